// TunnelLab's TOML vehicle file: every key checked, every error with its line.
#include "model/io/toml_vehicle.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <set>

#include "common/closest_match.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/units.hpp"
#include "model/io/inp_reader.hpp"
#include "model/geometry/panelizer.hpp"

namespace tl::model {
namespace {

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

class Reader {
 public:
  Reader(const toml::table& root, std::string file) : root_(root), file_(std::move(file)) {}

  [[noreturn]] void fail(int line, const std::string& field, const std::string& what) const {
    throw InputError(file_, line, field, what);
  }

  // Refuses keys that the schema does not know, naming the closest known one.
  void only_keys(const toml::table& t, const std::string& where,
                 const std::set<std::string>& known) const {
    for (auto&& [key, node] : t) {
      const std::string k(key.str());
      if (known.count(k)) continue;
      const std::string best = closest_match(k, known);
      std::string what = "unknown key '" + k + "'";
      if (!best.empty()) what += " (did you mean '" + best + "'?)";
      std::string list;
      for (const auto& cand : known) list += (list.empty() ? "" : ", ") + cand;
      what += "; the keys here are: " + list;
      fail(static_cast<int>(key.source().begin.line ? key.source().begin.line
                                                    : node.source().begin.line),
           where.empty() ? k : where + "." + k, what);
    }
  }

  const toml::table* table(const std::string& name, bool required) const {
    const toml::node* n = root_.get(name);
    if (!n) {
      if (required) fail(0, "[" + name + "]", "the table [" + name + "] is missing");
      return nullptr;
    }
    if (!n->is_table()) fail(line_of(*n), name, "must be a table [" + name + "]");
    return n->as_table();
  }

  const toml::node* get(const toml::table& t, const std::string& where, const std::string& key,
                        bool required) const {
    const toml::node* n = t.get(key);
    if (!n && required) {
      fail(line_of(t), where + "." + key, "is missing (required)");
    }
    return n;
  }

  std::string string(const toml::node& n, const std::string& field) const {
    if (!n.is_string()) fail(line_of(n), field, "must be a string in quotes");
    return n.as_string()->get();
  }

  double number(const toml::node& n, const std::string& field) const {
    double v = 0.0;
    if (n.is_integer()) {
      v = static_cast<double>(n.as_integer()->get());
    } else if (n.is_floating_point()) {
      v = n.as_floating_point()->get();
    } else {
      fail(line_of(n), field, "must be a number");
    }
    if (!std::isfinite(v)) fail(line_of(n), field, "must be finite (nan and inf are not accepted)");
    return v;
  }

  double positive(const toml::node& n, const std::string& field) const {
    const double v = number(n, field);
    if (!(v > 0.0)) fail(line_of(n), field, "must be positive, got " + short_number(v));
    return v;
  }

  int integer(const toml::node& n, const std::string& field, int lo, int hi) const {
    if (!n.is_integer()) fail(line_of(n), field, "must be a whole number");
    const auto v = n.as_integer()->get();
    if (v < lo || v > hi) {
      fail(line_of(n), field,
           "must lie between " + std::to_string(lo) + " and " + std::to_string(hi) + ", got " +
               std::to_string(v));
    }
    return static_cast<int>(v);
  }

  std::vector<double> numbers(const toml::node& n, const std::string& field) const {
    if (!n.is_array()) fail(line_of(n), field, "must be an array of numbers [..]");
    const auto& a = *n.as_array();
    if (a.size() > 100000) fail(line_of(n), field, "has more than 100000 values");
    std::vector<double> out;
    out.reserve(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      out.push_back(number(a[i], field + "[" + std::to_string(i + 1) + "]"));
    }
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  const toml::table& root_;
  std::string file_;
};

EndCondition end_condition(const Reader& rd, const toml::node& n, const std::string& field) {
  if (n.is_string()) {
    const std::string s = n.as_string()->get();
    if (s == "vertical") return EndCondition::vertical();
    if (s == "zero") return EndCondition::slope(0.0);
    if (s == "natural") return EndCondition::natural();
    if (s == "extrapolated") return EndCondition::extrapolated();
    rd.fail(line_of(n), field,
            "'" + s +
                "' is not \"vertical\", \"zero\", \"natural\", \"extrapolated\" or an angle in "
                "degrees");
  }
  const double deg = rd.number(n, field);
  if (!(std::abs(deg) < 90.0)) {
    rd.fail(line_of(n), field,
            "an angle must lie strictly between -90 and 90 degrees (use \"vertical\")");
  }
  return EndCondition::slope(deg);
}

}  // namespace

Vehicle parse_toml_vehicle(std::string_view text, const std::string& file) {
  if (text.find('\0') != std::string_view::npos) {
    throw InputError(file, 0, "", "is a binary file (it holds NUL bytes), not a TOML vehicle file");
  }
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(file, static_cast<int>(e.source().begin.line), "",
                     "not valid TOML: " + std::string(e.description()));
  }
  if (root.empty()) {
    throw InputError(file, 0, "",
                     "the file is empty; expected a TOML vehicle file with [vehicle] and [panels]");
  }
  Reader rd(root, file);
  rd.only_keys(root, "", {"vehicle", "panels", "placement", "flow"});

