// The errors of the panels around and along add: what the estimate's split rests on (heavy, ~1 min).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "tests/model/prediction/reference_cases.hpp"

namespace tl::model::testing {
namespace {

// The value of a case's quantity on one mesh, solved alone.
double value_at(const ReferenceCase& c, PanelCount n) {
  const Profile profile(c.vehicle);
  PredictOptions options;
  options.reference = reference_for(profile);
  Vehicle v = c.vehicle;
  v.nt = n.around;
  v.nx = n.along;
  const Prediction p = predict(panelize(v, profile), flow_for(v), options);
  return c.quantity(p.coefficients, p.added_mass);
}

// predict_with_error() refines around and along apart and adds the two parts: the error of a
// mesh coarser both ways must then be the sum of the two one-way errors. Checked where the
// parts are of opposite sign (the sphere's Cs, the Munk moment) and where one is not yet
// converging at one order (the spheroid's Cs around, near the wall): the mixed term
// f(a, b) − f(a, M) − f(N, b) + f(N, M) is at most a tenth of the two one-way changes at the
// estimate's own ratios (measured ≤ 2.8 % on these four, 0.3–0.8 % at the smallest ratios,
// since the loads integrate over the true patches; ≤ 5.4 % on the 36 cases with the earlier
// weights), so it stays inside the quarter of each part that the estimate adds as its margin. Prints every level, the diagnosis
// docs/biem.md quotes.
TEST(ErrorPartsHeavy, AroundAndAlongAdd) {
  const ErrorEstimateOptions o;
  for (const ReferenceCase& c : {sphere_wall_case(0.1, 24, 24), sphere_wall_case(1.0, 24, 24),
                                 munk_case(6.0, 24, 48, 5.0),
                                 spheroid_wall_case(6.0, 0.1, 0.0, false, 32, 64)}) {
    const PanelCount finest{c.vehicle.nt, c.vehicle.nx};
    const double f0 = value_at(c, finest);
    std::printf("%s: finest %.8f, error %+.3f %%\n", c.name.c_str(), f0,
                100.0 * (f0 - c.exact) / std::abs(c.exact));
    const std::vector<PanelCount> meshes = nested_counts(finest, o);
    ASSERT_EQ(meshes.size(), 5u) << c.name;
    std::vector<double> f{f0};
    for (std::size_t k = 1; k < meshes.size(); ++k) {
      f.push_back(value_at(c, meshes[k]));
      std::printf("  %3dx%-3d %.8f (%+.3f %% of exact)\n", meshes[k].around, meshes[k].along, f[k],
                  100.0 * (f[k] - c.exact) / std::abs(c.exact));
    }
    for (int a : {1, 2})      // meshes[1..2]: around
      for (int b : {3, 4}) {  // meshes[3..4]: along
        const PanelCount both{meshes[a].around, meshes[b].along};
        const double mixed = value_at(c, both) - f[a] - f[b] + f0;
        const double apart = std::abs(f[a] - f0) + std::abs(f[b] - f0);
        std::printf("  %3dx%-3d mixed term %.2e = %.3f of the one-way changes\n", both.around,
                    both.along, mixed, std::abs(mixed) / apart);
        EXPECT_LE(std::abs(mixed), 0.1 * apart) << c.name << " at " << both.around << "x"
                                                << both.along;
      }
  }
}

}  // namespace
}  // namespace tl::model::testing
