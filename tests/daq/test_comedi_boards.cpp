// The Comedi device against the fake's DAS-16, NI E-series and cb_pcidas boards: the scan rate a
// board really runs, a channel list it refuses, how its data arrives, a command left running, a
// start that waits for a trigger, the kernel's buffer grown to the point.
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "daq/comedi_device.hpp"
#include "tests/daq/comedi_fake_support.hpp"
#include "tests/daq/fake_comedi.hpp"

namespace tl::daq {
namespace {

using fake::Board;

bool has_note(const Point& p, const std::string& words) {
  for (const auto& n : p.notes)
    if (n.find(words) != std::string::npos) return true;
  return false;
}

TEST(ComediBoards, Das16FollowScansRecordTheRateItsConversionClockGives) {
  // comedilib gives a DAS-16 a FOLLOW scan on a 15 µs conversion timer: six channels asked for
  // at 20 kHz run at 1e9 / (6 × 15000 ns) = 11.1 kHz, and the point must say so.
  fake::install(fake::das16());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(200, 20000.0));
  const Point p = dev.acquire();
  const auto& cmd = fake::calls().last_command;
  EXPECT_EQ(cmd.scan_begin_src, static_cast<unsigned>(TRIG_FOLLOW));
  EXPECT_EQ(cmd.convert_arg, 15000u);
  EXPECT_TRUE(p.hardware_timed);
  EXPECT_DOUBLE_EQ(p.rate_hz, 1e9 / 90000.0);
  EXPECT_TRUE(has_note(p, "adjusted the scan period from 50000 ns to 90000 ns"));
  EXPECT_TRUE(has_note(p, "conversion clock (15000 ns per channel)"));
  EXPECT_EQ(p.raw.size(), 1200u);
}

TEST(ComediBoards, Das16AtTheThesisRateKeepsTheRateItsMicrosecondTimerGives) {
  // 10 ms / 6 channels = 1666667 ns, rounded by the 1 MHz 8254 to 1667000 ns: scans every
  // 10.002 ms. Exact integers, so the rate is compared exactly.
  fake::install(fake::das16());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(20, 100.0));
  const Point p = dev.acquire();
  EXPECT_EQ(fake::calls().last_command.convert_arg, 1667000u);
  EXPECT_DOUBLE_EQ(p.rate_hz, 1e9 / 10002000.0);
  EXPECT_TRUE(has_note(p, "from 10000000 ns to 10002000 ns"));
}

TEST(ComediBoards, Das16RefusesNonConsecutiveChannelsAndThePointIsTakenBySettledReads) {
  fake::install(fake::das16());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(10, 1000.0);
  cfg.channels = {0, 1, 2, 7};
  dev.configure(cfg);
  const Point p = dev.acquire();
  EXPECT_FALSE(p.hardware_timed);
  EXPECT_EQ(fake::calls().commands, 0);
  ASSERT_FALSE(p.notes.empty());
  EXPECT_NE(p.notes.front().find("comedi_command_test stage 5"), std::string::npos)
      << p.notes.front();
  EXPECT_NE(p.notes.front().find("consecutive channels"), std::string::npos);
  EXPECT_NE(p.notes.front().find("software-timed reads"), std::string::npos);
  ASSERT_EQ(fake::calls().data_reads, 40);
  for (const unsigned ns : fake::calls().data_read_settle_ns) EXPECT_GT(ns, 0u);  // settled
  for (std::size_t s = 0; s < 10; ++s) ASSERT_EQ(p.raw_at(s, 3), 700 + s);
}

TEST(ComediBoards, Das16WithoutItsDmaChannelIsSoftwareTimedAndTheAdviceNamesTheChannel) {
  Board b = fake::das16();
  b.commands = false;  // what das16 attaches as without a DMA channel in its options
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(5, 1000.0));
  const Point p = dev.acquire();
  EXPECT_FALSE(p.hardware_timed);
  EXPECT_TRUE(has_note(p, "DMA channel"));
  EXPECT_NE(advice_for(ErrorKind::NoDevice, "/dev/comedi0").find("das16 <io-base>,0,<dma-channel>"),
            std::string::npos);
}

