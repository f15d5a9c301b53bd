// The panelizer: exact areas and volumes approached at second order, outward normals, pitch,
// the wall, equal-size panels around elliptic sections, the CSDL vehicle's 15-gon deficit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "common/error.hpp"
#include "tests/model/geometry_test_util.hpp"
#include "model/io/inp_reader.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"

using namespace tl::model;
using namespace tl::model::testing;
constexpr double kPi = std::numbers::pi;

namespace {

MeshSummary summary_of(const Vehicle& v) {
  const Profile p(v);
  return summarize(v, p, panelize(v, p));
}

double prolate_area(double a, double b) {  // a semi-length, b radius, a > b
  const double e = std::sqrt(1 - b * b / (a * a));
  return 2 * kPi * b * b * (1 + a / (b * e) * std::asin(e));
}

}  // namespace

TEST(CosineStations, FollowAppendixEAndClusterAtBothEnds) {
  const auto x = cosine_stations(1.0, 5.0, 8);
  ASSERT_EQ(x.size(), 9u);
  for (int k = 0; k <= 8; ++k) {
    EXPECT_NEAR(x[k], 1.0 + 2.0 * (1 + std::cos(kPi - k * kPi / 8)), 1e-14) << k;
  }
  EXPECT_EQ(x.front(), 1.0);
  EXPECT_EQ(x.back(), 5.0);
  EXPECT_LT(x[1] - x[0], 0.3 * (x[5] - x[4]));   // clustered at the bow...
  EXPECT_NEAR(x[1] - x[0], x[8] - x[7], 1e-14);  // ...and equally at the stern
}

namespace {

// The section of a/b = ratio with a = 1 at the corners' angles.
struct Section2d {
  double a = 1.0, b = 1.0;
  Eigen::Vector2d at(double phi) const { return {b * std::sin(phi), a * std::cos(phi)}; }
};

// The polygon's area over the ellipse's (corners run clockwise seen from +x: y from +z).
double area_ratio(double ratio, const std::vector<double>& phi) {
  const Section2d e{1.0, 1.0 / ratio};
  double twice = 0;
  for (std::size_t l = 0; l + 1 < phi.size(); ++l) {
    const Eigen::Vector2d p = e.at(phi[l]), q = e.at(phi[l + 1]);
    twice += q.x() * p.y() - p.x() * q.y();
  }
  return 0.5 * twice / (kPi * e.a * e.b);
}

}  // namespace

TEST(SectionAngles, CircleHasEqualAngles) {
  for (int nt : {3, 12, 15}) {
    const auto c = section_angles(1.0, nt);
    ASSERT_EQ(c.size(), static_cast<std::size_t>(nt + 1));
    for (int l = 0; l <= nt; ++l) EXPECT_NEAR(c[l], 2 * kPi * l / nt, 1e-15);
  }
  // The ellipse's own search, a hair away from the circle, finds the circle's corners: the
  // equal-chord cut is continuous at ratio 1 (1e-7 rad is the 1e-9 perturbation's order).
  for (int nt : {4, 12, 15, 48}) {
    const auto e = section_angles(1.0 + 1e-9, nt);
    ASSERT_EQ(e.size(), static_cast<std::size_t>(nt + 1));
    for (int l = 0; l <= nt; ++l) EXPECT_NEAR(e[l], 2 * kPi * l / nt, 1e-7) << nt << " " << l;
  }
}

