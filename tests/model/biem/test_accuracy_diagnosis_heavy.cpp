// Heavy: where the panel code's error comes from, each stage fed the exact answer in turn, on
// the inscribed mesh of before (corners on the surface) and the panelizer's (straddling it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "model/biem/pressure_forces.hpp"
#include "model/biem/surface_velocity.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/reference/mfs_spheroid.hpp"
#include "tests/model/reference/sphere_wall.hpp"
#include "tests/model/reference/spheroid_values.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Breakdown {
  double depth;        // mean centroid depth below the sphere, over R
  double integration;  // Cs error with the exact velocity at the centroids' projections
  double gradient;     // Cs error with the exact φ there, through the surface gradient
  double total;        // Cs error of the whole prediction
};

// The sphere (R = 0.5, centre (0.5, 0, 0)) at gap/D 0.1 against the image series.
Breakdown breakdown(const Mesh& mesh, const reference::SphereNearWall& exact) {
  const double R = 0.5, q = 0.5 * 1000.0, s = kPi * R * R;
  const Vector3d centre(0.5, 0.0, 0.0);
  PredictOptions o;
  o.reference = {s, 2 * R};
  o.added_mass = false;
  const Prediction p = predict(mesh, Flow{}, o);
  std::vector<Vector3d> v_exact(mesh.size());
  Eigen::VectorXd phi_exact(mesh.size());
  double area = 0.0, depth = 0.0;
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d c = (mesh.panel(i).centroid - centre) / R;
    v_exact[i] = exact.velocity(c.normalized());
    phi_exact(i) = R * exact.potential(c.normalized());
    area += mesh.panel(i).area;
    depth += (1.0 - c.norm()) * mesh.panel(i).area;
  }
  const double cs = exact.cs();
  auto cs_of = [&](const std::vector<Vector3d>& v) {
    return -pressure_loads(mesh, v, 1.0, 1000.0).force.z() / (q * s) / cs - 1.0;
  };
  return {depth / area, cs_of(v_exact), cs_of(surface_velocity(mesh, phi_exact, Vector3d::UnitX())),
          p.coefficients.cs / cs - 1.0};
}

// What each stage contributes, printed for docs/biem.md ("Where the error came from"). The
// assertions pin the diagnosis: on the inscribed mesh the centroids are a sagitta deep and the
// whole prediction about two sagittas ((π/n)²) low (−3.3 % at 24, −0.81 % at 48 measured); the
// panelizer's panels straddle the surface, their centroids half as deep (the offset converges to
// 1e-5 of the sagitta and the centroid is linear in the corners: 0.5 ± 0.01), and the prediction
// is within half a sagitta (−0.66 % = 0.38 sagitta at 24, −0.13 % = 0.31 at 48 measured; 0.33
// and 0.19 with the centroids on the surface, +0.83 % at 48 — the solve's own error, which the
// old gradient's −0.95 % used to hide). The integration alone (midpoint rule: the pressure at
// the centroid times the true patch's vector area) is second order at 0.7 of a sagitta (0.71
// measured at both counts: 0.8 allowed). It was 0.48 with the patch's area along the flat
// panel's normal, which was closer only because it dropped the constant of Cp (any other
// constant gave another answer, and the unbounded CSDL a drag): docs/biem.md.
TEST(AccuracyDiagnosis, SphereNearTheWallStageByStage) {
  const double gap = 0.1, R = 0.5;
  const reference::SphereNearWall exact(gap);
  for (int n : {24, 48}) {
    Vehicle v;
    v.shape = Spheroid{1.0, 1.0};
    v.pivot = Vector3d(0.5, 0.0, 0.0);
    v.nt = v.nx = n;
    v.placement.gap_over_d = gap;
    const Mesh after = panelize(v);
    const Mesh before = testing::spheroid_mesh(R, R, n, n, Vector3d(0.5, 0.0, 0.0), 0.0,
                                               Vector3d(0.5, 0.0, 0.0), R + 2 * R * gap);
    const Breakdown b = breakdown(before, exact), a = breakdown(after, exact);
    for (const auto& [name, x] : {std::pair{"inscribed", b}, std::pair{"panelizer", a}}) {
      std::printf("sphere gap/D 0.1 %2dx%2d %-9s: centroid depth %.2e R; Cs error: exact V -> "
                  "integration %+.3f %%, exact phi -> gradient -> integration %+.3f %%, "
                  "prediction %+.3f %%\n",
                  n, n, name, x.depth, 100 * x.integration, 100 * x.gradient, 100 * x.total);
    }
    const double sagitta = std::pow(kPi / n, 2);  // (κh)² scale of the depth
    EXPECT_GT(b.depth, 0.3 * sagitta);
    EXPECT_NEAR(a.depth / b.depth, 0.5, 0.01);
    EXPECT_LT(b.total, -1.5 * sagitta);
    EXPECT_LT(std::abs(a.total), 0.5 * sagitta);
    EXPECT_LT(std::abs(a.integration), 0.8 * sagitta);
  }
}

