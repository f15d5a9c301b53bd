// Panelled bodies against their outlines: exact areas and volumes approached at second order,
// the section polygon's share held, the CSDL vehicle's 15-gon deficit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/io/inp_reader.hpp"
#include "tests/model/geometry_test_util.hpp"

using namespace tl::model;
using namespace tl::model::testing;
constexpr double kPi = std::numbers::pi;

namespace {

double prolate_area(double a, double b) {  // a semi-length, b radius, a > b
  const double e = std::sqrt(1 - b * b / (a * a));
  return 2 * kPi * b * b * (1 + a / (b * e) * std::asin(e));
}

}  // namespace

TEST(Panelizer, ElongatedEllipticSectionsHoldThePolygonsVolume) {
  // The reviewer's cases (L = 10 m, D = 1 m): before, 0.5/4 was a flat plate (volume 0), 5/8
  // held 0.36 of the outline, 10/8 crossed itself and 0.1/24 went round 1.6 times. The corners
  // start on the equal-chord polygon and are moved out halfway to where the panel centroids
  // would lie on the surface (true_surface.hpp), so the panels straddle it: the volume is still
  // a little short, by less than the inscribed polygon's deficit (for a circle about a quarter
  // of it), plus the along-body part (0.5 %).
  struct Case {
    double ratio;
    int nt;
  } cases[] = {{0.5, 4}, {5.0, 8}, {10.0, 8}, {0.1, 24}, {0.2, 12}, {2.0, 15}};
  for (const Case& c : cases) {
    Vehicle v = spheroid(10, 1, c.nt, 40);
    v.section = Section::elliptic;
    v.axis_ratio = c.ratio;
    const MeshSummary s = summary_of(v);
    const double polygon = area_ratio(c.ratio, section_angles(c.ratio, c.nt));
    EXPECT_LT(s.volume, s.exact_volume) << c.ratio << " " << c.nt;
    EXPECT_LT(1.0 - s.volume / s.exact_volume, 1.0 - polygon + 5e-3) << c.ratio << " " << c.nt;
  }
  // The thesis's own file with ICODE 1, ECCENTRICITY 0.2, NT 12 (was 0.73 of the outline).
  Vehicle csdl = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});
  csdl.section = Section::elliptic;
  csdl.axis_ratio = 0.2;
  csdl.nt = 12;
  const Profile profile(csdl);
  const MeshSummary s = summarize(csdl, profile, panelize(csdl, profile));
  const double polygon = area_ratio(0.2, section_angles(0.2, 12));
  EXPECT_NEAR(polygon, 0.9332, 1e-4);
  EXPECT_LT(s.volume, s.exact_volume);
  EXPECT_LT(1.0 - s.volume / s.exact_volume, 1.0 - polygon + 5e-3);
}

TEST(Panelizer, SphereAreaAndVolumeConvergeAtSecondOrder) {
  // Flat panels on (or straddling) a smooth surface err by O(h^2) in area and volume. The fitted
  // log-log slope over N = 8..64 must be -2 within 0.2 (a first-order or broken mesh gives -1
  // or no convergence at all).
  const double R = 0.5;
  std::vector<double> n, ea, ev;
  for (int N : {8, 16, 32, 64}) {
    const MeshSummary s = summary_of(spheroid(1.0, 1.0, N, N));
    n.push_back(N);
    ea.push_back(std::abs(s.area - 4 * kPi * R * R));
    ev.push_back(std::abs(s.volume - 4.0 / 3.0 * kPi * R * R * R));
  }
  // The straddling panels' flat area is closer still: its second-order terms nearly cancel
  // (measured slope −4), so the area is asked for at least second order.
  EXPECT_LT(loglog_slope(n, ea), -1.8);
  EXPECT_NEAR(loglog_slope(n, ev), -2.0, 0.2);
  // At 64 x 64 the straddling mesh is short by less than the inscribed polygons' deficit in one
  // direction, 1 − sin(2π/64)/(2π/64) = 1.6e-3 (the inscribed mesh is short by that in each
  // direction, the centroids-on-the-surface one was long by 1.1e-3); measured 5.5e-4.
  const double inscribed = 1.0 - std::sin(2 * kPi / 64) / (2 * kPi / 64);
  const MeshSummary s64 = summary_of(spheroid(1.0, 1.0, 64, 64));
  EXPECT_LT(s64.volume, 4.0 / 3.0 * kPi * R * R * R);
  EXPECT_LT(ev.back() / (4.0 / 3.0 * kPi * R * R * R), inscribed);
  // The area the loads integrate over (Panel::surface_area, the true patches) is the sphere's
  // twenty times closer than the flat panels' total: measured −2.2e-4 at 32 x 32 against +4.4e-3.
  double surface = 0.0;
  const Mesh fine = panelize(spheroid(1.0, 1.0, 32, 32));
  for (const Panel& p : fine.panels()) surface += p.surface_area;
  EXPECT_NEAR(surface / (4 * kPi * R * R), 1.0, 4e-4);
}

