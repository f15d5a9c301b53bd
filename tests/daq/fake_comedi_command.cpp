// The fake comedilib's commands: the generic timed command, the driver's five-stage command test,
// and the kernel's poll and read of a running command on the fake's clock.
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "daq/comedi_fd.hpp"
#include "tests/daq/fake_comedi_state.hpp"

using namespace tl::daq::fake;

namespace {

// comedi_check_trigger_src: keep the offered sources; fails unless one was asked and all offered.
bool check_src(unsigned& src, unsigned offered) {
  const unsigned asked = src;
  src &= offered;
  return src == asked && src != 0;
}

bool one_source(unsigned src) { return src != 0 && (src & (src - 1)) == 0; }

// comedi_check_trigger_arg_min / _is: raise or set the argument; true when it was already so.
bool at_least(unsigned& arg, unsigned min) {
  if (arg >= min) return true;
  arg = min;
  return false;
}
bool exactly(unsigned& arg, unsigned value) {
  if (arg == value) return true;
  arg = value;
  return false;
}

bool round_to_timer(unsigned& arg, unsigned tick) {
  const unsigned rounded = std::max(tick, (arg + tick / 2) / tick * tick);
  return exactly(arg, rounded);
}

// das16_ai_check_chanlist, cb_pcidas_ai_check_chanlist: consecutive channels counting upwards
// from the first, all at the first one's range.
bool consecutive(const Board& b, const comedi_cmd& cmd) {
  const unsigned chan0 = CR_CHAN(cmd.chanlist[0]), range0 = CR_RANGE(cmd.chanlist[0]);
  for (unsigned i = 1; i < cmd.chanlist_len; ++i)
    if (CR_CHAN(cmd.chanlist[i]) != (chan0 + i) % b.n_channels ||
        CR_RANGE(cmd.chanlist[i]) != range0)
      return false;
  return true;
}

std::size_t sample_size(const Board& b) { return b.lsampl ? sizeof(lsampl_t) : sizeof(sampl_t); }
std::size_t n_chan() { return g_calls.last_chanlist.size(); }

// The scans the running command has taken by time t, before faults and the stop count.
std::size_t scans_taken(const comedi_t* it, std::uint64_t t) {
  if (!it->running || !it->started || t < *it->started) return 0;
  return static_cast<std::size_t>((t - *it->started) / it->scan_ns);
}

// Unplugged while the scan after the k-th is being taken: the k scans are in the buffer.
bool detached_at(const comedi_t* it, std::uint64_t t) {
  const Board& b = of(const_cast<comedi_t*>(it));
  return b.vanish_after_scans && scans_taken(it, t) > *b.vanish_after_scans;
}

// The scans the board really took by t: a stop count, an overflow or a stalled clock ends them.
std::size_t scans_done(const comedi_t* it, std::uint64_t t) {
  const Board& b = of(const_cast<comedi_t*>(it));
  std::size_t n = std::min<std::size_t>(scans_taken(it, t), g_calls.last_command.stop_arg);
  for (const auto& k : {b.overflow_after_scans, b.stall_after_scans, b.vanish_after_scans})
    if (k) n = std::min(n, *k);
  return n;
}

bool complete_at(const comedi_t* it, std::uint64_t t) {
  return scans_done(it, t) == g_calls.last_command.stop_arg;
}

bool overflowed_at(const comedi_t* it, std::uint64_t t) {
  const Board& b = of(const_cast<comedi_t*>(it));
  return b.overflow_after_scans && scans_taken(it, t) >= *b.overflow_after_scans;
}

// Bytes in the kernel's buffer by time t: the driver moves samples as the board hands them over
// (each scan with TRIG_WAKE_EOS on a board that honours it, else per half FIFO), and only on its
// timer tick when it has one.
std::size_t bytes_in_buffer(const comedi_t* it, std::uint64_t t) {
  const Board& b = of(const_cast<comedi_t*>(it));
  if (b.tick_ns && it->started && t > *it->started)
    t = *it->started + (t - *it->started) / b.tick_ns * b.tick_ns;
  std::size_t samples = scans_done(it, t) * n_chan();
  const bool each_scan =
      (b.honours_wake_eos && (g_calls.last_command.flags & TRIG_WAKE_EOS)) || !b.fifo_half_samples;
  const bool ended = complete_at(it, t) || overflowed_at(it, t);
  if (!each_scan && !(ended && b.flushes_at_end))
    samples = samples / b.fifo_half_samples * b.fifo_half_samples;
  return samples * sample_size(b);
}

// comedi_poll: readable when the buffer holds unread bytes or the command no longer runs (an
// overflow ends it; so does its stop count once everything is in the buffer).
bool readable_at(const comedi_t* it, std::uint64_t t) {
  const std::size_t stop_bytes =
      g_calls.last_command.stop_arg * n_chan() * sample_size(of(const_cast<comedi_t*>(it)));
  return bytes_in_buffer(it, t) > it->delivered_bytes || overflowed_at(it, t) ||
         (complete_at(it, t) && bytes_in_buffer(it, t) == stop_bytes);
}

// The earliest time in (from, to] at which pred holds (pred is monotone in time), or none.
template <class Pred>
std::optional<std::uint64_t> earliest(std::uint64_t from, std::uint64_t to, Pred pred) {
  if (!pred(to)) return std::nullopt;
  while (to - from > 1) {
    const std::uint64_t mid = from + (to - from) / 2;
    (pred(mid) ? to : from) = mid;
  }
  return to;
}

comedi_t* handle(int fd) {
  const auto found = g_handles.find(fd);
  if (found == g_handles.end())
    throw std::logic_error("poll or read on a file the fake did not open");
  return found->second;
}

}  // namespace

