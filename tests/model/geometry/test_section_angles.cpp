// The panelizer's cuts: cosine stations along the body and equal-chord section angles around it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "common/error.hpp"
#include "model/geometry/panelizer.hpp"
#include "tests/model/geometry_test_util.hpp"

using namespace tl::model;
using namespace tl::model::testing;
constexpr double kPi = std::numbers::pi;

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
