// Heavy: observed orders of convergence of the BIEM results on refined meshes (label "heavy").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "model/geometry/panelizer.hpp"
#include "model/prediction/prediction.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
using testing::lamb_coefficients;
using testing::sphere_mesh;
using testing::spheroid_mesh;
constexpr double kPi = std::numbers::pi;

PredictOptions reference(double area, double length) {
  PredictOptions o;
  o.reference = {area, length};
  return o;
}

// The order p of f(n) = f* + C n^-p from three meshes (bisection on the ratio of changes).
double observed_order(const double n[3], const double f[3]) {
  const double ratio = (f[1] - f[0]) / (f[2] - f[1]);
  double lo = 0.3, hi = 5.0;
  for (int it = 0; it < 80; ++it) {
    const double p = 0.5 * (lo + hi);
    const double model =
        (std::pow(n[0], -p) - std::pow(n[1], -p)) / (std::pow(n[1], -p) - std::pow(n[2], -p));
    (model > ratio ? hi : lo) = p;  // the model ratio grows with p
  }
  return 0.5 * (lo + hi);
}

// The order from errors against an exact value: e ∝ n^-p between two meshes.
double order_from_errors(double n1, double e1, double n2, double e2) {
  return std::log(e1 / e2) / std::log(n2 / n1);
}

TEST(ConvergenceHeavy, SphereSurfaceSpeedAndSurgeAddedMassAreSecondOrder) {
  const double a = 0.5, half_displaced = 0.5 * 1000.0 * 4.0 / 3.0 * kPi * a * a * a;
  const int n[3] = {20, 30, 40};
  double speed[3], surge[3];
  for (int i = 0; i < 3; ++i) {
    const Mesh mesh = sphere_mesh(a, n[i], n[i]);
    const Prediction p = predict(mesh, Flow{}, reference(kPi * a * a, 2 * a));
    speed[i] = 0;
    for (int j = 0; j < mesh.size(); ++j) {
      const double c = mesh.panel(j).centroid.normalized().x();
      speed[i] = std::max(speed[i], std::abs(p.speed(j) - 1.5 * std::sqrt(1 - c * c)));
    }
    surge[i] = std::abs(p.added_mass(0, 0) / half_displaced - 1.0);
    std::printf("sphere %d panels: max speed error %.3e U, surge added mass error %.3e\n",
                mesh.size(), speed[i], surge[i]);
  }
  // Second order: the fitted order within [1.6, 2.6] (pre-asymptotic meshes).
  EXPECT_NEAR(order_from_errors(n[0], speed[0], n[2], speed[2]), 2.0, 0.6);
  EXPECT_NEAR(order_from_errors(n[0], surge[0], n[2], surge[2]), 2.0, 0.6);
  EXPECT_LT(speed[2], 0.005);  // 0.5 % of U at 1600 panels, every panel
}

TEST(ConvergenceHeavy, SpheroidAxialAddedMassAndSurfaceSpeedAreSecondOrder) {
  for (double ld : {6.0, 8.0}) {
    const double a = 0.5 * ld, b = 0.5;
    const auto lamb = lamb_coefficients(a, b);
    const double rho_v = 1000.0 * 4.0 / 3.0 * kPi * a * b * b;
    const int scale[2] = {1, 2};
    double k1_error[2], speed_error[2];
    for (int i = 0; i < 2; ++i) {
      const Mesh mesh = spheroid_mesh(a, b, 12 * scale[i], static_cast<int>(5 * ld) * scale[i]);
      const Prediction p = predict(mesh, Flow{}, reference(kPi * b * b, 2 * a));
      k1_error[i] = std::abs(p.added_mass(0, 0) / rho_v / lamb.k1 - 1.0);
      speed_error[i] = testing::spheroid_axial_speed_error(a, b, mesh, p.speed, lamb.k1);
      std::printf("L/D %.0f %d panels: k1 error %.3e, max surface speed error %.3e U\n", ld,
                  mesh.size(), k1_error[i], speed_error[i]);
    }
    EXPECT_NEAR(order_from_errors(1, k1_error[0], 2, k1_error[1]), 2.0, 0.6);
    EXPECT_LT(k1_error[1], 0.03);  // 3 % of a small end-effect coefficient at ~1500 panels
    EXPECT_NEAR(order_from_errors(1, speed_error[0], 2, speed_error[1]), 2.0, 0.6);
    EXPECT_LT(speed_error[1], 0.01);  // 1 % of U on every panel, poles included
  }
}

