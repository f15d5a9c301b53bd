// The offsets spline: the thesis's end conditions, sqrt behaviour at a blunt end, no overshoot.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "model/io/inp_reader.hpp"
#include "model/geometry/offsets.hpp"

using namespace tl::model;

namespace {

OffsetSpline csdl_spline() {
  const Vehicle v =
      read_inp(TL_SOURCE_DIR "/examples/csdl666.inp", {"m", "kg/m3"});  // keep ft numbers
  const auto& o = std::get<Offsets>(v.shape);
  return OffsetSpline(o.x, o.r, o.bow, o.stern);
}

}  // namespace

TEST(OffsetSpline, CsdlVolumeIsThe331CubicFeetOfItsOffsets) {
  // The issue quotes about 331.2 ft^3 for the CSDL offsets' spline. The quadrature is exact to
  // rounding, so the only slack is the issue's own rounding to 0.1 ft^3.
  const OffsetSpline s = csdl_spline();
  EXPECT_NEAR(std::numbers::pi * s.integral_r2(), 331.2, 0.05);
}

TEST(OffsetSpline, IntegralMatchesAFineTrapezoidRule) {
  // Independent of the Gauss rule: a trapezoid sum in sqrt-stretched coordinates near the
  // blunt bow. 2e5 panels give about 1e-6 relative error.
  const OffsetSpline s = csdl_spline();
  const int n = 200000;
  double sum = 0.0;
  const double x0 = s.x_begin(), x1 = s.x_end();
  auto xof = [&](double t) { return x0 + (x1 - x0) * t * t; };  // dx = 2 (x1 - x0) t dt
  for (int i = 0; i < n; ++i) {
    const double ta = double(i) / n, tb = double(i + 1) / n;
    const double fa = std::pow(s(xof(ta)), 2) * 2 * (x1 - x0) * ta;
    const double fb = std::pow(s(xof(tb)), 2) * 2 * (x1 - x0) * tb;
    sum += 0.5 * (fa + fb) / n;
  }
  EXPECT_NEAR(sum / s.integral_r2(), 1.0, 1e-5);
}

TEST(OffsetSpline, PassesThroughEveryOffset) {
  const OffsetSpline s = csdl_spline();
  for (std::size_t i = 0; i < s.x().size(); ++i) {
    EXPECT_NEAR(s(s.x()[i]), s.r()[i], 1e-12) << "station " << i + 1;
  }
}

TEST(OffsetSpline, CsdlIsMonotoneBetweenStationsAndNeverNegativeOrAboveItsMaximum) {
  // The CSDL offsets rise to a flat run of 2.250009 ft and fall again: an unlimited cubic
  // spline overshoots next to the flat run. Between two stations r(x) must stay between their
  // radii (monotone data) and never exceed the largest offset.
  const OffsetSpline s = csdl_spline();
  const auto& x = s.x();
  const auto& r = s.r();
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double lo = std::min(r[i], r[i + 1]), hi = std::max(r[i], r[i + 1]);
    double prev = r[i];
    for (int k = 1; k <= 200; ++k) {
      const double v = s(x[i] + (x[i + 1] - x[i]) * k / 200.0);
      EXPECT_GE(v, lo - 1e-12) << "segment " << i + 1;
      EXPECT_LE(v, hi + 1e-12) << "segment " << i + 1;
      if (r[i + 1] >= r[i]) {
        EXPECT_GE(v, prev - 1e-12) << "segment " << i + 1;
      }
      if (r[i + 1] <= r[i]) {
        EXPECT_LE(v, prev + 1e-12) << "segment " << i + 1;
      }
      prev = v;
    }
  }
}

TEST(OffsetSpline, WiggleProneDataStaysMonotone) {
  // A step: flat, a sudden rise, flat. An interpolating C2 cubic rings on both sides of it.
  const OffsetSpline s({0, 1, 2, 3, 3.1, 4, 5, 6}, {0, 1, 1, 1, 2, 2, 2, 0},
                       EndCondition::vertical(), EndCondition::vertical());
  EXPECT_TRUE(s.limited());
  double prev = 0.0;
  for (int k = 0; k <= 5000; ++k) {
    const double x = 5.0 * k / 5000.0;  // rising part [0, 5]
    const double v = s(x);
    EXPECT_GE(v, prev - 1e-12) << "x = " << x;
    EXPECT_LE(v, 2.0 + 1e-12) << "x = " << x;
    EXPECT_GE(v, 0.0);
    prev = v;
  }
  for (int k = 0; k <= 1000; ++k) EXPECT_GE(s(5.0 + k / 1000.0), 0.0);
}

