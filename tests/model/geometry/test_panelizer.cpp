// The panelizer's mesh: ring order, outward normals, equal panels around, pitch about the pivot,
// the wall and its smallest gap, and the vehicles it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/true_surface.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/io/inp_reader.hpp"
#include "tests/model/geometry_test_util.hpp"

using namespace tl::model;
using namespace tl::model::testing;
constexpr double kPi = std::numbers::pi;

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

TEST(Panelizer, EllipticSectionsAreCutIntoEqualChordsAndStraddleTheSurface) {
  // The corners start on the equal-chord cut of each section (the thesis's ELLIPSE) and are then
  // moved out so that each panel straddles the true surface (true_surface.hpp: halfway between
  // the corners on it and the centroids on it). So: equal chords on the true ellipse to
  // rounding, and on the mesh every quadrilateral's centroid inside the surface by about as
  // much as its corners are outside it.
  Vehicle v = capped_cylinder(8, 1, 24, 40);
  v.section = Section::elliptic;
  v.axis_ratio = 0.5;
  const std::vector<double> phi = section_angles(0.5, 24);
  auto at = [](double angle) { return Eigen::Vector2d(2.0 * std::sin(angle), std::cos(angle)); };
  const double w0 = (at(phi[1]) - at(phi[0])).norm();
  for (int l = 1; l < 24; ++l) EXPECT_NEAR((at(phi[l + 1]) - at(phi[l])).norm(), w0, 1e-9 * w0);
  const Profile profile(v);
  const Mesh m = panelize(v, profile);
  double low = 1e9, high = 0.0;
  for (int k = 1; k + 1 < m.nx(); ++k) {
    for (int l = 0; l < m.nt(); ++l) {
      const Panel& p = m.panel(m.index(k, l));
      const double r = (p.corners[2] - p.corners[0]).norm();
      const double inside = depth_below_surface(profile, p.centroid, p.normal, r);
      double outside = 0.0;
      for (const Eigen::Vector3d& c : p.corners) outside -= depth_below_surface(profile, c, p.normal, r) / 4;
      if (outside < 1e-9 * r) continue;  // a flat panel on the cylinder along the axis: nothing to straddle
      low = std::min(low, inside / outside);
      high = std::max(high, inside / outside);
    }
  }
  std::printf("centroid depth over the corners' height: %.3f .. %.3f\n", low, high);
  EXPECT_GT(low, 0.5);
  EXPECT_LT(high, 2.0);
}

TEST(Panelizer, PositivePitchTurnsTheBowAwayFromTheWallAboutThePivot) {
  Vehicle v = spheroid(6, 1, 12, 30);
  const MeshSummary flat = summary_of(v);
  v.placement.pitch = 10 * kPi / 180;
  const Mesh m = panelize(v);
  const Eigen::Vector3d bow = m.panel(m.index(0, 0)).corners[0];
  const Eigen::Vector3d stern = m.panel(m.index(v.nx - 1, 0)).corners[1];
  // The poles sit on the pitched axis, moved out along it by the collocation offset (a few
  // thousandths of the half length at 12 around: true_surface.hpp).
  const double bow_reach = (bow - v.pivot).norm(), stern_reach = (stern - v.pivot).norm();
  EXPECT_GT(bow_reach, 3.0);
  EXPECT_LT(bow_reach, 3.0 * 1.01);
  EXPECT_NEAR(bow.z(), bow_reach * std::sin(10 * kPi / 180), 1e-12);  // up, away from the wall
  EXPECT_NEAR(stern.z(), -stern_reach * std::sin(10 * kPi / 180), 1e-12);
  EXPECT_NEAR(bow.x(), 3 - bow_reach * std::cos(10 * kPi / 180), 1e-12);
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
  // The collocation points lie on the surface, so none is lower than its lowest point; the
  // corners are moved out by the panels' sagitta, ~(κh)²/8 κ⁻¹ ≈ 5e-3 here, and may reach
  // below it by as much, never more than 1 % of D.
  double corner_gap = 1e300, centroid_gap = 1e300;
  for (const Panel& p : m.panels()) {
    for (const auto& c : p.corners) corner_gap = std::min(corner_gap, c.z() + 1.0);
    centroid_gap = std::min(centroid_gap, p.centroid.z() + 1.0);
  }
  EXPECT_GE(centroid_gap, *s.min_gap - 1e-9);
  EXPECT_LT(centroid_gap - *s.min_gap, 0.01);  // and the panels follow it closely
  EXPECT_GT(corner_gap, *s.min_gap - 0.01);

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

// surface_corner_grid is where body_frame_mesh starts (and bench_added_mass_accuracy builds its
// other meshes from): every corner on the true section at its cosine station and equal-chord
// angle, the poles on the axis, the seam sharing its corners. A corner off its station or angle,
// or a section in the wrong axes (b along y), fails it.
TEST(Panelizer, SurfaceCornerGridLiesOnTheSectionsAtTheStationsAndAngles) {
  Vehicle v;
  v.shape = Spheroid{4.0, 1.0};
  v.section = Section::elliptic;
  v.axis_ratio = 0.5;  // a/b: the vertical semi-axis a (along z) half the b along y
  v.pivot = Eigen::Vector3d(2.0, 0.0, 0.0);
  v.nt = 24;
  v.nx = 30;
  const Profile profile(v);
  const CornerGrid g = surface_corner_grid(v, profile);
  const std::vector<double> xs = cosine_stations(profile.x_begin(), profile.x_end(), v.nx);
  const std::vector<double> phi = section_angles(profile.axis_ratio(), v.nt);
  ASSERT_EQ(g.corner.size(), static_cast<std::size_t>((v.nx + 1) * (v.nt + 1)));
  for (int k = 0; k <= v.nx; ++k) {
    const double a = profile.semi_axis_z(xs[k]), b = profile.semi_axis_y(xs[k]);
    for (int l = 0; l <= v.nt; ++l) {
      const Eigen::Vector3d& c = g.at(k, l);
      EXPECT_EQ(c.x(), xs[k]);
      if (k == 0 || k == v.nx) {
        EXPECT_EQ(c.y(), 0.0);
        EXPECT_EQ(c.z(), 0.0);
        continue;
      }
      const double angle = phi[l == v.nt ? 0 : l];
      // The same products of numbers below 4, computed again: equal but for a few roundings
      // (~1e-16 each); 1e-14 is far below any misplaced station or angle (~1e-2 here).
      EXPECT_NEAR(c.y(), b * std::sin(angle), 1e-14);
      EXPECT_NEAR(c.z(), a * std::cos(angle), 1e-14);
    }
    EXPECT_EQ(g.at(k, v.nt), g.at(k, 0));
  }
}
