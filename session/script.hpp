// Session scripts (TOML): a calibration, a tare (window-deflection) run, or a measurement run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "model/prediction/accuracy.hpp"
#include "session/rig.hpp"

namespace tl::session {

enum class SessionKind { Calibration, Tare, Run };

// What every script has: who runs it, on what, with which rig.
struct SessionHeader {
  SessionKind kind = SessionKind::Run;
  std::string file;  // the script's path, for messages and provenance
  std::string operator_name;
  std::string notes;
  std::string device = "mock";  // "mock" or "/dev/comediN"; the command line may override it
  bool interactive = false;     // wait for the operator at each step (Enter), or go on
  std::size_t samples = 500;    // scans per point (the thesis: 500 at 100 Hz)
  double rate_hz = 100.0;
  RigConfig rig;
  MockSettings mock;
};

struct CalibrationScript {
  std::filesystem::path schedule;  // the calibration schedule (calibration/schedule.hpp)
  int schedule_line = 0;
  std::string name;
  std::optional<std::filesystem::path> out;  // also write the calibration file here
};

struct TareScript {
  std::vector<double> speeds;  // m/s, each > 0: the shaft flush with the wall, no model
};

// A reference to a stored calibration or fit: the newest, a row id, or (fits only) none.
// A calibration may also be a calibration file (`tunnellab calibrate --out`, checksum verified),
// stored in the database when the session starts unless the same calibration is there already.
struct StoredRef {
  enum class Kind { Latest, Id, None, File } kind = Kind::Latest;
  long long id = 0;
  std::filesystem::path file;  // Kind::File
  int line = 0;                // where the script says it (its table's line when it is left out)
  std::string field;           // e.g. "run.calibration", for messages
};

// One configuration and speed to measure. Speed from `speed` (m/s) or from `rpm` through
// the rig's tunnel calibration; the manometer height at speed is read from the mock or,
// on real hardware, given here (manometer units) or asked of the operator.
struct PointPlan {
  double gap_over_d = 0.0;         // or, with height_m, worked out when the vehicle is known
  std::optional<double> height_m;  // wall to the body axis at the pivot (`height_in`, `height_m`)
  double pitch_deg = 0.0;
  std::optional<double> speed;  // m/s
  std::optional<double> rpm;
  std::optional<double> manometer_h;
  int line = 0;  // where it was written, for messages
};

struct RunScript {
  std::filesystem::path vehicle;
  int vehicle_line = 0;
  StoredRef calibration;
  StoredRef deflection_fit;
  int panels_nt = 0, panels_nx = 0;    // 0 = the vehicle file's own counts
  // `accuracy = "0.5%"`: the panel count is chosen to meet it (from panels, or the file's, up)
  // at the run's configuration nearest the wall, and used for the whole run.
  std::optional<double> accuracy;
  model::AccuracySource accuracy_source;  // where it was written, for a refusal
  std::optional<double> manometer_h0;  // at rest, manometer units (real hardware)
  std::vector<PointPlan> points;       // in the order they are taken
  // Extra BIEM predictions per pitch angle, between its smallest and largest measured gap/D,
  // so that the plots draw the predicted curve and not straight lines between the measured
  // configurations. Computed after the last point; 0 = none.
  int prediction_curve = 12;
};

struct SessionScript {
  SessionHeader header;
  std::variant<CalibrationScript, TareScript, RunScript> body;
};

// Reads a script; paths in it are relative to the script's folder. load_session_script also
// checks that the vehicle and schedule files it names exist. Errors are tl::InputError
// naming the file, the line and the key; unknown keys are refused (a typo is never ignored).
SessionScript parse_session_script(const std::string& text, const std::filesystem::path& file);
SessionScript load_session_script(const std::filesystem::path& file);

}  // namespace tl::session
