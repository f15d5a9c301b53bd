// Unit conversion factors to SI, for converting lab units at the program's edges.
#pragma once

#include <numbers>
#include <optional>
#include <string_view>

namespace tl::units {

inline constexpr double kInch = 0.0254;               // m
inline constexpr double kFoot = 0.3048;               // m
inline constexpr double kPound = 4.4482216152605;     // N (pound-force)
inline constexpr double kPoundInch = kPound * kInch;  // N·m
inline constexpr double kSlug = 14.593902937206;      // kg
inline constexpr double kSlugPerCubicFoot = kSlug / (kFoot * kFoot * kFoot);  // kg/m³
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;  // rad per degree
inline constexpr double kGravity = 9.80665;           // m/s², standard gravity

// Length of one named unit in metres: "m", "ft", "in" (also "mm", "cm").
inline std::optional<double> length_unit(std::string_view name) {
  if (name == "m") return 1.0;
  if (name == "ft") return kFoot;
  if (name == "in") return kInch;
  if (name == "mm") return 1e-3;
  if (name == "cm") return 1e-2;
  return std::nullopt;
}

}  // namespace tl::units
