// The Comedi device against scripted boards: a point that fails midway (overflow, a vanishing
// board, a stall, a cancel) is discarded, and the board is usable after.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <stop_token>

#include "daq/comedi_device.hpp"
#include "tests/daq/comedi_fake_support.hpp"
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq {
namespace {

using fake::Board;

TEST(ComediFake, OverflowMidPointDiscardsThePointCancelsAndTheNextPointWorks) {
  Board b;
  b.overflow_after_scans = 30;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(100));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.kind(), ErrorKind::Overflow);
  EXPECT_EQ(e.words(), std::strerror(EPIPE));
  EXPECT_NE(e.operation().find("after 30 of 100 scans"), std::string::npos);
  EXPECT_NE(e.advice().find("lower the rate"), std::string::npos);
  // The kernel's default buffer is 2048 kB: the advice asks for four times as much, never for
  // the 1024 kB that would shrink it.
  EXPECT_NE(e.advice().find("it holds 2048 kB now, so ask for 8192"), std::string::npos)
      << e.advice();
  EXPECT_EQ(e.advice().find("--read-buffer 1024"), std::string::npos);
  EXPECT_GE(fake::calls().cancels, 1);
  EXPECT_TRUE(dev.is_open());  // an overflow does not lose the board

  fake::board().overflow_after_scans.reset();
  const Point p = dev.acquire();  // the program keeps going
  EXPECT_EQ(p.raw.size(), 600u);
  EXPECT_EQ(fake::calls().commands, 2);
}

TEST(ComediFake, DeviceVanishingMidCommandIsDeviceGoneAtOnceAndCanBeReopened) {
  // Once detached, the kernel's poll answers with an empty mask: read (which would say ENODEV)
  // is never reached, so only asking the driver tells a dead board from a slow one.
  Board b;
  b.vanish_after_scans = 12;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(100));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.kind(), ErrorKind::DeviceGone);
  EXPECT_EQ(e.words(), std::strerror(ENODEV));
  EXPECT_NE(e.operation().find("after 12 of 100 scans"), std::string::npos) << e.operation();
  EXPECT_FALSE(dev.is_open());  // the dead handle was closed
  EXPECT_EQ(fake::calls().opens, fake::calls().closes);
  // Unplugged during scan 13 (0.12 to 0.13 s at 100 Hz) and noticed within one 100 ms wait,
  // not after the 2 s of slack.
  EXPECT_LE(fake::calls().board_time_s, 0.13 + 0.1 + 1e-9);

  // Plugged back in: the same object acquires again.
  fake::board().vanish_after_scans.reset();
  const Point p = dev.acquire();
  EXPECT_EQ(p.scans, 100u);
  EXPECT_EQ(fake::calls().opens, 2);
}

TEST(ComediFake, DeviceVanishingDuringSoftwareReadsIsDeviceGone) {
  Board b;
  b.commands = false;
  b.vanish_after_scans = 3;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(10, 1000.0));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.kind(), ErrorKind::DeviceGone);
  EXPECT_FALSE(dev.is_open());
  EXPECT_EQ(fake::calls().data_reads, 19);  // 3 whole scans, then the first read of scan 4 fails
}

TEST(ComediFake, BoardThatStopsDeliveringTimesOutAndIsCancelled) {
  Board b;
  b.stall_after_scans = 5;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 0.2});  // 0.2 s + two periods
  dev.configure(six_channels(100));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.kind(), ErrorKind::Timeout);
  EXPECT_NE(e.words().find("after 5 of 100 scans"), std::string::npos);
  EXPECT_GE(fake::calls().cancels, 1);
}

TEST(ComediFake, CancellingFromTheProgressCallbackStopsTheCommand) {
  Board b;
  b.chunk_bytes = 12;  // one scan per read, so progress comes often
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(500));
  std::stop_source stop;
  std::size_t last_done = 0;
  const auto e = expect_acquisition_error([&] {
    dev.acquire(stop.get_token(), [&](const Progress& pr) {
      EXPECT_GT(pr.scans_done, last_done);
      EXPECT_EQ(pr.scans_total, 500u);
      EXPECT_EQ(pr.last_scan_v.size(), 6u);
      last_done = pr.scans_done;
      if (pr.scans_done >= 100) stop.request_stop();
    });
  });
  EXPECT_EQ(e.kind(), ErrorKind::Cancelled);
  EXPECT_GE(last_done, 100u);
  EXPECT_LT(last_done, 500u);
  EXPECT_GE(fake::calls().cancels, 1);
  EXPECT_TRUE(dev.is_open());
}

}  // namespace
}  // namespace tl::daq