TEST(SectionAngles, EqualChordsGoRoundOnceWithOutwardEdgesForEveryRatio) {
  // With the seam (a corner) at the top, a flat section cannot be cut into 6 equal chords that
  // follow it: the right half's three chords must go from the top round the far tip to the
  // bottom, and the only such chords are a narrow box through the middle (a quarter of the
  // area). Those two are refused, naming the count that works; every other one is checked.
  const std::set<std::pair<double, int>> refused = {{0.1, 6}, {0.2, 6}};
  for (double ratio : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0}) {
    const Section2d e{1.0, 1.0 / ratio};
    double previous_area = 0.0;
    for (int nt : {4, 6, 8, 12, 24, 48}) {
      if (refused.count({ratio, nt})) {
        std::string why;
        EXPECT_TRUE(section_angles(ratio, nt, &why).empty()) << ratio << " " << nt;
        EXPECT_NE(why.find("use 8 panels around"), std::string::npos) << why;
        try {
          section_angles(ratio, nt);
          ADD_FAILURE() << "no InputError for " << ratio << " " << nt;
        } catch (const tl::InputError& err) {
          EXPECT_EQ(err.field(), "panels around");
        }
        continue;
      }
      const auto phi = section_angles(ratio, nt);
      ASSERT_EQ(phi.size(), static_cast<std::size_t>(nt + 1)) << ratio << " " << nt;
      EXPECT_EQ(phi.front(), 0.0);     // the seam: a corner at the top, +z
      EXPECT_EQ(phi.back(), 2 * kPi);  // ... and back to it after exactly one turn
      const double chord = (e.at(phi[1]) - e.at(phi[0])).norm();
      for (int l = 0; l < nt; ++l) {
        EXPECT_GT(phi[l + 1], phi[l]) << ratio << " " << nt << " " << l;
        // 1e-9: the bisection closes the chord to ~1e-15; a wrong cut is off by whole percents.
        EXPECT_NEAR((e.at(phi[l + 1]) - e.at(phi[l])).norm(), chord, 1e-9 * chord)
            << ratio << " " << nt << " " << l;
        // Outward: the edge's normal (-dz, dy) of a ring running clockwise in (y, z) (from +z
        // towards +y) points away from the centre.
        const Eigen::Vector2d d = e.at(phi[l + 1]) - e.at(phi[l]);
        const Eigen::Vector2d mid = 0.5 * (e.at(phi[l + 1]) + e.at(phi[l]));
        EXPECT_GT(Eigen::Vector2d(-d.y(), d.x()).dot(mid), 0.0) << ratio << " " << nt << " " << l;
      }
      // Port-starboard symmetry, as the body (1e-9: the closing chord's own rounding).
      for (int l = 0; l <= nt; ++l) EXPECT_NEAR(phi[l] + phi[nt - l], 2 * kPi, 1e-9);
      const double area = area_ratio(ratio, phi);
      EXPECT_LE(area, 1.0) << ratio << " " << nt;            // inscribed
      EXPECT_GT(area, previous_area) << ratio << " " << nt;  // more panels, closer
      previous_area = area;
    }
    EXPECT_GT(previous_area, 0.99) << ratio;  // at 48 around: the deficit is 0.3 to 0.8 %
  }
  // The check has teeth: equal angles would give chords differing by tens of percent.
  const Section2d e{1.0, 2.0};
  const double eq0 = (e.at(2 * kPi / 20) - e.at(0)).norm();
  const double eq5 = (e.at(2 * kPi * 6 / 20) - e.at(2 * kPi * 5 / 20)).norm();
  EXPECT_GT(std::abs(eq0 - eq5) / eq0, 0.2);
}

TEST(SectionAngles, PolygonAreaApproachesTheEllipseAtSecondOrder) {
  // An inscribed polygon of equal chords c misses sum c^3 kappa / 12 = c^2 (2 pi) / 12 of the
  // area: second order once c is well below the tips' radius of curvature (b^2/a for the 10:1
  // section is 0.1 of the long semi-axis, hence the 384 and 768 around). The measured order
  // there is 1.95-2.00 for every ratio; a first-order cut would give 1.
  for (double ratio : {0.1, 0.2, 0.5, 2.0, 5.0, 10.0}) {
    const double d1 = 1.0 - area_ratio(ratio, section_angles(ratio, 384));
    const double d2 = 1.0 - area_ratio(ratio, section_angles(ratio, 768));
    EXPECT_GT(d2, 0.0) << ratio;
    EXPECT_NEAR(std::log2(d1 / d2), 2.0, 0.1) << ratio;
  }
}

