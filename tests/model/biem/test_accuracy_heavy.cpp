// Heavy: the panelizer's predictions against the independent references, at <= 5000 panels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/reference/lamb.hpp"
#include "tests/model/reference/sphere_wall.hpp"
#include "tests/model/reference/spheroid_values.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

struct Solved {
  Prediction p;
  double volume = 0.0;
};

// A spheroid of diameter 1 and length L/D (a sphere at 1), pivot at its centre, as a user's
// file would give it, through the real panelizer and predict().
Solved run(double l_over_d, int nt, int nx, double gap, double pitch_deg) {
  Vehicle v;
  v.shape = Spheroid{l_over_d, 1.0};
  v.pivot = Vector3d(l_over_d / 2, 0.0, 0.0);
  v.nt = nt;
  v.nx = nx;
  if (gap > 0) v.placement.gap_over_d = gap;
  v.placement.pitch = pitch_deg * kPi / 180.0;
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  return {predict(panelize(v, profile), flow_for(v), o), profile.volume()};
}

// The sphere at 48 x 48 = 2304 panels against the image series. Measured: Cs −0.17 % (gap/D
// 0.05), −0.13 % (0.1), −0.08 % (0.5) over the true patches (−0.08, −0.04, +0.01 % with the
// flat-normal weights); the goals are 0.5 % (gap/D >= 0.1) and 2 % (0.05). The added
// mass parallel to the wall: +0.04 … +0.06 % against the goal of 0.2 % (+0.09 … +0.11 % with the
// flat-normal weights, +0.4 % with the centroids on the surface, −0.46 % on the inscribed mesh).
TEST(AccuracyHeavy, SphereNearTheWallAgainstTheImageSeries) {
  for (double gap : {0.05, 0.1, 0.5}) {
    const reference::SphereNearWall exact(gap);
    const Solved r = run(1.0, 48, 48, gap, 0.0);
    const double cs = r.p.coefficients.cs / exact.cs() - 1.0;
    const double m = r.p.added_mass(0, 0) / (0.5 * 1000.0 * r.volume) / exact.parallel_added_mass() - 1.0;
    std::printf("sphere 48x48 gap/D %.2f: Cs %.6f (series %.6f, %+.3f %%), surge m %+.3f %%\n", gap,
                r.p.coefficients.cs, exact.cs(), 100 * cs, 100 * m);
    EXPECT_LT(std::abs(cs), gap < 0.1 ? 0.02 : 0.005);
    EXPECT_LT(std::abs(m), 0.002);
  }
}

// Unbounded L/D 6 at 40 x 80 = 3200 panels: k1, k2 against Lamb (goal 0.5 %; measured −0.07 %
// and +0.16 %), and the Munk moment at 5° (goal 0.5 %; measured −0.06 %, was +0.96 %).
TEST(AccuracyHeavy, SpheroidAddedMassAndMunkMomentAgainstLamb) {
  const reference::Lamb k = reference::lamb_coefficients(3.0, 0.5);
  const Solved flat = run(6.0, 40, 80, 0.0, 0.0);
  const double rho_v = 1000.0 * flat.volume;
  const double k1 = flat.p.added_mass(0, 0) / rho_v / k.k1 - 1.0;
  const double k2 = flat.p.added_mass(2, 2) / rho_v / k.k2 - 1.0;
  const Solved pitched = run(6.0, 40, 80, 0.0, 5.0);
  const double munk = reference::munk_moment(3.0, 0.5, 5.0 * kPi / 180.0, 1.0, 1000.0);
  const double cm = pitched.p.moment.y() / munk - 1.0;
  std::printf("L/D 6 40x80: k1 %+.3f %%, k2 %+.3f %%, Munk moment at 5 deg %+.3f %%\n", 100 * k1,
              100 * k2, 100 * cm);
  EXPECT_LT(std::abs(k1), 0.005);
  EXPECT_LT(std::abs(k2), 0.005);
  EXPECT_LT(std::abs(cm), 0.005);
}

// The spheroids near the wall at 40 x 80 (L/D 6) and 40 x 100 (L/D 8) against the MFS, at the
// issue's goals: Cs within 0.5 % for gap/D >= 0.1 and 2 % at 0.05, Cm within 0.5 %. Measured:
// −0.06 … +0.01 % in Cs for every case, −0.05 % in Cm at ±5° (+0.03 … +0.11 % and +0.06 % with
// the flat-normal weights; −1.5 … −1.8 % in Cs and +0.7 % in Cm with the 3 x 3 least-squares
// gradient and the centroids on the surface).
TEST(AccuracyHeavy, SpheroidsNearTheWallAgainstTheMfs) {
  for (const reference::SpheroidNearWall& c : reference::kSpheroidNearWall) {
    if (c.gap_over_d < 0.1 && c.l_over_d == 8) continue;  // the slowest case; L/D 6 covers it
    const int nx = c.l_over_d == 6 ? 80 : 100;
    const Solved r = run(c.l_over_d, 40, nx, c.gap_over_d, c.pitch_deg);
    const double cs = r.p.coefficients.cs / c.cs - 1.0;
    std::printf("L/D %.0f 40x%d gap/D %.2f pitch %+.0f: Cs %.5f (MFS %.5f, %+.2f %%) Cm %+.5f (MFS %+.5f)\n",
                c.l_over_d, nx, c.gap_over_d, c.pitch_deg, r.p.coefficients.cs, c.cs, 100 * cs,
                r.p.coefficients.cm, c.cm);
    EXPECT_LT(std::abs(cs), c.gap_over_d < 0.1 ? 0.02 : 0.005);
    if (c.cm != 0.0) {
      EXPECT_LT(std::abs(r.p.coefficients.cm / c.cm - 1.0), 0.005);
    }
  }
}

}  // namespace
}  // namespace tl::model
