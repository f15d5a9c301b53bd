// A six-component load (Fx, Fy, Fz, Mx, My, Mz) and the names of its components.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>

namespace tl {

// Also the six load-cell outputs in volts that the calibration matrix turns into a load (a
// point's means, the mock's offsets and noise): C·v mixes every channel into every component, so
// a separate volts type would only add conversions at that one product.
using Load6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

inline constexpr std::array<std::string_view, 6> kLoadNames = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
// The six load cells, channels 0-5 of the scan, as the calibration report names them.
inline constexpr std::array<std::string_view, 6> kCellNames = {"l1", "l2", "l3", "l4", "l5", "l6"};

}  // namespace tl
