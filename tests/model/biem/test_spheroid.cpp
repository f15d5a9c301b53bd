// Prolate spheroids (L/D 6 and 8): Lamb's k1, k2, k', the exact axial-flow surface speed, Munk
// moment.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/prediction/prediction.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
using testing::lamb_coefficients;
using testing::spheroid_mesh;
constexpr double kPi = std::numbers::pi;

struct Body {
  double a, b;  // semi-axes: a along x, b radius
  double volume() const { return 4.0 / 3.0 * kPi * a * b * b; }
  PredictOptions options() const {
    PredictOptions o;
    o.reference = {kPi * b * b, 2.0 * a};
    return o;
  }
};

class SpheroidTest : public ::testing::TestWithParam<double> {};

TEST_P(SpheroidTest, AddedMassMatchesLambsCoefficients) {
  const double ld = GetParam();
  const Body body{0.5 * ld, 0.5};
  const auto lamb = lamb_coefficients(body.a, body.b);
  const double rho = 1000.0, rho_v = rho * body.volume();
  const double inertia = rho_v * (body.a * body.a + body.b * body.b) / 5.0;  // fluid's I about y
  const Mesh mesh = spheroid_mesh(body.a, body.b, 12, static_cast<int>(8 * ld));
  const Prediction p = predict(mesh, Flow{}, body.options());
  const double k1 = p.added_mass(0, 0) / rho_v, k2 = p.added_mass(2, 2) / rho_v;
  const double k2y = p.added_mass(1, 1) / rho_v, kr = p.added_mass(4, 4) / inertia;
  std::printf(
      "L/D %.0f %d panels: k1 %.5f (Lamb %.5f)  k2 %.5f / %.5f (Lamb %.5f)  k' %.5f (Lamb %.5f)\n",
      ld, p.panels, k1, lamb.k1, k2, k2y, lamb.k2, kr, lamb.k_rot);
  // k2 and k' come from the long mid-body and are resolved to ~0.1 % already: 0.5 % and 1 %
  // bounds. k1 (0.03–0.05) is an axial end effect, set by the few rings at the poles; it
  // converges at second order from below (test_biem_convergence_heavy), 7.5 % (L/D 6, 576
  // panels) and 7.6 % (L/D 8, 768) low here (docs/biem.md); the 8 % band holds both, and
  // EXPECT_LT keeps the side.
  EXPECT_NEAR(k1 / lamb.k1, 1.0, 0.08);
  EXPECT_LT(k1, lamb.k1);
  EXPECT_NEAR(k2 / lamb.k2, 1.0, 0.005);
  EXPECT_NEAR(k2y / lamb.k2, 1.0, 0.005);
  EXPECT_NEAR(kr / lamb.k_rot, 1.0, 0.01);
  // Symmetry: no surge–heave or sway–yaw coupling for a body centred at the pivot.
  EXPECT_LT(std::abs(p.added_mass(0, 2)), 1e-6 * p.added_mass(2, 2));
}

TEST_P(SpheroidTest, AxialFlowSurfaceSpeedIsOnePlusK1TimesTheTangentialStream) {
  const double ld = GetParam();
  const Body body{0.5 * ld, 0.5};
  const double k1 = lamb_coefficients(body.a, body.b).k1;
  const Mesh mesh = spheroid_mesh(body.a, body.b, 12, static_cast<int>(5 * ld));
  const double e = testing::spheroid_axial_speed_error(
      body.a, body.b, mesh, predict(mesh, Flow{}, body.options()).speed, k1);
  std::printf("L/D %.0f surface speed max error: %d panels %.2e\n", ld, mesh.size(), e);
  // Every panel, the pole triangles included, within 4 % of U on this coarse mesh (360/480
  // panels; the thesis's own sphere at 400 panels is worse). The heavy test shows the error
  // falling at second order from here.
  EXPECT_LT(e, 0.04);
}

TEST_P(SpheroidTest, MunkMomentAtIncidenceHasLambsSizeAndTurnsTheBowFurtherUp) {
  const double ld = GetParam();
  const Body body{0.5 * ld, 0.5};
  const auto lamb = lamb_coefficients(body.a, body.b);
  const double rho = 1000.0, u = 1.0;
  for (double deg : {15.0}) {
    const double theta = deg * kPi / 180.0;
    const Mesh mesh = spheroid_mesh(body.a, body.b, 24, static_cast<int>(5 * ld), Vector3d::Zero(),
                                    theta, Vector3d::Zero());
    const Prediction p = predict(mesh, Flow{}, body.options());
    const double munk =
        0.5 * rho * u * u * body.volume() * (lamb.k2 - lamb.k1) * std::sin(2 * theta);
    std::printf(
        "L/D %.0f pitch %.0f deg: My %.4f N.m, Munk %.4f N.m (ratio %.4f); Fx %.1e Fz %.1e\n", ld,
        deg, p.moment.y(), munk, p.moment.y() / munk, p.force.x(), p.force.z());
    // The pressure-integrated moment converges mainly with the panels around: it is high by
    // about the polygonal-section error, ~(2π/nt)²/6 ≈ 1.1 % at nt = 24 (3 % at 16, 1.2 % at
    // 32, measured); 2.5 % bound. The sign is the claim: positive My lifts the bow further (the
    // Munk moment is destabilizing), i.e. Cm > 0 by the lab's convention.
    EXPECT_NEAR(p.moment.y() / munk, 1.0, 0.025);
    EXPECT_GT(p.coefficients.cm, 0.0);
    // No force on a closed body in potential flow, pitched or not (d'Alembert).
    EXPECT_LT(p.force.norm(), 0.01 * munk / body.a);
  }
}

INSTANTIATE_TEST_SUITE_P(LengthOverDiameter, SpheroidTest, ::testing::Values(6.0, 8.0),
                         [](const auto& info) {
                           return "LD" + std::to_string(static_cast<int>(info.param));
                         });

}  // namespace
}  // namespace tl::model
