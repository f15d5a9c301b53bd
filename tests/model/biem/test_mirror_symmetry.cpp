// The port–starboard split: detected only on meshes that are their own mirror image, and then
// the same answer as the full dense system (φ, Cs, Cm, added mass) to 1e-9.
#include <gtest/gtest.h>

#include <memory>

#include <Eigen/Geometry>
#include <numbers>

#include "model/biem/mirror_symmetry.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;

Vehicle spheroid(double length_over_d, int nt, int nx, double gap_over_d, double pitch_deg) {
  Vehicle v;
  v.name = "spheroid";
  v.shape = Spheroid{length_over_d, 1.0};
  v.pivot = Vector3d(0.4 * length_over_d, 0.0, 0.0);
  v.nt = nt;
  v.nx = nx;
  if (gap_over_d > 0.0) v.placement.gap_over_d = gap_over_d;
  v.placement.pitch = pitch_deg * std::numbers::pi / 180.0;
  return v;
}

struct Pair {
  Prediction fast, exact;
};

// Both by the dense LU, so that the comparison is of the split alone (the default GMRES would
// add its 1e-10 tolerance to each path).
Pair both_paths(const Mesh& mesh, const Flow& flow, const Reference& reference) {
  PredictOptions o;
  o.reference = reference;
  o.solver = std::make_shared<DenseLuSolver>();
  Pair out;
  out.fast = predict(mesh, flow, o);
  o.mirror_symmetry = false;
  out.exact = predict(mesh, flow, o);
  return out;
}

// Equal to 1e-9 relative: the two paths differ only by the order of the sums (rounding, ~1e-14)
// and by the mesh's own asymmetry, which detection bounds at 1e-12 of its size.
void expect_same_answer(const Pair& p) {
  constexpr double tol = 1e-9;
  EXPECT_LT((p.fast.phi - p.exact.phi).norm(), tol * p.exact.phi.norm());
  const double scale = std::abs(p.exact.coefficients.cs) + std::abs(p.exact.coefficients.cm);
  EXPECT_NEAR(p.fast.coefficients.cs, p.exact.coefficients.cs, tol * scale);
  EXPECT_NEAR(p.fast.coefficients.cm, p.exact.coefficients.cm, tol * scale);
  EXPECT_NEAR(p.fast.coefficients.cy, p.exact.coefficients.cy, tol * scale);
  EXPECT_LT((p.fast.added_mass - p.exact.added_mass).norm(), tol * p.exact.added_mass.norm());
  EXPECT_LT(p.fast.residual, 1e-12);
}

TEST(MirrorSymmetry, PitchedSpheroidNearTheWallGivesTheFullSystemsAnswer) {
  const Vehicle v = spheroid(6.0, 12, 20, 0.2, 5.0);
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  const auto map = detect_mirror_symmetry(mesh);
  ASSERT_TRUE(map.has_value());
  EXPECT_EQ(map->even_panels.size(), 120u);
  EXPECT_EQ(map->odd_panels.size(), 120u);
  const Pair p = both_paths(mesh, flow_for(v), reference_for(profile));
  EXPECT_TRUE(p.fast.mirrored);
  EXPECT_FALSE(p.exact.mirrored);
  expect_same_answer(p);
  EXPECT_GT(p.exact.coefficients.cs, 0.01);  // a real suction, not a comparison of zeros
}

TEST(MirrorSymmetry, OddPanelsAroundHaveSelfMirroredPanelsAndStillGiveTheSameAnswer) {
  // nt = 11: the panels l = 5 straddle y = 0 and are their own mirror (no odd unknown).
  const Vehicle v = spheroid(4.0, 11, 16, 0.3, 0.0);
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  const auto map = detect_mirror_symmetry(mesh);
  ASSERT_TRUE(map.has_value());
  EXPECT_EQ(map->even_panels.size(), 16u * 6u);
  EXPECT_EQ(map->odd_panels.size(), 16u * 5u);
  expect_same_answer(both_paths(mesh, flow_for(v), reference_for(profile)));
}

TEST(MirrorSymmetry, AStreamAcrossTheBodyIsSplitIntoEvenAndOddPartsExactly) {
  // A stream with a y component is neither even nor odd; its two parts are solved separately
  // and added, which is exact by linearity (the sway force it causes is the check).
  const Vehicle v = spheroid(6.0, 12, 20, 0.25, 3.0);
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  Flow f;
  f.velocity = Vector3d(1.0, 0.3, 0.0);
  const Pair p = both_paths(mesh, f, reference_for(profile));
  EXPECT_TRUE(p.fast.mirrored);
  expect_same_answer(p);
}

TEST(MirrorSymmetry, AYawedOrOtherwiseLaidOutMeshFallsBackToTheFullSystem) {
  const Vehicle v = spheroid(6.0, 12, 20, 0.25, 0.0);
  const Mesh mesh = panelize(v, Profile(v));
  // Yawed by 2° about z: no longer its own mirror in y = 0.
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(0.035, Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Panel> panels = mesh.panels();
  for (Panel& p : panels) {
    for (auto& c : p.corners) c = yaw * c;
    p.centroid = yaw * p.centroid;
    p.normal = yaw * p.normal;
    p.t1 = yaw * p.t1;
    p.t2 = yaw * p.t2;
  }
  const Mesh yawed(mesh.nt(), mesh.nx(), panels, mesh.pivot(), mesh.wall_height());
  EXPECT_FALSE(detect_mirror_symmetry(yawed).has_value());
  PredictOptions o;
  o.reference = reference_for(Profile(v));
  EXPECT_FALSE(predict(yawed, Flow{}, o).mirrored);
  // One corner moved by 1e-6 of the size breaks it too (detection is not a loose guess).
  panels = mesh.panels();
  panels[7].corners[2].y() += 1e-6 * 6.0;
  EXPECT_FALSE(
      detect_mirror_symmetry(Mesh(mesh.nt(), mesh.nx(), panels, mesh.pivot(), mesh.wall_height()))
          .has_value());
  // A symmetric body whose mirror panel is elsewhere in the ring (the test meshes' layout,
  // seam at y > 0) is not the layout the split assumes: detected, full system.
  EXPECT_FALSE(detect_mirror_symmetry(testing::spheroid_mesh(3.0, 0.5, 12, 16)).has_value());
}

}  // namespace
}  // namespace tl::model
