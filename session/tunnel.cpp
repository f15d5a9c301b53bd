// The mock tunnel's controls, and the prompts that stand for them on a real tunnel.
#include "session/tunnel.hpp"

#include <cmath>

#include "common/number_format.hpp"

namespace tl::session {

namespace {
bool ask(const Observer& o, const std::string& what) { return !o.prompt || o.prompt(what); }
}  // namespace

std::optional<std::string> TunnelRequests::flow(double speed, bool running) {
  if (running == running_ && (!running || std::abs(speed - speed_) < 1e-9)) return std::nullopt;
  running_ = running;
  speed_ = speed;
  if (!running) return "stop the tunnel and let the water settle";
  return "run the tunnel at " + format_in(speed, rig_.units.speed);
}

std::optional<std::string> TunnelRequests::model(double wall_height, double pitch, bool present) {
  if (std::abs(wall_height - height_) < 1e-9 && std::abs(pitch - pitch_) < 1e-12)
    return std::nullopt;
  height_ = wall_height;
  pitch_ = pitch;
  if (!present) return "remove the model; set the shaft flush with the wall";
  return "set the model at " + format_in(wall_height, rig_.units.length) +
         " wall-to-axis height, pitch " + format_fixed(pitch * 180 / M_PI, 1) + " deg";
}

MockTunnelControl::MockTunnelControl(daq::MockTunnel& mock, const RigConfig& rig,
                                     const Observer& observer, bool interactive)
    : mock_(mock), rig_(rig), observer_(observer), interactive_(interactive), requests_(rig) {}

bool MockTunnelControl::set_flow(double speed, bool running) {
  const auto request = requests_.flow(speed, running);
  if (interactive_ && request && !ask(observer_, *request)) return false;
  auto s = mock_.state();
  s.running = running;
  s.speed_mps = speed;
  mock_.set_state(s);
  return true;
}

bool MockTunnelControl::set_model(double wall_height, double pitch, bool present) {
  const auto request = requests_.model(wall_height, pitch, present);
  if (interactive_ && request && !ask(observer_, *request)) return false;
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
    : rig_(rig), observer_(observer), requests_(rig) {}

bool OperatorTunnel::set_flow(double speed, bool running) {
  const auto request = requests_.flow(speed, running);
  return !request || ask(observer_, *request);
}

bool OperatorTunnel::set_model(double wall_height, double pitch, bool present) {
  const auto request = requests_.model(wall_height, pitch, present);
  return !request || ask(observer_, *request);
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
