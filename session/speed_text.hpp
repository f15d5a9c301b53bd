// A speed as session messages show it: two decimals in the rig's speed unit ("20.00 ft/s").
#pragma once

#include <string>

#include "common/number_format.hpp"
#include "session/rig.hpp"

namespace tl::session {

inline std::string format_speed(double mps, const SpeedUnit& unit) {
  return format_fixed(mps / unit.to_mps, 2) + " " + unit.name;
}

// The calibration report in app/cmd_record.cpp still writes session::format_fixed; this goes
// when that report has its own formatter.
using tl::format_fixed;

}  // namespace tl::session
