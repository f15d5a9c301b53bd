// The exact panel kernels against independent quadrature, solid-angle identities and finite
// differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "model/biem/images.hpp"
#include "model/biem/influence.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// A skewed, non-rectangular planar quadrilateral in a tilted plane (counter-clockwise about n).
FlatPanel skew_quad() {
  const Vector3d u = Vector3d(1.0, 0.2, 0.1).normalized();
  const Vector3d w = Vector3d(-0.1, 1.0, 0.3).normalized();
  const Vector3d v = (w - w.dot(u) * u).normalized();
  const Vector3d o(0.3, -0.2, 0.5);
  auto at = [&](double s, double t) { return Vector3d(o + s * u + t * v); };
  return flat_panel({at(0, 0), at(1.2, 0.1), at(1.0, 0.9), at(-0.2, 0.7)}, 4);
}

// Reference integrals by tensor Gauss–Legendre quadrature over the fan triangles, each split
// into many sub-triangles (Duffy-free: the test points are away from the panel, where the
// integrands are smooth and the quadrature converges to ~1e-12).
Influence quadrature(const Vector3d& p, const FlatPanel& f, int subdivisions = 64) {
  static const double gx[5] = {-0.906179845938664, -0.538469310105683, 0.0, 0.538469310105683,
                               0.906179845938664};
  static const double gw[5] = {0.236926885056189, 0.478628670499366, 0.568888888888889,
                               0.478628670499366, 0.236926885056189};
  Influence sum;
  for (int t = 1; t + 1 < f.count; ++t) {
    const Vector3d a = f.vertex[0], b = f.vertex[t], c = f.vertex[t + 1];
    // Map the unit square to the triangle (collapsed square) on a grid of sub-squares.
    const int m = subdivisions;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int qi = 0; qi < 5; ++qi)
          for (int qj = 0; qj < 5; ++qj) {
            const double s = (i + 0.5 * (gx[qi] + 1.0)) / m;
            const double r = (j + 0.5 * (gx[qj] + 1.0)) / m;
            const Vector3d q = a + s * (b - a) + s * r * (c - b);
            const double jac = s * (b - a).cross(c - b).norm();
            const double w = gw[qi] * gw[qj] * 0.25 / (m * m) * jac;
            const Vector3d d = p - q;
            const double R = d.norm();
            sum.source += w / R;
            sum.dipole += w * d.dot(f.normal) / (R * R * R);
          }
  }
  return sum;
}

TEST(Influence, SourceAndDipoleMatchQuadratureAroundASkewQuadrilateral) {
  const FlatPanel f = skew_quad();
  const Vector3d n = f.normal;
  const Vector3d t = (f.vertex[1] - f.vertex[0]).normalized();
  const Vector3d points[] = {
      f.centroid + 0.5 * n,                      // above the middle
      f.centroid - 0.3 * n + 0.2 * t,            // below (negative solid angle)
      f.vertex[1] + 0.25 * n + 0.1 * t,          // near a corner, outside the edge
      f.centroid + 3.0 * t + 0.4 * n,            // off to the side
      f.centroid + 4.0 * n.cross(t) + 1e-3 * n,  // nearly in the plane, outside
  };
  for (const Vector3d& p : points) {
    const Influence exact = influence(p, f);
    const Influence ref = quadrature(p, f);
    // The quadrature is converged to ~1e-10 relative here (checked by halving the grid);
    // the closed form is exact, so agreement to 1e-8 relative proves the formula and its signs.
    EXPECT_NEAR(exact.source, ref.source, 1e-8 * std::abs(ref.source) + 1e-12);
    EXPECT_NEAR(exact.dipole, ref.dipole, 1e-8 * std::abs(ref.source) + 1e-10);
  }
}

TEST(Influence, DipoleIsTheSolidAngleSoAClosedCubeGivesMinusFourPiInsideAndZeroOutside) {
  // Six unit-cube faces with normals out of the cube: seen from inside, each normal points
  // away, so the solid angles sum to −4π; from outside they cancel.
  std::vector<FlatPanel> faces;
  const Vector3d c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                         {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& q : quads) faces.push_back(flat_panel({c[q[0]], c[q[1]], c[q[2]], c[q[3]]}, 4));
  for (const FlatPanel& f : faces)
    EXPECT_GT((f.centroid - Vector3d(0.5, 0.5, 0.5)).dot(f.normal), 0);
  auto total = [&](const Vector3d& p) {
    double s = 0;
    for (const FlatPanel& f : faces) s += influence(p, f).dipole;
    return s;
  };
  // Rounding only: the solid-angle formula is exact.
  EXPECT_NEAR(total({0.3, 0.6, 0.45}), -4.0 * kPi, 1e-12);
  EXPECT_NEAR(total({0.01, 0.99, 0.5}), -4.0 * kPi, 1e-12);
  EXPECT_NEAR(total({1.7, 0.2, -0.4}), 0.0, 1e-12);
  // On a face centroid: the face itself contributes its principal value 0, the rest −2π.
  EXPECT_NEAR(total(faces[1].centroid), -2.0 * kPi, 1e-12);
}

TEST(Influence, SourceIsContinuousOntoThePanelPlaneAndDipoleVanishesThere) {
  const FlatPanel f = skew_quad();
  const Vector3d inside = f.centroid;
  const Influence on = influence(inside, f);
  const Influence above = influence(inside + 1e-7 * f.normal, f);
  EXPECT_EQ(on.dipole, 0.0);
  // ∬ 1/R is continuous across the panel with slope −Ω ≈ ∓2π: at 1e-7 it moves by ~6e-7.
  EXPECT_NEAR(on.source, above.source, 1e-6);
  EXPECT_NEAR(above.dipole, 2.0 * kPi, 1e-5);  // the one-sided limit is 2π, to O(z/size)
  // The self-source of a flat panel against a fine quadrature with the singular point
  // removed analytically is hard; instead: a unit square's centre value is 4 ln(1 + √2).
  const FlatPanel sq =
      flat_panel({Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(1, 1, 0), Vector3d(0, 1, 0)}, 4);
  EXPECT_NEAR(influence(Vector3d(0.5, 0.5, 0), sq).source, 4.0 * std::log(1.0 + std::sqrt(2.0)),
              1e-13);
}

