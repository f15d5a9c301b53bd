// Values and uncertainties appear with the digits the uncertainty justifies.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/number_format.hpp"

namespace tl {
namespace {

TEST(FormatWithUncertainty, RoundsUToTwoDigitsAndTheValueToTheSamePlace) {
  EXPECT_EQ(format_pm(0.51234, 0.01234), "0.512 ± 0.012");
  EXPECT_EQ(format_pm(-0.0421, 0.00095), "-0.04210 ± 0.00095");
  EXPECT_EQ(format_pm(12.345, 1.5), "12.3 ± 1.5");
  EXPECT_EQ(format_pm(123.4, 15.0), "123 ± 15");
}

TEST(FormatWithUncertainty, NeverPrintsMinusZero) {
  EXPECT_EQ(format_pm(-0.00001, 0.01), "0.000 ± 0.010");
}

TEST(FormatWithUncertainty, FallsBackToPlainDigitsWithoutAnUncertainty) {
  EXPECT_EQ(format_pm(0.123456, 0.0), "0.1235");
  EXPECT_EQ(format_pm(0.123456, std::nan("")), "0.1235");
  EXPECT_EQ(format_pm(std::nan(""), 0.1), "—");
}

TEST(FormatLike, GivesAPredictionTheDigitsOfTheMeasurementBesideIt) {
  EXPECT_EQ(format_like(0.75, 0.010), "0.750");
  EXPECT_EQ(format_like(-0.0285714, 0.0020), "-0.0286");
  EXPECT_EQ(format_like(0.123456, 0.0), "0.1235");
}

// The command line's columns: never fewer than the decimals asked for, more where u needs them.
TEST(FormatWithUncertainty, KeepsAMinimumNumberOfDecimals) {
  EXPECT_EQ(format_pm(0.16519, 0.00171, 4), "0.1652 ± 0.0017");
  EXPECT_EQ(format_pm(-0.012543, 0.000131, 4), "-0.01254 ± 0.00013");
  EXPECT_EQ(format_pm(0.51234, 0.01234, 4), "0.5123 ± 0.0123");
  EXPECT_EQ(format_pm(12.345, 1.5, 4), "12.3450 ± 1.5000");
  EXPECT_EQ(format_pm(-0.00001, 0.001, 4), "0.0000 ± 0.0010");
  EXPECT_EQ(format_like(-0.012543, 0.000131, 4), "-0.01254");
}

TEST(FormatWithUncertainty, WithoutAnUncertaintyKeepsTheMinimumDecimals) {
  EXPECT_EQ(format_pm(0.123456, 0.0, 4), "0.1235");
  EXPECT_EQ(format_pm(0.5, std::nan(""), 4), "0.5000");
  EXPECT_EQ(format_pm(std::nan(""), 0.1, 4), "—");
}

TEST(FormatWithUncertainty, GoesScientificBeyondTwelveDecimals) {
  EXPECT_EQ(format_pm(1.234e-15, 3.2e-16), "1.23e-15 ± 3.2e-16");
  EXPECT_EQ(format_pm(0.5, 2e-11), "0.500000000000 ± 0.000000000020");
}

TEST(FormatNumber, FixedSignificantAndPolynomialTerms) {
  EXPECT_EQ(format_fixed(0.0198, 3), "0.020");
  EXPECT_EQ(format_fixed(-12.5, 0), "-12");
  EXPECT_EQ(format_significant(0.15, 6), "0.15");
  EXPECT_EQ(format_significant(1e-7, 6), "1e-07");
  EXPECT_EQ(short_number(1234.5678), "1234.57");
  EXPECT_EQ(format_significant_or_dash(0.2, 3), "0.2");
  EXPECT_EQ(format_significant_or_dash(std::nan(""), 3), "—");
  EXPECT_EQ(format_term(-0.0198, 4), "- 0.0198");
  EXPECT_EQ(format_term(0.0198, 4), "+ 0.0198");
  // 3.5 in and 20 ft/s given in SI come back in the unit, with its name.
  EXPECT_EQ(format_in(3.5 * 0.0254, *units::find_unit(units::Quantity::Length, "in")), "3.50 in");
  EXPECT_EQ(format_in(6.096, *units::find_unit(units::Quantity::Speed, "ft/s")), "20.00 ft/s");
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// Export tables are read back by programs: the text must give back the very same double.
TEST(FormatRoundTrip, IsTheShortestTextThatReadsBackExactly) {
  EXPECT_EQ(format_round_trip(0.15), "0.15");
  EXPECT_EQ(format_round_trip(-2.5e-7), "-2.5e-07");
  for (double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -0.16514603827873434, 5e-324})
    EXPECT_EQ(std::strtod(format_round_trip(v).c_str(), nullptr), v) << format_round_trip(v);
}

}  // namespace
}  // namespace tl
