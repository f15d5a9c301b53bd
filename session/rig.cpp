// The rig configuration read from TOML, and the mock tunnel's settings beside it.
#include "session/rig.hpp"

#include <Eigen/LU>  // determinant()
#include <cmath>
#include <sstream>

#include "common/read_file.hpp"
#include "common/units.hpp"

namespace tl::session {
namespace {

// `key = "-x -y +z"`: where the dynamometer's x, y and z axes point, in wall axes. A
// left-handed set (a mirror image, e.g. one axis flipped) is refused with the field named.
Eigen::Matrix3d axes_of(TomlTable& t, const char* key, const Eigen::Matrix3d& fallback) {
  const auto text = t.optional<std::string>(key);
  if (!text) return fallback;
  std::istringstream words(*text);
  std::vector<std::string> names;
  for (std::string w; words >> w;) names.push_back(w);
  if (names.size() != 3)
    t.fail(key, "expected three axes such as \"-x -y +z\" (the dynamometer's x, y, z in wall axes)");
  Eigen::Matrix3d r = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const std::string& n = names[static_cast<std::size_t>(i)];
    if (n.size() != 2 || (n[0] != '+' && n[0] != '-') || n[1] < 'x' || n[1] > 'z')
      t.fail(key, "'" + n + "' is not an axis: expected +x, -x, +y, -y, +z or -z");
    r(n[1] - 'x', i) = n[0] == '+' ? 1.0 : -1.0;
  }
  if (std::abs(std::abs(r.determinant()) - 1.0) > 1e-12)
    t.fail(key, "names a wall axis twice: the three must be x, y and z in some order");
  if (r.determinant() < 0)
    t.fail(key, "is left-handed (a mirror image): a dynamometer's axes are a rotation of the "
                "wall axes, so one of these senses is wrong");
  return r;
}

}  // namespace

calibration::TypeBUncertainties RigConfig::default_uncertainty() {
  calibration::TypeBUncertainties u;
  u.shaft_radius_m = rig_defaults::kShaftRadiusSigma;
  u.water_density_kgm3 = rig_defaults::kWaterDensitySigma;
  u.weight_relative = rig_defaults::kCalibrationWeightSigma;
  u.lever_arm_m = rig_defaults::kLeverArmSigma;
  u.zero_drift_v_per_s = rig_defaults::kZeroDriftRate;
  return u;
}

