// The wall by images: zero normal velocity on it, Cs and parallel added mass against the image
// doublet.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/biem/bie_system.hpp"
#include "model/prediction/prediction.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
using testing::sphere_mesh;
using testing::spheroid_mesh;
constexpr double kPi = std::numbers::pi;
constexpr double kA = 0.5;  // sphere radius, D = 1

PredictOptions sphere_options() {
  PredictOptions o;
  o.reference = {kPi * kA * kA, 2.0 * kA};
  return o;
}

// First-order image-doublet results for a sphere of radius a, centre at h from the wall, in a
// stream U parallel to the wall (docs/biem.md derives both):
//   suction F = 3πρU²a⁶/(16h⁴), so Cs = F/(½ρU²πa²) = (3/8)(a/h)⁴;
//   added mass for motion parallel to the wall m = ½ρV (1 + (3/16)(a/h)³).
double cs_first_order(double h) { return 0.375 * std::pow(kA / h, 4); }
double parallel_mass_factor(double h) { return 1.0 + 3.0 / 16.0 * std::pow(kA / h, 3); }

// Richardson extrapolation of a second-order quantity from meshes n1 < n2 panels per direction.
double richardson(double f1, int n1, double f2, int n2) {
  const double r = std::pow(static_cast<double>(n2) / n1, 2);
  return f2 + (f2 - f1) / (r - 1.0);
}

TEST(Wall, NormalVelocityOnTheWallPlaneIsZeroWhereverProbed) {
  const double h = 0.7;
  const Mesh mesh = sphere_mesh(kA, 16, 16, h);
  const Prediction p = predict(mesh, Flow{}, sphere_options());
  const WallImages images(mesh);
  for (const Vector3d& w : {Vector3d(0, 0, -h), Vector3d(0.3, -0.2, -h), Vector3d(-1.1, 0.6, -h),
                            Vector3d(2.5, 1.0, -h), Vector3d(0.05, 0.0, -h)}) {
    const Vector3d v = field_velocity(mesh, images, p.phi, p.sigma, w);
    // The perturbation is O(0.1 U) at these points; the image pair cancels ∂φ/∂z exactly, so
    // only rounding remains. A wrongly signed or wrongly oriented image leaves O(v) there.
    EXPECT_LT(std::abs(v.z()), 1e-10 * (v.norm() + 1.0)) << "at " << w.transpose();
    EXPECT_GT(v.head<2>().norm(), 1e-4);  // the probe sees a real perturbation
  }
}

