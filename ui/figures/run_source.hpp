// Reads what the figures of one run need from a TunnelLab database (through the db module).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "db/reader.hpp"
#include "db/records.hpp"
#include "model/geometry/panel_count.hpp"
#include "ui/figures/run_figures.hpp"

namespace tl::ui {


struct RunSource {
  RunFigureInput input;
  std::vector<std::string> messages;  // what a person should know: missing predictions, skips
};

// Every Measurement point of the run that has a current reduction, the run's vehicle and date,
// and the stored predictions for the vehicle and the panel count (given, else recorded in the
// run; without either, no predictions): see add_predictions. Throws tl::InputError when there
// is no such run.
RunSource read_run(db::Reader& reader, db::Id run_id, std::optional<model::PanelCount> panels = {});

// Sets source.input.predictions to the curve of each pitch angle of source.input.points: every
// stored prediction of the vehicle at the panel count (given or recorded in the run) at that
// pitch, from its smallest to its largest measured gap/D (the measured configurations and the
// curve a session adds between them). Its messages say what is missing. Used by read_run and
// by the GUI each time a followed run grows.
void add_predictions(db::Reader& reader, const std::optional<db::VehicleRecord>& vehicle,
                     const db::RunRecord& run, std::optional<model::PanelCount> panels,
                     RunSource& source);

// The figures' input from the points of a snapshot, without predictions.
RunFigureInput run_input(const db::RunRecord& run,
                         const std::vector<db::PointWithReduction>& points);

}  // namespace tl::ui