TEST(ConvergenceHeavy, MunkMomentConvergesWithPanelsAround) {
  const double a = 3.0, b = 0.5, theta = 10.0 * kPi / 180.0;
  const auto lamb = lamb_coefficients(a, b);
  const double munk =
      0.5 * 1000.0 * 4.0 / 3.0 * kPi * a * b * b * (lamb.k2 - lamb.k1) * std::sin(2 * theta);
  const double nt[3] = {16, 24, 32};
  double err[3];
  for (int i = 0; i < 3; ++i) {
    const Mesh mesh =
        spheroid_mesh(a, b, static_cast<int>(nt[i]), 48, Vector3d::Zero(), theta, Vector3d::Zero());
    const Prediction p = predict(mesh, Flow{}, reference(kPi * b * b, 2 * a));
    err[i] = p.moment.y() / munk - 1.0;
    std::printf("Munk L/D 6, 10 deg, nt %.0f (%d panels): My/Munk - 1 = %.4e\n", nt[i], mesh.size(),
                err[i]);
    EXPECT_GT(p.moment.y(), 0.0);
  }
  EXPECT_LT(std::abs(err[2]), std::abs(err[0]));
  EXPECT_LT(std::abs(err[2]), 0.015);  // 1.5 % at nt = 32
}

TEST(ConvergenceHeavy, SphereSuctionNearTheWallIsSecondOrderAndApproachesTheImageDoublet) {
  const double a = 0.5;
  for (double gap_over_d : {0.5, 1.5}) {
    const double h = a + 2.0 * a * gap_over_d;
    const double n[3] = {16, 24, 32};
    double cs[3];
    for (int i = 0; i < 3; ++i) {
      const int k = static_cast<int>(n[i]);
      cs[i] =
          predict(sphere_mesh(a, k, k, h), Flow{}, reference(kPi * a * a, 2 * a)).coefficients.cs;
    }
    const double order = observed_order(n, cs);
    const double r = std::pow(n[2] / n[1], order);
    const double extrapolated = cs[2] + (cs[2] - cs[1]) / (r - 1.0);
    const double first = 0.375 * std::pow(a / h, 4);
    std::printf(
        "Cs gap/D %.2f: %.6e %.6e %.6e, observed order %.2f, extrapolated %.6e, first order %.6e "
        "(ratio %.4f)\n",
        gap_over_d, cs[0], cs[1], cs[2], order, extrapolated, first, extrapolated / first);
    EXPECT_NEAR(order, 2.0, 0.5);
    if (gap_over_d > 1.0) {
      EXPECT_NEAR(extrapolated / first, 1.0, 0.01);  // O((a/2h)³) ≈ 0.2 %
    }
    if (gap_over_d < 1.0) {
      EXPECT_GT(extrapolated, first);  // (a/2h)³ ≈ 1.6 %: the higher image terms add
    }
  }
}

TEST(ConvergenceHeavy, CsdlNumericalDragVanishesWithPanelsAroundAndAlong) {
  // d'Alembert: the unbounded CSDL vehicle has no drag. With the index-difference gradient
  // (issue 10, second round) and the flat-normal weights the 900-panel mesh showed −4.8e-3, set
  // by the 15 around. Over the true patches (fourth round) it is −1.44e-3, set by the 60 along
  // (−1.67e-3 at 30 x 60, +3.1e-4 at 15 x 120). So both are doubled here, and second order must
  // divide it by at least 4 (measured 3e-6 at 30 x 120: the sign changes near there; −8.8e-5 at
  // 60 x 120).
  double cx[2];
  const int nt[2] = {15, 30}, nx[2] = {60, 120};
  for (int i = 0; i < 2; ++i) {
    Vehicle v = load_vehicle(TL_SOURCE_DIR "/examples/csdl666.inp");
    v.placement.wall_height.reset();
    v.placement.gap_over_d.reset();
    v.nt = nt[i];
    v.nx = nx[i];
    const Profile profile(v);
    PredictOptions o = reference(profile.frontal_area(), profile.length());
    o.added_mass = false;
    cx[i] = predict(panelize(v, profile), flow_for(v), o).coefficients.cx;
    std::printf("CSDL unbounded, %d x %d: Cx %.3e\n", nt[i], nx[i], cx[i]);
  }
  EXPECT_LT(std::abs(cx[0]), 5e-3);
  EXPECT_LT(std::abs(cx[1]), 0.25 * std::abs(cx[0]));
}

}  // namespace
}  // namespace tl::model

