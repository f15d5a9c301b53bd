// The scripted boards behind the link-time fake of comedilib (fake_comedi*.cpp) used by the tests.
#pragma once

#include <comedilib.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace tl::daq::fake {

// One scripted board at one device path. Defaults: a 12-bit, 16-channel board with commands on a
// scan timer and a conversion timer, no speed limit, no FIFO batching (fake_boards.cpp scripts
// real ones from their drivers).
struct Board {
  std::string path = "/dev/comedi0";
  int open_errno = 0;  // comedi_open fails with this errno (ENOENT, EACCES, ENODEV) when not 0
  std::string driver = "das16";
  std::string board = "das-16";
  bool has_ai = true;
  unsigned ai_subdevice = 0;  // the analog input's index; a digital I/O subdevice is the next one
  unsigned n_channels = 16;
  lsampl_t maxdata = 4095;
  std::vector<comedi_range> ranges{{-10.0, 10.0, UNIT_volt}, {-5.0, 5.0, UNIT_volt}};
  int arefs = SDF_GROUND | SDF_COMMON | SDF_DIFF;
  bool commands = true;  // SDF_CMD
  bool lsampl = false;   // SDF_LSAMPL: 32-bit samples in the stream

  // What the driver's command test accepts, stage by stage (comedi_command_test returns the
  // first stage that fails, after adjusting what it can, as the kernel drivers do).
  // Stage 1: the trigger sources offered (a non-burst das16 offers scan_begin TRIG_FOLLOW only).
  unsigned start_srcs = TRIG_NOW | TRIG_INT;
  unsigned scan_begin_srcs = TRIG_TIMER;
  unsigned convert_srcs = TRIG_TIMER;
  unsigned stop_srcs = TRIG_COUNT | TRIG_NONE;
  unsigned ai_speed_ns = 0;    // stage 3: convert_arg ≥ this, a timed scan ≥ this × channels
  unsigned min_period_ns = 0;  // stage 3: a timed scan ≥ this too
  unsigned timer_ns = 1;       // stage 4: timers tick in multiples of this (rounded to nearest)
  bool consecutive_channels = false;  // stage 5: channels count upwards, all at one range
  int command_test_always = 0;        // > 0: comedi_command_test never converges, returns this

  // How a running command's samples reach the kernel's buffer (and so poll and read).
  bool honours_wake_eos = true;         // TRIG_WAKE_EOS hands each scan over as it ends
  std::size_t fifo_half_samples = 0;    // otherwise samples come in batches of this many (0: each)
  bool flushes_at_end = true;           // the last partial batch comes when the command ends
  std::uint64_t tick_ns = 0;            // data is moved only on a timer of this period (das16 DMA)
  unsigned buffer_bytes = 2048 * 1024;  // comedi_get_buffer_size (the kernel's default)
  unsigned max_buffer_bytes = 20480 * 1024;  // comedi_get_max_buffer_size
  bool busy_elsewhere = false;  // another program runs a command: comedi_command fails EBUSY

  // Calibration.
  bool soft_calibrated = false;                // SDF_SOFT_CALIBRATED
  bool has_caldacs = false;                    // a COMEDI_SUBD_CALIB subdevice
  bool calibration_file_exists = true;         // comedi_parse_calibration_file succeeds
  bool calibration_covers = true;              // it has an entry for every channel and range
  std::optional<comedi_polynomial_t> softcal;  // what comedi_get_softcal_converter gives

  // The count of sample n (0, 1, ...) of channel ch.
  std::function<lsampl_t(std::size_t n, unsigned ch)> sample = [](std::size_t n, unsigned ch) {
    return static_cast<lsampl_t>((100 * ch + n) % 4096);
  };
  // Faults, counted in whole scans taken by the running command (or scans of data reads).
  std::optional<std::size_t> overflow_after_scans;  // the buffer overflows: read fails EPIPE
  // The driver is detached (unplugged): poll's mask is empty from then on, read and every ioctl
  // fail with ENODEV, as comedi_fops.c does; data reads fail with ENODEV.
  std::optional<std::size_t> vanish_after_scans;
  std::optional<std::size_t> stall_after_scans;  // the board's clock stops: no more data
  std::size_t chunk_bytes = 1000;  // most bytes one read returns (odd sizes split samples)
};

// The thesis's rig and two common boards, from their kernel drivers' documented limits.
Board das16();        // das16 "das-16" with its DMA channel set: FOLLOW scans, 15 µs conversions
Board ni_e_series();  // ni_pcimio "pci-6035e": 16 bits, scan timer, calibration DACs
Board cb_pcidas();    // cb_pcidas "pci-das1602/16": half-FIFO batches without TRIG_WAKE_EOS

// What the code under test called.
struct Calls {
  int opens = 0, closes = 0, command_tests = 0, commands = 0, cancels = 0, data_reads = 0;
  int internal_triggers = 0;
  int oor_behavior = -1;  // last comedi_set_global_oor_behavior argument
  comedi_cmd last_command{};
  std::vector<unsigned> last_chanlist;
  std::vector<unsigned> data_read_chanspecs;   // CR_PACK(chan, range, aref) of each data read
  std::vector<unsigned> data_read_settle_ns;   // the settling wait of each data read (0: none)
  std::vector<unsigned> calibrations_applied;  // CR_PACK(chan, range, aref) of each application
  std::vector<unsigned> buffer_sizes_set;      // comedi_set_buffer_size arguments
  double board_time_s = 0.0;  // the fake's clock: how long the board took, waits included
};

// Replaces every scripted board and clears the call record.
void install(std::vector<Board> boards);
inline void install(Board board) { install(std::vector<Board>{std::move(board)}); }
Board& board(const std::string& path = "/dev/comedi0");  // change a script between calls
Calls& calls();

}  // namespace tl::daq::fake
