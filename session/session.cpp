// The Session facade: one context, three kinds of session.
#include "session/session.hpp"

#include "session/session_context.hpp"

namespace tl::session {

Session::Session(Bench bench, SessionHeader header, Observer observer, std::stop_token stop)
    : ctx_(std::make_unique<SessionContext>(bench, std::move(header), std::move(observer),
                                            std::move(stop))) {}

Session::~Session() = default;

Outcome Session::calibrate(const CalibrationScript& script, calibration::CalibrationFile* result) {
  return run_calibration(*ctx_, script, result);
}

Outcome Session::tare(const TareScript& script, const StoredRef& calibration) {
  return run_tare(*ctx_, script, calibration);
}

Outcome Session::measure(const RunScript& script) { return run_measurement(*ctx_, script); }

}  // namespace tl::session
