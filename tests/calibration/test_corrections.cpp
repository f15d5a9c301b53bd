// Shaft pressure (worked example) and the window-deflection fit.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "calibration/corrections.hpp"
#include "common/error.hpp"

namespace tl::calibration {
namespace {

using ::testing::HasSubstr;

TEST(ShaftPressure, ThesisExampleAt24FtPerSecond) {
  // §5.12: at 24 ft/s, h − h0 ≈ −85 in of water. By hand: ΔP = 998.2 kg/m³ · 9.80665 m/s² ·
  // (−85 · 0.0254 m) = −21 134.4 Pa (−3.07 psi).
  const double dp = shaft_pressure_change(Manometer{}, -85.0, 0.0);
  EXPECT_NEAR(dp, -21134.4467, 1e-3);
  EXPECT_DOUBLE_EQ(shaft_pressure_change(Manometer{}, 10.0, 95.0), dp);  // only h − h0 counts
  // On the 1-1/2 in shaft (A = π·0.01905² = 1.14009e-3 m²) the balance sees +24.095 N
  // (5.417 lb) along +z, away from the wall: the end face's push towards the wall has dropped.
  const Load6 f = shaft_pressure_load(dp, 0.75 * 0.0254);
  EXPECT_NEAR(f(2), 24.0952, 1e-4);
  EXPECT_EQ(f.norm(), std::abs(f(2)));  // along the shaft axis only, no moment
}

TEST(ShaftPressure, ManometerFluidAndUnitAreHonoured) {
  // Mercury (13 534 kg/m³) read in millimetres: 100 mm ⇒ 13 534 · 9.80665 · 0.1 Pa.
  const Manometer hg{13534.0, 1e-3, 9.80665};
  EXPECT_NEAR(shaft_pressure_change(hg, 100.0, 0.0), 13534.0 * 9.80665 * 0.1, 1e-9);
}

TEST(WindowDeflection, AnExactQuadraticIsRecovered) {
  // The curve of Figure 5.6 with its coefficient read as −2.24e-4 (the printed "−224" lost its
  // exponent), on 8 speeds.
  std::vector<double> u, y;
  for (double s = 2; s <= 30; s += 4)
    u.push_back(s), y.push_back(-2.24e-4 * s * s - 0.0235 * s + 0.0975);
  const auto fit = fit_window_deflection(u, y);
  EXPECT_NEAR(fit.a, -2.24e-4, 1e-14);
  EXPECT_NEAR(fit.b, -0.0235, 1e-13);
  EXPECT_NEAR(fit.c, 0.0975, 1e-12);
  EXPECT_LT(fit.residual_rms, 1e-13);
  EXPECT_EQ(fit.speeds, u);  // the data is kept with the fit
  EXPECT_NEAR(fit(10.0), -2.24e-2 - 0.235 + 0.0975, 1e-12);
}

TEST(WindowDeflection, CovarianceMatchesMonteCarloSpread) {
  const std::vector<double> u = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const double sigma = 0.05;
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0, sigma);
  const int M = 3000;
  double sum = 0, sum2 = 0, cov_aa = 0;
  for (int m = 0; m < M; ++m) {
    std::vector<double> y;
    for (double s : u) y.push_back(0.01 * s * s - 0.1 * s + 0.3 + n(rng));
    const auto fit = fit_window_deflection(u, y);
    sum += fit(8.5), sum2 += fit(8.5) * fit(8.5);
    cov_aa += fit.sigma(8.5) * fit.sigma(8.5);
  }
  const double sd = std::sqrt((sum2 - sum * sum / M) / (M - 1));
  // Relative standard error of a sample sd over 3000 draws: 1.3 %; 5 % is ~4 of them.
  EXPECT_NEAR(std::sqrt(cov_aa / M) / sd, 1.0, 0.05);
}

TEST(WindowDeflection, RefusesFewerThanThreeDistinctSpeeds) {
  try {
    fit_window_deflection({5, 5, 10, 10, 10}, {1, 1.1, 2, 2.1, 2});
    FAIL() << "accepted two speeds";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("at least 3 distinct tunnel speeds, got 2"));
  }
  EXPECT_THROW(fit_window_deflection({1, 2, 3}, {1, 2}), InputError);
  EXPECT_THROW(fit_window_deflection({1, 2, NAN}, {1, 2, 3}), InputError);
}

// The zero line between an opening and a closing zero reading. The bound is checked against the
// two extreme drifts a rate limit R allows through both readings, written out independently:
// the highest, min(z0 + R t, z1 + R (T − t)), and the lowest, max(z0 − R t, z1 − R (T − t)).
TEST(ZeroLine, IsTheStraightLineInTimeAndBoundsEveryDriftWithinTheRate) {
  ZeroReading opening, closing;
  opening.volts << 0.10, -0.20, 0.30, 0.0, 0.05, -0.05;
  closing.volts = opening.volts + (Load6() << 2e-3, -1e-3, 0.0, 5e-4, -4e-3, 1e-5).finished();
  opening.sem.setConstant(3e-4);
  closing.sem.setConstant(4e-4);
  const double T = 40.0, r = 5e-6;

  const ZeroLine at_open = zero_between(opening, closing, 0.0, T, r);
  const ZeroLine at_close = zero_between(opening, closing, T, T, r);
  EXPECT_TRUE(at_open.volts.isApprox(opening.volts, 1e-15));
  EXPECT_TRUE(at_close.volts.isApprox(closing.volts, 1e-15));
  EXPECT_TRUE(at_open.sem.isApprox(opening.sem, 1e-15));
  EXPECT_NEAR(at_open.departure_bound.maxCoeff(), 0.0, 1e-18);  // the zero is known there
  EXPECT_NEAR(at_close.departure_bound.maxCoeff(), 0.0, 1e-18);

  for (double t : {3.0, 10.0, 20.0, 31.0}) {
    const ZeroLine line = zero_between(opening, closing, t, T, r);
    // Half-way the line is the mean of the two, with half the root sum square of their errors.
    for (int k = 0; k < 6; ++k) {
      const double z0 = opening.volts(k), z1 = closing.volts(k);
      const double s = (z1 - z0) / T;
      EXPECT_NEAR(line.volts(k), z0 + s * t, 1e-15);
      EXPECT_NEAR(line.sem(k), std::hypot((1 - t / T) * 3e-4, t / T * 4e-4), 1e-18);
      const double R = r + std::abs(s);
      const double highest = std::min(z0 + R * t, z1 + R * (T - t));
      const double lowest = std::max(z0 - R * t, z1 - R * (T - t));
      const double bound = std::max(highest - line.volts(k), line.volts(k) - lowest);
      EXPECT_NEAR(line.departure_bound(k), bound, 1e-15) << "channel " << k << " at " << t << " s";
    }
  }
  // A still zero: the rig's bound, r·t from the nearer reading (half-way r·T/2).
  const ZeroLine still = zero_between(opening, opening, T / 2, T, r);
  EXPECT_NEAR(still.departure_bound(0), r * T / 2, 1e-18);
  EXPECT_THROW(zero_between(opening, closing, 1.0, 0.0, r), InputError);  // closing not after
}

}  // namespace
}  // namespace tl::calibration