  const toml::table& veh = *rd.table("vehicle", true);
  const std::string shape = rd.string(*rd.get(veh, "vehicle", "shape", true), "vehicle.shape");
  std::set<std::string> known = {"name",    "description", "units", "shape",
                                 "section", "axis_ratio",  "pivot"};
  if (shape == "spheroid" || shape == "capped-cylinder") {
    known.insert({"length", "diameter"});
  } else if (shape == "offsets") {
    known.insert({"x", "r", "bow_slope", "stern_slope"});
  } else {
    rd.fail(line_of(*veh.get("shape")), "vehicle.shape",
            "'" + shape + "' is not \"spheroid\", \"capped-cylinder\" or \"offsets\"");
  }
  rd.only_keys(veh, "vehicle", known);

  Vehicle v;
  v.source = file;
  const std::string units = rd.string(*rd.get(veh, "vehicle", "units", true), "vehicle.units");
  const auto unit = tl::units::length_unit(units);
  if (!unit || (units != "m" && units != "ft" && units != "in")) {
    rd.fail(line_of(*veh.get("units")), "vehicle.units",
            "'" + units + "' is not \"m\", \"ft\" or \"in\"");
  }
  const double u = *unit;
  v.length_unit = units;
  v.unit_to_m = u;
  if (const auto* n = veh.get("name")) {
    v.name = rd.string(*n, "vehicle.name");
  } else {
    v.name = std::filesystem::path(file).stem().string();
  }

