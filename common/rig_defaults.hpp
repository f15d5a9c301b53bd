// The thesis's rig where a rig file says nothing: the one source of these defaults.
#pragma once

#include "common/units.hpp"

namespace tl::rig_defaults {

inline constexpr double kWaterDensity = 998.2;                // kg/m³, fresh water at 20 °C
inline constexpr double kShaftRadius = 0.75 * units::kInch;  // m: the 1-1/2 in shaft of §5.6
inline constexpr double kManometerFluidDensity = kWaterDensity;  // a water manometer

// Type B standard uncertainties (k = 1) where a rig file says nothing; the reasons are in
// docs/uncertainty.md.
inline constexpr double kShaftRadiusSigma = 0.001 * units::kInch;  // micrometer on the shaft
inline constexpr double kWaterDensitySigma = 0.5;         // kg/m³: water temperature ±2.5 °C
inline constexpr double kCalibrationWeightSigma = 5e-4;   // relative: weights checked to 0.1 %
inline constexpr double kLeverArmSigma = 0.01 * units::kInch;  // arm positions to ±1/64 in
inline constexpr double kZeroDriftRate = 5e-6;            // V/s: bound of a bridge's zero drift

// A zero drift beyond this fraction of a load cell's largest signal is warned of at the end of a
// tare or model position (docs/sessions.md): 1 % is the size of a good point's whole budget
// (docs/uncertainty.md), so a drift above it would dominate the points if left uncorrected.
inline constexpr double kZeroDriftWarning = 0.01;

}  // namespace tl::rig_defaults
