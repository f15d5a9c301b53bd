// The surface-gradient operator alone: second order everywhere, poles and seam included.
#include <gtest/gtest.h>

#include <cmath>

#include "model/biem/surface_velocity.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
using testing::spheroid_mesh;

// A smooth field with no symmetry the mesh could hide errors behind.
double field(const Vector3d& p) {
  return p.x() * p.x() + 0.7 * p.y() * p.z() + 0.3 * p.x() - 0.2 * p.z();
}
Vector3d field_gradient(const Vector3d& p) {
  return {2.0 * p.x() + 0.3, 0.7 * p.z(), 0.7 * p.y() - 0.2};
}

struct Errors {
  double pole = 0, seam = 0, interior = 0;
};

// Sample the field at the centroids scaled onto the exact spheroid, and compare the fitted
// surface gradient with the exact one projected onto the exact tangent plane there.
Errors gradient_errors(double a, double b, int nt, int nx) {
  const Mesh mesh = spheroid_mesh(a, b, nt, nx);
  Eigen::VectorXd phi(mesh.size());
  std::vector<Vector3d> surface(mesh.size()), normal(mesh.size());
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d c = mesh.panel(i).centroid;
    const double s =
        1.0 / std::sqrt(std::pow(c.x() / a, 2) + (c.y() * c.y() + c.z() * c.z()) / (b * b));
    surface[i] = s * c;
    normal[i] =
        Vector3d(surface[i].x() / (a * a), surface[i].y() / (b * b), surface[i].z() / (b * b))
            .normalized();
    phi(i) = field(surface[i]);
  }
  const SurfaceGradient g = surface_gradient(mesh, phi);
  Errors e;
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d exact =
        field_gradient(surface[i]) - field_gradient(surface[i]).dot(normal[i]) * normal[i];
    const double err = (g.gradient[i] - exact).norm();
    const int k = i / nt, l = i % nt;
    if (k == 0 || k == nx - 1) {
      e.pole = std::max(e.pole, err);
    } else if (l == 0 || l == nt - 1) {
      e.seam = std::max(e.seam, err);
    } else {
      e.interior = std::max(e.interior, err);
    }
    EXPECT_LT((g.normal[i] - normal[i]).norm(), 0.05) << "fitted normal at panel " << i;
  }
  return e;
}

TEST(SurfaceGradient, IsSecondOrderAtThePolesAcrossTheSeamAndInBetween) {
  // A 2:1 spheroid with cosine spacing along x: the spacing is far from uniform.
  const Errors coarse = gradient_errors(1.0, 0.5, 16, 16);
  const Errors fine = gradient_errors(1.0, 0.5, 32, 32);
  std::printf("pole %.2e -> %.2e, seam %.2e -> %.2e, interior %.2e -> %.2e\n", coarse.pole,
              fine.pole, coarse.seam, fine.seam, coarse.interior, fine.interior);
  // Halving the spacing: second order divides the error by 4; > 3 allows for the
  // pre-asymptotic part. A first-order operator (e.g. the panel plane's tilt at the pole
  // triangles) gives ~2 and fails.
  EXPECT_GT(coarse.pole / fine.pole, 3.0);
  EXPECT_GT(coarse.seam / fine.seam, 3.0);
  EXPECT_GT(coarse.interior / fine.interior, 3.0);
  // |∇φ| reaches ~2.3 here; the fine mesh resolves it to about 1 % of that.
  EXPECT_LT(std::max({fine.pole, fine.seam, fine.interior}), 0.025);
}

TEST(SurfaceGradient, StencilWrapsAroundTheSeamAndStraddlesThePole) {
  const Mesh mesh = spheroid_mesh(1.0, 0.5, 8, 6);
  const auto seam = gradient_stencil(mesh, 2, 0);
  EXPECT_EQ(seam.size(), 9u);
  EXPECT_NE(std::find(seam.begin(), seam.end(), mesh.index(2, 7)), seam.end());
  const auto pole = gradient_stencil(mesh, 0, 1);
  // l−2..l+2 and l+4±1 in the pole ring (8 distinct of 8), and 3 in ring 1.
  EXPECT_NE(std::find(pole.begin(), pole.end(), mesh.index(0, 5)), pole.end());
  EXPECT_NE(std::find(pole.begin(), pole.end(), mesh.index(1, 0)), pole.end());
  EXPECT_GE(pole.size(), 9u);
}

}  // namespace
}  // namespace tl::model
