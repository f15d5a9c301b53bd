// The mock tunnel: a known load in, C_true⁻¹·f + offsets out, and each effect of the rig on its
// own.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stop_token>

#include "common/error.hpp"
#include "common/units.hpp"
#include "daq/mock_tunnel.hpp"

namespace tl::daq {
namespace {

const Load6 kLoad = (Load6() << 10.0, -5.0, 20.0, 0.5, -0.8, 0.3).finished();

// A rig with only Gaussian noise and quantization: no drift, no hum, no shaft, no window.
MockConfig quiet_rig(int bits = 12) {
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
double mean_tolerance(double sigma, std::size_t n, int bits, double span = 20.0) {
  const double lsb = span / (std::pow(2.0, bits) - 1.0);
  return 5.0 * sigma / std::sqrt(static_cast<double>(n)) + 0.5 * lsb;
}

Load6 expected_volts(const MockConfig& c, const Load6& f) {
  return c.c_true.fullPivLu().solve(f) + c.zero_offset_v;
}

TEST(MockTunnel, MeanVoltsAreTrueCalibrationInverseTimesLoadPlusOffsets) {
  for (const int bits : {12, 16}) {
    const MockConfig cfg = quiet_rig(bits);
    MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
    mock.configure({});  // the thesis's point: six channels, 100 Hz, 500 scans
    const Point p = mock.acquire();
    ASSERT_EQ(p.scans, 500u);
    const Load6 want = expected_volts(cfg, kLoad);
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(p.stats[k].mean_v, want[k], mean_tolerance(cfg.noise_v[k], 500, bits))
          << bits << " bits, channel " << k;
      // The scatter is the configured noise plus quantization noise (LSB²/12 in quadrature; only
      // approximate when σ < 1 LSB, as at 12 bits). Within 16 %: five times the 3.2 % standard
      // deviation of a standard deviation estimated from 500 samples.
      const double lsb = 20.0 / (std::pow(2.0, bits) - 1.0);
      const double scatter = std::sqrt(cfg.noise_v[k] * cfg.noise_v[k] + lsb * lsb / 12.0);
      EXPECT_NEAR(p.stats[k].std_v, scatter, 0.16 * scatter) << bits << " bits";
      EXPECT_EQ(p.stats[k].out_of_range, 0u);
    }
  }
}

TEST(MockTunnel, WithoutNoiseEverySampleIsTheNearestCountOfTheTrueVolts) {
  MockConfig cfg = quiet_rig(12);
  cfg.noise_v.setZero();
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  AcquisitionConfig a;
  a.scans = 10;
  mock.configure(a);
  const Point p = mock.acquire();
  const Load6 want = expected_volts(cfg, kLoad);
  for (int k = 0; k < 6; ++k) {
    const double code = std::nearbyint((want[k] + 10.0) / 20.0 * 4095.0);
    EXPECT_EQ(p.raw_at(7, k), static_cast<std::uint32_t>(code));
    EXPECT_DOUBLE_EQ(p.volts_at(7, k), -10.0 + 20.0 * code / 4095.0);
    EXPECT_LE(std::abs(p.stats[k].mean_v - want[k]), 0.5 * 20.0 / 4095.0 + 1e-12);
  }
}

TEST(MockTunnel, SameSeedSamePointsDifferentSeedDifferentNoise) {
  MockConfig cfg;  // everything on: drift, hum, noise
  MockTunnel a(cfg), b(cfg);
  cfg.seed = 2;
  MockTunnel c(cfg);
  for (MockTunnel* m : {&a, &b, &c}) m->configure({});
  const Point pa = a.acquire(), pb = b.acquire(), pc = c.acquire();
  EXPECT_EQ(pa.raw, pb.raw);
  EXPECT_NE(pa.raw, pc.raw);
  EXPECT_EQ(a.acquire().raw, b.acquire().raw);  // the second points too
}

TEST(MockTunnel, HungCalibrationLoadAddsToTheInjectedLoad) {
  const MockConfig cfg = quiet_rig(16);
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  TunnelState s;
  s.hung_load << 0.0, 0.0, -44.48, 0.0, 2.0, 0.0;  // 10 lb hung under the arm, 2 N·m of pitch
  mock.set_state(s);
  mock.configure({});
  const Point p = mock.acquire();
  const Load6 want = expected_volts(cfg, kLoad + s.hung_load);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(p.stats[k].mean_v, want[k], mean_tolerance(cfg.noise_v[k], 500, 16));
}

TEST(MockTunnel, LoadFunctionSeesTheTunnelState) {
  TunnelState seen;
  MockTunnel mock(quiet_rig(), [&](const TunnelState& s) {
    seen = s;
    return Load6::Zero().eval();
  });
  TunnelState s;
  s.running = true;
  s.speed_mps = 5.0;
  s.height_m = 0.08;
  s.pitch_rad = 0.1;
  mock.set_state(s);
  AcquisitionConfig a;
  a.scans = 5;
  mock.configure(a);
  mock.acquire();
  EXPECT_TRUE(seen.running);
  EXPECT_EQ(seen.speed_mps, 5.0);
  EXPECT_EQ(seen.height_m, 0.08);
  EXPECT_EQ(seen.pitch_rad, 0.1);
}

TEST(MockTunnel, ShaftPressureAndWindowDeflectionAddToFzWithSpeed) {
  MockConfig cfg = quiet_rig(16);
  cfg.pressure_coefficient = 0.79;
  cfg.shaft_radius_m = 0.0127;
  cfg.window_a = -0.05;
  cfg.window_b = 0.01;
  MockTunnel mock(cfg, [](const TunnelState&) { return kLoad; });
  TunnelState s;
  s.running = true;
  s.speed_mps = 7.3152;  // 24 ft/s, the thesis's top speed
  mock.set_state(s);
  mock.configure({});
  const Point p = mock.acquire();

  // Independently: ΔP = −k_p ½ρU², ΔF = ΔP π r² on Fz; window a U² + b U on Fz.
  const double u = s.speed_mps;
  const double dp = -0.79 * 0.5 * 998.2 * u * u;
  Load6 f = kLoad;
  f[2] += dp * std::numbers::pi * 0.0127 * 0.0127 + (-0.05 * u * u + 0.01 * u);
  const Load6 want = expected_volts(cfg, f);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(p.stats[k].mean_v, want[k], mean_tolerance(cfg.noise_v[k], 500, 16)) << k;
  EXPECT_DOUBLE_EQ(mock.balance_load(s)[2], f[2]);

  // Tunnel off: the speed setting no longer matters.
  s.running = false;
  EXPECT_DOUBLE_EQ(mock.balance_load(s)[2], kLoad[2]);
}

TEST(MockTunnel, RpmRunsTheTunnelAtTheCalibratedSpeed) {
  MockConfig cfg;
  cfg.speed_calibration = {0.02, 0.1};
  MockTunnel mock(cfg);
  mock.set_rpm(300.0);
  EXPECT_TRUE(mock.state().running);
  EXPECT_DOUBLE_EQ(mock.state().speed_mps, 0.1 + 0.02 * 300.0);
  mock.set_rpm(0.0);
  EXPECT_FALSE(mock.state().running);
}

TEST(MockTunnel, DefaultConfigurationOnASmallerBoardIsRefusedNotOverrun) {
  MockConfig cfg;
  cfg.n_channels = 4;  // fewer than the six load cells the default configuration reads
  MockTunnel mock(cfg);
  try {
    mock.acquire();
    FAIL();
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.field(), "channels");
  }
}

TEST(MockTunnel, ManometerReadsShaftPressureOverRhoGWithItsNoise) {
  MockConfig cfg;
  cfg.manometer_noise_m = 2e-3;
  MockTunnel mock(cfg);
  TunnelState s;
  s.running = true;
  s.speed_mps = 7.3152;
  mock.set_state(s);
  const double want =
      -0.79 * 0.5 * 998.2 * s.speed_mps * s.speed_mps / (998.2 * tl::units::kGravity);
  // The thesis: about −85 in of water at 24 ft/s (k_p was chosen so).
  EXPECT_NEAR(want / tl::units::kInch, -85.0, 1.0);
  double sum = 0.0, sq = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double h = mock.read_manometer_m();
    sum += h;
    sq += (h - want) * (h - want);
  }
  EXPECT_NEAR(sum / n, want, 5.0 * 2e-3 / std::sqrt(n));  // 5-sigma bound on the mean
  EXPECT_NEAR(std::sqrt(sq / n), 2e-3, 0.2 * 2e-3);       // σ of σ at n = 400 is 3.5 %
}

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

