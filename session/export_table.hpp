// The coefficient table of stored runs: measured coefficients beside their predictions.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "common/load.hpp"
#include "common/units.hpp"
#include "session/rig.hpp"
#include "db/records.hpp"

namespace tl::session {

// One measurement point of a run in its current reduction, with the prediction for its
// configuration when the store has one. Every value can be traced back in the store through
// run, point and calibration.
struct ExportRow {
  db::Id run = 0;
  int point = 0;  // the point's number among the run's measurements (db::PointRecord::number)
  db::Id point_id = 0;
  std::string vehicle;
  double pitch_deg = 0.0, gap_over_d = 0.0, speed_mps = 0.0;
  double cs = 0.0, u_cs = 0.0, cm = 0.0, u_cm = 0.0;
  double cx = 0.0, u_cx = 0.0, cy = 0.0, u_cy = 0.0, cz = 0.0, u_cz = 0.0;
  std::optional<double> cs_pred, cm_pred;
  // The predictions' discretization errors (coefficient units); missing when the prediction is,
  // or was stored without one (schema < 4, or a mesh too coarse to estimate).
  std::optional<double> cs_pred_error, cm_pred_error;
  std::string panels;  // the predictions' mesh, NTxNX; empty when the run recorded none
  std::optional<db::Id> calibration;
  std::vector<db::Id> fits;
  std::string run_status;  // open, complete or aborted: an exported table says which
  std::string quality;     // ok or clipped (db::PointQuality): a clipped point is not valid data
  std::vector<db::BudgetLineRecord> budget;  // the reduction's uncertainty budget, if stored
};

// Where a run's numbers come from: what a reviewer needs to trace them back.
// A zero reading of a run and the drift its closing reading measured (none when the run stopped
// before it, or was recorded before there were any).
struct ExportZeroDrift {
  int zero_reading = 0;  // its number among the run's zero readings
  std::optional<int> closing_zero_reading;
  double seconds = 0.0;
  Load6 drift_v = Load6::Zero(), signal_v = Load6::Zero();  // per load cell
};

struct ExportRunSource {
  db::Id run = 0;
  std::vector<ExportZeroDrift> zero_drift;
  std::string status, started_utc, finished_utc;
  std::string vehicle, vehicle_sha256;
  std::string panels;
  std::vector<std::pair<db::Id, std::string>> calibrations;  // id, name: those its rows use
  std::vector<std::pair<db::Id, std::string>> fits;          // id, kind
};

struct ExportTable {
  std::string database;  // the file it was read from
  std::vector<ExportRow> rows;
  std::vector<ExportRunSource> runs;
};

// The rows of one run, or of every measurement run (oldest first) when `run` is empty. Zero
// readings and points without a reduction are left out: they have no coefficients. The
// notebook is opened read-only (db::Reader): it is never written, and a read-only share or an
// archived (0444) notebook exports as well.
ExportTable export_table(const std::filesystem::path& notebook, std::optional<db::Id> run);
// Its rows only.
std::vector<ExportRow> export_rows(const std::filesystem::path& notebook,
                                   std::optional<db::Id> run);

// CSV with a header whose names carry the units: speed_ft_s (the lab's speed unit), pitch_deg.
// Empty cells where a prediction or its error is missing. Numbers at full double precision.
void write_csv(const ExportTable& table, const units::LabUnits& lab, std::ostream& out);

// What a CSV does not say, for the file beside it (FILE.meta.json): each column's unit and
// meaning (u is a standard uncertainty, k = 1), the lab's units it was written in (speed,
// force, moment, length), and the provenance of every run in it.
void write_csv_sidecar(const ExportTable& table, const units::LabUnits& lab, std::ostream& out);

// The sidecar with the rows: {"columns": [...], "provenance": {...}, "rows": [...]}, null for
// a missing prediction or error.
void write_json(const ExportTable& table, const units::LabUnits& lab, std::ostream& out);

// The uncertainty budgets, one line per point and source (docs/uncertainty.md): run, point,
// source, u (the source's standard uncertainty, k = 1, in unit), distribution, its contribution
// to the standard uncertainty of each coefficient (u_Cs ... u_Cm, k = 1), its share of u(Cs)²
// and u(Cm)², and what u is of. A point reduced before schema 7 has no lines.
void write_budget_csv(const ExportTable& table, std::ostream& out);

}  // namespace tl::session