TEST(SectionAngles, TooFewPanelsAroundAnElongatedSectionIsRefusedNamingACountThatWorks) {
  // An odd count puts a chord across the bottom; on a 10:1 tall section it can be at most the
  // width 2b, too short for the others to follow the long sides round.
  std::string why;
  EXPECT_TRUE(section_angles(10.0, 15, &why).empty());
  EXPECT_NE(why.find("use 16 panels around"), std::string::npos) << why;
  EXPECT_FALSE(section_angles(10.0, 16).empty());
  EXPECT_TRUE(section_angles(2.0, 3, &why).empty());  // a triangle cannot follow any ellipse
  EXPECT_NE(why.find("use 4 panels around"), std::string::npos) << why;
  // Through the vehicle: validate() names the field.
  Vehicle v = spheroid(10, 1, 15, 20);
  v.section = Section::elliptic;
  v.axis_ratio = 10.0;
  try {
    panelize(v);
    FAIL() << "15 around a 10:1 section was panelled";
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.field(), "NT (panels around)");
  }
}

TEST(Panelizer, ElongatedEllipticSectionsHoldThePolygonsVolume) {
  // The reviewer's cases (L = 10 m, D = 1 m): before, 0.5/4 was a flat plate (volume 0), 5/8
  // held 0.36 of the outline, 10/8 crossed itself and 0.1/24 went round 1.6 times. Now the
  // panel volume is the section polygon's share of the outline, less the along-body deficit
  // of 40 cosine-spaced rings (0.15 % measured; 0.5 % allowed).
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
    EXPECT_NEAR(s.volume / s.exact_volume / polygon, 1.0, 5e-3) << c.ratio << " " << c.nt;
    EXPECT_LT(s.volume, s.exact_volume);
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
  EXPECT_NEAR(s.volume / s.exact_volume / polygon, 1.0, 5e-3);
}

TEST(Panelizer, SphereAreaAndVolumeConvergeAtSecondOrder) {
  // Flat panels inscribed in a smooth surface err by O(h^2) in area and volume. The fitted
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
  // At 64 x 64 the deficit is that of inscribing in both directions: the 64-gon section holds
  // 1 - sin(2 pi/64) 64/(2 pi) = 1.6e-3 less, and the equal-angle meridian about as much.
  const double gon = 1 - std::sin(2 * kPi / 64) * 64 / (2 * kPi);
  EXPECT_LT(ev.back() / (4.0 / 3.0 * kPi * R * R * R), 2 * gon);
  EXPECT_GT(ev.back() / (4.0 / 3.0 * kPi * R * R * R), gon);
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
      EXPECT_LT(s.volume, 4.0 / 3.0 * kPi * a * b * b);  // inscribed: always a little less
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

TEST(Panelizer, CsdlVolumeConvergesToItsSplineAndHolds15GonDeficitAtNT15) {
  const Vehicle base = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});
  const Profile profile(base);
  const double spline_volume = profile.volume();
  EXPECT_NEAR(spline_volume, 331.2, 0.05);  // ft^3 (read as metres: numbers unchanged)

  Vehicle v = base;  // NT = 15, NX = 60 as in the thesis (Figure 4.14, 900 panels)
  const Mesh mesh = panelize(v, profile);
  ASSERT_EQ(mesh.size(), 900);
  const MeshSummary s = summarize(v, profile, mesh);
  // A regular 15-gon inscribed in a circle holds sin(2 pi/15) 15/(2 pi) of its area; the 60
  // cosine-spaced stations add an along-body deficit of about 0.07 % (measured by refining NX
  // alone below), hence the 0.2 % band.
  const double gon = std::sin(2 * kPi / 15) * 15 / (2 * kPi);
  EXPECT_NEAR(gon, 0.971, 5e-4);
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

