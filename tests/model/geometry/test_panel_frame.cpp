// CENTER (Appendix F): normal, projected area, centroid and frame of single panels.
#include <gtest/gtest.h>

#include "common/error.hpp"
#include "model/geometry/panel_frame.hpp"

using tl::model::make_panel;
using V = Eigen::Vector3d;

TEST(PanelFrame, FlatRectangleHasItsAreaCentreAndNormal) {
  // 2 x 1 rectangle in z = 3, corners counter-clockwise seen from +z: normal +z.
  const auto p = make_panel({V(0, 0, 3), V(2, 0, 3), V(2, 1, 3), V(0, 1, 3)});
  EXPECT_NEAR(p.area, 2.0, 1e-15);
  EXPECT_TRUE(p.centroid.isApprox(V(1, 0.5, 3), 1e-15));
  EXPECT_TRUE(p.normal.isApprox(V(0, 0, 1), 1e-15));
  EXPECT_TRUE(p.t1.isApprox(V(2, 1, 0).normalized(), 1e-15));  // along corner 0 -> 2
  EXPECT_TRUE(p.t2.isApprox(p.normal.cross(p.t1), 1e-15));
  EXPECT_NEAR(p.t1.dot(p.normal), 0.0, 1e-15);
  EXPECT_FALSE(p.triangle);
}

TEST(PanelFrame, TrapezoidCentroidIsTheAreaCentroidNotTheCornerMean) {
  // Trapezoid with parallel sides 4 (y = 0) and 2 (y = 1): area 3, centroid
  // y = h (b1 + 2 b2) / (3 (b1 + b2)) = (4 + 4) / 18 = 4/9; the corner mean would say 1/2.
  const auto p = make_panel({V(0, 0, 0), V(4, 0, 0), V(3, 1, 0), V(1, 1, 0)});
  EXPECT_NEAR(p.area, 3.0, 1e-14);
  EXPECT_NEAR(p.centroid.y(), 4.0 / 9.0, 1e-14);
  EXPECT_NEAR(p.centroid.x(), 2.0, 1e-14);
}

TEST(PanelFrame, TriangleWithCoincidentCornersIsATriangle) {
  const auto p = make_panel({V(0, 0, 0), V(3, 0, 0), V(0, 3, 0), V(0, 0, 0)});
  EXPECT_TRUE(p.triangle);
  EXPECT_NEAR(p.area, 4.5, 1e-14);
  EXPECT_TRUE(p.centroid.isApprox(V(1, 1, 0), 1e-14));
  EXPECT_TRUE(p.normal.isApprox(V(0, 0, 1), 1e-15));
}

TEST(PanelFrame, WarpedPanelIsProjectedOntoItsMeanPlane) {
  // Corners alternately +-0.1 off z = 0: the diagonals' normal is +z, the projected panel is
  // the unit square in z = 0 whatever the warp.
  const auto p = make_panel({V(0, 0, 0.1), V(1, 0, -0.1), V(1, 1, 0.1), V(0, 1, -0.1)});
  EXPECT_TRUE(p.normal.isApprox(V(0, 0, 1), 1e-15));
  EXPECT_NEAR(p.area, 1.0, 1e-15);
  EXPECT_TRUE(p.centroid.isApprox(V(0.5, 0.5, 0), 1e-15));
  for (const auto& q : tl::model::projected_corners(p)) EXPECT_NEAR(q.z(), 0.0, 1e-15);
}

TEST(PanelFrame, ReversedCornerOrderFlipsTheNormal) {
  const auto p = make_panel({V(0, 0, 0), V(0, 1, 0), V(1, 1, 0), V(1, 0, 0)});
  EXPECT_TRUE(p.normal.isApprox(V(0, 0, -1), 1e-15));
}

TEST(PanelFrame, DegeneratePanelIsRefused) {
  EXPECT_THROW(make_panel({V(0, 0, 0), V(1, 0, 0), V(2, 0, 0), V(3, 0, 0)}), tl::NumericalError);
  EXPECT_THROW(make_panel({V(1, 1, 1), V(1, 1, 1), V(1, 1, 1), V(1, 1, 1)}), tl::NumericalError);
}
