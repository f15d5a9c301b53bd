// The mock tunnel's controls, and the prompts that stand for them on a real tunnel.
#include "session/tunnel.hpp"

#include <cmath>

#include "common/number_format.hpp"
#include "session/speed_text.hpp"

namespace tl::session {

MockTunnelControl::MockTunnelControl(daq::MockTunnel& mock, const RigConfig& rig,
                                     const Observer& observer, bool interactive)
    : mock_(mock), rig_(rig), observer_(observer), interactive_(interactive) {}

bool MockTunnelControl::set_flow(double speed, bool running) {
  auto s = mock_.state();
  s.running = running;
  s.speed_mps = speed;
  mock_.set_state(s);
  return true;
}

bool MockTunnelControl::set_model(double wall_height, double pitch, bool present) {
  auto s = mock_.state();
  s.height_m = wall_height;
  s.pitch_rad = pitch;
  mock_.set_state(s);
  present_ = present;
  return true;
}

bool MockTunnelControl::hang(const Load6& load, const std::string& description) {
  if (interactive_ && observer_.prompt && !observer_.prompt(description)) return false;
  auto s = mock_.state();
  s.hung_load = load;
  mock_.set_state(s);
  return true;
}

std::optional<double> MockTunnelControl::manometer(std::optional<double>) {
  return rig_.manometer_rest + mock_.read_manometer_m() / rig_.manometer.height_unit;
}

OperatorTunnel::OperatorTunnel(const RigConfig& rig, const Observer& observer)
    : rig_(rig), observer_(observer) {}

namespace {
bool ask(const Observer& o, const std::string& what) { return !o.prompt || o.prompt(what); }
}  // namespace

bool OperatorTunnel::set_flow(double speed, bool running) {
  if (running == running_ && (!running || std::abs(speed - speed_) < 1e-9)) return true;
  running_ = running;
  speed_ = speed;
  if (!running) return ask(observer_, "stop the tunnel and let the water settle");
  return ask(observer_, "run the tunnel at " + format_speed(speed, rig_.speed_unit));
}

bool OperatorTunnel::set_model(double wall_height, double pitch, bool present) {
  if (std::abs(wall_height - height_) < 1e-9 && std::abs(pitch - pitch_) < 1e-12) return true;
  height_ = wall_height;
  pitch_ = pitch;
  if (!present) return ask(observer_, "remove the model; set the shaft flush with the wall");
  return ask(observer_, "set the model at " + format_length(wall_height, "in") +
                            " wall-to-axis height, pitch " + format_fixed(pitch * 180 / M_PI, 1) +
                            " deg");
}

bool OperatorTunnel::hang(const Load6&, const std::string& description) {
  return ask(observer_, description);
}

std::optional<double> OperatorTunnel::manometer(std::optional<double> given) {
  if (given) return given;
  if (!observer_.ask_number) return std::nullopt;
  return observer_.ask_number("manometer height (" + rig_.manometer_unit + ")");
}

}  // namespace tl::session
