// The discretization-error estimate's honesty over every reference case (heavy: ~12 s at rest).
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "tests/model/prediction/reference_cases.hpp"

namespace tl::model::testing {
namespace {

// The goal for the estimate: over all reference cases the true error lies inside it at
// least 90 % of the time, and it is not wider than about three times the true error. Missing
// estimates are counted apart (they are honest, not covered): at most one in five, and every
// case at 24 or more around must have one. The width is judged only where the true error is
// above the estimate's stated resolution (1e-4 relative), below which errors of the panels
// around and along may cancel and any estimate is "wide". Measured: 36 of 36 inside, 33 of the
// 34 judged within 3× (docs/biem.md prints the table; each case's `levels` line gives its five
// values, on which another rule can be judged without solving again).
TEST(DiscretizationErrorHeavy, IsHonestOverTheReferenceCases) {
  std::vector<ReferenceCase> cases;
  for (int n : {16, 24, 32}) {
    cases.push_back(added_mass_case(1.0, n, n, 0));
    cases.push_back(added_mass_case(1.0, n, n, 1));
  }
  for (double ld : {6.0, 8.0})
    for (int n : {24, 32}) {
      cases.push_back(added_mass_case(ld, n, 2 * n, 0));
      cases.push_back(added_mass_case(ld, n, 2 * n, 2));
      cases.push_back(munk_case(ld, n, 2 * n, 5.0));
    }
  for (double gap : {0.05, 0.1, 0.2, 0.5, 1.0})
    for (int n : {24, 32}) cases.push_back(sphere_wall_case(gap, n, n));
  for (double ld : {6.0, 8.0})
    for (double gap : {0.1, 0.5}) cases.push_back(spheroid_wall_case(ld, gap, 0.0, false, 32, 64));
  for (double pitch : {-5.0, 5.0}) {
    cases.push_back(spheroid_wall_case(6.0, 0.2, pitch, false, 32, 64));
    cases.push_back(spheroid_wall_case(6.0, 0.2, pitch, true, 32, 64));
  }

  int given = 0, inside = 0, judged_width = 0, narrow = 0, missing = 0;
  for (const ReferenceCase& c : cases) {
    const Judged j = judge(c);
    if (!j.error) {
      ++missing;
      EXPECT_LT(c.vehicle.nt, 24) << j.name << ": missing at a fine mesh: " << j.why;
      continue;
    }
    ++given;
    inside += j.inside();
    if (std::abs(j.value - j.exact) > 1e-4 * std::abs(j.exact)) {
      ++judged_width;
      narrow += j.width() <= 3.0;
    }
  }
  std::printf("%d cases: %d estimates, %d inside (%.0f %%), %d of %d judged no wider than 3x; "
              "%d missing\n",
              static_cast<int>(cases.size()), given, inside, 100.0 * inside / given, narrow,
              judged_width, missing);
  EXPECT_GE(inside, 0.9 * given);
  EXPECT_GE(narrow, 0.9 * judged_width);
  EXPECT_LE(missing, static_cast<int>(cases.size()) / 5);
}

}  // namespace
}  // namespace tl::model::testing
