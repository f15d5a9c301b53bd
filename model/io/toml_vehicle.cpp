// TunnelLab's TOML vehicle file: every key checked, every error with its line.
#include "model/io/toml_vehicle.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/toml_table.hpp"
#include "common/units.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/io/inp_reader.hpp"

namespace tl::model {
namespace {

// More stations than any body needs: a runaway list is refused before it is panelled.
constexpr std::size_t kMaxStations = 100000;

double positive(TomlTable& t, std::string_view key) {
  const double v = t.required<double>(key);
  if (!(v > 0.0)) t.fail(key, "must be positive, got " + short_number(v));
  return v;
}

int whole_number(TomlTable& t, std::string_view key, int lo, int hi) {
  const auto v = t.required<std::int64_t>(key);
  if (v < lo || v > hi)
    t.fail(key, "must lie between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
                    std::to_string(v));
  return static_cast<int>(v);
}

std::vector<double> stations(TomlTable& t, std::string_view key) {
  std::vector<double> v = t.required<std::vector<double>>(key);
  if (v.size() > kMaxStations)
    t.fail(key, "has more than " + std::to_string(kMaxStations) + " values");
  return v;
}

// Station i of an offsets list, as a person counts them (from 1: "x[3]" is the third).
[[noreturn]] void fail_station(const TomlTable& t, std::string_view key, std::size_t i,
                               const std::string& what) {
  throw InputError(t.file(), t.line(key, i), t.field(key) + "[" + std::to_string(i + 1) + "]",
                   what);
}

EndCondition end_condition(TomlTable& t, std::string_view key) {
  if (t.is_string(key)) {
    const std::string s = t.required<std::string>(key);
    if (s == "vertical") return EndCondition::vertical();
    if (s == "zero") return EndCondition::slope(0.0);
    if (s == "natural") return EndCondition::natural();
    if (s == "extrapolated") return EndCondition::extrapolated();
    t.fail(key, "'" + s +
                    "' is not \"vertical\", \"zero\", \"natural\", \"extrapolated\" or an angle in "
                    "degrees");
  }
  const double deg = t.required<double>(key);
  if (!(std::abs(deg) < 90.0))
    t.fail(key, "an angle must lie strictly between -90 and 90 degrees (use \"vertical\")");
  return EndCondition::slope(deg);
}

// x, r and the end conditions of an offsets body, in the file's unit.
Offsets offsets(TomlTable& veh) {
  std::vector<double> x = stations(veh, "x");
  std::vector<double> r = stations(veh, "r");
  if (x.size() < 3) veh.fail("x", "needs at least 3 stations");
  if (x.size() != r.size())
    veh.fail("r", "has " + std::to_string(r.size()) + " radii but x has " +
                      std::to_string(x.size()) + " stations");
  for (std::size_t i = 1; i < x.size(); ++i)
    if (!(x[i] > x[i - 1]))
      fail_station(veh, "x", i,
                   "stations must increase from the bow: " + short_number(x[i]) + " follows " +
                       short_number(x[i - 1]));
  for (std::size_t i = 0; i < r.size(); ++i)
    if (r[i] < 0.0)
      fail_station(veh, "r", i, "a radius cannot be negative, got " + short_number(r[i]));
  if (r.front() != 0.0 || r.back() != 0.0)
    veh.fail("r", "the first and last radius must be 0: the body must close at both ends");
  const EndCondition bow = end_condition(veh, "bow_slope");
  const EndCondition stern = end_condition(veh, "stern_slope");
  return Offsets{std::move(x), std::move(r), bow, stern};
}

// The outline of the given shape, in metres; returns the body's length.
double read_shape(TomlTable& veh, const std::string& shape, double u, Vehicle& v) {
  if (shape == "offsets") {
    Offsets o = offsets(veh);
    const double length = (o.x.back() - o.x.front()) * u;
    for (auto& xi : o.x) xi *= u;
    for (auto& ri : o.r) ri *= u;
    v.shape = std::move(o);
    return length;
  }
  const double length = positive(veh, "length") * u;
  const double d = positive(veh, "diameter") * u;
  if (shape == "spheroid") {
    v.shape = Spheroid{length, d};
  } else {
    if (length < d)
      veh.fail("length", "a capped cylinder is at least as long as its diameter (" +
                             short_number(length / u) + " < " + short_number(d / u) + ")");
    v.shape = CappedCylinder{length, d};
  }
  return length;
}

// section = "circular" | "elliptic" with its axis ratio.
void read_section(TomlTable& veh, Vehicle& v) {
  const std::string section = veh.get_or<std::string>("section", "circular");
  if (section == "elliptic") {
    v.section = Section::elliptic;
    v.axis_ratio = positive(veh, "axis_ratio");
    if (v.axis_ratio < 0.1 || v.axis_ratio > 10.0)
      veh.fail("axis_ratio", "must lie between 0.1 and 10, got " + short_number(v.axis_ratio));
  } else if (section == "circular") {
    if (auto a = veh.optional<double>("axis_ratio"); a && *a != 1.0)
      veh.fail("axis_ratio", "is only for section = \"elliptic\"");
  } else {
    veh.fail("section", "'" + section + "' is not \"circular\" or \"elliptic\"");
  }
}

void read_pivot(TomlTable& veh, const std::string& shape, double length, double u, Vehicle& v) {
  if (auto p = veh.vector3("pivot")) {
    v.pivot = *p * u;
  } else {
    // No pivot given: the middle of the body on its axis.
    const double x0 = shape == "offsets" ? std::get<Offsets>(v.shape).x.front() : 0.0;
    v.pivot = Eigen::Vector3d(x0 + length / 2, 0.0, 0.0);
  }
}

// [panels] around, along; the section must be cuttable into that many panels around.
void read_panels(TomlTable& root, TomlTable pan, Vehicle& v) {
  pan.only_keys({"around", "along"});
  v.nt = whole_number(pan, "around", 3, kMaxPanelsAround);
  v.nx = whole_number(pan, "along", 2, kMaxPanelsAlong);
  if (static_cast<long>(v.nt) * v.nx > kMaxPanels)
    root.fail("panels", std::to_string(static_cast<long>(v.nt) * v.nx) + " panels is more than " +
                            std::to_string(kMaxPanels));
  if (v.section == Section::elliptic) {
    std::string why;
    if (section_angles(v.axis_ratio, v.nt, &why).empty()) pan.fail("around", why);
  }
}

// [placement] height (in the file's unit) or gap_over_d; pitch in degrees.
void read_placement(TomlTable& pl, double u, Placement& p) {
  pl.only_keys({"height", "gap_over_d", "pitch"});
  if (pl.has("height") && pl.has("gap_over_d"))
    pl.fail("gap_over_d", "give either height or gap_over_d, not both");
  if (pl.has("height")) p.wall_height = positive(pl, "height") * u;
  if (pl.has("gap_over_d")) p.gap_over_d = positive(pl, "gap_over_d");
  if (auto deg = pl.optional<double>("pitch")) {
    if (!(std::abs(*deg) < 90.0)) pl.fail("pitch", "must lie strictly between -90 and 90 degrees");
    p.pitch = *deg * std::numbers::pi / 180.0;
  }
}

// [flow] speed (the file's unit per second, along +x), density in density_units.
void read_flow(TomlTable& fl, const std::string& units, double u, Vehicle& v) {
  fl.only_keys({"speed", "density", "density_units"});
  if (auto speed = fl.optional<double>("speed")) {
    if (!(*speed > 0.0))
      fl.fail("speed", "must be positive (a stream), got " + short_number(*speed));
    v.velocity = Eigen::Vector3d(*speed * u, 0.0, 0.0);
    v.velocity_line = fl.line("speed");
  }
  const std::string du =
      fl.get_or<std::string>("density_units", units == "m" ? "kg/m3" : "slug/ft3");
  if (du != "kg/m3" && du != "slug/ft3")
    fl.fail("density_units", "'" + du + "' is not \"kg/m3\" or \"slug/ft3\"");
  if (fl.has("density"))
    v.density = positive(fl, "density") * (du == "kg/m3" ? 1.0 : tl::units::kSlugPerCubicFoot);
}

}  // namespace

Vehicle parse_toml_vehicle(std::string_view text, const std::string& file) {
  if (text.find('\0') != std::string_view::npos) {
    throw InputError(file, 0, "", "is a binary file (it holds NUL bytes), not a TOML vehicle file");
  }
  const toml::table doc = parse_toml(text, file);
  if (doc.empty()) {
    throw InputError(file, 0, "",
                     "the file is empty; expected a TOML vehicle file with [vehicle] and [panels]");
  }
  TomlTable root(doc, file, "");
  root.only_keys({"vehicle", "panels", "placement", "flow"});
  auto required_table = [&](std::string_view name) {
    auto t = root.table(name);
    if (!t)
      throw InputError(file, 0, "[" + std::string(name) + "]",
                       "the table [" + std::string(name) + "] is missing");
    return *t;
  };

  TomlTable veh = required_table("vehicle");
  const std::string shape = veh.required<std::string>("shape");
  if (shape == "spheroid" || shape == "capped-cylinder")
    veh.allow({"length", "diameter"});
  else if (shape == "offsets")
    veh.allow({"x", "r", "bow_slope", "stern_slope"});
  else
    veh.fail("shape", "'" + shape + "' is not \"spheroid\", \"capped-cylinder\" or \"offsets\"");
  veh.only_keys({"name", "description", "units", "section", "axis_ratio", "pivot"});

  Vehicle v;
  v.source = file;
  const std::string units = veh.required<std::string>("units");
  const auto unit = tl::units::length_unit(units);
  if (!unit || (units != "m" && units != "ft" && units != "in"))
    veh.fail("units", "'" + units + "' is not \"m\", \"ft\" or \"in\"");
  const double u = *unit;
  v.length_unit = units;
  v.unit_to_m = u;
  v.name = veh.get_or<std::string>("name", std::filesystem::path(file).stem().string());

  const double length = read_shape(veh, shape, u, v);
  read_section(veh, v);
  read_pivot(veh, shape, length, u, v);
  read_panels(root, required_table("panels"), v);
  if (auto pl = root.table("placement")) read_placement(*pl, u, v.placement);
  if (auto fl = root.table("flow")) read_flow(*fl, units, u, v);
  validate(v);
  return v;
}

Vehicle read_toml_vehicle(const std::string& path) {
  return parse_toml_vehicle(read_text_file(path), path);
}

}  // namespace tl::model