TEST(Panelizer, NormalsPointOutOfTheBodyEverywhereIncludingPolesAndPitch) {
  Vehicle csdl = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp");
  Vehicle ell = spheroid(6, 1, 24, 40);
  ell.section = Section::elliptic;
  ell.axis_ratio = 0.5;
  Vehicle pitched_csdl = csdl;
  pitched_csdl.placement.pitch = 15 * kPi / 180;
  pitched_csdl.placement.wall_height = 10 * 0.3048;
  Vehicle pitched_down = spheroid(1, 1, 12, 12);  // a sphere, nose down
  pitched_down.placement.pitch = -12 * kPi / 180;
  std::vector<Vehicle> elongated;
  for (auto [ratio, nt] : {std::pair{0.5, 4}, {5.0, 8}, {10.0, 8}, {0.1, 24}}) {
    Vehicle e = spheroid(10, 1, nt, 20);
    e.section = Section::elliptic;
    e.axis_ratio = ratio;
    elongated.push_back(e);
  }
  for (const Vehicle& v : {csdl, ell, pitched_csdl, pitched_down, capped_cylinder(40, 1, 8, 80),
                           elongated[0], elongated[1], elongated[2], elongated[3]}) {
    const Profile profile(v);
    const Mesh m = panelize(v, profile);
    ASSERT_EQ(m.size(), v.nt * v.nx);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double area = 0, signed_volume = 0;
    int triangles = 0;
    for (int i = 0; i < m.size(); ++i) {
      const Panel& p = m.panel(i);
      Eigen::Vector3d c, nrm;
      unpitch(p, v, c, nrm);
      // Outward: the normal has a positive component along the radius from the axis, at
      // every panel, pole triangles included (their centroid is off the axis).
      EXPECT_GT(nrm.dot(Eigen::Vector3d(0, c.y(), c.z())), 0.0) << v.name << " panel " << i;
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-14);
      EXPECT_GT(p.area, 0.0);
      EXPECT_TRUE(convex_and_consistent(p)) << v.name << " panel " << i;
      sum += p.normal * p.area;
      area += p.area;
      signed_volume += p.centroid.dot(p.normal) * p.area / 3;
      triangles += p.triangle;
    }
    EXPECT_EQ(triangles, 2 * v.nt);
    for (int l = 0; l < v.nt; ++l) {
      EXPECT_TRUE(m.panel(m.index(0, l)).triangle);
      EXPECT_TRUE(m.panel(m.index(v.nx - 1, l)).triangle);
      // The bow ring faces forward (-x of the body), the stern ring aft.
      Eigen::Vector3d c, nb, ns;
      unpitch(m.panel(m.index(0, l)), v, c, nb);
      unpitch(m.panel(m.index(v.nx - 1, l)), v, c, ns);
      EXPECT_LT(nb.x(), 0.0);
      EXPECT_GT(ns.x(), 0.0);
    }
    // A closed body: sum n A vanishes (to rounding: corners are shared exactly).
    EXPECT_LT(sum.norm(), 1e-12 * area) << v.name;
    EXPECT_GT(signed_volume, 0.0);  // inward normals would make it negative
  }
}

TEST(Panelizer, RingOrderStartsAtTheBowAndRunsAroundFromTheTop) {
  const Vehicle v = spheroid(6, 1, 8, 10);
  const Mesh m = panelize(v);
  EXPECT_EQ(m.nt(), 8);
  EXPECT_EQ(m.nx(), 10);
  for (int k = 0; k + 1 < m.nx(); ++k) {
    EXPECT_LT(m.panel(m.index(k, 0)).centroid.x(), m.panel(m.index(k + 1, 0)).centroid.x());
  }
  // l = 0 is the panel from the top (+z) towards starboard (+y).
  const Panel& p = m.panel(m.index(4, 0));
  EXPECT_GT(p.centroid.z(), 0.0);
  EXPECT_GT(p.centroid.y(), 0.0);
  EXPECT_EQ(m.index(3, -1), m.index(3, 7));  // wraps around
}