RigConfig parse_rig(TomlTable t) {
  RigConfig rig;
  // The lab's units: each key's unit read by the one owner, a bad name refused with its line.
  auto lab_unit = [&t](const char* key, units::Quantity q, const units::Unit& fallback) {
    const auto name = t.optional<std::string>(key);
    return name ? units::parse_unit(q, *name, t.file(), t.line(key), t.field(key)) : fallback;
  };
  auto& lab = rig.units;
  lab.length = lab_unit("length_unit", units::Quantity::Length, lab.length);
  lab.speed = lab_unit("speed_unit", units::Quantity::Speed, lab.speed);
  lab.force = lab_unit("force_unit", units::Quantity::Force, lab.force);
  lab.moment = lab_unit("moment_unit", units::Quantity::Moment, units::moment_of(lab.force));
  rig.file_units = lab;
  const double length_si = lab.length.to_si;
  auto length = [&](const char* key, double fallback_m) {
    auto v = t.optional<double>(key);
    if (!v) return fallback_m;
    if (*v < 0) t.fail(key, "must not be negative");
    return *v * length_si;
  };
  rig.shaft_radius = length("shaft_radius", rig.shaft_radius);
  rig.dynamometer_depth = length("dynamometer_depth", rig.dynamometer_depth);
  if (rig.shaft_radius <= 0) t.fail("shaft_radius", "must be positive");

  rig.dynamometer_rotation = axes_of(t, "dynamometer_axes", rig.dynamometer_rotation);
  if (auto off = t.numbers("dynamometer_offset")) {
    if (off->size() != 2)
      t.fail("dynamometer_offset", "expected [x, y]: the centre's offset from the shaft axis");
    rig.dynamometer_offset = Eigen::Vector2d((*off)[0], (*off)[1]) * length_si;
  }

  rig.water_density = t.get_or("water_density", rig.water_density);
  if (!(rig.water_density > 500 && rig.water_density < 1500))
    t.fail("water_density", "expected the density of water in kg/m³ (500..1500)");

  if (auto m = t.table("manometer")) {
    rig.manometer.fluid_density = m->get_or("fluid_density", rig.manometer.fluid_density);
    if (!(rig.manometer.fluid_density > 0)) m->fail("fluid_density", "must be positive (kg/m³)");
    const std::string hu = m->get_or<std::string>("unit", "in");
    rig.manometer.height_unit =
        units::parse_unit(units::Quantity::Length, hu, m->file(), m->line("unit"), m->field("unit"))
            .to_si;
    rig.manometer_unit = hu;
    rig.manometer_rest = m->get_or("rest_reading", rig.manometer_rest);
    rig.manometer_sigma = m->get_or("sigma", rig.manometer_sigma);
    if (!(rig.manometer_sigma >= 0)) m->fail("sigma", "must not be negative");
    m->finish();
  }

  rig.speed_sigma = t.get_or("speed_sigma_relative", rig.speed_sigma);
  if (!(rig.speed_sigma >= 0 && rig.speed_sigma < 1))
    t.fail("speed_sigma_relative", "expected a fraction between 0 and 1");

  rig.zero_drift_warning = t.get_or("zero_drift_warning", rig.zero_drift_warning);
  if (!(rig.zero_drift_warning > 0 && rig.zero_drift_warning < 1))
    t.fail("zero_drift_warning",
           "expected a fraction between 0 and 1 of a load cell's largest signal (0.01 is 1 %)");

  if (auto tc = t.table("tunnel")) {
    // U = k·RPM + U0, k and U0 in the rig's speed unit.
    TunnelSpeedCalibration cal;
    const double su = rig.units.speed.to_si;
    cal.k = tc->required<double>("per_rpm") * su;
    cal.u0 = tc->get_or("offset", 0.0) * su;
    cal.sigma_k = tc->get_or("sigma_per_rpm", 0.0) * su;
    cal.sigma_u0 = tc->get_or("sigma_offset", 0.0) * su;
    rig.rpm_sigma = tc->get_or("rpm_sigma", rig.rpm_sigma);
    if (!(cal.k > 0)) tc->fail("per_rpm", "must be positive: the speed grows with the RPM");
    // Standard uncertainties: a negative one would silently count as its square.
    for (const char* key : {"sigma_per_rpm", "sigma_offset", "rpm_sigma"})
      if (tc->get_or(key, 0.0) < 0) tc->fail(key, "must not be negative");
    tc->finish();
    rig.tunnel = cal;
  }
  if (auto u = t.table("uncertainty")) {
    auto sigma = [&](const char* key, double fallback, double scale) {
      auto v = u->optional<double>(key);
      if (!v) return fallback;
      if (!(*v >= 0)) u->fail(key, "must not be negative (a standard uncertainty)");
      return *v * scale;
    };
    auto& b = rig.uncertainty;
    b.shaft_radius_m = sigma("shaft_radius", b.shaft_radius_m, length_si);
    b.lever_arm_m = sigma("lever_arm", b.lever_arm_m, length_si);
    b.water_density_kgm3 = sigma("water_density", b.water_density_kgm3, 1.0);
    b.weight_relative = sigma("weight_relative", b.weight_relative, 1.0);
    b.zero_drift_v_per_s = sigma("zero_drift_v_per_s", b.zero_drift_v_per_s, 1.0);
    u->finish();
  }
  t.allow({"mock"});
  t.finish();
  return rig;
}

