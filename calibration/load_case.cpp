// Lab load units and their conversion to SI.
#include "calibration/load_case.hpp"

#include "common/error.hpp"
#include "common/units.hpp"

namespace tl::calibration {
namespace {

std::optional<double> force_unit(const std::string& name) {
  if (auto u = units::find_unit(units::Quantity::Force, name)) return u->to_si;
  return std::nullopt;
}

}  // namespace

double LoadUnits::force_to_si() const {
  auto f = force_unit(force);
  if (!f) throw InputError("", 0, "units.force", "unknown force unit '" + force + "'");
  return *f;
}

double LoadUnits::length_to_si() const {
  auto l = units::length_unit(length);
  if (!l) throw InputError("", 0, "units.length", "unknown length unit '" + length + "'");
  return *l;
}

Load6 LoadUnits::load_to_si() const {
  const double f = force_to_si(), m = f * length_to_si();
  Load6 s;
  s << f, f, f, m, m, m;
  return s;
}

std::string LoadUnits::component_unit(int component) const {
  return component < 3 ? force : force + "·" + length;
}

LoadUnits make_load_units(const std::string& force, const std::string& length,
                          const std::string& file, int line) {
  units::parse_unit(units::Quantity::Force, force, file, line, "force unit");
  units::parse_unit(units::Quantity::Length, length, file, line, "length unit");
  return LoadUnits{force, length};
}

LoadUnits lab_load_units(const units::LabUnits& lab) {
  const auto parts = units::moment_parts(lab.moment);
  if (!parts || parts->force != lab.force.name)
    throw InputError("", 0, "moment unit",
                     "the lab's moment unit " + lab.moment.name + " is not its force unit " +
                         lab.force.name +
                         " times a length: a calibration's loads are a force and a force times a "
                         "length, so choose both in one system, or state the calibration file's "
                         "own units");
  return make_load_units(parts->force, parts->length);
}

}  // namespace tl::calibration