TEST(Panelizer, SpheroidsConvergeAtSecondOrderToTheirExactAreaAndVolume) {
  for (double ld : {6.0, 8.0}) {
    const double a = ld / 2, b = 0.5;
    std::vector<double> n, ea, ev;
    for (int N : {8, 16, 32, 64}) {
      const MeshSummary s = summary_of(spheroid(ld, 1.0, N, 2 * N));
      n.push_back(N);
      ea.push_back(std::abs(s.area - prolate_area(a, b)));
      ev.push_back(std::abs(s.volume - 4.0 / 3.0 * kPi * a * b * b));
      EXPECT_LT(s.volume, 4.0 / 3.0 * kPi * a * b * b);  // straddling halfway: a little less
    }
    EXPECT_NEAR(loglog_slope(n, ea), -2.0, 0.2) << "L/D " << ld;
    EXPECT_NEAR(loglog_slope(n, ev), -2.0, 0.2) << "L/D " << ld;
  }
}

TEST(Panelizer, CappedCylinderConvergesToItsExactAreaAndVolume) {
  const double L = 40, R = 0.5;
  const double area = 4 * kPi * R * R + 2 * kPi * R * (L - 2 * R);
  const double vol = 4.0 / 3.0 * kPi * R * R * R + kPi * R * R * (L - 2 * R);
  std::vector<double> n, ea, ev;
  for (int N : {8, 16, 32}) {
    const MeshSummary s = summary_of(capped_cylinder(L, 1.0, N, 10 * N));
    n.push_back(N);
    ea.push_back(std::abs(s.area - area));
    ev.push_back(std::abs(s.volume - vol));
  }
  // The cylinder dominates: its N-gon error is exactly second order.
  EXPECT_NEAR(loglog_slope(n, ea), -2.0, 0.2);
  EXPECT_NEAR(loglog_slope(n, ev), -2.0, 0.2);
}

TEST(Panelizer, CsdlVolumeConvergesToItsSplineAndHoldsTheStraddling15GonAtNT15) {
  const Vehicle base = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});
  const Profile profile(base);
  const double spline_volume = profile.volume();
  EXPECT_NEAR(spline_volume, 331.2, 0.05);  // ft^3 (read as metres: numbers unchanged)

  Vehicle v = base;  // NT = 15, NX = 60 as in the thesis (Figure 4.14, 900 panels)
  const Mesh mesh = panelize(v, profile);
  ASSERT_EQ(mesh.size(), 900);
  const MeshSummary s = summarize(v, profile, mesh);
  // The straddling 15-gon has its corners halfway between the circle (radius R) and where the
  // edge midpoints would be on it (R / cos(π/15)), so it holds n sin(2π/n)/(2π) · ((1 +
  // 1/cos(π/n))/2)² of the circle's area; the 60 cosine-spaced stations add an along-body part
  // of about 0.1 % (measured by refining NX alone below), hence the 0.2 % band.
  const double n15 = 15;
  const double gon = n15 * std::sin(2 * kPi / n15) / (2 * kPi) *
                     std::pow((1.0 + 1.0 / std::cos(kPi / n15)) / 2, 2);
  EXPECT_NEAR(gon, 0.99283, 5e-5);
  EXPECT_NEAR(s.volume / spline_volume, gon, 2e-3);
  v.nx = 600;
  EXPECT_NEAR(summary_of(v).volume / spline_volume, gon, 2e-4);  // NX -> many: the 15-gon alone

  std::vector<double> n, err;
  for (int N : {15, 30, 60, 120}) {
    v.nt = N;
    v.nx = 4 * N;
    n.push_back(N);
    err.push_back(std::abs(summary_of(v).volume - spline_volume));
  }
  EXPECT_NEAR(loglog_slope(n, err), -2.0, 0.2);
  EXPECT_LT(err.back() / spline_volume, 1e-3);
}

TEST(Panelizer, EllipticSpheroidVolumeConvergesToFourThirdsPiABC) {
  // a/b = 2: a = 0.5 vertical, b = 0.25, c = 3.
  std::vector<double> n, ev;
  const double exact = 4.0 / 3.0 * kPi * 0.5 * 0.25 * 3.0;
  for (int N : {8, 16, 32, 64}) {
    Vehicle v = spheroid(6, 1, N, 2 * N);
    v.section = Section::elliptic;
    v.axis_ratio = 2.0;
    const MeshSummary s = summary_of(v);
    EXPECT_NEAR(s.exact_volume, exact, 1e-12);
    EXPECT_NEAR(s.frontal_area, kPi * 0.5 * 0.25, 1e-12);
    n.push_back(N);
    ev.push_back(std::abs(s.volume - exact));
  }
  EXPECT_NEAR(loglog_slope(n, ev), -2.0, 0.2);
}