TEST(Wall, WallIsFeltOnlyWhenNearAndVanishesFarAway) {
  const Mesh free = sphere_mesh(kA, 16, 16);
  const Mesh far = sphere_mesh(kA, 16, 16, 50.0);
  const Prediction pf = predict(free, Flow{}, sphere_options());
  const Prediction pw = predict(far, Flow{}, sphere_options());
  // At h = 100 a the image effect is (a/h)³ ~ 1e-6 on φ and (a/h)⁴ ~ 1e-8 on Cs.
  EXPECT_LT((pf.phi - pw.phi).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LT(std::abs(pw.coefficients.cs), 1e-6);
}

TEST(Wall, SphereSuctionApproachesTheImageDoubletAtLargeGapsAndExceedsItAtSmallGaps) {
  struct Case {
    double gap_over_d;
    double cs16, cs24;
  };
  Case cases[] = {{1.5, 0, 0}, {0.05, 0, 0}};
  for (Case& c : cases) {
    const double h = kA + c.gap_over_d * 2.0 * kA;
    c.cs16 = predict(sphere_mesh(kA, 16, 16, h), Flow{}, sphere_options()).coefficients.cs;
    c.cs24 = predict(sphere_mesh(kA, 24, 24, h), Flow{}, sphere_options()).coefficients.cs;
    const double extrapolated = richardson(c.cs16, 16, c.cs24, 24);
    std::printf(
        "gap/D %.2f: Cs 256 %.5e, 576 %.5e, extrapolated %.5e, first order %.5e (ratio %.4f)\n",
        c.gap_over_d, c.cs16, c.cs24, extrapolated, cs_first_order(h),
        extrapolated / cs_first_order(h));
    EXPECT_GT(c.cs24, c.cs16);  // converges from below (the coarse polygon is thinner)
    if (c.gap_over_d > 1.0) {
      // h = 4a: the terms the first-order result neglects are O((a/2h)³) ≈ 0.2 % relative;
      // the extrapolation's own remainder is ~0.5 % (measured between 576 and 1024 panels in
      // the heavy test). 2 % would catch any error in the images or the pressure integration.
      EXPECT_NEAR(extrapolated / cs_first_order(h), 1.0, 0.02);
    } else {
      // gap/D = 0.05: the image series no longer converges fast; the thesis (§4.3) finds the
      // panel result well above the first-order one there. The 576-panel value, which still
      // under-estimates (it converges from below), must exceed it by 20 %.
      EXPECT_GT(c.cs24, 1.2 * cs_first_order(h));
    }
  }
}

TEST(Wall, ParallelAddedMassApproachesTheImageDoubletAtLargeGapsAndExceedsItAtSmallGaps) {
  const Prediction unbounded = predict(sphere_mesh(kA, 24, 24), Flow{}, sphere_options());
  for (double gap : {1.5, 0.05}) {
    const double h = kA + 2.0 * gap * kA;
    const Prediction p = predict(sphere_mesh(kA, 24, 24, h), Flow{}, sphere_options());
    // Sway (y) is parallel to the wall and has no poles on the mesh: the cleanest mode. The
    // ratio to the same mesh's unbounded value cancels most of the discretization error.
    const double effect = p.added_mass(1, 1) / unbounded.added_mass(1, 1) - 1.0;
    const double first = parallel_mass_factor(h) - 1.0;
    std::printf("gap/D %.2f: m_yy/m_yy(inf) - 1 = %.5e, first order %.5e\n", gap, effect, first);
    if (gap > 1.0) {
      // 5 % of a 0.3 % effect: the O((a/2h)³) neglected terms plus the mesh's ~1 % error.
      EXPECT_NEAR(effect / first, 1.0, 0.05);
    } else {
      EXPECT_GT(effect, first);
    }
    // Surge is parallel to the wall too: the same wall effect within the surge mode's own
    // larger pole error (its unbounded value is ~1.5 % low at this mesh).
    const double surge = p.added_mass(0, 0) / unbounded.added_mass(0, 0) - 1.0;
    EXPECT_NEAR(surge, effect, 0.1 * effect + 1e-4);
  }
}

TEST(Wall, ForeAftSymmetricBodiesFeelNoPitchMomentAndNoDragNearTheWall) {
  // L/D 6 spheroid, pivot at its centre, at gap/D = 0.2: suction but no moment, no drag.
  const double a = 1.5, b = 0.25;
  const double h = b + 0.2 * 2.0 * b;
  const Mesh mesh = spheroid_mesh(a, b, 12, 40, Vector3d::Zero(), 0.0, Vector3d::Zero(), h);
  PredictOptions o;
  o.reference = {kPi * b * b, 2.0 * a};
  const Prediction p = predict(mesh, Flow{}, o);
  std::printf("spheroid L/D 6 gap/D 0.2: Cs %.5f Cm %.2e Cx %.2e\n", p.coefficients.cs,
              p.coefficients.cm, p.coefficients.cx);
  EXPECT_GT(p.coefficients.cs, 0.01);  // sucked towards the wall
  // The mesh is fore–aft symmetric, so Cm and Cx vanish to rounding; 1e-6 is ~1e-4 of Cs.
  EXPECT_LT(std::abs(p.coefficients.cm), 1e-6);
  EXPECT_LT(std::abs(p.coefficients.cx), 1e-6);
  EXPECT_LT(std::abs(p.coefficients.cy), 1e-6);
}

}  // namespace
}  // namespace tl::model
