// Panelled bodies against their outlines: exact areas and volumes approached at second order,
// the section polygon's share held, the CSDL vehicle's 15-gon deficit.
#include <gtest/gtest.h>

#include <cmath>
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
  // start on the equal-chord polygon and are moved out until the panel centroids lie on the
  // surface (collocation_offset.hpp), so the panels now straddle it: the volume error is of
  // the other sign and no larger than the inscribed polygon's deficit (for a circle it is half
  // of it: tan(π/n)/(π/n) − 1 against 1 − sin(2π/n)/(2π/n)), plus the along-body part (0.5 %).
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
    EXPECT_GT(s.volume, s.exact_volume) << c.ratio << " " << c.nt;
    EXPECT_LT(s.volume / s.exact_volume - 1.0, 1.0 - polygon + 5e-3) << c.ratio << " " << c.nt;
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
  EXPECT_GT(s.volume, s.exact_volume);
  EXPECT_LT(s.volume / s.exact_volume - 1.0, 1.0 - polygon + 5e-3);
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
  EXPECT_NEAR(loglog_slope(n, ea), -2.0, 0.2);
  EXPECT_NEAR(loglog_slope(n, ev), -2.0, 0.2);
  // At 64 x 64, with the centroids on the sphere, the excess is that of the polygons whose edge
  // midpoints are on the circle, tan(π/64)/(π/64) − 1 = 8.0e-4 in each direction (the inscribed
  // mesh was short by 1.6e-3 in each); measured 1.1e-3 in all.
  const double gon = std::tan(kPi / 64) / (kPi / 64) - 1.0;
  EXPECT_LT(ev.back() / (4.0 / 3.0 * kPi * R * R * R), 2 * gon);
  EXPECT_GT(ev.back() / (4.0 / 3.0 * kPi * R * R * R), gon);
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
      EXPECT_GT(s.volume, 4.0 / 3.0 * kPi * a * b * b);  // straddling: always a little more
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

TEST(Panelizer, CsdlVolumeConvergesToItsSplineAndHolds15GonExcessAtNT15) {
  const Vehicle base = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});
  const Profile profile(base);
  const double spline_volume = profile.volume();
  EXPECT_NEAR(spline_volume, 331.2, 0.05);  // ft^3 (read as metres: numbers unchanged)

  Vehicle v = base;  // NT = 15, NX = 60 as in the thesis (Figure 4.14, 900 panels)
  const Mesh mesh = panelize(v, profile);
  ASSERT_EQ(mesh.size(), 900);
  const MeshSummary s = summarize(v, profile, mesh);
  // A regular 15-gon whose edge midpoints are on the circle (the panels' centroids are on the
  // surface) holds tan(π/15)/(π/15) of its area; the 60 cosine-spaced stations add an
  // along-body part of about 0.1 % (measured by refining NX alone below), hence the 0.2 % band.
  const double gon = std::tan(kPi / 15) / (kPi / 15);
  EXPECT_NEAR(gon, 1.0149, 5e-4);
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
