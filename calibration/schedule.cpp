// Reading the TOML calibration schedule and turning its sequences into load cases.
#include "calibration/schedule.hpp"

#include <Eigen/Geometry>
#include <sstream>

#include "common/error.hpp"
#include "common/read_file.hpp"
#include "common/toml_table.hpp"

namespace tl::calibration {
namespace {

std::string format_weight(double w) {
  std::ostringstream s;
  s << w;
  return s.str();
}

Sequence parse_sequence(TomlTable& t, int index) {
  Sequence s;
  s.name = t.get_or<std::string>("name", std::to_string(index));
  t.rename("sequence '" + s.name + "'");
  // A key the schedule does not know is a typo ("armm"), never silently ignored: the sequence
  // would otherwise be calibrated with a default the operator did not mean.
  t.only_keys({"direction", "arm", "weights", "readings"});
  for (const char* key : {"direction", "arm", "weights"})
    if (!t.has(key)) t.fail(key, "is missing");
  s.direction = *t.vector3("direction");
  // stableNorm: the squares of [1e300, 1e300, 0] overflow and those of [1e-200, 0, 0] vanish,
  // yet both are directions.
  const double norm = s.direction.stableNorm();
  if (norm == 0.0) t.fail("direction", "must not be zero");
  s.direction /= norm;
  s.arm = *t.vector3("arm");
  s.weights = *t.numbers("weights");
  if (s.weights.empty()) t.fail("weights", "is empty");
  for (std::size_t k = 0; k < s.weights.size(); ++k) {
    const double w = s.weights[k];
    if (w <= 0.0)
      t.fail("weights", "weights must be positive (a pull reverses by its direction)");
    // The moment r × w·d of a huge weight at a huge arm overflows; a case whose load is not a
    // number could be neither hung nor fitted.
    if (!applied_load(s, w).allFinite())
      throw InputError(t.file(), t.line("weights", k), t.field("weights"),
                       "the load of weight " + format_weight(w) + " at arm [" +
                           format_weight(s.arm.x()) + ", " + format_weight(s.arm.y()) + ", " +
                           format_weight(s.arm.z()) + "] is not a finite number");
  }
  if (auto rows = t.number_rows("readings", 6)) {
    if (rows->size() != s.weights.size())
      t.fail("readings",
             "expected one row of six volts per weight (" + std::to_string(s.weights.size()) + ")");
    for (const auto& row : *rows) s.readings.push_back(Eigen::Map<const Load6>(row.data()));
  }
  return s;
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

Schedule parse_schedule(std::string_view toml_text, const std::string& file_name,
                        const LoadUnits& unstated) {
  const toml::table doc = parse_toml(toml_text, file_name);
  TomlTable top(doc, file_name, "");
  top.only_keys({"units", "sequence"});
  Schedule schedule;
  schedule.units = unstated;
  if (auto units = top.table("units")) {
    units->only_keys({"force", "length"});
    schedule.units = make_load_units(units->get_or<std::string>("force", unstated.force),
                                     units->get_or<std::string>("length", unstated.length),
                                     file_name, units->line());
  }
  auto sequences = top.tables("sequence");
  if (sequences.empty())
    throw InputError(file_name, 0, "sequence",
                     "no [[sequence]] tables: a schedule needs at least one");
  int index = 0;
  for (auto& t : sequences) schedule.sequences.push_back(parse_sequence(t, ++index));
  return schedule;
}

Schedule load_schedule(const std::filesystem::path& path, const LoadUnits& unstated) {
  return parse_schedule(read_file(path, "cannot open the schedule"), path.string(), unstated);
}

}  // namespace tl::calibration
