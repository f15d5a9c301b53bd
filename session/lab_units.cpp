// The units of a command, from its options, the lab's rig file and the defaults, in that order.
#include "session/lab_units.hpp"

#include "session/rig.hpp"

namespace tl::session {

units::LabUnits with_options(units::LabUnits base, const UnitOptions& o) {
  using units::Quantity;
  auto take = [&base](Quantity q, const std::string& name, const char* option) {
    if (!name.empty()) base.of(q) = units::parse_unit(q, name, "", 0, option);
  };
  take(Quantity::Speed, o.speed, "--speed-unit");
  take(Quantity::Force, o.force, "--force-unit");
  if (!o.force.empty() && o.moment.empty()) base.moment = units::moment_of(base.force);
  take(Quantity::Moment, o.moment, "--moment-unit");
  take(Quantity::Length, o.length, "--length-unit");
  return base;
}

units::LabUnits command_units(const std::filesystem::path& rig_file, const UnitOptions& options) {
  const units::LabUnits base =
      rig_file.empty() ? units::LabUnits{} : load_rig_file(rig_file).rig.units;
  return with_options(base, options);
}

}  // namespace tl::session
