// The mock's viscous cross-flow term: its signs follow the thesis (§5.12), its size the model.
#include <gtest/gtest.h>

#include <cmath>

#include "session/crossflow.hpp"
#include "model/geometry/profile.hpp"

namespace {

tl::model::Profile cylinder() {
  tl::model::Vehicle v;
  v.shape = tl::model::CappedCylinder{10.0, 1.0};
  v.nt = 8;
  v.nx = 8;
  return tl::model::Profile(v);
}

}  // namespace

TEST(Crossflow, BowAwayFromTheWallPushesTheBodyAwayAndTheBowBack) {
  const auto p = cylinder();
  const Eigen::Vector3d pivot(5.0, 0.0, 0.0);
  const auto up = tl::session::crossflow_load_per_q(p, pivot, 10 * M_PI / 180, 1.2, 0.4);
  EXPECT_GT(up(2), 0.0);  // away from the wall: less suction than potential flow
  EXPECT_GT(up(0), 0.0);  // a drag, downstream
  EXPECT_LT(up(4), 0.0);  // on the aft body: turns the bow back down, against Munk
  const auto down = tl::session::crossflow_load_per_q(p, pivot, -10 * M_PI / 180, 1.2, 0.4);
  EXPECT_LT(down(2), 0.0);  // towards the wall: more suction
  EXPECT_GT(down(4), 0.0);
  // Mirror images: the same drag, the normal force and moment reversed.
  EXPECT_NEAR(down(0), up(0), 1e-12);
  EXPECT_NEAR(down(2), -up(2), 1e-12);
  EXPECT_NEAR(down(4), -up(4), 1e-12);
  EXPECT_EQ(tl::session::crossflow_load_per_q(p, pivot, 0.0, 1.2, 0.4).norm(), 0.0);
}

TEST(Crossflow, SizeIsTheDragOfThePlanformAftOfSeparation) {
  // Aft of 40 % of a 10 m capped cylinder of diameter 1 (cylinder from 0.5 to 9.5 m): 5.5 m of
  // cylinder (5.5 m²) and the hemispherical tail cap (a half disc, π/8 m²).
  const double area = 5.5 + M_PI / 8.0;
  const double theta = 0.2;
  const auto f = tl::session::crossflow_load_per_q(cylinder(), {5, 0, 0}, theta, 1.2, 0.4);
  const double magnitude = f.head<3>().norm();
  // The midpoint rule on 2000 cells resolves the sqrt-shaped cap edge to ~1e-5 relative.
  EXPECT_NEAR(magnitude, 1.2 * area * std::sin(theta) * std::sin(theta), 1e-4 * magnitude);
  // Perpendicular to the pitched body axis (cos θ, 0, −sin θ).
  EXPECT_NEAR(f(0) * std::cos(theta) - f(2) * std::sin(theta), 0.0, 1e-12);
}