TEST(MockTunnel, VanishingAfterKScansIsDeviceGoneAndReopenWorks) {
  MockConfig cfg = quiet_rig();
  cfg.faults.vanish_after_scans = 700;
  MockTunnel mock(cfg);
  mock.configure({});
  const Point first = mock.acquire();  // scans 0-499: fine
  EXPECT_EQ(first.scans, 500u);
  try {
    mock.acquire();  // dies at scan 700, i.e. scan 201 of the second point
    FAIL() << "expected DeviceGone";
  } catch (const AcquisitionError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::DeviceGone);
    EXPECT_NE(e.operation().find("scan 201 of 500"), std::string::npos);
  }
  EXPECT_FALSE(mock.is_open());
  EXPECT_EQ(first.scans, 500u);        // the point recorded before is untouched
  const Point again = mock.acquire();  // reopened: the count starts again
  EXPECT_EQ(again.scans, 500u);
}

TEST(MockTunnel, StuckChannelReadsAConstant) {
  MockConfig cfg;
  cfg.faults.stuck_channel = 2;
  cfg.faults.stuck_volts = 1.234;
  MockTunnel mock(cfg);
  mock.configure({});
  const Point p = mock.acquire();
  // Zero but for the rounding of the mean (sum/N of 500 equal values): ~1e-15 V.
  EXPECT_LT(p.stats[2].std_v, 1e-12);
  EXPECT_NEAR(p.stats[2].mean_v, 1.234, 0.5 * 20.0 / 4095.0);
  EXPECT_GT(p.stats[1].std_v, 0.0);
}

