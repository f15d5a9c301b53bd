// Reading the TOML calibration schedule and turning its sequences into load cases.
#include "calibration/schedule.hpp"

#include <toml++/toml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "common/closest_match.hpp"
#include "common/error.hpp"
#include "common/read_file.hpp"

namespace tl::calibration {
namespace {

int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

std::string format_weight(double w) {
  std::ostringstream s;
  s << w;
  return s.str();
}

std::vector<double> number_array(const toml::node& node, std::size_t expected,
                                 const std::string& file, const std::string& field) {
  const auto* arr = node.as_array();
  if (!arr) throw InputError(file, line_of(node), field, "expected an array of numbers");
  if (expected != 0 && arr->size() != expected)
    throw InputError(
        file, line_of(node), field,
        "expected " + std::to_string(expected) + " numbers, found " + std::to_string(arr->size()));
  std::vector<double> out;
  for (const auto& el : *arr) {
    const auto v = el.value<double>();  // integers are accepted and widened
    if (!v || !std::isfinite(*v))
      throw InputError(file, line_of(el), field, "expected a finite number");
    out.push_back(*v);
  }
  return out;
}

Eigen::Vector3d vec3(const toml::node& node, const std::string& file, const std::string& field) {
  const auto v = number_array(node, 3, file, field);
  return {v[0], v[1], v[2]};
}

// A key the schedule does not know is a typo ("armm"), never silently ignored: the sequence
// would otherwise be calibrated with a default the operator did not mean.
void only_keys(const toml::table& t, std::initializer_list<const char*> known,
               const std::string& file, const std::string& where) {
  std::vector<std::string> names(known.begin(), known.end());
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (std::find(names.begin(), names.end(), k) != names.end()) continue;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    const std::string near = closest_match(k, names);
    throw InputError(file, line_of(node), where.empty() ? k : where + "." + k,
                     "unknown key" + (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; expected one of: " + list);
  }
}

}  // namespace

std::size_t Schedule::case_count() const {
  std::size_t n = 0;
  for (const auto& s : sequences) n += s.weights.size();
  return n;
}

bool Schedule::has_readings() const {
  for (const auto& s : sequences)
    if (s.readings.size() != s.weights.size()) return false;
  return !sequences.empty();
}

Load6 applied_load(const Sequence& sequence, double weight) {
  const Eigen::Vector3d F = weight * sequence.direction;
  Load6 f;
  f.head<3>() = F;
  f.tail<3>() = sequence.arm.cross(F);
  return f;
}

LoadCases planned_cases(const Schedule& schedule) {
  LoadCases cases;
  for (const auto& s : schedule.sequences)
    for (double w : s.weights)
      cases.push_back({s.name + " " + format_weight(w) + " " + schedule.units.force, Load6::Zero(),
                       applied_load(s, w)});
  return cases;
}

LoadCases cases_with_readings(const Schedule& schedule, const std::vector<Load6>& readings) {
  LoadCases cases = planned_cases(schedule);
  if (readings.size() != cases.size())
    throw InputError("", 0, "readings",
                     "the schedule has " + std::to_string(cases.size()) + " cases but " +
                         std::to_string(readings.size()) + " readings were given");
  for (std::size_t k = 0; k < cases.size(); ++k) cases[k].readings = readings[k];
  return cases;
}

LoadCases recorded_cases(const Schedule& schedule) {
  std::vector<Load6> readings;
  for (const auto& s : schedule.sequences) {
    if (s.readings.size() != s.weights.size())
      throw InputError("", 0, "sequence '" + s.name + "'.readings",
                       "has " + std::to_string(s.readings.size()) + " readings for " +
                           std::to_string(s.weights.size()) + " weights");
    readings.insert(readings.end(), s.readings.begin(), s.readings.end());
  }
  return cases_with_readings(schedule, readings);
}

Schedule parse_schedule(std::string_view toml_text, const std::string& file_name) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file_name);
  } catch (const toml::parse_error& e) {
    throw InputError(file_name, static_cast<int>(e.source().begin.line), "",
                     std::string(e.description()));
  }
  Schedule schedule;
  only_keys(root, {"units", "sequence"}, file_name, "");
  if (const auto* units = root["units"].as_table()) {
    only_keys(*units, {"force", "length"}, file_name, "units");
    const auto force = (*units)["force"].value<std::string>();
    const auto length = (*units)["length"].value<std::string>();
    schedule.units =
        make_load_units(force.value_or("lb"), length.value_or("in"), file_name, line_of(*units));
  }
  const auto* seqs = root["sequence"].as_array();
  if (!seqs || seqs->empty())
    throw InputError(file_name, 0, "sequence",
                     "no [[sequence]] tables: a schedule needs at least one");
  int index = 0;
  for (const auto& node : *seqs) {
    ++index;
    const auto* t = node.as_table();
    if (!t) throw InputError(file_name, line_of(node), "sequence", "expected a table");
    Sequence s;
    s.name = (*t)["name"].value<std::string>().value_or(std::to_string(index));
    const std::string where = "sequence '" + s.name + "'";
    const int line = line_of(node);
    only_keys(*t, {"name", "direction", "arm", "weights", "readings"}, file_name, where);
    for (const char* key : {"direction", "arm", "weights"})
      if (!t->contains(key)) throw InputError(file_name, line, where + "." + key, "is missing");
    s.direction = vec3(*t->get("direction"), file_name, where + ".direction");
    const double norm = s.direction.norm();
    if (norm == 0.0)
      throw InputError(file_name, line_of(*t->get("direction")), where + ".direction",
                       "must not be zero");
    s.direction /= norm;
    s.arm = vec3(*t->get("arm"), file_name, where + ".arm");
    s.weights = number_array(*t->get("weights"), 0, file_name, where + ".weights");
    if (s.weights.empty()) throw InputError(file_name, line, where + ".weights", "is empty");
    for (double w : s.weights)
      if (w <= 0.0)
        throw InputError(file_name, line_of(*t->get("weights")), where + ".weights",
                         "weights must be positive (a pull reverses by its direction)");
    if (const auto* r = t->get("readings")) {
      const auto* rows = r->as_array();
      if (!rows || rows->size() != s.weights.size())
        throw InputError(
            file_name, line_of(*r), where + ".readings",
            "expected one row of six volts per weight (" + std::to_string(s.weights.size()) + ")");
      for (const auto& row : *rows) {
        const auto v = number_array(row, 6, file_name, where + ".readings");
        s.readings.push_back(Eigen::Map<const Load6>(v.data()));
      }
    }
    schedule.sequences.push_back(std::move(s));
  }
  return schedule;
}

Schedule load_schedule(const std::filesystem::path& path) {
  return parse_schedule(read_file(path, "cannot open the schedule"), path.string());
}

}  // namespace tl::calibration