extern "C" {

// lib/cmd.c's __generic_timed over the board's source mask: FOLLOW + TIMER first, then
// TIMER scans with TRIG_NOW conversions, then two timers; a TRIG_NOW start before TRIG_INT.
int comedi_get_cmd_generic_timed(comedi_t* it, unsigned int subdevice, comedi_cmd* cmd,
                                 unsigned chanlist_len, unsigned scan_period_ns) {
  const Board& b = of(it);
  if (!b.commands) return fail(EIO);
  std::memset(cmd, 0, sizeof *cmd);
  cmd->subdev = subdevice;
  if (b.start_srcs & TRIG_NOW)
    cmd->start_src = TRIG_NOW;
  else if (b.start_srcs & TRIG_INT)
    cmd->start_src = TRIG_INT;
  else
    return fail(EOPNOTSUPP);
  const unsigned convert_ns = (scan_period_ns + chanlist_len / 2) / chanlist_len;
  if ((b.convert_srcs & TRIG_TIMER) && (b.scan_begin_srcs & TRIG_FOLLOW)) {
    cmd->convert_src = TRIG_TIMER;
    cmd->convert_arg = convert_ns;
    cmd->scan_begin_src = TRIG_FOLLOW;
  } else if ((b.convert_srcs & TRIG_NOW) && (b.scan_begin_srcs & TRIG_TIMER)) {
    cmd->convert_src = TRIG_NOW;
    cmd->scan_begin_src = TRIG_TIMER;
    cmd->scan_begin_arg = scan_period_ns;
  } else if ((b.convert_srcs & TRIG_TIMER) && (b.scan_begin_srcs & TRIG_TIMER)) {
    cmd->convert_src = TRIG_TIMER;
    cmd->convert_arg = convert_ns;
    cmd->scan_begin_src = TRIG_TIMER;
    cmd->scan_begin_arg = scan_period_ns;
  } else {
    return fail(EOPNOTSUPP);
  }
  cmd->scan_end_src = TRIG_COUNT;
  cmd->scan_end_arg = chanlist_len;
  cmd->stop_src = TRIG_COUNT;
  cmd->stop_arg = 2;
  cmd->chanlist_len = chanlist_len;
  int ret = comedi_command_test(it, cmd);
  if (ret == 3) ret = comedi_command_test(it, cmd);
  if (ret == 4 || ret == 0) return 0;
  return fail(EOPNOTSUPP);
}

// A driver's do_cmdtest, in the kernel's five stages (das16_cmd_test, ni_ai_cmdtest, ...).
int comedi_command_test(comedi_t* it, comedi_cmd* cmd) {
  const Board& b = of(it);
  ++g_calls.command_tests;
  if (!b.commands) return fail(EIO);
  if (b.command_test_always > 0) return b.command_test_always;
  bool ok = check_src(cmd->start_src, b.start_srcs);
  ok = check_src(cmd->scan_begin_src, b.scan_begin_srcs) && ok;
  ok = check_src(cmd->convert_src, b.convert_srcs) && ok;
  ok = check_src(cmd->scan_end_src, TRIG_COUNT) && ok;
  ok = check_src(cmd->stop_src, b.stop_srcs) && ok;
  if (!ok) return 1;
  for (const unsigned src :
       {cmd->start_src, cmd->scan_begin_src, cmd->convert_src, cmd->scan_end_src, cmd->stop_src})
    if (!one_source(src)) return 2;
  // Scans that follow each other need a conversion clock; timed scans need conversions paced
  // within them.
  if (cmd->scan_begin_src == TRIG_FOLLOW && cmd->convert_src == TRIG_NOW) return 2;

  ok = exactly(cmd->start_arg, cmd->start_src == TRIG_INT ? cmd->start_arg : 0);
  ok = exactly(cmd->scan_end_arg, cmd->chanlist_len) && ok;
  if (cmd->scan_begin_src == TRIG_FOLLOW) ok = exactly(cmd->scan_begin_arg, 0) && ok;
  if (cmd->scan_begin_src == TRIG_TIMER)
    ok = at_least(cmd->scan_begin_arg,
                  std::max(b.ai_speed_ns * cmd->chanlist_len, b.min_period_ns)) &&
         ok;
  if (cmd->convert_src == TRIG_TIMER)
    ok = at_least(cmd->convert_arg, std::max(b.ai_speed_ns, 1u)) && ok;
  if (cmd->stop_src == TRIG_COUNT) ok = at_least(cmd->stop_arg, 1) && ok;
  if (cmd->stop_src == TRIG_NONE) ok = exactly(cmd->stop_arg, 0) && ok;
  if (!ok) return 3;

  if (cmd->scan_begin_src == TRIG_TIMER) ok = round_to_timer(cmd->scan_begin_arg, b.timer_ns);
  if (cmd->convert_src == TRIG_TIMER) ok = round_to_timer(cmd->convert_arg, b.timer_ns) && ok;
  if (cmd->scan_begin_src == TRIG_TIMER && cmd->convert_src == TRIG_TIMER)
    ok = at_least(cmd->scan_begin_arg, cmd->convert_arg * cmd->chanlist_len) && ok;
  if (!ok) return 4;

  if (cmd->chanlist && cmd->chanlist_len > 0 && b.consecutive_channels && !consecutive(b, *cmd))
    return 5;
  return 0;
}

int comedi_command(comedi_t* it, comedi_cmd* cmd) {
  const Board& b = of(it);
  ++g_calls.commands;
  if (it->running || b.busy_elsewhere) return fail(EBUSY);
  // The kernel tests the command again and refuses (EAGAIN) one its driver would change.
  const int tested = comedi_command_test(it, cmd);
  --g_calls.command_tests;
  if (tested != 0) return fail(EAGAIN);
  g_calls.last_command = *cmd;
  g_calls.last_chanlist.assign(cmd->chanlist, cmd->chanlist + cmd->chanlist_len);
  g_calls.last_command.chanlist = nullptr;
  it->running = true;
  it->delivered_bytes = 0;
  it->scan_ns = cmd->scan_begin_src == TRIG_TIMER
                    ? cmd->scan_begin_arg
                    : std::uint64_t{cmd->convert_arg} * cmd->chanlist_len;
  if (cmd->start_src == TRIG_INT)
    it->started.reset();
  else
    it->started = g_now_ns;
  return 0;
}

int comedi_internal_trigger(comedi_t* it, unsigned, unsigned trignum) {
  ++g_calls.internal_triggers;
  if (!it->running || it->started || g_calls.last_command.start_src != TRIG_INT ||
      trignum != g_calls.last_command.start_arg)
    return fail(EINVAL);
  it->started = g_now_ns;
  return 0;
}

int comedi_cancel(comedi_t* it, unsigned int) {
  ++g_calls.cancels;
  if (detached_at(it, g_now_ns)) return fail(ENODEV);
  it->running = false;
  return 0;
}

int comedi_get_buffer_contents(comedi_t* it, unsigned int) {
  if (it->running && detached_at(it, g_now_ns)) return fail(ENODEV);
  if (!it->running) return 0;
  return static_cast<int>(bytes_in_buffer(it, g_now_ns) - it->delivered_bytes);
}

int comedi_get_buffer_size(comedi_t* it, unsigned int) {
  return static_cast<int>(of(it).buffer_bytes);
}

int comedi_get_max_buffer_size(comedi_t* it, unsigned int) {
  return static_cast<int>(of(it).max_buffer_bytes);
}

// The kernel rounds up to whole pages, and only root may go beyond the maximum.
int comedi_set_buffer_size(comedi_t* it, unsigned int, unsigned int size) {
  Board& b = of(it);
  g_calls.buffer_sizes_set.push_back(size);
  if (size > b.max_buffer_bytes) return fail(EPERM);
  b.buffer_bytes = (size + 4095) / 4096 * 4096;
  return static_cast<int>(b.buffer_bytes);
}

}  // extern "C"

