// What the mock tunnel's tests share: a known load, a quiet rig, the volts it should read and the
// tolerance on a mean of noisy samples.
#pragma once

#include <Eigen/LU>
#include <cmath>
#include <cstddef>

#include "daq/mock_tunnel.hpp"

namespace tl::daq {

// A load on all six components (N, N·m).
inline const Load6 kLoad = (Load6() << 10.0, -5.0, 20.0, 0.5, -0.8, 0.3).finished();

// A rig with only Gaussian noise and quantization: no drift, no hum, no shaft, no window.
inline MockConfig quiet_rig(int bits = 12) {
  MockConfig c;
  c.seed = 42;
  c.bits = bits;
  c.drift_v_per_s.setZero();
  c.hum_v = 0.0;
  c.pressure_coefficient = 0.0;
  c.window_a = c.window_b = c.window_c = 0.0;
  return c;
}

// The tolerance on a mean of N samples: 5 σ/√N for the noise (a 5-sigma bound: false alarms one
// in 1.7 million per channel) plus half an LSB for quantization, which the noise does not fully
// dither away when σ is comparable with one LSB.
inline double mean_tolerance(double sigma, std::size_t n, int bits, double span = 20.0) {
  const double lsb = span / (std::pow(2.0, bits) - 1.0);
  return 5.0 * sigma / std::sqrt(static_cast<double>(n)) + 0.5 * lsb;
}

inline Load6 expected_volts(const MockConfig& c, const Load6& f) {
  return c.c_true.fullPivLu().solve(f) + c.zero_offset_v;
}

}  // namespace tl::daq
