// The real panelizer's bodies near the wall (§4.5): the CSDL vehicle's suction and bow-down moment.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "model/geometry/panelizer.hpp"
#include "model/prediction/prediction.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/vehicle_prediction.hpp"

namespace tl::model {
namespace {

Prediction at_gap(Vehicle v, double gap_over_d, double pitch_deg = 0.0) {
  v.placement.wall_height.reset();
  v.placement.gap_over_d = gap_over_d;
  v.placement.pitch = pitch_deg * 3.14159265358979323846 / 180.0;
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;
  return predict(panelize(v, profile), flow_for(v), o);
}

const std::string kCsdl = TL_SOURCE_DIR "/examples/csdl666.inp";

TEST(WallVehicles, CsdlIsSuckedTowardsTheWallWithItsBowForcedDown) {
  const Vehicle csdl = load_vehicle(kCsdl);  // the thesis's 15 x 60 = 900 panels
  for (double gap : {0.1, 1.0}) {
    const Prediction p = at_gap(csdl, gap);
    std::printf("CSDL 666 gap/D %.2f: Cs %.5f Cm %.5f Cx %.2e\n", gap, p.coefficients.cs,
                p.coefficients.cm, p.coefficients.cx);
    // §4.5: suction (Cs > 0) and a negative pitch moment (bow towards the wall): the blunt
    // bow carries the low pressure of the narrowing gap further forward than the tail does.
    EXPECT_GT(p.coefficients.cs, 0.0);
    EXPECT_LT(p.coefficients.cm, 0.0);
    // Near-zero drag: the wall adds none at zero pitch (Cx barely changes with the gap); what
    // is left is the blunt bow's discretization error, 2.4e-3 at these 900 panels unbounded,
    // 2.8e-4 at 15 x 120 (CmdPredict.NoWallMeansNoSuctionAndNoDrag). 5e-3 bounds it.
    EXPECT_LT(std::abs(p.coefficients.cx), 5e-3);
  }
}

TEST(WallVehicles, CsdlSuctionExceedsTheLd6SpheroidsAndFallsWithTheGap) {
  // §4.5: at the same gap/D the CSDL vehicle (fuller sections) is sucked harder than the
  // L/D 6 spheroid, and both fall monotonically with the gap.
  // Coarse meshes (12 x 40) suffice for this ordering although each Cs is about a quarter low
  // there: the error is second order in the panels around, ~37/NT^2 for the CSDL and ~42/NT^2
  // for a spheroid (docs/biem.md), so at the same 12 around both are low by nearly the same
  // fraction (26 % and 29 %) and the ~30 % between them survives.
  Vehicle csdl = load_vehicle(kCsdl);
  csdl.nt = 12;
  csdl.nx = 40;
  Vehicle spheroid = load_vehicle(TL_SOURCE_DIR "/examples/spheroid-6.toml");
  spheroid.nt = 12;
  spheroid.nx = 40;
  double last_csdl = 1e9, last_spheroid = 1e9;
  for (double gap : {0.2, 0.5}) {
    const double cs_csdl = at_gap(csdl, gap).coefficients.cs;
    const Prediction ps = at_gap(spheroid, gap);
    std::printf("gap/D %.2f: Cs CSDL %.5f, spheroid L/D 6 %.5f\n", gap, cs_csdl,
                ps.coefficients.cs);
    EXPECT_GT(cs_csdl, ps.coefficients.cs) << "gap/D " << gap;
    EXPECT_LT(cs_csdl, last_csdl);
    EXPECT_LT(ps.coefficients.cs, last_spheroid);
    // The spheroid is fore-aft symmetric about its pivot: no moment (rounding only).
    EXPECT_LT(std::abs(ps.coefficients.cm), 1e-6);
    last_csdl = cs_csdl;
    last_spheroid = ps.coefficients.cs;
  }
}

}  // namespace
}  // namespace tl::model