TEST(Influence, CollapsedCornerIsTheTriangle) {
  Panel p;
  p.corners = {Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(1, 0.2, 0.1), Vector3d(0.1, 1, 0.2)};
  const FlatPanel tri = flat_panel(p);
  EXPECT_EQ(tri.count, 3);
  const Vector3d x(0.4, 0.3, 0.9);
  const Influence ref = quadrature(x, tri);
  const Influence got = influence(x, tri);
  EXPECT_NEAR(got.source, ref.source, 1e-8 * ref.source);  // quadrature converged to ~1e-10
  EXPECT_NEAR(got.dipole, ref.dipole, 1e-8 * std::abs(ref.dipole));
}

TEST(Influence, GradientsMatchCentralDifferencesOfThePotentials) {
  const FlatPanel f = skew_quad();
  const Vector3d t = (f.vertex[1] - f.vertex[0]).normalized();
  const Vector3d points[] = {f.centroid + 0.5 * f.normal, f.centroid - 0.2 * f.normal + 0.9 * t,
                             f.vertex[2] + Vector3d(0.3, -0.2, 0.25), f.centroid + 5.0 * t};
  const double h = 1e-5;
  for (const Vector3d& p : points) {
    const InfluenceGradient g = influence_gradient(p, f);
    for (int d = 0; d < 3; ++d) {
      const Vector3d e = Vector3d::Unit(d) * h;
      const Influence plus = influence(p + e, f), minus = influence(p - e, f);
      // Central differences at h = 1e-5 are accurate to ~h² ~ 1e-10 times the third
      // derivative, with rounding ~1e-16/h ~ 1e-11: 1e-7 absolute is a comfortable margin.
      EXPECT_NEAR(g.source(d), (plus.source - minus.source) / (2 * h), 1e-7);
      EXPECT_NEAR(g.dipole(d), (plus.dipole - minus.dipole) / (2 * h), 1e-7);
    }
  }
}

TEST(Influence, FarFieldExpansionErrorFallsLikeTheCubeOfSizeOverDistance) {
  const FlatPanel f = skew_quad();
  const PanelMultipole m = panel_multipole(f);
  // Two directions: oblique (both kernels large) and nearly in the panel's plane, where the
  // dipole is small.
  for (const Vector3d& dir : {Vector3d(0.3, 0.5, 0.8), Vector3d(0.9, 0.4, 0.1)}) {
    double first_source = 0, first_dipole = 0, err_source = 0, err_dipole = 0;
    for (double ratio : {8.0, 16.0, 32.0, 64.0}) {
      const Vector3d p = f.centroid + ratio * f.radius * dir.normalized();
      const Influence exact = influence(p, f), far = influence_far(p, m);
      // Errors relative to the monopole's size A/d and A/d² (what the sums over the mesh
      // weigh them by), not to a dipole that may vanish in the panel's plane.
      const double d = ratio * f.radius;
      err_source = std::abs(far.source - exact.source) / (f.area / d);
      err_dipole = std::abs(far.dipole - exact.dipole) / (f.area / (d * d));
      // The first neglected term is the octupole, ~ (radius/distance)³ relative.
      EXPECT_LT(err_source, 1.0 / (ratio * ratio * ratio));
      EXPECT_LT(err_dipole, 1.0 / (ratio * ratio * ratio));
      if (ratio == 8.0) first_source = err_source, first_dipole = err_dipole;
    }
    // From 8 to 64 radii: cubic decay is 512, the monopole's quadratic 64; measured 300–410
    // (the octupole's and the next terms' signs mix at single doublings, so the whole range).
    EXPECT_LT(err_source, first_source / 200.0);
    EXPECT_LT(err_dipole, first_dipole / 200.0);
  }
}

TEST(Images, MirroredPanelHasTheMirroredNormalAndTheSamePotentialAtMirroredPoints) {
  const FlatPanel f = skew_quad();
  const double h = 2.0;
  const FlatPanel img = mirror_panel(f, h);
  EXPECT_NEAR(img.normal.x(), f.normal.x(), 1e-14);
  EXPECT_NEAR(img.normal.y(), f.normal.y(), 1e-14);
  EXPECT_NEAR(img.normal.z(), -f.normal.z(), 1e-14);
  EXPECT_NEAR(img.area, f.area, 1e-14);
  const Vector3d p(0.7, -0.4, 1.3);
  const Influence a = influence(p, f);
  const Influence b = influence(mirror_point(p, h), img);
  EXPECT_NEAR(a.source, b.source, 1e-13);  // an exact symmetry: rounding only
  EXPECT_NEAR(a.dipole, b.dipole, 1e-13);
  // On the wall plane the pair's normal velocity cancels (source and dipole both).
  const Vector3d w(0.4, 0.2, -h);
  const InfluenceGradient g1 = influence_gradient(w, f), g2 = influence_gradient(w, img);
  EXPECT_NEAR(g1.source.z() + g2.source.z(), 0.0, 1e-13);
  EXPECT_NEAR(g1.dipole.z() + g2.dipole.z(), 0.0, 1e-13);
}

}  // namespace
}  // namespace tl::model