namespace tl::model {
namespace {

// The CSDL vehicle of the thesis's file, re-placed and re-panelled (no added mass: Cs only).
Prediction csdl(int nt, int nx, std::optional<double> gap_over_d, double pitch_deg) {
  Vehicle v = load_vehicle(TL_SOURCE_DIR "/examples/csdl666.inp");
  v.placement.wall_height.reset();
  v.placement.gap_over_d = gap_over_d;
  v.placement.pitch = pitch_deg * kPi / 180.0;
  v.nt = nt;
  v.nx = nx;
  const Profile profile(v);
  PredictOptions o = reference(profile.frontal_area(), profile.length());
  o.added_mass = false;
  return predict(panelize(v, profile), flow_for(v), o);
}

TEST(ConvergenceHeavy, CsdlSuctionConvergesInPanelsAroundAndIsWithinOnePercentAtTheThesisCount) {
  // At gap/D 0.2, NX 60: Cs = 0.14774, 0.14891, 0.14910 for 15, 30, 45 around (measured over
  // the true patches), extrapolated 0.14923; the converged limit of the geometry is 0.14916 ±
  // 0.00002 (docs/biem.md, refined to 96 x 240). The thesis's 15 × 60, examples/csdl666.inp's
  // own count and so a default, is −0.95 % of that limit: the 1 % for the defaults. (It
  // was −0.33 % with the flat-normal weights, whose surplus of (2π/15)²/24 = 0.7 % in |a| hid as
  // much of the solve's deficit; 16 % with the inscribed mesh and the 3 x 3 gradient.) The NT
  // error is small enough that the observed order (2.2) is near the formal one; at least second
  // order is asked (a first-order or stalled convergence gives below 1.5), and the limit within
  // 0.2 % of the converged one.
  const double n[3] = {15, 30, 45};
  const double converged = 0.14916;
  double cs[3];
  for (int i = 0; i < 3; ++i) cs[i] = csdl(static_cast<int>(n[i]), 60, 0.2, 0.0).coefficients.cs;
  const double order = observed_order(n, cs);
  const double r = std::pow(n[2] / n[1], order);
  const double extrapolated = cs[2] + (cs[2] - cs[1]) / (r - 1.0);
  std::printf("CSDL gap/D 0.2, NX 60: Cs %.5f %.5f %.5f, order %.2f, extrapolated %.5f; 15 x 60 "
              "%+.2f %% of the converged %.5f\n",
              cs[0], cs[1], cs[2], order, extrapolated, 100 * (cs[0] / converged - 1), converged);
  EXPECT_GT(order, 1.5);
  EXPECT_NEAR(extrapolated / converged, 1.0, 0.002);
  EXPECT_LT(std::abs(1.0 - cs[0] / converged), 0.01);
}

TEST(ConvergenceHeavy, CsdlPitchedUnboundedNormalForceIsNumericalAndShrinks) {
  // d'Alembert: no force in an unbounded stream, pitched or not. At +10 degrees the mesh shows
  // Cz = +0.0023 at 15 x 60 and +0.0005 at 30 x 120 (−0.0090 and −0.0025 before issue 10:
  // docs/biem.md); it must shrink by at least half when both counts are doubled, or it would be
  // physics, not discretization.
  const double cz15 = csdl(15, 60, std::nullopt, 10.0).coefficients.cz;
  const double cz30 = csdl(30, 120, std::nullopt, 10.0).coefficients.cz;
  std::printf("CSDL unbounded, +10 deg: Cz %.4f (15 x 60), %.4f (30 x 120)\n", cz15, cz30);
  EXPECT_LT(std::abs(cz15), 0.015);
  EXPECT_LT(std::abs(cz30), 0.5 * std::abs(cz15));
}

}  // namespace
}  // namespace tl::model
