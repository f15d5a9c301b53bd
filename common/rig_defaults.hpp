// The thesis's rig where a rig file says nothing: the one source of these defaults.
#pragma once

#include "common/units.hpp"

namespace tl::rig_defaults {

inline constexpr double kWaterDensity = 998.2;                // kg/m³, fresh water at 20 °C
inline constexpr double kShaftRadius = 0.75 * units::kInch;  // m: the 1-1/2 in shaft of §5.6
inline constexpr double kManometerFluidDensity = kWaterDensity;  // a water manometer

}  // namespace tl::rig_defaults
