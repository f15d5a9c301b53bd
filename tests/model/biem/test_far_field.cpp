// The far-field expansion's effect on the answers: below 1e-4 relative on Cs, Cm and the added
// mass at the default ratio, for the cases where it is largest (close to the wall, pitched).
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <string>

#include "model/biem/far_field.hpp"
#include "model/biem/images.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/geometry_test_util.hpp"

namespace tl::model {
namespace {

struct Effect {
  double cs = 0, cm = 0, added_mass = 0;
};

// Relative changes of Cs, Cm (each relative to |Cs| + |Cm|, so that a Cm near zero by symmetry
// does not turn rounding into a large ratio) and of the added-mass matrix (Frobenius norm).
Effect far_field_effect(const Vehicle& v, double ratio) {
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.assembly.far_field_ratio = 0.0;
  const Prediction exact = predict(mesh, flow_for(v), o);
  o.assembly.far_field_ratio = ratio;
  const Prediction far = predict(mesh, flow_for(v), o);
  const double scale = std::abs(exact.coefficients.cs) + std::abs(exact.coefficients.cm);
  Effect e;
  e.cs = std::abs(far.coefficients.cs - exact.coefficients.cs) / scale;
  e.cm = std::abs(far.coefficients.cm - exact.coefficients.cm) / scale;
  e.added_mass = (far.added_mass - exact.added_mass).norm() / exact.added_mass.norm();
  return e;
}

Vehicle csdl(double gap_over_d, double pitch_deg) {
  Vehicle v = load_vehicle(std::string(TL_SOURCE_DIR) + "/examples/csdl666.inp");
  v.nt = 15;
  v.nx = 60;
  v.placement.wall_height.reset();
  v.placement.gap_over_d = gap_over_d;
  v.placement.pitch = pitch_deg * std::numbers::pi / 180.0;
  return v;
}

Vehicle sphere(int n, double gap_over_d) {
  Vehicle v = testing::spheroid(1.0, 1.0, n, n);  // pivot at the centre
  v.name = "sphere";
  v.placement.gap_over_d = gap_over_d;
  return v;
}

TEST(FarField, DefaultRatioChangesCsCmAndAddedMassByLessThanOneInTenThousand) {
  const double ratio = AssemblyOptions{}.far_field_ratio;
  ASSERT_GT(ratio, 0.0) << "the far field is on by default (docs/architecture.md item 4)";
  const struct {
    const char* name;
    Vehicle v;
  } cases[] = {{"CSDL 15x60 gap/D 0.05", csdl(0.05, 0.0)},
               {"CSDL 15x60 gap/D 0.2 pitch 8", csdl(0.2, 8.0)},
               {"sphere 30x30 gap/D 0.1", sphere(30, 0.1)}};
  for (const auto& c : cases) {
    const Effect e = far_field_effect(c.v, ratio);
    std::printf("%s, ratio %.1f: dCs %.2e dCm %.2e dm %.2e\n", c.name, ratio, e.cs, e.cm,
                e.added_mass);
    // The goal (issue 14): far below the discretization error (percent), under 1e-4.
    EXPECT_LT(e.cs, 1e-4) << c.name;
    EXPECT_LT(e.cm, 1e-4) << c.name;
    EXPECT_LT(e.added_mass, 1e-4) << c.name;
  }
}

TEST(FarField, EffectFallsAsTheRatioGrows) {
  // The expansion converges: doubling the ratio shrinks its effect on Cs by well over 4
  // ((1/2)³ per kernel, fewer panels approximated).
  const Vehicle v = csdl(0.1, 0.0);
  const Effect near = far_field_effect(v, 2.0), far = far_field_effect(v, 4.0);
  std::printf("CSDL gap/D 0.1: dCs %.2e at ratio 2, %.2e at ratio 4\n", near.cs, far.cs);
  EXPECT_GT(near.cs, 0.0);
  EXPECT_LT(far.cs, near.cs / 4.0);
}

TEST(FarField, VectorizedRowEqualsThePanelByPanelExpansion) {
  // The assembly's structure-of-arrays loop against influence_far() one panel at a time, for a
  // sphere's panels and their wall images, at centroids of the mesh and at points off it: the
  // same formula in another order of operations (and FMA on AVX2 machines), so they agree to a
  // few rounding errors of the largest term; 1e-13 of it is ~500 of them. The near test must be
  // influence_far's criterion exactly, since the caller replaces those pairs.
  const Vehicle v = sphere(20, 0.1);
  const Mesh mesh = panelize(v, Profile(v));
  const WallImages images(mesh);
  const double ratio = AssemblyOptions{}.far_field_ratio;
  for (const std::vector<FlatPanel>* set : {&mesh.flat_panels(), &images.panels()}) {
    const FarFieldPanels soa(*set, ratio);
    ASSERT_EQ(soa.size(), static_cast<int>(set->size()));
    std::vector<double> source(set->size()), dipole(set->size()), margin(set->size());
    int far_pairs = 0, near_pairs = 0;
    for (int i = 0; i < mesh.size(); i += 7) {
      for (const Eigen::Vector3d& p :
           {mesh.panel(i).centroid, Eigen::Vector3d(mesh.panel(i).centroid * 1.7)}) {
        soa.row(p, source.data(), dipole.data(), margin.data());
        for (std::size_t j = 0; j < set->size(); ++j) {
          const FlatPanel& f = (*set)[j];
          const bool near = (p - f.centroid).norm() <= ratio * f.radius;
          ASSERT_EQ(soa.near(p, static_cast<int>(j)), near) << "panel " << j;
          ASSERT_EQ(margin[j] <= 0.0, near) << "panel " << j;  // the row's margin says the same
          if (near) {
            ++near_pairs;
            continue;
          }
          ++far_pairs;
          const Influence one = influence_far(p, panel_multipole(f));
          const double scale = std::abs(one.source) + std::abs(one.dipole);
          ASSERT_NEAR(source[j], one.source, 1e-13 * scale) << "panel " << j;
          ASSERT_NEAR(dipole[j], one.dipole, 1e-13 * scale) << "panel " << j;
        }
      }
    }
    EXPECT_GT(near_pairs, 0);  // both kinds of pair were checked
    EXPECT_GT(far_pairs, near_pairs);
  }
}

}  // namespace
}  // namespace tl::model