// The loads integrate the pressure over each true patch's vector area and moment
// (Panel::surface_vector, surface_moment): over a closed body they must sum to zero, so that a
// constant pressure (p∞, or the 1 of Cp = 1 − |V|²/U²) gives no force and no moment at all. The
// flat-area weights they replaced, true-surface area times the flat panel's normal, left
// |Σ n A| = 2.3e-4 of the CSDL's area at 15 x 60 (measured here), most of its numerical drag
// (docs/biem.md). Checked on bodies with blunt ends, elliptic sections and pitch about a pivot
// off the centre; what is left is rounding (1e-13 of the area, of the area times the reach from the
// pivot).
TEST(Panelizer, TruePatchesCloseSoAConstantPressureGivesNoForceAndNoMoment) {
  Vehicle csdl = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp");
  csdl.placement.pitch = 8 * kPi / 180;
  Vehicle ell = spheroid(6, 1, 17, 40);
  ell.section = Section::elliptic;
  ell.axis_ratio = 0.5;
  ell.pivot = Eigen::Vector3d(1.0, 0.0, 0.3);
  ell.placement.pitch = -5 * kPi / 180;
  const std::vector<Vehicle> bodies{csdl, ell, capped_cylinder(40, 1, 8, 80)};
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const Vehicle& v = bodies[b];
    const Mesh m = panelize(v);
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    double area = 0.0, reach = 0.0, flat_mismatch = 0.0;
    Eigen::Vector3d flat = Eigen::Vector3d::Zero();
    for (const Panel& p : m.panels()) {
      force += p.surface_vector;
      moment += (p.centroid - m.pivot()).cross(p.surface_vector) + p.surface_moment;
      area += p.surface_area;
      reach = std::max(reach, (p.centroid - m.pivot()).norm());
      flat += p.surface_area * p.normal;
      // A patch's vector area is its area along (nearly) the flat panel's normal.
      flat_mismatch = std::max(
          flat_mismatch, (p.surface_vector - p.surface_area * p.normal).norm() / p.surface_area);
    }
    EXPECT_LT(force.norm(), 1e-13 * area) << v.name;
    EXPECT_LT(moment.norm(), 1e-13 * area * reach) << v.name;
    // The CSDL and the pitched elliptic spheroid are not closed by the old weights (measured
    // 2.3e-4 and 2.5e-4 of the area), so the check above is not empty there (the capped
    // cylinder closes by symmetry anyway); and everywhere the new weights stay within the
    // panels' own tilt (h/R ≲ 0.4 at these counts) of the old.
    std::printf("%s: |sum a| / A = %.1e, |sum A n| / A = %.1e\n", v.name.c_str(),
                force.norm() / area, flat.norm() / area);
    if (b < 2) {
      EXPECT_GT(flat.norm(), 1e3 * force.norm());
    }
    EXPECT_LT(flat_mismatch, 0.4) << v.name;
  }
}

// The upper half of a sphere's patches (z > 0) has the vector area of its shadow, πR² along
// +z: the half's boundary is the equator, whose points the patches take on the true outline.
// What is left is the polygon the pieces cut the equator into, cosine-spaced with the square
// root of the poles, where Richardson over m = 2, 4 cannot remove the h² term: measured
// −1.6e-4 at 24 x 24 and −3.8e-5 at 48 x 48 (second order), against +1.75e-3 and +4.4e-4 for
// the old weights (the patch areas along the flat panels' normals, which overshoot the shadow
// by the panels' tilt). Weights that missed the patch's curvature so fail the bound (3e-4 at
// 24 x 24, falling as h²) six times over.
TEST(Panelizer, HalfASpheresTruePatchesHaveTheVectorAreaOfItsShadow) {
  const double R = 0.5;
  for (int n : {24, 48}) {
    const Mesh m = panelize(spheroid(1.0, 2 * R, n, n));
    Eigen::Vector3d upper = Eigen::Vector3d::Zero();
    double old_weights = 0.0;
    for (const Panel& p : m.panels())
      if (p.centroid.z() > 0.0) {
        upper += p.surface_vector;
        old_weights += p.surface_area * p.normal.z();
      }
    std::printf(
        "upper half of the %d x %d sphere: vector area / pi R^2 - 1 = %.2e (old weights %.2e)\n", n,
        n, upper.z() / (kPi * R * R) - 1.0, old_weights / (kPi * R * R) - 1.0);
    EXPECT_NEAR(upper.z() / (kPi * R * R), 1.0, 3e-4 * std::pow(24.0 / n, 2));
    EXPECT_LT(std::abs(upper.x()) + std::abs(upper.y()), 1e-13);
  }
}
