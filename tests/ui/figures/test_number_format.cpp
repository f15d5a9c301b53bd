// Values and uncertainties appear with the digits the uncertainty justifies.
#include <gtest/gtest.h>

#include <cmath>

#include "ui/figures/number_format.hpp"

namespace tl::ui {
namespace {

TEST(FormatWithUncertainty, RoundsUToTwoDigitsAndTheValueToTheSamePlace) {
  EXPECT_EQ(format_with_uncertainty(0.51234, 0.01234), "0.512 ± 0.012");
  EXPECT_EQ(format_with_uncertainty(-0.0421, 0.00095), "-0.04210 ± 0.00095");
  EXPECT_EQ(format_with_uncertainty(12.345, 1.5), "12.3 ± 1.5");
  EXPECT_EQ(format_with_uncertainty(123.4, 15.0), "123 ± 15");
}

TEST(FormatWithUncertainty, NeverPrintsMinusZero) {
  EXPECT_EQ(format_with_uncertainty(-0.00001, 0.01), "0.000 ± 0.010");
}

TEST(FormatWithUncertainty, FallsBackToPlainDigitsWithoutAnUncertainty) {
  EXPECT_EQ(format_with_uncertainty(0.123456, 0.0), "0.1235");
  EXPECT_EQ(format_with_uncertainty(0.123456, std::nan("")), "0.1235");
  EXPECT_EQ(format_with_uncertainty(std::nan(""), 0.1), "—");
}

TEST(FormatLike, GivesAPredictionTheDigitsOfTheMeasurementBesideIt) {
  EXPECT_EQ(format_like(0.75, 0.010), "0.750");
  EXPECT_EQ(format_like(-0.0285714, 0.0020), "-0.0286");
  EXPECT_EQ(format_like(0.123456, 0.0), "0.1235");
}

}  // namespace
}  // namespace tl::ui
