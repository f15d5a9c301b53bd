// A tunnel session: calibration, tare or measurement run — acquire, reduce, store, predict.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <stop_token>
#include <vector>

#include "session/observer.hpp"
#include "session/predictor.hpp"
#include "session/script.hpp"
#include "session/tunnel.hpp"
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
  struct Acquired;
  std::optional<Acquired> acquire(const std::string& what);
  // The calibration a session uses and its id; a calibration file not yet in the store comes
  // back with id 0 and its record in `to_store`, for the caller to store once nothing can
  // refuse the session any more.
  calibration::CalibrationFile resolve_calibration(const StoredRef& ref, db::Id* id,
                                                   std::optional<db::CalibrationRecord>* to_store);

  Bench bench_;
  SessionHeader header_;
  Observer observer_;
  std::stop_token stop_;
  std::unique_ptr<Tunnel> tunnel_;
};

// The mock tunnel's true hydrodynamic load for a session: the potential-flow prediction of the
// configuration the model is in, plus the viscous cross-flow term, as the balance sees it.
// Predictions are registered by the session before the tunnel is set to them. It keeps copies
// of what it needs, and the mock's load function shares its ownership: the function stays
// valid however long the mock keeps it.
class MockLoads : public std::enable_shared_from_this<MockLoads> {
 public:
  MockLoads(const Predictor& predictor, const SessionHeader& header);
  void add(double wall_height, double pitch, const Load6& per_q);
  daq::LoadFunction function();

  // The load on wall axes about the pivot that the mock puts on the model (no rig effects).
  Load6 model_load(const daq::TunnelState& state) const;

 private:
  model::Profile profile_;
  Eigen::Vector3d pivot_;
  RigConfig rig_;
  MockSettings mock_;
  mutable std::mutex mutex_;  // the session adds while the mock's thread may read
  std::vector<std::tuple<double, double, Load6>> table_;
};

}  // namespace tl::session
