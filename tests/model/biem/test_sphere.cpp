// The unbounded sphere: potential, surface speed 1.5 U sin θ, added mass ½ρV, no force.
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
constexpr double kPi = std::numbers::pi;

struct SphereErrors {
  double phi;    // max |φ − U a cos θ / 2| / (U a)
  double speed;  // max |V − 1.5 U sin θ| / U over all panels, poles and seam included
  double rms_speed;
};

PredictOptions sphere_options(double a) {
  PredictOptions o;
  o.reference = {kPi * a * a, 2.0 * a};
  return o;
}

SphereErrors sphere_errors(const Mesh& mesh, const Prediction& p, double a, double u) {
  SphereErrors e{0, 0, 0};
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d c = mesh.panel(i).centroid.normalized();  // the radial surface point
    const double cos_t = c.x();
    const double sin_t = std::sqrt(std::max(0.0, 1.0 - cos_t * cos_t));
    e.phi = std::max(e.phi, std::abs(p.phi(i) - 0.5 * u * a * cos_t) / (u * a));
    const double err = std::abs(p.speed(i) - 1.5 * u * sin_t) / u;
    e.speed = std::max(e.speed, err);
    e.rms_speed += err * err;
  }
  e.rms_speed = std::sqrt(e.rms_speed / mesh.size());
  return e;
}

TEST(Sphere, PotentialAndSurfaceSpeedMatchTheExactSolutionAndConvergeAtSecondOrder) {
  const double a = 0.5, u = 2.0;
  Flow flow;
  flow.velocity = Vector3d(u, 0, 0);
  const Mesh coarse = sphere_mesh(a, 20, 20);  // 400 panels (the thesis's Figure 4.3)
  const Mesh fine = sphere_mesh(a, 30, 30);    // 900 panels (Figure 4.4)
  const Prediction pc = predict(coarse, flow, sphere_options(a));
  const Prediction pf = predict(fine, flow, sphere_options(a));
  const SphereErrors ec = sphere_errors(coarse, pc, a, u);
  const SphereErrors ef = sphere_errors(fine, pf, a, u);
  std::printf(
      "sphere 400: phi %.2e speed max %.2e rms %.2e | 1600: phi %.2e speed max %.2e rms %.2e\n",
      ec.phi, ec.speed, ec.rms_speed, ef.phi, ef.speed, ef.rms_speed);
  // Absolute bounds: 2 % of U at 400 panels is what a constant-panel method with flat panels
  // gives (the thesis's Figure 4.1 is visibly worse); 1 % at 900.
  EXPECT_LT(ec.speed, 0.02);
  EXPECT_LT(ef.speed, 0.01);
  EXPECT_LT(ef.phi, 0.005);
  // 1.5x the panels each way: second order divides the error by 2.25; 1.8 leaves margin for
  // the pre-asymptotic part (test_biem_convergence_heavy fits the order on finer meshes).
  EXPECT_GT(ec.speed / ef.speed, 1.8);
  EXPECT_GT(ec.phi / ef.phi, 1.8);
  // The default solver takes GMRES at this size, which stops once every column is below 1e-10
  // of its right-hand side (LU would be at rounding level).
  EXPECT_LT(pf.residual, 1e-10);
}

TEST(Sphere, AddedMassIsHalfTheDisplacedMassInEveryDirectionAndRotationAddsNothing) {
  const double a = 0.5, rho = 1025.0;
  Flow flow;
  flow.density = rho;
  const Mesh mesh = sphere_mesh(a, 30, 30);
  const Prediction p = predict(mesh, flow, sphere_options(a));
  const double half_displaced = 0.5 * rho * 4.0 / 3.0 * kPi * a * a * a;
  std::printf("sphere 900 added mass / (rho V/2): %.5f %.5f %.5f  rot %.2e\n",
              p.added_mass(0, 0) / half_displaced, p.added_mass(1, 1) / half_displaced,
              p.added_mass(2, 2) / half_displaced, p.added_mass(4, 4) / (half_displaced * a * a));
  // Sway and heave have no poles in their way: 0.2 %. Surge sees the pole triangles, where φ
  // is largest for that mode, and the polygon's smaller volume: ~1 % at 900 panels, converging
  // at second order (the heavy test); 2 % bound.
  EXPECT_NEAR(p.added_mass(0, 0) / half_displaced, 1.0, 0.02);
  for (int d = 1; d < 3; ++d) EXPECT_NEAR(p.added_mass(d, d) / half_displaced, 1.0, 0.002);
  // A sphere rotating about its centre moves no fluid: the rotational terms are only
  // discretization noise, far below the translational ones.
  for (int d = 3; d < 6; ++d)
    EXPECT_LT(std::abs(p.added_mass(d, d)), 1e-3 * half_displaced * a * a);
  EXPECT_LT(std::abs(p.added_mass(0, 1)), 1e-3 * half_displaced);
}

TEST(Sphere, UnboundedFlowExertsNoForceAndNoMoment) {
  const double a = 0.5;
  const Mesh mesh = sphere_mesh(a, 20, 20);
  const Prediction p = predict(mesh, Flow{}, sphere_options(a));
  // d'Alembert: zero drag and lift. Panel-level pressure errors of ~1e-3 cancel by symmetry
  // to far below that; 1e-3 of ½ρU²S would already be a visible defect.
  EXPECT_LT(std::abs(p.coefficients.cx), 1e-3);
  EXPECT_LT(std::abs(p.coefficients.cz), 1e-3);
  EXPECT_LT(std::abs(p.coefficients.cy), 1e-3);
  EXPECT_LT(std::abs(p.coefficients.cm), 1e-3);
}

TEST(Sphere, FieldPotentialAndVelocityOffTheBodyMatchTheDoublet) {
  const double a = 0.5;
  const Mesh mesh = sphere_mesh(a, 24, 24);
  const Prediction p = predict(mesh, Flow{}, sphere_options(a));
  const WallImages images(mesh);
  for (const Vector3d& x :
       {Vector3d(0.9, 0.3, 0.2), Vector3d(-0.4, 0.0, 0.7), Vector3d(0.1, -1.5, 0.4)}) {
    const double r = x.norm();
    const double exact = a * a * a * x.x() / (2.0 * r * r * r);  // U = 1
    const Vector3d v_exact =
        a * a * a / 2.0 * (Vector3d::UnitX() / (r * r * r) - 3.0 * x.x() * x / std::pow(r, 5));
    // 2 % of the local value: the surface solution's discretization error at 576 panels.
    EXPECT_NEAR(field_potential(mesh, images, p.phi, p.sigma, x), exact,
                0.02 * std::abs(exact) + 1e-4);
    EXPECT_LT((field_velocity(mesh, images, p.phi, p.sigma, x) - v_exact).norm(),
              0.02 * v_exact.norm() + 1e-4);
  }
}

}  // namespace
}  // namespace tl::model
