// The plain records the store reads and writes: vehicles, calibrations, fits, runs, points,
// reductions, predictions.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/load.hpp"

namespace tl::db {

// A row id. 0 means "not stored yet"; the store fills it in.
using Id = std::int64_t;

// The vehicle geometry as it was given: the file's whole text, so a run can be re-predicted
// years later from the database alone. The store computes geometry_sha256 from geometry_text.
struct VehicleRecord {
  Id id = 0;
  std::string name;
  std::string source_file;      // the file name it was read from (informative only)
  std::string geometry_text;    // the file's content, byte for byte
  std::string geometry_sha256;  // hex SHA-256 of geometry_text (filled in by the store)
  double frontal_area_m2 = 0;   // S, the reference area of the coefficients
  double length_m = 0;          // L, the reference length of the moment coefficient
  std::string created_utc;      // filled in by the store when empty
};

// A balance calibration: volts (zero-corrected) -> six loads, loads = matrix * volts.
struct CalibrationRecord {
  Id id = 0;
  std::string name;
  std::string source_file;  // the schedule or data file it was computed from
  tl::Matrix6 matrix = tl::Matrix6::Zero();
  std::string units;           // e.g. "N/V (rows Fx Fy Fz), N·m/V (rows Mx My Mz)"
  std::string report_json;     // the calibration module's report (residuals, condition, ...)
  std::string cases_json;      // the load cases and their readings the matrix was fitted to
  std::string checksum;        // hex SHA-256 of matrix + cases_json (filled in by the store)
  std::string calibrated_utc;  // when the calibration was performed (ISO-8601 UTC)
  std::string created_utc;     // when it was stored (filled in by the store when empty)
  std::string notes;
  // The calibration session whose points (the zero reading and every case, raw scans kept) it
  // was fitted from; none for one read from a file or stored before schema 6.
  std::optional<Id> session_run_id;
};

enum class FitKind { WindowDeflection, TunnelSpeed, Zero };
std::string_view to_string(FitKind kind);
FitKind fit_kind_from_string(std::string_view text);  // throws tl::StorageError on unknown text

// A correction fit, e.g. window-deflection load as a polynomial of speed, or the tunnel speed
// as a function of RPM/manometer head. What the coefficients mean is said in `model`.
struct CorrectionFitRecord {
  Id id = 0;
  FitKind kind = FitKind::WindowDeflection;
  std::string model;  // e.g. "poly2(U) per load component", free text, documented
  std::vector<double> coefficients;
  std::string data_json;    // the points the fit was made from
  double residual = 0;      // RMS residual of the fit, in the fitted quantity's SI unit
  std::string created_utc;  // filled in by the store when empty
  std::string notes;
  // The tare session whose points (raw scans, speeds, manometer readings) it was fitted from;
  // none for a fit not measured here (the tunnel's RPM line) or stored before schema 6.
  std::optional<Id> session_run_id;
};

enum class RunStatus { Open, Complete, Aborted };
std::string_view to_string(RunStatus status);
RunStatus run_status_from_string(std::string_view text);

// What a run is the sitting of: a measurement with a vehicle, or a calibration or tare session
// (no vehicle), whose points are stored as they are taken so that a stopped one can go on.
enum class RunKind { Measurement, Calibration, Tare };
std::string_view to_string(RunKind kind);
RunKind run_kind_from_string(std::string_view text);

// One sitting in the tunnel: a measurement run with one vehicle, one calibration and one set of
// fits, or a calibration or tare session (schema 6).
struct RunRecord {
  Id id = 0;
  RunKind kind = RunKind::Measurement;
  Id vehicle_id = 0;  // 0 (NULL) exactly for a calibration or tare session
  std::optional<Id> calibration_id;  // absent for a calibration run itself
  std::vector<Id> fit_ids;
  std::string operator_name;
  std::string notes;
  std::string started_utc;   // ISO-8601 UTC, filled in by the store when empty
  std::string finished_utc;  // empty while open
  std::string configuration_json;
  std::string device;           // e.g. "comedi:/dev/comedi0" or "mock"
  std::string program_version;  // filled in with tl::kVersion when empty
  RunStatus status = RunStatus::Open;
  // The process recording it (db/recorder.hpp), filled in by the store when empty; "" for a
  // run recorded before schema 5.
  std::string recorder;
};

enum class PointKind { Zero, Tare, Measurement, CalibrationCase };
std::string_view to_string(PointKind kind);
PointKind point_kind_from_string(std::string_view text);

// Whether a point's samples are all data: `clipped` when any sample of any channel sat at an end
// of the converter's scale (a load cell or its conditioner out of range). Such a point's mean is
// biased by an unknown amount, so it never gets a normal uncertainty (schema 6).
enum class PointQuality { Ok, Clipped };
std::string_view to_string(PointQuality quality);
PointQuality point_quality_from_string(std::string_view text);

// The raw scans of one point exactly as the board gave them, so the point can be reprocessed.
// counts is scan-major: counts[scan * channels + channel]. volts = offset + gain * count.
struct RawScans {
  int channels = 0;
  int scans = 0;
  std::vector<std::int32_t> counts;
  std::vector<double> volts_per_count;  // gain, one per channel
  std::vector<double> volts_offset;     // offset, one per channel
};

// One acquired point: the tunnel's state and the averaged channels, with the raw scans.
struct PointRecord {
  Id id = 0;
  Id run_id = 0;
  int sequence = 0;  // 1, 2, ... within the run over every kind (unique per run; the store's key)
  // 1, 2, ... among the run's points of its kind: "point 3" is the third measurement wherever a
  // person sees it (export, db points, the window, messages). Read, never stored.
  int number = 0;
  PointKind kind = PointKind::Measurement;
  double speed_mps = 0;
  double rpm = 0;
  double manometer_h_m = 0;   // manometer reading (head of water, m)
  double manometer_h0_m = 0;  // manometer reading at rest
  double height_m = 0;        // wall-to-axis height h
  double pitch_rad = 0;       // pitch angle, > 0 turns the bow away from the wall
  double gap_over_d = 0;
  std::vector<double> mean_v;  // per channel, volts
  std::vector<double> std_v;   // per channel, volts
  RawScans raw;
  // Samples at an end of the converter's scale, per channel; empty when unknown (a point
  // stored before schema 6). The store sets quality from them when they are given.
  std::vector<int> clipped;
  PointQuality quality = PointQuality::Ok;
  // A zero reading taken at the end of a tare or of a model position (schema 8): the opening
  // zero reading it closes, whose drift it measures. None for every other point.
  std::optional<Id> closes_zero_id;
  std::string acquired_utc;  // ISO-8601 UTC (the first scan's), filled in by the store when empty
  std::string notes;
};

// One line of a reduction's uncertainty budget (calibration::BudgetLine as stored, schema 7):
// a source's standard uncertainty (k = 1) and its contribution to each coefficient's.
struct BudgetLineRecord {
  std::string source;  // "point_scatter", "speed", ... (docs/uncertainty.md)
  std::string description;
  double u = 0;  // the source's standard uncertainty, in `unit`
  std::string unit;
  std::string distribution;  // "normal" or "rectangular"
  double u_cs = 0, u_cx = 0, u_cy = 0, u_cz = 0, u_cm = 0;  // |sensitivity| × u
};

// One reduction of one point with one calibration and one set of fits. A point may have many
// (reprocessing adds one); exactly one of them is current.
struct ReductionRecord {
  Id id = 0;
  Id point_id = 0;
  std::optional<Id> calibration_id;
  std::vector<Id> fit_ids;
  std::optional<Id> zero_point_id;        // the zero reading subtracted
  tl::Load6 loads = tl::Load6::Zero();    // N and N·m, after corrections
  tl::Load6 u_loads = tl::Load6::Zero();  // standard uncertainties of loads
  double speed_mps = 0;                   // the speed used for the coefficients
  double density_kgm3 = 0;                // the water density used
  double cs = 0, u_cs = 0;
  double cx = 0, u_cx = 0;
  double cy = 0, u_cy = 0;
  double cz = 0, u_cz = 0;
  double cm = 0, u_cm = 0;
  std::string created_utc;      // filled in by the store when empty
  std::string program_version;  // filled in with tl::kVersion when empty
  bool is_current = true;
  std::string notes;
  // Its uncertainty budget, one line per source (empty for reductions stored before schema 7);
  // u_cs, ..., u_cm above are its root sum.
  std::vector<BudgetLineRecord> budget;
};

// A BIEM prediction for one configuration of one vehicle.
struct PredictionRecord {
  Id id = 0;
  std::string vehicle_sha256;
  int panels_nt = 0;  // panels around
  int panels_nx = 0;  // panels along
  double gap_over_d = 0;
  double pitch_rad = 0;
  double cs = 0, cm = 0, cx = 0, cy = 0, cz = 0;
  // The discretization error of each, in its units; NaN = missing (not estimated, or stored
  // by a program before schema 4). error_method says how it was estimated, or why it is missing.
  double cs_error = std::numeric_limits<double>::quiet_NaN();
  double cm_error = std::numeric_limits<double>::quiet_NaN();
  double cx_error = std::numeric_limits<double>::quiet_NaN();
  double cz_error = std::numeric_limits<double>::quiet_NaN();
  std::string error_method;
  std::string added_mass_json;
  double solve_seconds = 0;     // wall-clock time of the solution
  std::string timing_json;      // per-step timings, if any
  std::string program_version;  // filled in with tl::kVersion when empty
  std::string created_utc;
};

// What identifies a prediction: the same key gives the same answer, so it is computed once.
struct PredictionKey {
  std::string vehicle_sha256;
  int panels_nt = 0;
  int panels_nx = 0;
  double gap_over_d = 0;
  double pitch_rad = 0;
  std::string program_version;  // empty: any version (the newest is returned)
};

// A point with its current reduction, as the GUI and the exporters want it.
struct PointWithReduction {
  PointRecord point;  // raw.counts left empty unless asked for
  std::optional<ReductionRecord> reduction;
};

// The quality of a point's current reduction: clipped when the point clipped or the zero
// reading it subtracted did (found among `run`, the points of its run).
PointQuality reduction_quality(const PointWithReduction& point,
                               const std::vector<PointWithReduction>& run);

// One line of a list of runs: the run with the names and counts a person wants beside it.
struct RunSummary {
  RunRecord run;
  std::string vehicle_name;
  std::string calibration_name;  // empty when the run has none
  int points = 0;  // measurement points, calibration cases or tare speeds (not zero readings)
  int reduced_points = 0;  // measurement points with a current reduction
};

}  // namespace tl::db
