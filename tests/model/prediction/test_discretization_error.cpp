// The discretization-error estimate: Richardson's rules on known sequences, and honesty on exact cases.
#include "model/prediction/discretization_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/model/prediction/reference_cases.hpp"

namespace tl::model {
namespace {

using testing::added_mass_case;
using testing::judge;
using testing::munk_case;

// Mesh sizes of three nested meshes 24x48, 16x32, 10x22 as predict_with_error takes them.
std::vector<double> sizes() {
  return {1.0 / std::sqrt(24.0 * 48), 1.0 / std::sqrt(16.0 * 32), 1.0 / std::sqrt(10.0 * 22)};
}

std::vector<double> sequence(double limit, double c, double p, const std::vector<double>& h) {
  std::vector<double> f;
  for (double x : h) f.push_back(limit + c * std::pow(x, p));
  return f;
}

TEST(RichardsonError, FindsTheOrderAndBoundsTheErrorOfASecondOrderSequence) {
  const auto h = sizes();
  const auto f = sequence(0.15, -40.0, 2.0, h);  // converging from below, as Cs does
  const ErrorEstimate e = richardson_error(f, h, {});
  ASSERT_TRUE(e.error) << e.why;
  ASSERT_TRUE(e.order);
  // Unequal ratios (1.50, 1.53): the fixed point of Celik's equation is the order exactly.
  EXPECT_NEAR(*e.order, 2.0, 1e-8);
  // An exact second-order sequence: the estimate is Roache's 1.25 times the true error.
  EXPECT_NEAR(*e.error / std::abs(f[0] - 0.15), 1.25, 1e-8);
}

TEST(RichardsonError, NeverTrustsAnOrderAboveTheFormalOneToShrinkTheEstimate) {
  const auto h = sizes();
  const auto f = sequence(1.0, 5e3, 3.5, h);
  const ErrorEstimate e = richardson_error(f, h, {});
  ASSERT_TRUE(e.error) << e.why;
  EXPECT_NEAR(*e.order, 3.5, 1e-6);  // reported as observed …
  // … but extrapolated with order 2: wider than the true error (the order-3.5 estimate would be
  // 1.25 times it), and so on the safe side.
  EXPECT_GT(*e.error, 1.5 * std::abs(f[0] - 1.0));
}

TEST(RichardsonError, IsMissingWhenTheMeshesOscillateDivergeOrShowAnInsaneOrder) {
  const auto h = sizes();
  const ErrorEstimate oscillating = richardson_error({0.150, 0.148, 0.151}, h, {});
  EXPECT_FALSE(oscillating.error);
  EXPECT_NE(oscillating.why.find("oscillate"), std::string::npos) << oscillating.why;
  const ErrorEstimate growing = richardson_error({0.150, 0.149, 0.1485}, h, {});
  EXPECT_FALSE(growing.error);
  EXPECT_NE(growing.why.find("does not shrink"), std::string::npos) << growing.why;
  const ErrorEstimate slow = richardson_error(sequence(1.0, 0.5, 0.5, h), h, {});  // order ½
  EXPECT_FALSE(slow.error);
  ASSERT_TRUE(slow.order);
  EXPECT_NEAR(*slow.order, 0.5, 1e-6);
  EXPECT_NE(slow.why.find("outside"), std::string::npos) << slow.why;
}

TEST(RichardsonError, TwoMeshesAssumeTheFormalOrderWithTheLargerFactor) {
  const std::vector<double> h{sizes()[0], sizes()[1]};
  const auto f = sequence(0.5, -10.0, 2.0, h);
  const ErrorEstimate e = richardson_error(f, h, {});
  ASSERT_TRUE(e.error);
  EXPECT_FALSE(e.order);  // nothing observed
  EXPECT_NEAR(*e.error / std::abs(f[0] - 0.5), 3.0, 1e-8);  // Roache's two-mesh factor 3
  EXPECT_FALSE(richardson_error({0.5}, {h[0]}, {}).error);  // one mesh: nothing to compare
}

TEST(RichardsonError, AQuantityConvergedToRoundOffHasARoundOffError) {
  // Cs of a body in unbounded fluid: zero by symmetry on every mesh, up to rounding.
  const ErrorEstimate e = richardson_error({1e-16, -2e-16, 3e-17}, sizes(), {});
  ASSERT_TRUE(e.error) << e.why;
  EXPECT_LT(*e.error, 1e-15);
}

TEST(NestedCounts, CoarsenBothWaysByAboutTheRatioKeepingEachCountsParity) {
  std::string why;
  const auto c = nested_counts({24, 48}, {}, &why);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].around, 16);
  EXPECT_EQ(c[1].along, 32);
  EXPECT_EQ(c[2].around, 10);  // 24 / 2.25 = 10.7: the nearest even count
  EXPECT_EQ(c[2].along, 22);   // 48 / 2.25 = 21.3: the nearest even count
  // The thesis's 15 around: odd counts stay odd (a panel, not a vertex, faces the wall), and
  // the third mesh (7 around) is below the minimum, so two meshes, with the reason.
  const auto thesis = nested_counts({15, 60}, {}, &why);
  ASSERT_EQ(thesis.size(), 2u);
  EXPECT_EQ(thesis[1].around, 11);
  EXPECT_NE(why.find("7x26"), std::string::npos) << why;
}

TEST(PredictWithError, ATooSmallMeshHasEveryErrorMissingAndSaysWhy) {
  const auto c = added_mass_case(1.0, 10, 10, 0);
  const testing::Judged j = judge(c);
  EXPECT_FALSE(j.error);
  EXPECT_NE(j.why.find("below the 8x8"), std::string::npos) << j.why;
  EXPECT_NE(j.method.find("no estimate"), std::string::npos) << j.method;
}

// Honesty on exact answers, small meshes (the heavy suite has the full set): the true error
// lies inside the estimate and the estimate is not wider than three times it. The meshes come
// from the product's panelizer, so a panelizer that changes its error keeps being judged.
TEST(PredictWithError, IsHonestForTheSphereAndTheMunkMoment) {
  for (const auto& c : {added_mass_case(1.0, 24, 24, 1), added_mass_case(1.0, 24, 24, 0),
                        munk_case(6.0, 24, 48, 5.0)}) {
    const testing::Judged j = judge(c);
    ASSERT_TRUE(j.error) << j.name << ": " << j.why;
    EXPECT_TRUE(j.inside()) << j.name;
    EXPECT_LE(j.width(), 3.0) << j.name;
  }
}

}  // namespace
}  // namespace tl::model