TEST(OffsetSpline, VerticalEndGrowsLikeTheSquareRootOfTheDistance) {
  // A semicircle of radius 1 has r = sqrt(2 s - s^2) ~ sqrt(2) sqrt(s) at both ends. The
  // spline's end segment is r0 + b s + c sqrt(s): r/sqrt(s) tends to c as s -> 0 and must be
  // finite and positive, and close to sqrt(2) for 41 offsets (3 % covers the fit of the first
  // segment, whose width is 1/20 of the diameter).
  std::vector<double> x, r;
  for (int i = 0; i <= 40; ++i) {
    const double xi = 2.0 * i / 40.0;
    x.push_back(xi);
    r.push_back(std::sqrt(std::max(0.0, 1.0 - (xi - 1) * (xi - 1))));
  }
  const OffsetSpline s(x, r, EndCondition::vertical(), EndCondition::vertical());
  for (double dist : {1e-4, 1e-6, 1e-8}) {
    EXPECT_NEAR(s(dist) / std::sqrt(dist), std::sqrt(2.0), 0.03 * std::sqrt(2.0)) << dist;
    EXPECT_NEAR(s(2.0 - dist) / std::sqrt(dist), std::sqrt(2.0), 0.03 * std::sqrt(2.0)) << dist;
  }
  // The ratio converges as s -> 0 (a sqrt law, not a power with another exponent).
  EXPECT_NEAR(s(1e-8) / 1e-4, s(1e-10) / 1e-5, 1e-3);
  EXPECT_TRUE(std::isinf(s.derivative(0.0)));
  // Everywhere else the circle is followed to within 1e-3 (h = 0.05, a smooth cubic fit).
  for (int k = 1; k < 400; ++k) {
    const double xi = 2.0 * k / 400;
    EXPECT_NEAR(s(xi), std::sqrt(1.0 - (xi - 1) * (xi - 1)), 2e-3) << xi;
  }
}

TEST(OffsetSpline, ExtrapolatedEndsReproduceACubicExactly) {
  // NCL = NCR = 1 extrapolates the second derivative linearly; a cubic's second derivative is
  // linear, so a monotone cubic must come back to rounding (the limiter has nothing to do).
  auto f = [](double x) { return 0.5 + x + 0.2 * x * x + 0.03 * x * x * x; };
  std::vector<double> x = {0, 0.3, 1.1, 1.7, 2.6, 3.0, 4.2};
  std::vector<double> r;
  for (double xi : x) r.push_back(f(xi));
  const OffsetSpline s(x, r, EndCondition::extrapolated(), EndCondition::extrapolated());
  EXPECT_FALSE(s.limited());
  for (int k = 0; k <= 420; ++k) EXPECT_NEAR(s(k / 100.0), f(k / 100.0), 1e-12);
}

TEST(OffsetSpline, SlopeEndsReproduceACubicWithTheRightSignConvention) {
  // NCL = NCR = 2: with the cubic's true end slopes the clamped spline reproduces it. The
  // angles follow the documented convention: positive when the radius grows into the body,
  // so the stern angle of a body still widening at its last station is negative.
  auto f = [](double x) { return 1.0 + 0.8 * x - 0.05 * x * x + 0.004 * x * x * x; };
  auto df = [](double x) { return 0.8 - 0.1 * x + 0.012 * x * x; };
  std::vector<double> x = {0, 0.5, 1.5, 2.0, 3.5, 5.0};
  std::vector<double> r;
  for (double xi : x) r.push_back(f(xi));
  const double bow = std::atan(df(0.0)) * 180 / std::numbers::pi;
  const double stern = -std::atan(df(5.0)) * 180 / std::numbers::pi;
  const OffsetSpline s(x, r, EndCondition::slope(bow), EndCondition::slope(stern));
  EXPECT_FALSE(s.limited());
  for (int k = 0; k <= 500; ++k) EXPECT_NEAR(s(k / 100.0), f(k / 100.0), 1e-12);
  EXPECT_NEAR(s.derivative(0.0), df(0.0), 1e-12);
  EXPECT_NEAR(s.derivative(5.0), df(5.0), 1e-12);
}

TEST(OffsetSpline, NaturalEndsReproduceAStraightLine) {
  // NCL = NCR = 0 sets r'' = 0 at the ends; a straight line has r'' = 0 everywhere.
  const OffsetSpline s({0, 1, 3, 4}, {1, 2, 4, 5}, EndCondition::natural(),
                       EndCondition::natural());
  for (int k = 0; k <= 40; ++k) EXPECT_NEAR(s(k / 10.0), 1.0 + k / 10.0, 1e-13);
}

TEST(OffsetSpline, RefusesBadOffsetsNamingTheField) {
  auto field_of = [](auto&& make) {
    try {
      make();
    } catch (const tl::InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  const auto v = EndCondition::vertical();
  EXPECT_EQ(field_of([&] { OffsetSpline({0, 1}, {0, 0}, v, v); }), "x");
  EXPECT_EQ(field_of([&] { OffsetSpline({0, 1, 1, 2}, {0, 1, 1, 0}, v, v); }), "x[3]");
  EXPECT_EQ(field_of([&] { OffsetSpline({0, 1, 2}, {0, -1, 0}, v, v); }), "r[2]");
  EXPECT_EQ(field_of([&] { OffsetSpline({0, 1, 2}, {0, NAN, 0}, v, v); }), "r[2]");
  EXPECT_EQ(field_of([&] { OffsetSpline({0, 1, 2}, {0, 1}, v, v); }), "r");
  EXPECT_EQ(field_of([&] {
              OffsetSpline({0, 1, 2}, {0, 1, 0}, EndCondition::extrapolated(), v);
            }),
            "x");
  EXPECT_EQ(field_of([&] {
              OffsetSpline({0, 1, 2}, {0, 1, 0}, EndCondition::slope(95), v);
            }),
            "bow_slope");
}