MockSettings parse_mock(std::optional<TomlTable> t, const RigConfig& rig) {
  MockSettings mock;
  mock.config.water_density = rig.water_density;
  if (!t) return mock;
  auto& c = mock.config;
  c.dynamometer_axes = axes_of(*t, "dynamometer_axes", c.dynamometer_axes);
  if (auto r = t->optional<double>("shaft_radius")) {
    const std::string lu = t->get_or<std::string>("length_unit", "in");
    const units::Unit unit = units::parse_unit(units::Quantity::Length, lu, t->file(),
                                               t->line("length_unit"), t->field("length_unit"));
    if (!(*r > 0)) t->fail("shaft_radius", "must be positive");
    c.shaft_radius_m = unit.in_si(*r);
  }
  c.speed_error_relative = t->get_or("speed_error_relative", c.speed_error_relative);
  if (!(std::abs(c.speed_error_relative) < 0.5))
    t->fail("speed_error_relative", "expected a fraction between -0.5 and 0.5");
  c.seed = static_cast<std::uint64_t>(t->get_or<std::int64_t>("seed", 1));
  c.bits = t->get_or("bits", c.bits);
  if (c.bits < 8 || c.bits > 24) t->fail("bits", "expected a converter resolution of 8 to 24 bits");
  if (auto v = t->optional<double>("noise_v")) {
    // A σ below zero is no noise model (and breaks std::normal_distribution's precondition).
    if (*v < 0) t->fail("noise_v", "must not be negative (the standard deviation of the noise)");
    c.noise_v.setConstant(*v);
  }
  if (auto v = t->optional<double>("drift_v_per_s")) c.drift_v_per_s.setConstant(*v);
  c.hum_v = t->get_or("hum_v", c.hum_v);
  // An amplitude and a frequency are magnitudes: a negative one is a typo, not a phase.
  if (!(c.hum_v >= 0)) t->fail("hum_v", "must not be negative (the hum's amplitude, V)");
  c.hum_hz = t->get_or("hum_hz", c.hum_hz);
  if (!(c.hum_hz >= 0)) t->fail("hum_hz", "must not be negative (the hum's frequency, Hz)");
  c.pressure_coefficient = t->get_or("shaft_pressure_coefficient", c.pressure_coefficient);
  c.window_a = t->get_or("window_a", c.window_a);
  c.window_b = t->get_or("window_b", c.window_b);
  c.window_c = t->get_or("window_c", c.window_c);
  c.realtime = t->get_or("realtime", c.realtime);
  if (auto offs = t->numbers("zero_offset_v")) {
    if (offs->size() != 6) t->fail("zero_offset_v", "expected six offsets, one per load cell");
    for (int i = 0; i < 6; ++i) c.zero_offset_v(i) = (*offs)[i];
  }
  // The faults a real rig shows, switched on to rehearse them before they happen in the tunnel.
  auto& f = c.faults;
  f.absent = t->get_or("fault_no_board", f.absent);
  // A glitch (the board is back when reopened) or an unplugged board (it stays gone).
  for (const char* key : {"fault_vanish_after_scans", "fault_unplugged_after_scans"})
    if (auto n = t->optional<std::int64_t>(key)) {
      if (*n < 1) t->fail(key, "expected a number of scans, 1 or more");
      if (f.vanish_after_scans)
        t->fail(key, "give fault_vanish_after_scans or fault_unplugged_after_scans, not both");
      f.vanish_after_scans = static_cast<std::size_t>(*n);
      f.stays_gone = std::string_view(key) == "fault_unplugged_after_scans";
    }
  auto load_cell = [&](const char* key) -> std::optional<std::size_t> {
    auto n = t->optional<std::int64_t>(key);
    if (!n) return std::nullopt;
    if (*n < 0 || *n > 5) t->fail(key, "expected a load cell's position in the scan, 0 to 5");
    return static_cast<std::size_t>(*n);
  };
  f.stuck_channel = load_cell("fault_stuck_channel");
  f.stuck_volts = t->get_or("fault_stuck_volts", f.stuck_volts);
  f.saturated_channel = load_cell("fault_overflow_channel");
  if (f.stuck_channel && f.saturated_channel && *f.stuck_channel == *f.saturated_channel)
    t->fail("fault_overflow_channel", "is the stuck channel too: give each fault its own channel");
  mock.crossflow_drag = t->get_or("crossflow_drag", mock.crossflow_drag);
  mock.separation_station = t->get_or("separation_station", mock.separation_station);
  if (!(mock.separation_station >= 0 && mock.separation_station < 1))
    t->fail("separation_station", "expected a fraction of the body length, 0 to 1");
  t->finish();
  return mock;
}

RigFile load_rig_file(const std::filesystem::path& path) {
  const std::optional<std::string> text = read_file_if_readable(path);
  if (!text) throw InputError(path.string(), 0, "", "cannot read the rig file");
  const toml::table doc = parse_toml(*text, path.string());
  TomlTable top(doc, path.string(), "");
  std::optional<TomlTable> rig_table = top.table("rig");
  if (!rig_table)
    throw InputError(path.string(), 1, "rig", "missing: a rig file holds a [rig] table");
  top.finish();
  auto mock_table = rig_table->table("mock");
  RigFile f;
  f.rig = parse_rig(*rig_table);
  f.mock = parse_mock(mock_table, f.rig);
  return f;
}

daq::MockConfig consistent_mock_config(const MockSettings& mock, const RigConfig& rig) {
  daq::MockConfig c = mock.config;
  c.water_density = rig.water_density;
  c.manometer_density = rig.manometer.fluid_density;
  c.manometer_noise_m = rig.manometer_sigma * rig.manometer.height_unit;
  return c;
}

}  // namespace tl::session
