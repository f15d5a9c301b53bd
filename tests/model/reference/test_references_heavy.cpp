// The MFS spheroid references converge to the digits they are used for, and give the tabulated
// values (heavy: up to a minute each).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/model/reference/mfs_spheroid.hpp"
#include "tests/model/reference/spheroid_values.hpp"

namespace tl::model::reference {
namespace {

constexpr double kPi = std::numbers::pi;

using Case = SpheroidNearWall;

// Three source counts, each about 2.2 times the last. The differences must shrink (the method
// converges, geometrically in the source spacing) and the last must be below 1e-4 relative for
// Cs and 2e-4 of the pitch moment's scale for Cm, a twentieth of the 0.2–0.5 % the panel code
// is asked to reach, so the references settle those goals with room.
class MfsConvergence : public ::testing::TestWithParam<Case> {};

TEST_P(MfsConvergence, CsAndCmSettleAsSourcesAreAdded) {
  const Case c = GetParam();
  const double b = 0.5, a = c.l_over_d * b, pitch = c.pitch_deg * kPi / 180.0;
  const Spheroid body{a, b, {0.0, 0.0, 0.0}, pitch};
  const double h = spheroid_wall_height(a, b, pitch, c.gap_over_d);
  double cs[3], cm[3];
  const int rings[3] = {48, 72, 108}, around[3] = {8, 10, 14};
  for (int i = 0; i < 3; ++i) {
    MfsOptions o;
    o.rings = rings[i];
    o.around = around[i];
    const MfsResult r = mfs_spheroid(body, h, o);
    cs[i] = r.cs;
    cm[i] = r.cm;
    std::printf("L/D %.0f gap/D %.2f pitch %+.0f: %4d sources Cs %.8f Cm %+.8f k_surge %.8f residual %.1e\n",
                c.l_over_d, c.gap_over_d, c.pitch_deg, r.sources, r.cs, r.cm, r.k_surge,
                r.boundary_residual);
  }
  EXPECT_LT(std::abs(cs[2] - cs[1]), std::abs(cs[1] - cs[0]));
  EXPECT_LT(std::abs(cs[2] / cs[1] - 1.0), 1e-4);
  EXPECT_LT(std::abs(cm[2] - cm[1]), 2e-4 * (std::abs(cm[2]) + 1e-3));
  // And the tabulated values (spheroid_values.hpp, 2048 sources) are what the method gives:
  // within 3e-5, the table's own stated accuracy plus the difference 1512 sources leave.
  EXPECT_NEAR(cs[2] / c.cs, 1.0, 3e-5);
  EXPECT_NEAR(cm[2], c.cm, 3e-5);
}

INSTANTIATE_TEST_SUITE_P(Spheroids, MfsConvergence,
                         ::testing::ValuesIn(kSpheroidNearWall));

}  // namespace
}  // namespace tl::model::reference
