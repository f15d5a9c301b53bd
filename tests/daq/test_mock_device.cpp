// The mock tunnel as a Device: the configurations it refuses, cancelling, progress and real-time
// pacing.
#include <gtest/gtest.h>

#include <chrono>
#include <stop_token>

#include "common/error.hpp"
#include "daq/mock_tunnel.hpp"
#include "tests/daq/mock_rig.hpp"

namespace tl::daq {
namespace {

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
