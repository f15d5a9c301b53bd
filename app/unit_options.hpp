// The unit options a command shares (--rig, --speed-unit, --force-unit, ...), in one wording.
#pragma once

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <string>

#include "common/units.hpp"
#include "session/lab_units.hpp"

namespace tl::app {

// What a command was told about units; `resolve()` gives them in precedence order: an option,
// then the rig file's, then the defaults.
struct UnitArgs {
  std::string rig;  // the lab's rig file, empty when not given
  session::UnitOptions units;

  units::LabUnits resolve() const { return session::command_units(rig, units); }
};

// The help pages' one sentence on where a command's units come from.
inline std::string units_note(bool with_rig) {
  return with_rig ? "Units: an option such as --speed-unit wins over the rig file's (--rig: its "
                    "speed_unit, force_unit, moment_unit, length_unit), which wins over the "
                    "defaults ft/s, lbf, lbf·in and in (the thesis's tunnel)."
                  : "Units: an option such as --speed-unit wins over the script's rig file "
                    "(speed_unit, force_unit, moment_unit, length_unit), which wins over the "
                    "defaults ft/s, lbf, lbf·in and in; the script's own numbers are always read "
                    "in its rig's units.";
}

// Adds --rig FILE (when `with_rig`) and one --<quantity>-unit option per quantity named.
inline void add_unit_options(CLI::App& cmd, UnitArgs& args,
                             std::initializer_list<units::Quantity> which, bool with_rig = true) {
  if (with_rig)
    cmd.add_option("--rig", args.rig, "the lab's rig file, e.g. examples/rig.toml: its units")
        ->type_name("FILE");
  for (units::Quantity q : which) {
    std::string* target = nullptr;
    switch (q) {
      case units::Quantity::Speed:
        target = &args.units.speed;
        break;
      case units::Quantity::Force:
        target = &args.units.force;
        break;
      case units::Quantity::Moment:
        target = &args.units.moment;
        break;
      case units::Quantity::Length:
        target = &args.units.length;
        break;
    }
    const std::string name = units::quantity_name(q);
    std::string what = name + "s in UNIT: " + units::accepted_units(q);
    if (q == units::Quantity::Moment) what += " (also written N*m, lbf*in ...)";
    what += "; default: the rig file's, else " + units::LabUnits{}.of(q).name;
    cmd.add_option("--" + name + "-unit", *target, what)->type_name("UNIT");
  }
}

}  // namespace tl::app