// The L/D 6 spheroid (D = 1, centre (3, 0, 0)) at gap/D 0.2 against the MFS's own surface field
// (at the centroids themselves, half a sagitta inside: the field is smooth there): the same
// three stages, plus the integration with the exact velocity and the true normals (what the
// panel's flat normal costs).
struct SpheroidBreakdown {
  double integration, integration_true_normal, gradient, total;
};

SpheroidBreakdown spheroid_breakdown(int nt, int nx, const reference::MfsResult& exact,
                                     double cs_exact) {
  const double gap = 0.2, a = 3.0, b = 0.5, q = 0.5 * 1000.0, s = kPi * b * b;
  Vehicle v;
  v.shape = Spheroid{2 * a, 2 * b};
  v.pivot = Vector3d(a, 0.0, 0.0);
  v.nt = nt;
  v.nx = nx;
  v.placement.gap_over_d = gap;
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;
  const Prediction p = predict(mesh, flow_for(v), o);
  std::vector<Vector3d> v_exact(mesh.size());
  Eigen::VectorXd phi_exact(mesh.size());
  double fz_true_normal = 0.0;
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d c = mesh.panel(i).centroid;
    v_exact[i] = Vector3d::UnitX() + exact.perturbation_velocity(c);
    phi_exact(i) = exact.potential(c);
    // The spheroid's outward normal at c: the gradient of (x − a)²/a² + (y² + z²)/b².
    const Vector3d n = Vector3d((c.x() - a) / (a * a), c.y() / (b * b), c.z() / (b * b)).normalized();
    fz_true_normal += q * v_exact[i].squaredNorm() * mesh.panel(i).surface_area * n.z();
  }
  auto cs_of = [&](const std::vector<Vector3d>& vel) {
    return -pressure_loads(mesh, vel, 1.0, 1000.0).force.z() / (q * s) / cs_exact - 1.0;
  };
  return {cs_of(v_exact), -fz_true_normal / (q * s) / cs_exact - 1.0,
          cs_of(surface_velocity(mesh, phi_exact, Vector3d::UnitX())),
          p.coefficients.cs / cs_exact - 1.0};
}

// Measured before this round (3 x 3 least-squares gradient, centroids on the surface), 20 x 80
// and 40 x 80: integration −0.06 %, +0.04 %; the exact φ's gradient −8.35 %, −2.31 %; the
// prediction −6.03 %, −1.68 %: the gradient carried the error. Now the gradient adds little to
// the integration (−0.40 → −0.46 % at 20 x 80, −0.06 → −0.06 % at 40 x 80) and the prediction is
// −0.29 %, −0.04 %. The integration over the true patches' vector areas is −0.40 % and −0.06 %
// (with the flat panels' normals, which do not close, it was −0.02 % and +0.04 %: the
// midpoint rule's own second-order error, now exposed, is mostly around). The bounds: the
// gradient stage within 0.5 % (the goal for Cs, which the old gradient missed by 4.6
// and 17 times), and the prediction at 40 x 80 within that goal.
TEST(AccuracyDiagnosis, SpheroidNearTheWallStageByStage) {
  const reference::SpheroidNearWall& ref = reference::kSpheroidNearWall[2];
  ASSERT_EQ(ref.gap_over_d, 0.2);
  const double h = 0.5 + 0.2 * 1.0;  // wall below the axis: b + gap
  reference::MfsOptions mo;
  mo.rings = 96;
  mo.around = 12;
  const reference::MfsResult exact =
      reference::mfs_spheroid({3.0, 0.5, Vector3d(3.0, 0.0, 0.0), 0.0}, h, mo);
  std::printf("MFS %d sources: Cs %.7f (table %.7f), boundary residual %.1e\n", exact.sources,
              exact.cs, ref.cs, exact.boundary_residual);
  // The 1152-source field is the tabulated 2048-source one to the table's 2e-5 (its stated
  // convergence), so the stages below are measured against a converged field.
  ASSERT_NEAR(exact.cs / ref.cs, 1.0, 2e-5);
  for (const auto& [nt, nx] : {std::pair{20, 80}, std::pair{40, 80}}) {
    const SpheroidBreakdown d = spheroid_breakdown(nt, nx, exact, ref.cs);
    std::printf("L/D 6 gap/D 0.2 %2dx%2d: Cs error: exact V -> integration %+.3f %% (true normals "
                "%+.3f %%), exact phi -> gradient -> integration %+.3f %%, prediction %+.3f %%\n",
                nt, nx, 100 * d.integration, 100 * d.integration_true_normal, 100 * d.gradient,
                100 * d.total);
    EXPECT_LT(std::abs(d.gradient), 0.005);
    if (nt == 40) {
      EXPECT_LT(std::abs(d.total), 0.005);
    }
  }
}

}  // namespace
}  // namespace tl::model
