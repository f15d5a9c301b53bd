// A sweep keeps the body's own blocks across its cases: the same answers as predict() from
// scratch, reused only for rigid motions of the mesh they were made for.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/sweep.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model {
namespace {

Vehicle spheroid() {
  Vehicle v;
  v.name = "spheroid";
  v.shape = Spheroid{6.0, 1.0};
  v.pivot = Eigen::Vector3d(2.5, 0.0, 0.0);
  v.nt = 12;
  v.nx = 20;
  return v;
}

TEST(SweepReuse, KeptBodyFramesArePlacedAsPanelizeWouldMakeThem) {
  // Two panel counts in turn (so that the kept body frames are looked up, not just made), at a
  // gap, a pitch, a wall height and unbounded: every corner, centroid, normal and true patch must be
  // panelize()'s to the last bit, since the engine's own equality tests use these meshes.
  const Vehicle v = spheroid();
  const Profile profile(v);
  const VehicleMeshes meshes(v, profile);
  std::vector<Placement> placements(4);
  placements[0].gap_over_d = 0.1;
  placements[1].gap_over_d = 0.3;
  placements[1].pitch = -6.0 * std::numbers::pi / 180.0;
  placements[2].wall_height = 0.9;
  placements[2].pitch = 4.0 * std::numbers::pi / 180.0;
  for (int round = 0; round < 2; ++round) {
    for (const PanelCount count : {PanelCount{12, 20}, PanelCount{16, 24}}) {
      for (const Placement& at : placements) {
        Vehicle placed = v;
        placed.nt = count.around;
        placed.nx = count.along;
        placed.placement = at;
        const Mesh want = panelize(placed, profile);
        const Mesh got = meshes(count, at);
        ASSERT_EQ(got.size(), want.size());
        EXPECT_EQ(got.wall_height(), want.wall_height());
        for (int i = 0; i < want.size(); ++i) {
          const Panel &g = got.panel(i), &w = want.panel(i);
          for (int c = 0; c < 4; ++c) EXPECT_EQ(g.corners[c], w.corners[c]) << i;
          EXPECT_EQ(g.centroid, w.centroid) << i;
          EXPECT_EQ(g.normal, w.normal) << i;
          EXPECT_EQ(g.area, w.area) << i;
          EXPECT_EQ(g.surface_area, w.surface_area) << i;
          EXPECT_EQ(g.surface_vector, w.surface_vector) << i;
          EXPECT_EQ(g.surface_moment, w.surface_moment) << i;
        }
      }
    }
  }
}

TEST(SweepReuse, EveryCaseEqualsTheFullDensePathFromScratch) {
  const Vehicle v = spheroid();
  const Profile profile(v);
  const MeshForCase mesh_for = sweep_meshes(v, profile);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = true;  // the added mass too, so that all seven right-hand sides are checked
  const auto cases = sweep_grid({0.0, 4.0, -6.0}, {0.1, 0.3, 1.0});
  const auto rows = sweep(cases, mesh_for, flow_for(v), o);
  ASSERT_EQ(rows.size(), cases.size());
  PredictOptions exact = o;
  exact.mirror_symmetry = false;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    // Every case after the first is a rigid motion of the first mesh (pitch and height only).
    EXPECT_EQ(rows[c].body_block_reused, c > 0) << c;
    const Prediction ref = predict(mesh_for(cases[c]), flow_for(v), exact);
    // 1e-9 relative to |Cs| + |Cm|: the kept block is the same numbers to rounding (~1e-14).
    const double scale = std::abs(ref.coefficients.cs) + std::abs(ref.coefficients.cm);
    EXPECT_NEAR(rows[c].coefficients.cs, ref.coefficients.cs, 1e-9 * scale) << c;
    EXPECT_NEAR(rows[c].coefficients.cm, ref.coefficients.cm, 1e-9 * scale) << c;
    EXPECT_NEAR(rows[c].coefficients.cx, ref.coefficients.cx, 1e-9 * scale) << c;
  }
}

TEST(SweepReuse, AMeshThatIsNotARigidMotionGetsItsOwnBlocksAndTheRightAnswer) {
  // A mesher that changes the body with the case (here its length), and one that changes the
  // panel count: neither may reuse the kept blocks.
  const Profile base(spheroid());
  PredictOptions o;
  o.reference = reference_for(base);
  o.added_mass = false;
  const MeshForCase stretched = [](const SweepCase& c) {
    Vehicle v = spheroid();
    v.shape = Spheroid{6.0 + c.gap_over_d, 1.0};
    v.placement.gap_over_d = c.gap_over_d;
    return panelize(v, Profile(v));
  };
  const MeshForCase refined = [](const SweepCase& c) {
    Vehicle v = spheroid();
    v.nx = c.gap_over_d < 0.2 ? 20 : 24;
    v.placement.gap_over_d = c.gap_over_d;
    return panelize(v, Profile(v));
  };
  for (const MeshForCase& mesh_for : {stretched, refined}) {
    const auto cases = sweep_grid({0.0}, {0.1, 0.3});
    const auto rows = sweep(cases, mesh_for, Flow{}, o);
    EXPECT_FALSE(rows[1].body_block_reused);
    const Prediction ref = predict(mesh_for(cases[1]), Flow{}, o);
    EXPECT_NEAR(rows[1].coefficients.cs, ref.coefficients.cs, 1e-9 * ref.coefficients.cs);
  }
}

}  // namespace
}  // namespace tl::model
