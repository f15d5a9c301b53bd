// The pressure integration over the true patches: nothing from a constant, no drag from nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "model/biem/added_mass.hpp"
#include "model/biem/pressure_forces.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"

namespace tl::model {
namespace {

const std::string kCsdl = TL_SOURCE_DIR "/examples/csdl666.inp";

// The CSDL vehicle of the thesis's file (15 x 60) pitched 8° near the wall: not fore-aft
// symmetric, so no symmetry can hide an integration that does not close.
Mesh pitched_csdl() {
  Vehicle v = load_vehicle(kCsdl);
  v.placement.pitch = 8.0 * std::numbers::pi / 180.0;
  return panelize(v);
}

// A closed body in a fluid at one pressure feels nothing: p∞ (or the 1 of Cp = 1 − |V|²/U²)
// must integrate to no force and no moment, and a potential constant over the body to no added
// mass. The weights close to rounding (1e-13 of q times the area, times the reach from the
// pivot for moments). The flat-normal weights they replaced gave |F| = 2.3e-4 q A here, so a
// constant of Cp's size would have shown a force a billion times this bound.
TEST(PressureForces, AConstantPressureGivesNoForceNoMomentAndNoAddedMass) {
  const Mesh mesh = pitched_csdl();
  double area = 0.0, reach = 0.0;
  for (const Panel& p : mesh.panels()) {
    area += p.surface_area;
    reach = std::max(reach, (p.centroid - mesh.pivot()).norm());
  }
  const double speed = 2.0, density = 1000.0, q = 0.5 * density * speed * speed;
  // |V| = 1.7 U on every panel: Cp = 1 − 2.89 everywhere.
  const std::vector<Eigen::Vector3d> velocity(mesh.size(), Eigen::Vector3d(0.0, 1.7 * speed, 0.0));
  const PressureLoads loads = pressure_loads(mesh, velocity, speed, density);
  EXPECT_NEAR(loads.cp(0), 1.0 - 2.89, 1e-12);
  EXPECT_LT(loads.force.norm(), 1e-13 * q * area);
  EXPECT_LT(loads.moment.norm(), 1e-13 * q * area * reach);
  const Matrix6 m = added_mass(mesh, Eigen::MatrixXd::Ones(mesh.size(), 6), density);
  EXPECT_LT(m.cwiseAbs().maxCoeff(), 1e-13 * density * area * reach * reach);
}

// d'Alembert: the unbounded CSDL has no drag. With the flat-normal weights its Cx was −4.84e-3
// at this 15 x 60, set by the panels around (−2.22e-3 at 30 x 60, −0.80e-3 at 30 x 120), most of
// it the weights. Over the true patches it is −1.44e-3, set by the 60 stations along the blunt
// bow (−1.67e-3 at 30 x 60; +3.1e-4 at 15 x 120, 3e-6 at 30 x 120, −8.8e-5 at 60 x 120:
// docs/biem.md): the solution's own error. 2e-3 is what it may be at this count; the old
// weights' error alone, 3.4e-3 here, fails it.
TEST(PressureForces, UnboundedCsdlHasNoDragBeyondItsDiscretization) {
  Vehicle v = load_vehicle(kCsdl);
  v.placement.wall_height.reset();
  v.placement.gap_over_d.reset();
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;
  const Prediction p = predict(panelize(v, profile), flow_for(v), o);
  std::printf("CSDL unbounded 15 x 60: Cx %.3e\n", p.coefficients.cx);
  EXPECT_LT(std::abs(p.coefficients.cx), 2e-3);
}

}  // namespace
}  // namespace tl::model