  double length = 0.0;
  if (shape == "offsets") {
    const toml::node& xn = *rd.get(veh, "vehicle", "x", true);
    const toml::node& rn = *rd.get(veh, "vehicle", "r", true);
    std::vector<double> x = rd.numbers(xn, "vehicle.x");
    std::vector<double> r = rd.numbers(rn, "vehicle.r");
    if (x.size() != r.size()) {
      rd.fail(line_of(rn), "vehicle.r",
              "has " + std::to_string(r.size()) + " radii but x has " + std::to_string(x.size()) +
                  " stations");
    }
    if (x.size() < 3) rd.fail(line_of(xn), "vehicle.x", "needs at least 3 stations");
    for (std::size_t i = 1; i < x.size(); ++i) {
      if (!(x[i] > x[i - 1])) {
        rd.fail(line_of(*xn.as_array()->get(i)), "vehicle.x[" + std::to_string(i + 1) + "]",
                "stations must increase from the bow: " + short_number(x[i]) + " follows " +
                    short_number(x[i - 1]));
      }
    }
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r[i] < 0.0) {
        rd.fail(line_of(*rn.as_array()->get(i)), "vehicle.r[" + std::to_string(i + 1) + "]",
                "a radius cannot be negative, got " + short_number(r[i]));
      }
    }
    if (r.front() != 0.0 || r.back() != 0.0) {
      rd.fail(line_of(rn), "vehicle.r",
              "the first and last radius must be 0: the body must close at both ends");
    }
    const EndCondition bow =
        end_condition(rd, *rd.get(veh, "vehicle", "bow_slope", true), "vehicle.bow_slope");
    const EndCondition stern =
        end_condition(rd, *rd.get(veh, "vehicle", "stern_slope", true), "vehicle.stern_slope");
    length = (x.back() - x.front()) * u;
    for (auto& xi : x) xi *= u;
    for (auto& ri : r) ri *= u;
    v.shape = Offsets{std::move(x), std::move(r), bow, stern};
  } else {
    length = rd.positive(*rd.get(veh, "vehicle", "length", true), "vehicle.length") * u;
    const double d = rd.positive(*rd.get(veh, "vehicle", "diameter", true), "vehicle.diameter") * u;
    if (shape == "spheroid") {
      v.shape = Spheroid{length, d};
    } else {
      if (length < d) {
        rd.fail(line_of(*veh.get("length")), "vehicle.length",
                "a capped cylinder is at least as long as its diameter (" +
                    short_number(length / u) + " < " + short_number(d / u) + ")");
      }
      v.shape = CappedCylinder{length, d};
    }
  }

  const std::string section =
      veh.get("section") ? rd.string(*veh.get("section"), "vehicle.section") : "circular";
  if (section == "elliptic") {
    v.section = Section::elliptic;
    const toml::node& an = *rd.get(veh, "vehicle", "axis_ratio", true);
    v.axis_ratio = rd.positive(an, "vehicle.axis_ratio");
    if (v.axis_ratio < 0.1 || v.axis_ratio > 10.0) {
      rd.fail(line_of(an), "vehicle.axis_ratio",
              "must lie between 0.1 and 10, got " + short_number(v.axis_ratio));
    }
  } else if (section == "circular") {
    if (const auto* an = veh.get("axis_ratio"); an && rd.number(*an, "vehicle.axis_ratio") != 1.0) {
      rd.fail(line_of(*an), "vehicle.axis_ratio", "is only for section = \"elliptic\"");
    }
  } else {
    rd.fail(line_of(*veh.get("section")), "vehicle.section",
            "'" + section + "' is not \"circular\" or \"elliptic\"");
  }

  if (const auto* pn = veh.get("pivot")) {
    const auto p = rd.numbers(*pn, "vehicle.pivot");
    if (p.size() != 3) rd.fail(line_of(*pn), "vehicle.pivot", "must be three numbers [x, y, z]");
    v.pivot = Eigen::Vector3d(p[0], p[1], p[2]) * u;
  } else {
    // No pivot given: the middle of the body on its axis.
    const double x0 = shape == "offsets" ? std::get<Offsets>(v.shape).x.front() : 0.0;
    v.pivot = Eigen::Vector3d(x0 + length / 2, 0.0, 0.0);
  }

  const toml::table& pan = *rd.table("panels", true);
  rd.only_keys(pan, "panels", {"around", "along"});
  v.nt = rd.integer(*rd.get(pan, "panels", "around", true), "panels.around", 3, kMaxPanelsAround);
  v.nx = rd.integer(*rd.get(pan, "panels", "along", true), "panels.along", 2, kMaxPanelsAlong);
  if (static_cast<long>(v.nt) * v.nx > kMaxPanels) {
    rd.fail(line_of(pan), "panels",
            std::to_string(static_cast<long>(v.nt) * v.nx) + " panels is more than " +
                std::to_string(kMaxPanels));
  }

  if (v.section == Section::elliptic) {
    std::string why;
    if (section_angles(v.axis_ratio, v.nt, &why).empty())
      rd.fail(line_of(*pan.get("around")), "panels.around", why);
  }

  if (const auto* pl = rd.table("placement", false)) {
    rd.only_keys(*pl, "placement", {"height", "gap_over_d", "pitch"});
    if (pl->get("height") && pl->get("gap_over_d")) {
      rd.fail(line_of(*pl->get("gap_over_d")), "placement.gap_over_d",
              "give either height or gap_over_d, not both");
    }
    if (const auto* n = pl->get("height"))
      v.placement.wall_height = rd.positive(*n, "placement.height") * u;
    if (const auto* n = pl->get("gap_over_d"))
      v.placement.gap_over_d = rd.positive(*n, "placement.gap_over_d");
    if (const auto* n = pl->get("pitch")) {
      const double deg = rd.number(*n, "placement.pitch");
      if (!(std::abs(deg) < 90.0))
        rd.fail(line_of(*n), "placement.pitch", "must lie strictly between -90 and 90 degrees");
      v.placement.pitch = deg * std::numbers::pi / 180.0;
    }
  }

  if (const auto* fl = rd.table("flow", false)) {
    rd.only_keys(*fl, "flow", {"speed", "density", "density_units"});
    if (const auto* n = fl->get("speed")) {
      const double speed = rd.number(*n, "flow.speed");
      if (!(speed > 0.0))
        rd.fail(line_of(*n), "flow.speed",
                "must be positive (a stream), got " + short_number(speed));
      v.velocity = Eigen::Vector3d(speed * u, 0.0, 0.0);
      v.velocity_line = line_of(*n);
    }
    std::string du = units == "m" ? "kg/m3" : "slug/ft3";
    if (const auto* n = fl->get("density_units")) {
      du = rd.string(*n, "flow.density_units");
      if (du != "kg/m3" && du != "slug/ft3") {
        rd.fail(line_of(*n), "flow.density_units", "'" + du + "' is not \"kg/m3\" or \"slug/ft3\"");
      }
    }
    if (const auto* n = fl->get("density")) {
      v.density =
          rd.positive(*n, "flow.density") * (du == "kg/m3" ? 1.0 : tl::units::kSlugPerCubicFoot);
    }
  }
  validate(v);
  return v;
}

Vehicle read_toml_vehicle(const std::string& path) {
  return parse_toml_vehicle(read_text_file(path), path);
}

}  // namespace tl::model