namespace tl::daq::detail {

// poll(2) on the fake's clock: it waits (moves the clock) until the command's data is readable
// or the timeout; a detached board keeps the mask empty (comedi_poll), so poll only times out.
int poll_readable(int fd, int timeout_ms) {
  comedi_t* it = handle(fd);
  const std::uint64_t from = g_now_ns, to = g_now_ns + std::uint64_t(timeout_ms) * 1'000'000;
  std::optional<std::uint64_t> when;
  if (!detached_at(it, from)) {
    if (readable_at(it, from)) return 1;
    when = earliest(from, to, [&](std::uint64_t t) { return readable_at(it, t); });
    const auto gone = earliest(from, to, [&](std::uint64_t t) { return detached_at(it, t); });
    if (gone && when && *gone <= *when) when.reset();
  }
  g_now_ns = when.value_or(to);
  g_calls.board_time_s = static_cast<double>(g_now_ns) * 1e-9;
  return when ? 1 : 0;
}

// read(2) of the command's data (comedi_read): what the buffer holds; then EPIPE after an
// overflow, 0 once the command has ended; ENODEV once detached.
long read_available(int fd, void* buffer, std::size_t n) {
  comedi_t* it = handle(fd);
  Board& b = of(it);
  if (detached_at(it, g_now_ns)) return fail(ENODEV);
  const std::size_t bps = sample_size(b);
  const std::size_t nch = n_chan();
  const std::size_t have = bytes_in_buffer(it, g_now_ns) - it->delivered_bytes;
  if (have == 0) {
    if (overflowed_at(it, g_now_ns)) return fail(EPIPE);
    if (complete_at(it, g_now_ns)) return 0;
    // The kernel's read would block; the code under test must poll first.
    throw std::logic_error("read of a running command with nothing to read");
  }
  const std::size_t len = std::min({n, b.chunk_bytes, have});
  auto* out = static_cast<unsigned char*>(buffer);
  // The byte stream is the little-endian samples in chanlist order, scan after scan; a read may
  // end in the middle of a sample.
  for (std::size_t i = 0; i < len; ++i) {
    const std::size_t pos = it->delivered_bytes + i;
    const std::size_t byte = pos % bps;
    if (byte == 0) {
      const unsigned ch = CR_CHAN(g_calls.last_chanlist[(pos / bps) % nch]);
      const lsampl_t v = next_sample(it, ch);
      if (b.lsampl) {
        std::memcpy(it->sample_bytes, &v, sizeof v);
      } else {
        const auto s = static_cast<sampl_t>(v);
        std::memcpy(it->sample_bytes, &s, sizeof s);
      }
    }
    out[i] = it->sample_bytes[byte];
  }
  it->delivered_bytes += len;
  return static_cast<long>(len);
}

}  // namespace tl::daq::detail