TEST(Panelizer, EllipticSectionsHaveEqualSizePanelsAround) {
  // A capped cylinder of elliptic section: on its parallel part each panel is a rectangle
  // whose width is the section chord, so equal chords give equal areas to rounding.
  Vehicle v = capped_cylinder(8, 1, 24, 40);
  v.section = Section::elliptic;
  v.axis_ratio = 0.5;
  const Mesh m = panelize(v);
  int rings_checked = 0;
  for (int k = 1; k + 1 < m.nx(); ++k) {
    const auto& c0 = m.panel(m.index(k, 0)).corners;
    if (c0[0].x() < 0.6 || c0[1].x() > 7.4) continue;  // parallel part only (caps are 0.5 long)
    ++rings_checked;
    double lo = 1e300, hi = 0;
    for (int l = 0; l < m.nt(); ++l) {
      lo = std::min(lo, m.panel(m.index(k, l)).area);
      hi = std::max(hi, m.panel(m.index(k, l)).area);
    }
    EXPECT_LT((hi - lo) / hi, 1e-9) << "ring " << k;
  }
  EXPECT_GT(rings_checked, 10);
  // Every ring (caps too): equal widths around.
  for (int k = 1; k + 1 < m.nx(); ++k) {
    const double w0 =
        (m.panel(m.index(k, 0)).corners[3] - m.panel(m.index(k, 0)).corners[0]).norm();
    for (int l = 1; l < m.nt(); ++l) {
      const auto& c = m.panel(m.index(k, l)).corners;
      EXPECT_NEAR((c[3] - c[0]).norm(), w0, 1e-9 * w0) << k << " " << l;
    }
  }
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

TEST(Panelizer, PositivePitchTurnsTheBowAwayFromTheWallAboutThePivot) {
  Vehicle v = spheroid(6, 1, 12, 30);
  const MeshSummary flat = summary_of(v);
  v.placement.pitch = 10 * kPi / 180;
  const Mesh m = panelize(v);
  const Eigen::Vector3d bow = m.panel(m.index(0, 0)).corners[0];
  const Eigen::Vector3d stern = m.panel(m.index(v.nx - 1, 0)).corners[1];
  EXPECT_NEAR(bow.z(), 3 * std::sin(10 * kPi / 180), 1e-12);  // up, away from the wall
  EXPECT_NEAR(stern.z(), -3 * std::sin(10 * kPi / 180), 1e-12);
  EXPECT_NEAR(bow.x(), 3 - 3 * std::cos(10 * kPi / 180), 1e-12);
  EXPECT_EQ(m.pivot(), v.pivot);
  // A rigid rotation keeps area and volume.
  const MeshSummary s = summary_of(v);
  EXPECT_NEAR(s.area, flat.area, 1e-12 * flat.area);
  EXPECT_NEAR(s.volume, flat.volume, 1e-12 * flat.volume);
}

TEST(Panelizer, SmallestGapOfAPitchedSpheroidIsTheExactSupportDistance) {
  // Spheroid a = 3 (half length), b = 0.5, pitched 10 degrees about its centre: its lowest
  // point is sqrt(a^2 sin^2 + b^2 cos^2) below the centre (support function of the ellipse).
  Vehicle v = spheroid(6, 1, 16, 40);
  const double th = 10 * kPi / 180;
  v.placement.pitch = th;
  v.placement.wall_height = 1.0;
  const double depth =
      std::sqrt(9 * std::sin(th) * std::sin(th) + 0.25 * std::cos(th) * std::cos(th));
  const Profile profile(v);
  const Mesh m = panelize(v, profile);
  const MeshSummary s = summarize(v, profile, m);
  ASSERT_TRUE(s.min_gap);
  EXPECT_NEAR(*s.min_gap, 1.0 - depth, 1e-9);  // golden-section refinement: ~1e-12 in x
  EXPECT_NEAR(*s.gap_over_d, (1.0 - depth) / 1.0, 1e-9);
  // The surface reaches lower than (or as low as) any panel corner.
  double corner_gap = 1e300;
  for (const Panel& p : m.panels()) {
    for (const auto& c : p.corners) corner_gap = std::min(corner_gap, c.z() + 1.0);
  }
  EXPECT_GE(corner_gap, *s.min_gap - 1e-12);
  EXPECT_LT(corner_gap - *s.min_gap, 0.01);  // and the panels follow it closely

  // Placed by gap/D instead: h follows so that the smallest gap is exactly G D.
  v.placement.wall_height.reset();
  v.placement.gap_over_d = 0.25;
  const Mesh m2 = panelize(v, profile);
  ASSERT_TRUE(m2.wall_height());
  EXPECT_NEAR(*m2.wall_height(), 0.25 + depth, 1e-9);
  EXPECT_NEAR(*summarize(v, profile, m2).gap_over_d, 0.25, 1e-12);
}

TEST(Panelizer, RefusesABodyThatTouchesOrCrossesTheWallStatingTheGap) {
  Vehicle v = spheroid(1, 1, 8, 8);  // a sphere of radius 0.5 on the axis
  v.placement.wall_height = 0.4;
  try {
    panelize(v);
    FAIL() << "a sphere 0.1 m into the wall was meshed";
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.field(), "height");
    EXPECT_NE(std::string(e.what()).find("smallest gap is -0.1 m"), std::string::npos) << e.what();
  }
  v.placement.wall_height = 0.5;
  EXPECT_THROW(panelize(v), tl::InputError);  // touching
  v.placement.wall_height = 0.5001;
  EXPECT_NO_THROW(panelize(v));

  // A long body that clears the wall level but not once pitched bow-down.
  Vehicle s = spheroid(6, 1, 8, 20);
  s.placement.wall_height = 0.7;
  EXPECT_NO_THROW(panelize(s));
  s.placement.pitch = -10 * kPi / 180;
  try {
    panelize(s);
    FAIL() << "the pitched spheroid crossing the wall was meshed";
  } catch (const tl::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crosses the wall"), std::string::npos) << e.what();
  }
}

