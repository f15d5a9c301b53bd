// Running one session script from its file to its stored result: the command line's `record`
// and the window's sessions both go through here.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>

#include "calibration/calibration_file.hpp"
#include "session/lab_units.hpp"
#include "session/observer.hpp"
#include "session/script.hpp"
#include "session/session.hpp"

namespace tl::session {

struct SessionRequest {
  std::filesystem::path script;
  std::filesystem::path database;  // created when missing
  std::string device;              // overrides the script's [session] device when not empty
  std::optional<std::uint64_t> seed;  // overrides the mock tunnel's [rig.mock] seed
  std::optional<bool> interactive;    // overrides the script's: wait for the operator at prompts
  // Overrides the rig's [rig.mock] realtime: pace the mock tunnel at the scan rate (a live view).
  std::optional<bool> realtime_mock;
  // Override the rig's units in what the session says (the script's numbers stay in its own).
  UnitOptions units;
};

struct SessionResult {
  SessionKind kind = SessionKind::Run;
  Outcome outcome;
  // A calibration session's calibration, complete, for its report.
  std::optional<calibration::CalibrationFile> calibration;
};

// What a session runs on, told before anything is taken.
struct SessionStart {
  std::string device;  // "mock tunnel (simulated data, seed 1)" or the device file
  const SessionHeader& header;  // the script's, with the request's overrides
};

// Loads the script, opens the device and the database, runs the session and closes them again
// before it returns; `started` hears what it runs on first. A session refused or failed
// before it stored anything leaves no new database behind (a typo at 2 a.m. must not litter
// the folder with empty notebooks); an existing one is never removed. Errors propagate.
SessionResult run_session(const SessionRequest& request, const Observer& observer,
                          std::stop_token stop,
                          const std::function<void(const SessionStart&)>& started = {});

// "calibration", "tare" or "run".
std::string to_string(SessionKind kind);

}  // namespace tl::session
