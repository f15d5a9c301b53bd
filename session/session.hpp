// A tunnel session: calibration, tare or measurement run — acquire, reduce, store, predict.
// The session kinds live in their own files (calibration_session.cpp, tare_session.cpp,
// measurement_session.cpp) and share session_context.hpp.
#pragma once

#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "session/observer.hpp"
#include "session/script.hpp"
#include "calibration/calibration_file.hpp"
#include "daq/device.hpp"
#include "daq/mock_tunnel.hpp"
#include "db/store.hpp"

namespace tl::session {

// How a session ended: all planned points done, or stopped (Ctrl-C, the operator) with every
// point taken before stored.
struct Outcome {
  bool complete = false;
  db::Id id = 0;  // the calibration, fit or run it stored (0 when nothing was stored)
  int points = 0;
  std::string summary;  // one line for the operator
};

// The devices and the store a session runs on. With the mock tunnel, `mock` is the device
// itself (so the session can set the tunnel's state); otherwise it is null.
struct Bench {
  db::Store& store;
  daq::Device& device;
  daq::MockTunnel* mock = nullptr;
};

class SessionContext;

class Session {
 public:
  Session(Bench bench, SessionHeader header, Observer observer, std::stop_token stop = {});
  ~Session();

  // Zero reading, then each case of the schedule: hang, acquire, next; then fit C and store
  // it. A calibration the cases cannot support is refused (tl::InputError) and nothing is
  // stored. The calibration file is also returned, for its report.
  Outcome calibrate(const CalibrationScript& script,
                    calibration::CalibrationFile* result = nullptr);

  // Zero reading, then the shaft flush with the wall and no model at each speed: the Z-force
  // error after the shaft-pressure correction, fitted against U and stored.
  Outcome tare(const TareScript& script, const StoredRef& calibration = {});

  // The vehicle, the calibration and fits; for each configuration a prediction (computed once
  // and kept in the store) and a zero reading; then each point acquired, reduced and stored.
  Outcome measure(const RunScript& script);

 private:
  std::unique_ptr<SessionContext> ctx_;
};

}  // namespace tl::session
