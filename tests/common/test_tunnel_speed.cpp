// The tunnel's RPM-to-speed line and the uncertainty it gives a speed.
#include <gtest/gtest.h>

#include <cmath>

#include "common/tunnel_speed.hpp"

namespace tl {
namespace {

TEST(TunnelSpeed, LinearCalibrationAndItsUncertainty) {
  const TunnelSpeedCalibration cal{0.01, 0.2, 1e-4, 0.01};
  EXPECT_DOUBLE_EQ(cal.speed(600), 6.2);
  // σ_U² = k²σ_rpm² + rpm²σ_k² + σ_U0² = (0.05)² + (0.06)² + (0.01)².
  EXPECT_NEAR(cal.speed_sigma(600, 5), std::sqrt(0.0025 + 0.0036 + 0.0001), 1e-15);
}

}  // namespace
}  // namespace tl
