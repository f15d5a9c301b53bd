// A synthetic balance for the calibration tests: a known C, Table 5.2 loads, seeded noise.
#pragma once

#include <Eigen/LU>
#include <random>

#include "calibration/calibration_file.hpp"
#include "calibration/load_case.hpp"
#include "calibration/schedule.hpp"

namespace tl::calibration::testing {

// A plausible C (lb/V, lb·in/V): each row dominated by the cells the thesis names, with a few
// percent of misalignment elsewhere. Fixed numbers, so every test sees the same balance.
inline Matrix6 known_C() {
  Matrix6 C;
  C << -0.11, -0.23, 20.0, -0.025, -0.034, -0.010,  //
      10.0, 9.97, 0.029, 0.022, 0.0092, 0.034,      //
      0.067, -0.22, 0.27, 5.0, 5.0, 5.0,            //
      -0.027, -0.011, 0.11, -0.004, 21.6, -21.7,    //
      -0.29, -0.89, -40.0, -25.0, 12.5, 12.5,       //
      40.0, -40.0, -0.051, 0.095, 0.12, -0.15;
  return C;
}

// Table 5.2 on dynamometer axes, three weights per sequence (lb, in).
inline Schedule table_5_2() {
  Schedule s;
  auto add = [&](const char* name, Eigen::Vector3d d, Eigen::Vector3d r, std::vector<double> w) {
    s.sequences.push_back({name, d, r, w, {}});
  };
  add("1", {1, 0, 0}, {0, 0, 0}, {5, 10, 20});
  add("2", {0, 1, 0}, {0, 0, 0}, {5, 10, 20});
  add("3", {0, 0, -1}, {0, 0, 0}, {5, 10, 20});
  add("4", {1, 0, 0}, {0, 0, 8}, {5, 10, 15});
  add("5", {1, 0, 0}, {0, -6, 0}, {5, 10, 15});
  add("6", {0, 1, 0}, {0, 0, -8}, {5, 10, 15});
  add("7", {0, 1, 0}, {6, 0, 0}, {5, 10, 15});
  add("8", {0, 0, -1}, {0, 6, 0}, {5, 10, 15});
  add("9", {0, 0, -1}, {-6, 0, 0}, {5, 10, 15});
  return s;
}

// Exact readings l = C⁻¹ f for each planned case.
inline LoadCases exact_cases(const Schedule& s, const Matrix6& C) {
  LoadCases cases = planned_cases(s);
  const Matrix6 K = C.inverse();
  for (auto& c : cases) c.readings = K * c.applied;
  return cases;
}

// The same cases with Gaussian noise of `sigma` on every applied-load component (the regression
// model f = C l + e of the least-squares formulae) and `sigma_v` volts on every reading.
inline LoadCases noisy_cases(LoadCases cases, std::mt19937_64& rng, double sigma,
                             double sigma_v = 0) {
  std::normal_distribution<double> n(0.0, 1.0);
  for (auto& c : cases)
    for (int j = 0; j < 6; ++j) {
      c.applied(j) += sigma * n(rng);
      c.readings(j) += sigma_v * n(rng);
    }
  return cases;
}

// The calibration file of the Table 5.2 schedule on the known balance with 0.02 lb of noise.
inline CalibrationFile sample_calibration_file() {
  std::mt19937_64 rng(1);
  return make_calibration_file(noisy_cases(exact_cases(table_5_2(), known_C()), rng, 0.02),
                               LoadUnits{"lb", "in"}, "synthetic");
}

}  // namespace tl::calibration::testing