TEST(Panelizer, RefusesInvalidVehicles) {
  Vehicle v = spheroid(6, 1, 2, 10);
  EXPECT_THROW(panelize(v), tl::InputError);  // NT < 3
  v = spheroid(6, 1, 8, 0);
  EXPECT_THROW(panelize(v), tl::InputError);  // zero panels along
  v = spheroid(6, -1, 8, 8);
  EXPECT_THROW(panelize(v), tl::InputError);
  v = capped_cylinder(0.5, 1, 8, 8);
  EXPECT_THROW(panelize(v), tl::InputError);  // shorter than its diameter
  v = spheroid(1, 1e-9, 8, 8);  // a needle: diagonals nearly parallel, refused as input
  EXPECT_THROW(panelize(v), tl::InputError);
  v = spheroid(1e-9, 1e-9, 8, 8);  // a nanometre sphere: a unit mistake
  EXPECT_THROW(panelize(v), tl::InputError);
  v.shape = Offsets{{0, 1, 2}, {0, 1e-300, 0}, EndCondition::natural(), EndCondition::natural()};
  EXPECT_THROW(panelize(v), tl::InputError);
  v = spheroid(6, 1, 8, 8);
  v.placement.pitch = kPi / 2;
  EXPECT_THROW(panelize(v), tl::InputError);
  v = spheroid(6, 1, 8, 8);
  v.placement.wall_height = 2.0;
  v.placement.gap_over_d = 0.5;
  EXPECT_THROW(panelize(v), tl::InputError);  // both placements
}
