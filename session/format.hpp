// Numbers with units for people: speeds in the rig's unit, lengths, fixed decimals, ± values.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "session/rig.hpp"
#include "common/units.hpp"

namespace tl::session {

inline std::string format_fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

inline std::string format_speed(double mps, const SpeedUnit& unit) {
  return format_fixed(mps / unit.to_mps, 2) + " " + unit.name;
}

inline std::string format_length(double m, const std::string& unit_name) {
  const double u = units::length_unit(unit_name).value_or(1.0);
  return format_fixed(m / u, 2) + " " + unit_name;
}

// v ± u with enough decimals to show two significant digits of u (at least `decimals`).
inline std::string format_pm(double v, double u, int decimals = 4) {
  if (u > 0 && std::isfinite(u))
    decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(u))), decimals, 8);
  return format_fixed(v, decimals) + " ± " + format_fixed(u, decimals);
}

// "+ 0.0198" / "- 0.0198": a term of a polynomial written out.
inline std::string format_term(double v, int decimals) {
  return (v < 0 ? "- " : "+ ") + format_fixed(std::abs(v), decimals);
}

}  // namespace tl::session
