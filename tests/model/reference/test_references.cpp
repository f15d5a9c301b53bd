// The references themselves: the sphere's image series against its limits and its own
// convergence, Lamb's closed forms and the method of fundamental solutions against each other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/model/reference/lamb.hpp"
#include "tests/model/reference/mfs_spheroid.hpp"
#include "tests/model/reference/sphere_wall.hpp"

namespace tl::model::reference {
namespace {

constexpr double kPi = std::numbers::pi;

// Far from the wall the series must reduce to the image doublet (docs/biem.md):
// Cs = (3/8)(a/h)⁴ and m∥/(½ρV) − 1 = (3/16)(a/h)³, m⊥/(½ρV) − 1 = (3/8)(a/h)³, each with a
// relative correction O((a/2h)³) from the image's own response (which adds: the series is
// above the doublet). The bound 1.5 (a/2h)³ is that order with room for its constant (about
// 1.1 for Cs measured at gap/D 1.5); an error in a harmonic's normalization or the image's
// sign changes the leading term itself and fails by far more.
TEST(SphereSeries, ApproachesTheImageDoubletFarFromTheWall) {
  for (double gap : {1.5, 3.0, 6.0}) {
    const SphereNearWall s(gap);
    const double h = s.height();
    const double next = std::pow(0.5 / h, 3);
    const double cs = s.cs() / (0.375 / std::pow(h, 4)) - 1.0;
    const double par = (s.parallel_added_mass() - 1.0) / (3.0 / 16.0 / std::pow(h, 3)) - 1.0;
    const double nor = (s.normal_added_mass() - 1.0) / (3.0 / 8.0 / std::pow(h, 3)) - 1.0;
    std::printf("gap/D %.1f: Cs %.12e (doublet %+.2e), m_par %+.2e, m_norm %+.2e; (a/2h)^3 %.2e\n",
                gap, s.cs(), cs, par, nor, next);
    EXPECT_GT(cs, 0.0);
    EXPECT_LT(cs, 1.5 * next);
    EXPECT_GT(par, 0.0);
    EXPECT_LT(par, 1.5 * next);
    EXPECT_GT(nor, 0.0);
    EXPECT_LT(nor, 1.5 * next);
  }
}

// Doubling the order must not move anything beyond rounding: 1e-13 relative is a few hundred
// ulps of the quadrature's sums (measured: 1e-15 for Cs, 1e-14 for the added masses), while a
// series not yet converged at the default order would differ by its next term, λ^{2N} ≫ 1e-13.
// The boundary condition holds between the collocation points too, to its rounding floor
// (1e-12 measured at the default order and at twice it: the high harmonics' gradients).
TEST(SphereSeries, HasConvergedToRoundingAtItsDefaultOrder) {
  for (double gap : {0.05, 0.2, 1.0}) {
    const SphereNearWall s(gap);
    const SphereNearWall twice(gap, 2 * s.order());
    std::printf("gap/D %.2f order %d: Cs %.15f (x2: %+.1e) m_par %.15f (%+.1e) residual %.1e\n", gap,
                s.order(), s.cs(), twice.cs() / s.cs() - 1.0, s.parallel_added_mass(),
                twice.parallel_added_mass() / s.parallel_added_mass() - 1.0, s.boundary_residual());
    EXPECT_NEAR(twice.cs() / s.cs(), 1.0, 1e-13);
    EXPECT_NEAR(twice.parallel_added_mass() / s.parallel_added_mass(), 1.0, 1e-13);
    EXPECT_NEAR(twice.normal_added_mass() / s.normal_added_mass(), 1.0, 1e-13);
    EXPECT_LT(s.boundary_residual(), 1e-11);
  }
}

// A second route to the force: the fluid's kinetic energy T = ½ m∥(h) U², and Lagrange gives the
// force along h as ∂T/∂h, so Cs = −(2/3) a dk/dh = −(1/3) dk/d(gap/D) with k = m∥/(½ρV). The
// derivative comes from the added mass (potential only), the Cs from the pressure integral of
// the surface velocity: they share nothing but the series. Central differences with steps δ and
// 2δ, Richardson-combined, leave O(δ⁴) (2e-9 relative measured at gap/D 0.1 with δ = 1e-3,
// where the derivatives are largest); 1e-8 also covers the rounding of the difference (1e-15/δ).
// A wrong sign or factor in either the pressure or the added mass fails by O(1).
TEST(SphereSeries, SuctionIsTheGapDerivativeOfTheKineticEnergy) {
  for (double gap : {0.1, 0.5}) {
    const double d = 1e-3;
    auto k = [](double g) { return SphereNearWall(g).parallel_added_mass(); };
    const double d1 = (k(gap + d) - k(gap - d)) / (2.0 * d);
    const double d2 = (k(gap + 2.0 * d) - k(gap - 2.0 * d)) / (4.0 * d);
    const double dk = (4.0 * d1 - d2) / 3.0;
    const double cs = SphereNearWall(gap).cs();
    std::printf("gap/D %.2f: Cs %.12f from the pressure, %.12f from dT/dh\n", gap, cs, -dk / 3.0);
    EXPECT_NEAR(-dk / 3.0 / cs, 1.0, 1e-8);
  }
}

// Lamb against the MFS, unbounded (the MFS knows nothing of Lamb): the L/D 6 spheroid pitched
// 5°, whose tunnel-axis added masses are k1 cos²θ + k2 sin²θ (surge), k1 sin²θ + k2 cos²θ
// (heave) and k' (pitch), and whose moment is Munk's. 512 sources leave < 3e-7 (measured, and
// 1152 sources agree with Lamb to 1e-8); 2e-6 is a hundred times the differences between the
// coefficients' last quoted digits, far below any formula slip.
TEST(LambAndMfs, UnboundedPitchedSpheroidGivesLambsCoefficientsAndMunksMoment) {
  const double a = 3.0, b = 0.5, pitch = 5.0 * kPi / 180.0;
  const Lamb k = lamb_coefficients(a, b);
  MfsOptions o;
  o.rings = 64;
  o.around = 8;
  const MfsResult r = mfs_spheroid({a, b, {0.0, 0.0, 0.0}, pitch}, std::nullopt, o);
  const double c2 = std::cos(pitch) * std::cos(pitch), s2 = 1.0 - c2;
  const double munk_cm = munk_moment(a, b, pitch, 1.0, 1.0) / (0.5 * kPi * b * b * 2.0 * a);
  std::printf("L/D 6, 5 deg, %d sources: k_surge %.9f (Lamb %.9f) k_heave %.9f (%.9f) k' %.9f (%.9f) "
              "Cm %.9f (Munk %.9f) residual %.1e\n",
              r.sources, r.k_surge, k.k1 * c2 + k.k2 * s2, r.k_heave, k.k1 * s2 + k.k2 * c2,
              r.k_pitch, k.k_rot, r.cm, munk_cm, r.boundary_residual);
  EXPECT_NEAR(r.k_surge / (k.k1 * c2 + k.k2 * s2), 1.0, 2e-6);
  EXPECT_NEAR(r.k_heave / (k.k1 * s2 + k.k2 * c2), 1.0, 2e-6);
  EXPECT_NEAR(r.k_pitch / k.k_rot, 1.0, 2e-6);
  EXPECT_NEAR(r.cm / munk_cm, 1.0, 2e-6);
  // d'Alembert: no force; the quadrature's rounding is 1e-15, the residual flow's 1e-7.
  EXPECT_LT(std::abs(r.cs) + std::abs(r.cx), 1e-6);
  // Lamb's values to the five digits docs/biem.md has always quoted for L/D 6.
  EXPECT_NEAR(k.k1, 0.04518, 5e-6);
  EXPECT_NEAR(k.k2, 0.91712, 5e-6);
  EXPECT_NEAR(k.k_rot, 0.76231, 5e-6);
}

// The MFS near the wall against the sphere's image series (two methods that share only the
// quadrature): at gap/D 0.1, 288 sources give Cs to 4e-5 and the added masses to 3e-5
// (measured); 2e-4 is five times that, and a wrong image (sign, height) is off by 10 % or more.
TEST(LambAndMfs, SphereNearTheWallAgreesWithTheImageSeries) {
  const double gap = 0.1;
  const SphereNearWall series(gap);
  MfsOptions o;
  o.rings = 24;
  o.around = 12;
  o.source_depth = 0.5;
  const MfsResult r = mfs_spheroid({0.5, 0.5, {0.0, 0.0, 0.0}, 0.0}, 0.5 + gap, o);
  std::printf("sphere gap/D 0.1, %d sources: Cs %.9f (series %.9f), surge %.9f (%.9f), heave %.9f (%.9f)\n",
              r.sources, r.cs, series.cs(), 2.0 * r.k_surge, series.parallel_added_mass(),
              2.0 * r.k_heave, series.normal_added_mass());
  EXPECT_NEAR(r.cs / series.cs(), 1.0, 2e-4);
  EXPECT_NEAR(2.0 * r.k_surge / series.parallel_added_mass(), 1.0, 2e-4);
  EXPECT_NEAR(2.0 * r.k_heave / series.normal_added_mass(), 1.0, 2e-4);
}

}  // namespace
}  // namespace tl::model::reference
