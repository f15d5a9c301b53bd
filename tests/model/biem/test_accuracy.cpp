// The panelizer's Cs near the wall against the sphere's exact image series, at a small mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/reference/sphere_wall.hpp"
#include "tests/model/reference/spheroid_values.hpp"

namespace tl::model {
namespace {

// 24 x 24 = 576 panels (the example sphere's count) at gap/D 0.1: −0.66 % against the series
// now (−0.29 % with the flat-normal weights, whose tilt surplus offset part of the solve's
// deficit), −6.1 % when the corners were on the surface and the centroids a sagitta inside it
// (docs/biem.md, "Where the error came from"). 1 % is the bound for the defaults, and
// an inscribed mesh, a lost surface area or a wrong image fails it several times over.
TEST(Accuracy, SphereAtTheExamplesCountIsWithinOnePercentOfTheImageSeries) {
  const double gap = 0.1;
  Vehicle v;
  v.shape = Spheroid{1.0, 1.0};
  v.pivot = Eigen::Vector3d(0.5, 0.0, 0.0);
  v.nt = v.nx = 24;
  v.placement.gap_over_d = gap;
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;
  const Prediction p = predict(panelize(v, profile), flow_for(v), o);
  const double exact = reference::SphereNearWall(gap).cs();
  std::printf("sphere 24x24 gap/D 0.1: Cs %.6f, series %.6f (%+.2f %%)\n", p.coefficients.cs, exact,
              100 * (p.coefficients.cs / exact - 1));
  EXPECT_NEAR(p.coefficients.cs / exact, 1.0, 0.01);
}

// examples/spheroid-6.toml's own 16 x 60 = 960 panels at gap/D 0.1 against the converged MFS.
// It was −9.1 % low (docs/biem.md): the 3 x 3 least-squares gradient averaged the slope around
// over the neighbouring rings, which costs (h_ξ²/3) ∂³φ/∂ξ²∂η on the spheroid's long panels.
// Now −0.45 % (measured; +0.14 % with the flat-normal weights); 1 % is the bound for
// the defaults, which the old gradient fails nine times over.
TEST(Accuracy, SpheroidAtItsExampleCountIsWithinOnePercentOfTheMfs) {
  const reference::SpheroidNearWall& ref = reference::kSpheroidNearWall[1];
  ASSERT_EQ(ref.gap_over_d, 0.1);
  Vehicle v;
  v.shape = Spheroid{6.0, 1.0};
  v.pivot = Eigen::Vector3d(3.0, 0.0, 0.0);
  v.nt = 16;
  v.nx = 60;
  v.placement.gap_over_d = ref.gap_over_d;
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;
  const Prediction p = predict(panelize(v, profile), flow_for(v), o);
  std::printf("L/D 6 16x60 gap/D 0.1: Cs %.6f, MFS %.6f (%+.2f %%)\n", p.coefficients.cs, ref.cs,
              100 * (p.coefficients.cs / ref.cs - 1));
  EXPECT_NEAR(p.coefficients.cs / ref.cs, 1.0, 0.01);
}

}  // namespace
}  // namespace tl::model