TEST(MockTunnel, SaturatedChannelIsFlaggedNotHidden) {
  MockConfig cfg;
  cfg.faults.saturated_channel = 4;
  MockTunnel mock(cfg);
  mock.configure({});
  const Point p = mock.acquire();
  EXPECT_EQ(p.stats[4].out_of_range, 500u);
  EXPECT_EQ(p.stats[4].max_v, 10.0);
  EXPECT_EQ(p.out_of_range(), 500u);
}

TEST(MockTunnel, LoadBeyondFullScaleSaturatesOnlyThatCell) {
  MockConfig cfg = quiet_rig();
  MockTunnel mock(cfg, [](const TunnelState&) {
    Load6 f = Load6::Zero();
    f[0] = 2000.0;  // Fx: 2000 N / 60 N/V ≈ 33 V on cell 3 (channel 2), far beyond ±10 V
    return f;
  });
  mock.configure({});
  const Point p = mock.acquire();
  EXPECT_EQ(p.stats[2].out_of_range, 500u);
  EXPECT_EQ(p.stats[2].mean_v, 10.0);
}

TEST(MockTunnel, AbsentMockFailsToOpenWithNoDevice) {
  MockConfig cfg;
  cfg.faults.absent = true;
  MockTunnel mock(cfg);
  try {
    mock.open();
    FAIL();
  } catch (const AcquisitionError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::NoDevice);
  }
  mock.set_faults({});
  EXPECT_NO_THROW(mock.open());
}

TEST(MockTunnel, StopRequestCancelsThePoint) {
  MockTunnel mock;
  mock.configure({});
  std::stop_source stop;
  std::size_t reports = 0;
  try {
    mock.acquire(stop.get_token(), [&](const Progress& pr) {
      ++reports;
      if (pr.scans_done >= 100) stop.request_stop();
    });
    FAIL();
  } catch (const AcquisitionError& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
  }
  EXPECT_GE(reports, 20u);        // every 5 scans at 100 Hz, up to scan 100
  EXPECT_LT(mock.time_s(), 5.0);  // stopped before the end
}

TEST(MockTunnel, ProgressCountsUpToTheTotalWithTheLatestScan) {
  MockTunnel mock(quiet_rig(), [](const TunnelState&) { return kLoad; });
  mock.configure({});
  std::vector<std::size_t> done;
  std::vector<double> last_fz_cell;
  const Point p = mock.acquire({}, [&](const Progress& pr) {
    done.push_back(pr.scans_done);
    EXPECT_EQ(pr.scans_total, 500u);
    ASSERT_EQ(pr.last_scan_v.size(), 6u);
    last_fz_cell.push_back(pr.last_scan_v[3]);
  });
  ASSERT_FALSE(done.empty());
  EXPECT_EQ(done.back(), 500u);
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end()));
  EXPECT_EQ(last_fz_cell.back(), p.volts_at(499, 3));
}

TEST(MockTunnel, RealtimePacesAtTheScanRate) {
  MockConfig cfg;
  cfg.realtime = true;
  MockTunnel mock(cfg);
  AcquisitionConfig a;
  a.scans = 20;
  a.rate_hz = 200.0;
  mock.configure(a);
  const auto t0 = std::chrono::steady_clock::now();
  mock.acquire();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(wall, 0.099);  // 20 scans at 200 Hz: 100 ms, less scheduling slack of 1 ms
}

TEST(MockTunnel, ConfigurationBeyondTheBoardIsAnInputError) {
  MockTunnel mock;
  AcquisitionConfig a;
  a.channels = {0, 8};
  EXPECT_THROW(mock.configure(a), tl::InputError);
  a.channels = {0, 1, 2, 3, 4, 5};
  a.rate_hz = 20000.0;  // six channels at 10 µs each allow at most 16.7 kHz
  try {
    mock.configure(a);
    FAIL();
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.field(), "rate_hz");
  }
}

TEST(MockTunnel, BadMockConfigurationIsAnInputErrorNamingTheField) {
  MockConfig c;
  c.c_true.setZero();
  try {
    MockTunnel m(c);
    FAIL();
  } catch (const tl::InputError& e) {
    EXPECT_EQ(e.field(), "mock.c_true");
  }
}

}  // namespace
}  // namespace tl::daq
