// Heavy: where the panel code's error comes from, each stage fed the exact answer in turn.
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
#include "tests/model/reference/sphere_wall.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

Vehicle sphere(int nt, int nx, double gap) {
  Vehicle v;
  v.shape = Spheroid{1.0, 1.0};
  v.pivot = Vector3d(0.5, 0.0, 0.0);
  v.nt = nt;
  v.nx = nx;
  v.placement.gap_over_d = gap;
  return v;
}

TEST(AccuracyDiagnosis, SphereNearTheWall) {
  const double gap = 0.1, R = 0.5;
  const reference::SphereNearWall exact(gap);
  const Vector3d centre(0.5, 0.0, 0.0);
  auto unit = [&](const Vector3d& p) -> Vector3d { return (p - centre) / R; };
  for (int n : {24, 48}) {
    const Vehicle v = sphere(n, n, gap);
    const Profile profile(v);
    const Mesh mesh = panelize(v, profile);
    PredictOptions o;
    o.reference = reference_for(profile);
    o.added_mass = false;
    const Prediction p = predict(mesh, flow_for(v), o);
    const double q = 0.5 * 1000.0, s = kPi * R * R;
    // Integration alone: the exact velocity at each centroid's radial projection onto the sphere.
    std::vector<Vector3d> v_exact(mesh.size());
    Eigen::VectorXd phi_exact(mesh.size());
    double area = 0.0, depth = 0.0, phi_err = 0.0, phi_max = 0.0;
    for (int i = 0; i < mesh.size(); ++i) {
      const Vector3d c = unit(mesh.panel(i).centroid);
      const Vector3d on = c.normalized();
      v_exact[i] = exact.velocity(on);
      phi_exact(i) = R * exact.potential(on);
      area += mesh.panel(i).area;
      depth += (1.0 - c.norm()) * mesh.panel(i).area;
      phi_err = std::max(phi_err, std::abs(p.phi(i) - phi_exact(i)));
      phi_max = std::max(phi_max, std::abs(phi_exact(i)));
    }
    const PressureLoads li = pressure_loads(mesh, v_exact, 1.0, 1000.0);
    const std::vector<Vector3d> vg = surface_velocity(mesh, phi_exact, Vector3d::UnitX());
    const PressureLoads lg = pressure_loads(mesh, vg, 1.0, 1000.0);
    const double cs = exact.cs();
    std::printf(
        "sphere gap/D %.2f %dx%d: area deficit %+.3e, mean centroid depth %.3e R; max |phi err| %.2e "
        "of %.2e\n  Cs panel %.6f (%+.3f %%); exact phi -> gradient -> integration %+.3f %%; exact V "
        "-> integration %+.3f %%\n",
        gap, n, n, area / (4 * kPi * R * R) - 1.0, depth / area, phi_err, phi_max,
        p.coefficients.cs, 100 * (p.coefficients.cs / cs - 1), 100 * (-lg.force.z() / (q * s) / cs - 1),
        100 * (-li.force.z() / (q * s) / cs - 1));
  }
}

TEST(AccuracyDiagnosis, SphereScaledOutwards) {
  const double R = 0.5;
  for (double gap : {0.05, 0.5}) {
  const double cs = reference::SphereNearWall(gap).cs();
  for (int n : {24}) {
    for (double c : {0.0, 0.25, 0.5, 0.75}) {
      const double f = 1.0 + c * std::pow(kPi / n, 2);
      const Mesh mesh = testing::sphere_mesh(R * f, n, n, R + 2 * R * gap);
      PredictOptions o;
      o.reference = {kPi * R * R, 2 * R};
      o.added_mass = true;
      const Prediction p = predict(mesh, Flow{}, o);
      const double m = p.added_mass(0, 0) / (0.5 * 1000.0 * 4.0 / 3.0 * kPi * R * R * R);
      std::printf("gap %.2f n %d c %.3f: Cs %+.3f %%  surge m %+.3f %%\n", gap, n, c, 100 * (p.coefficients.cs / cs - 1),
                  100 * (m / reference::SphereNearWall(gap).parallel_added_mass() - 1));
    }
  }
  }
}

}  // namespace
}  // namespace tl::model
