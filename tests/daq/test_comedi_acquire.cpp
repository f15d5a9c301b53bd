// The Comedi device against scripted boards: a point by timed command, and by software-timed
// reads when the board offers no command.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>

#include "daq/comedi_device.hpp"
#include "tests/daq/comedi_fake_support.hpp"
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq {
namespace {

using fake::Board;

TEST(ComediFake, TimedCommandOn12BitBoardKeepsEveryCountAndConvertsLinearly) {
  Board b;
  b.chunk_bytes = 7;  // odd: reads end in the middle of 16-bit samples
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(50);
  cfg.range = 1;
  cfg.aref = Aref::Differential;
  dev.configure(cfg);
  const Point p = dev.acquire();

  // The command: the channel list packed with range and aref, stop after 50 scans, 10 ms period.
  const auto& cmd = fake::calls().last_command;
  EXPECT_EQ(cmd.stop_src, static_cast<unsigned>(TRIG_COUNT));
  EXPECT_EQ(cmd.stop_arg, 50u);
  EXPECT_EQ(cmd.scan_begin_arg, 10'000'000u);
  ASSERT_EQ(fake::calls().last_chanlist.size(), 6u);
  for (unsigned k = 0; k < 6; ++k)
    EXPECT_EQ(fake::calls().last_chanlist[k], CR_PACK(k, 1, AREF_DIFF));
  EXPECT_EQ(fake::calls().commands, 1);
  EXPECT_GE(fake::calls().command_tests, 1);
  EXPECT_GE(fake::calls().cancels, 1);  // left idle for the next point

  EXPECT_TRUE(p.hardware_timed);
  EXPECT_EQ(p.converter, "linear");
  ASSERT_EQ(p.raw.size(), 300u);
  for (std::size_t s = 0; s < 50; ++s)
    for (unsigned k = 0; k < 6; ++k) {
      const lsampl_t want = static_cast<lsampl_t>((100 * k + s) % 4096);
      ASSERT_EQ(p.raw_at(s, k), want) << "scan " << s << " channel " << k;
      // Exact up to rounding of one multiply-divide.
      EXPECT_NEAR(p.volts_at(s, k), linear_volts(want, -5, 5, 4095), 1e-12);
    }
  // Channel k's counts are 100k + 0..49: mean 100k + 24.5 counts.
  EXPECT_NEAR(p.stats[2].mean_v, linear_volts(0, -5, 5, 4095) + 10.0 / 4095 * 224.5, 1e-9);
}

TEST(ComediFake, SixteenBitBoardWith32BitSamplesIsDecodedWhole) {
  Board b;
  b.maxdata = 65535;
  b.lsampl = true;
  b.chunk_bytes = 5;  // splits 32-bit samples
  b.sample = [](std::size_t n, unsigned ch) { return static_cast<lsampl_t>(60000 + 10 * n + ch); };
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(20));
  const Point p = dev.acquire();
  ASSERT_EQ(p.raw.size(), 120u);
  for (std::size_t s = 0; s < 20; ++s)
    for (unsigned k = 0; k < 6; ++k) ASSERT_EQ(p.raw_at(s, k), 60000 + 10 * s + k);
  EXPECT_EQ(p.maxdata[0], 65535u);
}

TEST(ComediFake, RateTheBoardAdjustsIsReportedAndUsed) {
  Board b;
  b.min_period_ns = 20'000'000;  // the board cannot go faster than 50 Hz
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(10, 100.0));
  const Point p = dev.acquire();
  EXPECT_DOUBLE_EQ(p.rate_hz, 50.0);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.front().find("adjusted the scan period from 10000000 ns to 20000000 ns"),
            std::string::npos)
      << p.notes.front();
  EXPECT_GE(fake::calls().command_tests, 2);  // tested again after the adjustment
}

TEST(ComediFake, CommandTheBoardNeverAcceptsIsUnsupportedNotALoop) {
  Board b;
  b.command_test_always = 4;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(10));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.kind(), ErrorKind::Unsupported);
  EXPECT_NE(e.words().find("comedi_command_test stage 4"), std::string::npos) << e.words();
  // comedi_get_cmd_generic_timed tests once (it accepts a 4), the device at most three times.
  EXPECT_LE(fake::calls().command_tests, 1 + 3);
  EXPECT_EQ(fake::calls().commands, 0);
}

TEST(ComediFake, BoardWithoutCommandsFallsBackToSoftwareTimedReads) {
  Board b;
  b.commands = false;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(10, 1000.0);  // 10 ms of software timing
  cfg.range = 1;
  dev.configure(cfg);
  const Point p = dev.acquire();
  EXPECT_FALSE(p.hardware_timed);
  EXPECT_EQ(fake::calls().commands, 0);
  EXPECT_EQ(fake::calls().data_reads, 60);
  EXPECT_EQ(fake::calls().data_read_chanspecs[3], CR_PACK(3, 1, AREF_GROUND));
  for (std::size_t s = 0; s < 10; ++s)
    for (unsigned k = 0; k < 6; ++k) ASSERT_EQ(p.raw_at(s, k), 100 * k + s);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.front().find("software-timed"), std::string::npos);
  // Software timing keeps the pace: ten scans at 1 kHz take at least nine periods.
  EXPECT_GE(p.elapsed_s, 9e-3);
}

TEST(ComediFake, BoardWithoutGenericTimedCommandFallsBackToReads) {
  Board b;
  b.scan_begin_srcs = TRIG_EXT;  // scans only on an external signal: nothing comedilib can time
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(5, 1000.0));
  const Point p = dev.acquire();
  EXPECT_FALSE(p.hardware_timed);
  EXPECT_EQ(fake::calls().data_reads, 30);
  EXPECT_NE(p.notes.front().find("no generic timed command"), std::string::npos);
  EXPECT_NE(p.notes.front().find(std::strerror(EOPNOTSUPP)), std::string::npos);  // the library's
}

}  // namespace
}  // namespace tl::daq
