// The units a command speaks: its own options over the rig file's over the thesis's tunnel.
#pragma once

#include <filesystem>
#include <string>

#include "common/units.hpp"

namespace tl::session {

// A command's unit options as typed (--speed-unit ...); an empty one is not given.
struct UnitOptions {
  std::string speed, force, moment, length;
};

// `base` with the options that were given, each read by the units' owner; a bad name is an
// InputError naming its option and the accepted names. A force given without a moment brings
// its own moment (--force-unit N: N·m).
units::LabUnits with_options(units::LabUnits base, const UnitOptions& options);

// The units of a command: the options, over the rig file's (when `rig_file` is not empty),
// over the defaults (ft/s, lbf, lbf·in, in).
units::LabUnits command_units(const std::filesystem::path& rig_file, const UnitOptions& options);

}  // namespace tl::session
