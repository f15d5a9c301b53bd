// The mock tunnel: what rides on the signal besides the noise (drift, mains hum and its
// aliasing) and what the spare channels read.
#include <gtest/gtest.h>

#include <cmath>

#include "daq/mock_tunnel.hpp"
#include "tests/daq/mock_rig.hpp"

namespace tl::daq {
namespace {

TEST(MockTunnel, DriftShowsAsTheDriftRateTimesTheMeanSampleTime) {
  MockConfig cfg = quiet_rig(16);
  cfg.drift_v_per_s = Load6::Constant(1e-3);  // exaggerated: 1 mV/s
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  mock.advance(100.0);  // a hundred seconds after the zero reading
  mock.configure({});
  const Point p = mock.acquire();
  const Load6 base = expected_volts(cfg, kLoad);
  for (int k = 0; k < 6; ++k) {
    // Sample s of channel k is taken at 100 + s/100 + k·10 µs: the mean time is 100 + 2.495 s.
    const double t_mean = 100.0 + 499.0 / 2.0 / 100.0 + k * cfg.convert_interval_s;
    EXPECT_NEAR(p.stats[k].mean_v, base[k] + 1e-3 * t_mean,
                mean_tolerance(cfg.noise_v[k], 500, 16));
  }
  EXPECT_DOUBLE_EQ(mock.time_s(), 105.0);
}

TEST(MockTunnel, SixtyHertzHumAliasesAt100HzAndAveragesOutOverWholeAliasPeriods) {
  MockConfig cfg = quiet_rig(24);  // 24 bits: quantization (1.2 µV) far below the 1 mV hum
  cfg.noise_v.setZero();
  cfg.hum_v = 1e-3;
  cfg.hum_hz = 60.0;
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  mock.configure({});
  const Point p = mock.acquire();
  const Load6 want = expected_volts(cfg, kLoad);
  const double lsb = 20.0 / (std::pow(2.0, 24) - 1.0);
  for (int k = 0; k < 6; ++k) {
    // 60 Hz sampled at 100 Hz repeats every 5 scans (alias at 40 Hz): 500 scans hold 100 whole
    // alias periods, so the mean is the true value to within quantization.
    EXPECT_NEAR(p.stats[k].mean_v, want[k], lsb);
    // A sine's RMS is amplitude/√2, whatever the phase, when sampled at 5 evenly spaced phases
    // (times √(N/(N−1)) for the sample std). Quantization errors of at most half an LSB, repeated
    // with the same five phases, can move it by up to half an LSB.
    EXPECT_NEAR(p.stats[k].std_v, 1e-3 / std::sqrt(2.0) * std::sqrt(500.0 / 499.0), 0.5 * lsb);
    // The alias period: every fifth sample repeats.
    EXPECT_NEAR(p.volts_at(12, k), p.volts_at(17, k), 2 * lsb);
  }
}

TEST(MockTunnel, FiftyHertzHumAt100HzAlternatesScanToScan) {
  MockConfig cfg = quiet_rig(20);
  cfg.noise_v.setZero();
  cfg.hum_v = 1e-3;
  cfg.hum_hz = 50.0;
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  AcquisitionConfig a;
  a.scans = 100;
  mock.configure(a);
  const Point p = mock.acquire();
  const double lsb = 20.0 / (std::pow(2.0, 20) - 1.0);
  for (int k = 0; k < 6; ++k) {
    const double m = p.stats[k].mean_v;
    // Nyquist exactly: sin(π s + φ) = (−1)^s sin φ; deviations alternate in sign.
    EXPECT_NEAR(p.volts_at(10, k) - m, -(p.volts_at(11, k) - m), 3 * lsb);
  }
}

TEST(MockTunnel, SpareChannelsReadNoiseAroundZero) {
  const MockConfig cfg = quiet_rig(16);
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  AcquisitionConfig a;
  a.channels = {0, 1, 2, 3, 4, 5, 6, 7};
  mock.configure(a);
  const Point p = mock.acquire();
  ASSERT_EQ(p.stats.size(), 8u);
  EXPECT_NEAR(p.stats[6].mean_v, 0.0, mean_tolerance(cfg.spare_noise_v, 500, 16));
  EXPECT_NEAR(p.stats[7].mean_v, 0.0, mean_tolerance(cfg.spare_noise_v, 500, 16));
}

}  // namespace
}  // namespace tl::daq