TEST(ComediBoards, NiEScanTimerRateIsTheOneItsTimebaseRoundsTo) {
  // 20 kHz over six channels: 8333 ns conversions round to 8350 ns on the 50 ns timebase, and
  // the board lengthens the scan to 6 × 8350 = 50100 ns.
  fake::install(fake::ni_e_series());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(100, 20000.0));
  const Point p = dev.acquire();
  EXPECT_EQ(fake::calls().last_command.scan_begin_src, static_cast<unsigned>(TRIG_TIMER));
  EXPECT_DOUBLE_EQ(p.rate_hz, 1e9 / 50100.0);
}

TEST(ComediBoards, CbPcidasSlowShortPointArrivesBecauseTheCommandAsksForEachScan) {
  // The project's hardware test: 1 channel, 100 Hz, 50 scans. Without TRIG_WAKE_EOS a
  // pci-das1602/16 hands samples over 256 at a time and never the last partial batch.
  fake::install(fake::cb_pcidas());
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(50, 100.0);
  cfg.channels = {0};
  dev.configure(cfg);
  const Point p = dev.acquire();
  EXPECT_NE(fake::calls().last_command.flags & TRIG_WAKE_EOS, 0u);
  EXPECT_EQ(p.raw.size(), 50u);
  // The fake's clock: 50 scans of 10 ms, read as they end.
  EXPECT_NEAR(fake::calls().board_time_s, 0.5, 0.011);
}

TEST(ComediBoards, BoardThatIgnoresWakeEosIsWaitedForUntilItsFifoIsHalfFull) {
  // A driver that batches anyway: the first 256 samples come after 2.56 s, longer than the
  // 2 s of slack; the wait allows for a half FIFO at the rate.
  Board b = fake::cb_pcidas();
  b.honours_wake_eos = false;
  b.flushes_at_end = true;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  AcquisitionConfig cfg = six_channels(600, 100.0);
  cfg.channels = {0};
  dev.configure(cfg);
  const Point p = dev.acquire();
  EXPECT_EQ(p.raw.size(), 600u);
  EXPECT_GE(fake::calls().board_time_s, 6.0);
}

TEST(ComediBoards, ProgressCallbackThatThrowsLeavesTheBoardIdleForTheNextPoint) {
  fake::install(Board{});
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(100));
  EXPECT_THROW(dev.acquire({}, [](const Progress&) { throw std::runtime_error("window closed"); }),
               std::runtime_error);
  EXPECT_EQ(fake::calls().cancels, 1);
  const Point p = dev.acquire();  // no EBUSY from a command left running
  EXPECT_EQ(p.raw.size(), 600u);
}

TEST(ComediBoards, BoardBusyWithAnotherProgramSaysSo) {
  Board b;
  b.busy_elsewhere = true;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(10));
  const auto e = expect_acquisition_error([&] { dev.acquire(); });
  EXPECT_EQ(e.words(), std::strerror(EBUSY));
  EXPECT_NE(e.advice().find("Another program is acquiring"), std::string::npos) << e.advice();
}

TEST(ComediBoards, CommandThatStartsOnAnInternalTriggerIsTriggered) {
  Board b;
  b.start_srcs = TRIG_INT;  // comedilib then chooses TRIG_INT, which waits for the trigger
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 0.5});
  dev.configure(six_channels(20));
  const Point p = dev.acquire();
  EXPECT_EQ(fake::calls().last_command.start_src, static_cast<unsigned>(TRIG_INT));
  EXPECT_EQ(fake::calls().internal_triggers, 1);
  EXPECT_EQ(p.raw.size(), 120u);
}

TEST(ComediBoards, KernelBufferGrowsToHoldThePointUpToItsLimit) {
  Board b = fake::ni_e_series();
  b.buffer_bytes = 64 * 1024;
  b.max_buffer_bytes = 100 * 1024;
  fake::install(b);
  ComediDevice dev({"/dev/comedi0", "", 2.0});
  dev.configure(six_channels(5000, 1000.0));  // 6 × 5000 16-bit samples = 60000 bytes: fits
  dev.acquire();
  EXPECT_TRUE(fake::calls().buffer_sizes_set.empty());
  dev.configure(six_channels(10000, 1000.0));  // 120000 bytes, above the 100 kB limit
  dev.acquire();
  ASSERT_EQ(fake::calls().buffer_sizes_set.size(), 1u);
  EXPECT_EQ(fake::calls().buffer_sizes_set[0], 100u * 1024u);
  EXPECT_EQ(fake::board().buffer_bytes, 100u * 1024u);
}

}  // namespace
}  // namespace tl::daq
