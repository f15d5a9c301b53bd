// What the session fuzz targets check in a script that was accepted: every number is usable.
#pragma once

#include <string>
#include <variant>

#include "session/script.hpp"
#include "tests/support/fuzz_invariants.hpp"

namespace tl::session::fuzz {

using tl::fuzz::require_finite;
using tl::fuzz::violated;

inline void require_non_negative(double v, const std::string& what) {
  require_finite(v, what);
  if (!(v >= 0)) violated(what + " is negative");
}

inline void require_positive(double v, const std::string& what) {
  require_finite(v, what);
  if (!(v > 0)) violated(what + " is not positive");
}

// The rig and the mock as the reduction and the simulated tunnel will use them.
inline void check_rig(const RigConfig& rig, const MockSettings& mock) {
  require_positive(rig.water_density, "rig.water_density");
  require_positive(rig.shaft_radius, "rig.shaft_radius");
  require_non_negative(rig.dynamometer_depth, "rig.dynamometer_depth");
  require_finite(rig.dynamometer_rotation, "rig.dynamometer_rotation");
  require_positive(rig.manometer.fluid_density, "rig.manometer.fluid_density");
  require_positive(rig.manometer.height_unit, "rig.manometer.unit");
  require_positive(rig.manometer.gravity, "rig.manometer.gravity");
  require_finite(rig.manometer_rest, "rig.manometer.rest_reading");
  require_non_negative(rig.manometer_sigma, "rig.manometer.sigma");
  require_non_negative(rig.speed_sigma, "rig.speed_sigma_relative");
  require_non_negative(rig.rpm_sigma, "rig.tunnel.rpm_sigma");
  require_positive(rig.units.speed.to_si, "rig.speed_unit");
  if (rig.tunnel) {
    require_positive(rig.tunnel->k, "rig.tunnel.per_rpm");
    require_finite(rig.tunnel->u0, "rig.tunnel.offset");
    require_non_negative(rig.tunnel->sigma_k, "rig.tunnel.sigma_per_rpm");
    require_non_negative(rig.tunnel->sigma_u0, "rig.tunnel.sigma_offset");
  }
  const daq::MockConfig& c = mock.config;
  require_finite(c.zero_offset_v, "rig.mock.zero_offset_v");
  require_finite(c.noise_v, "rig.mock.noise_v");
  if ((c.noise_v.array() < 0).any()) violated("rig.mock.noise_v is a negative σ");
  require_finite(c.drift_v_per_s, "rig.mock.drift_v_per_s");
  require_finite(c.hum_v, "rig.mock.hum_v");
  require_finite(c.hum_hz, "rig.mock.hum_hz");
  require_finite(c.pressure_coefficient, "rig.mock.shaft_pressure_coefficient");
  require_finite(c.window_a, "rig.mock.window_a");
  require_finite(c.window_b, "rig.mock.window_b");
  require_finite(c.window_c, "rig.mock.window_c");
  require_finite(mock.crossflow_drag, "rig.mock.crossflow_drag");
  require_finite(mock.separation_station, "rig.mock.separation_station");
}

// A point's speed in m/s, as the session will set the tunnel to it.
inline void check_point(const PointPlan& p, const RigConfig& rig) {
  const std::string where = "the point on line " + std::to_string(p.line) + ": ";
  require_finite(p.gap_over_d, where + "gap_over_d");
  if (p.height_m) require_positive(*p.height_m, where + "height");
  else require_positive(p.gap_over_d, where + "gap_over_d");
  require_finite(p.pitch_deg, where + "pitch_deg");
  if (p.speed) require_positive(*p.speed, where + "speed");
  if (p.rpm) {
    require_positive(*p.rpm, where + "rpm");
    if (!rig.tunnel) violated(where + "an rpm without a tunnel calibration");
    require_positive(rig.tunnel->speed(*p.rpm), where + "the speed at its rpm");
    require_finite(rig.tunnel->speed_sigma(*p.rpm, rig.rpm_sigma), where + "σ of that speed");
  }
  if (!p.speed && !p.rpm) violated(where + "no speed");
  if (p.manometer_h) require_finite(*p.manometer_h, where + "manometer_h");
}

inline void check_script(const SessionScript& script) {
  const SessionHeader& h = script.header;
  if (h.samples < 2) violated("fewer than 2 samples per point");
  require_positive(h.rate_hz, "session.rate_hz");
  check_rig(h.rig, h.mock);
  if (const auto* tare = std::get_if<TareScript>(&script.body))
    for (double u : tare->speeds) require_positive(u, "a tare speed");
  if (const auto* run = std::get_if<RunScript>(&script.body)) {
    if (run->points.empty()) violated("a run without points");
    if (run->manometer_h0) require_finite(*run->manometer_h0, "run.manometer_h0");
    if (run->prediction_curve < 0) violated("a negative prediction_curve");
    for (const PointPlan& p : run->points) check_point(p, h.rig);
  }
}

}  // namespace tl::session::fuzz
