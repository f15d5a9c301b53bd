// Reads what the figures of one run need from a TunnelLab database (through the db module).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "db/reader.hpp"
#include "db/records.hpp"
#include "ui/figures/run_figures.hpp"

namespace tl::ui {

// The BIEM discretisation whose predictions are plotted.
struct PanelCount {
  int nt = 0;  // around
  int nx = 0;  // along
};

// "24x40" (or "24×40") -> {24, 40}; throws tl::InputError naming `field` otherwise.
PanelCount parse_panel_count(const std::string& text, const std::string& field = "--panels");

// The panel count a run recorded in its configuration JSON: the first object (depth first)
// holding integer "panels_nt" and "panels_nx", or a "panels" object with "around" and "along"
// (as tl::session records it); nothing otherwise.
std::optional<PanelCount> recorded_panel_count(const std::string& configuration_json);

struct RunSource {
  RunFigureInput input;
  std::vector<std::string> messages;  // what a person should know: missing predictions, skips
};

// Every Measurement point of the run that has a current reduction, the run's vehicle and date,
// and the stored predictions for the vehicle and the panel count (given, else recorded in the
// run; without either, no predictions): see add_predictions. Throws tl::InputError when there
// is no such run.
RunSource read_run(db::Reader& reader, db::Id run_id, std::optional<PanelCount> panels = {});

// Sets source.input.predictions to the curve of each pitch angle of source.input.points: every
// stored prediction of the vehicle at the panel count (given or recorded in the run) at that
// pitch, from its smallest to its largest measured gap/D (the measured configurations and the
// curve a session adds between them). Its messages say what is missing. Used by read_run and
// by the GUI each time a followed run grows.
void add_predictions(db::Reader& reader, const std::optional<db::VehicleRecord>& vehicle,
                     const db::RunRecord& run, std::optional<PanelCount> panels, RunSource& source);

// The figures' input from the points of a snapshot, without predictions.
RunFigureInput run_input(const db::RunRecord& run,
                         const std::vector<db::PointWithReduction>& points);

}  // namespace tl::ui
