// The session's whole life: script, device, store, dispatch, and the clean-up of a refused one.
#include "session/run_session.hpp"

#include <memory>
#include <system_error>

#include "daq/device_factory.hpp"
#include "db/store.hpp"
#include "session/rig.hpp"

namespace tl::session {
namespace {

// True when the store holds no calibration, fit or run: a new database a refused session made.
bool holds_no_session(db::Store& store) {
  using db::FitKind;
  if (!store.runs().empty() || !store.calibrations().empty()) return false;
  for (FitKind k : {FitKind::WindowDeflection, FitKind::TunnelSpeed, FitKind::Zero})
    if (store.latest_fit(k)) return false;
  return true;
}

void remove_database_files(const std::filesystem::path& db) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::filesystem::remove(db.string() + suffix, ec);
}

SessionResult dispatch(const SessionScript& script, Session& session) {
  SessionResult result;
  if (const auto* c = std::get_if<CalibrationScript>(&script.body)) {
    result.kind = SessionKind::Calibration;
    calibration::CalibrationFile file;
    result.outcome = session.calibrate(*c, &file);
    if (result.outcome.complete) result.calibration = std::move(file);
  } else if (const auto* t = std::get_if<TareScript>(&script.body)) {
    result.kind = SessionKind::Tare;
    result.outcome = session.tare(*t);
  } else {
    result.kind = SessionKind::Run;
    result.outcome = session.measure(std::get<RunScript>(script.body));
  }
  return result;
}

}  // namespace

std::string to_string(SessionKind kind) {
  switch (kind) {
    case SessionKind::Calibration:
      return "calibration";
    case SessionKind::Tare:
      return "tare";
    case SessionKind::Run:
      break;
  }
  return "run";
}

SessionResult run_session(const SessionRequest& request, const Observer& observer,
                          std::stop_token stop,
                          const std::function<void(const SessionStart&)>& started) {
  SessionScript script = load_session_script(request.script);
  SessionHeader& h = script.header;
  if (!request.device.empty()) h.device = request.device;
  if (request.seed) h.mock.config.seed = *request.seed;
  if (request.interactive) h.interactive = *request.interactive;
  h.rig.units = with_options(h.rig.units, request.units);

  daq::DeviceOptions options;
  options.mock = consistent_mock_config(h.mock, h.rig);
  if (request.realtime_mock) options.mock.realtime = *request.realtime_mock;
  const std::unique_ptr<daq::Device> device = daq::make_device(h.device, options);
  auto* mock = dynamic_cast<daq::MockTunnel*>(device.get());
  if (started)
    started({mock ? "mock tunnel (simulated data, seed " + std::to_string(h.mock.config.seed) + ")"
                  : h.device,
             h});

  const bool created = !std::filesystem::exists(request.database);
  db::OpenOptions create;
  create.mode = db::OpenMode::CreateOrOpen;
  auto store = std::make_unique<db::Store>(request.database, create);
  try {
    Session session({*store, *device, mock}, h, observer, std::move(stop));
    return dispatch(script, session);
  } catch (...) {
    bool empty = false;
    try {
      empty = created && holds_no_session(*store);
    } catch (...) {
      // The store itself failed: keep the file, and report the first error, not this one.
    }
    if (empty) {
      store.reset();
      remove_database_files(request.database);
    }
    throw;
  }
}

}  // namespace tl::session
