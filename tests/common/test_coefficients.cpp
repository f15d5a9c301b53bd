// The coefficient convention: Cs towards the wall, Cm bow away, forces on qS and moments on qSL,
// and its three forms (coefficients of a load, the linear map, the load back) agreeing.
#include <gtest/gtest.h>

#include <cmath>

#include "common/coefficients.hpp"

namespace tl {
namespace {

Load6 load(double fx, double fy, double fz, double mx, double my, double mz) {
  Load6 l;
  l << fx, fy, fz, mx, my, mz;
  return l;
}

TEST(Coefficients, SuctionIsPositiveCsAndBowAwayIsPositiveCm) {
  // q = 500 Pa, S = 0.5 m², L = 2 m: qS = 250 N, qSL = 500 N·m.
  const Coefficients c = coefficients_of(load(1.0, 2.0, -3.0, 7.0, 4.0, 9.0), 500.0, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(c.cs, 3.0 / 250.0);  // towards the wall (−z): suction
  EXPECT_DOUBLE_EQ(c.cz, -3.0 / 250.0);
  EXPECT_DOUBLE_EQ(c.cx, 1.0 / 250.0);
  EXPECT_DOUBLE_EQ(c.cy, 2.0 / 250.0);
  EXPECT_DOUBLE_EQ(c.cm, 4.0 / 500.0);  // My > 0 lifts the bow away from the wall
}

TEST(Coefficients, TheLinearMapGivesTheSameCoefficientsInTheSameOrder) {
  const Load6 l = load(0.3, -1.2, -8.7, 0.01, -5.6, 0.02);
  const double q = 46.3, area = 1.4776, length = 8.2296;
  const Coefficients c = coefficients_of(l, q, area, length);
  const Eigen::Matrix<double, 5, 1> k = coefficient_matrix(area, length) * l / q;
  const double want[5] = {c.cs, c.cx, c.cy, c.cz, c.cm};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(k(i), want[i], 1e-15 * std::abs(want[i])) << i;
}

TEST(Coefficients, LoadPerQRebuildsTheForcesAndPitchMomentButNotRollOrYaw) {
  const Load6 l = load(0.3, -1.2, -8.7, 0.01, -5.6, 0.02);
  const double q = 46.3, area = 1.4776, length = 8.2296;
  const Load6 back = q * load_per_q(coefficients_of(l, q, area, length), area, length);
  for (int i : {0, 1, 2, 4}) EXPECT_NEAR(back(i), l(i), 1e-14 * std::abs(l(i))) << i;
  EXPECT_EQ(back(3), 0.0);
  EXPECT_EQ(back(5), 0.0);
}

}  // namespace
}  // namespace tl
