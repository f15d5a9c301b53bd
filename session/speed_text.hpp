// A speed as session messages show it: two decimals in the rig's speed unit ("20.00 ft/s").
#pragma once

#include <string>

#include "common/number_format.hpp"
#include "session/rig.hpp"

namespace tl::session {

inline std::string format_speed(double mps, const SpeedUnit& unit) {
  return format_fixed(mps / unit.to_mps, 2) + " " + unit.name;
}

}  // namespace tl::session
