// The Comedi device against a real /dev/comedi0 through the real comedilib; skipped on machines
// without one. 'sudo modprobe comedi comedi_num_legacy_minors=1 && sudo comedi_config
// /dev/comedi0 comedi_test' gives any Linux machine a board whose commands the kernel runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "daq/comedi_device.hpp"

namespace tl::daq {
namespace {

// The volts of a point lie within the range it was taken on; a calibrated conversion may reach
// a little past the nominal ends, and 5 % of the span is generous for that.
void expect_within_range(const Point& p, const RangeInfo& r) {
  for (const double v : p.volts) {
    EXPECT_TRUE(std::isfinite(v));
    EXPECT_GE(v, r.min - 0.05 * (r.max - r.min));
    EXPECT_LE(v, r.max + 0.05 * (r.max - r.min));
  }
}

TEST(ComediHardware, RealBoardDescribesItselfAndAcquiresAShortPoint) {
  if (!std::filesystem::exists("/dev/comedi0")) GTEST_SKIP() << "no /dev/comedi0 on this machine";
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const DeviceInfo inf = dev.info();
  ASSERT_FALSE(inf.channels.empty());
  // One channel, 100 Hz, 50 scans: the slow, short point a FIFO-batching board never delivers
  // without TRIG_WAKE_EOS.
  AcquisitionConfig c;
  c.channels = {0};
  c.scans = 50;
  dev.configure(c);
  const Point p = dev.acquire();
  ASSERT_EQ(p.raw.size(), 50u);
  expect_within_range(p, inf.channels[0].ranges[0]);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_EQ(p.notes.back(), "volts: " + p.converter);
}

TEST(ComediHardware, BoardTimedPointTakesAsLongAsTheRateItRecords) {
  if (!std::filesystem::exists("/dev/comedi0")) GTEST_SKIP() << "no /dev/comedi0 on this machine";
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  const DeviceInfo inf = dev.info();
  if (!inf.hardware_timed) GTEST_SKIP() << inf.driver << " offers no commands";
  if (inf.channels.size() < 6) GTEST_SKIP() << "fewer than six channels";
  AcquisitionConfig c;  // the thesis's six channels at 100 Hz, 50 scans
  c.scans = 50;
  dev.configure(c);
  const Point p = dev.acquire();
  ASSERT_TRUE(p.hardware_timed) << (p.notes.empty() ? "" : p.notes.front());
  ASSERT_EQ(p.raw.size(), 300u);
  // The board's timers round the period (comedi_test and the DAS-16 to 1 µs per channel:
  // 10.002 ms), never by 1 %.
  EXPECT_NEAR(p.rate_hz, 100.0, 1.0);
  // The scans were paced by the board at that rate: the last one ends 50 periods after the
  // start. A loaded machine can only make the point take longer; 2 % covers the clocks.
  EXPECT_GE(p.elapsed_s, 0.98 * 49.0 / p.rate_hz);
  expect_within_range(p, inf.channels[0].ranges[0]);
}

}  // namespace
}  // namespace tl::daq
