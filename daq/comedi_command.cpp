// Board-timed acquisition: set up and test a Comedi command, stream its samples, stop it.
#include <comedilib.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "common/number_format.hpp"
#include "daq/comedi_calibration.hpp"
#include "daq/comedi_command_test.hpp"
#include "daq/comedi_device.hpp"
#include "daq/comedi_stream.hpp"
#include "daq/comedi_terms.hpp"

namespace tl::daq {

namespace {

std::vector<unsigned> packed_channel_list(const AcquisitionConfig& acq) {
  const unsigned aref = detail::comedi_aref(acq.aref);
  std::vector<unsigned> chanlist;
  for (const unsigned ch : acq.channels) chanlist.push_back(CR_PACK(ch, acq.range, aref));
  return chanlist;
}

// The board's generic timed command for the channel list at period_ns, stopping after the
// configured scans; false when the board offers none (comedi_errno() says why). comedilib
// prefers scans that follow each other on a conversion timer (TRIG_FOLLOW + TRIG_TIMER, all a
// non-burst DAS-16 offers) to a scan timer, and a TRIG_NOW start to TRIG_INT (lib/cmd.c).
bool generic_timed_command(comedi_t* dev, unsigned subdevice, const AcquisitionConfig& acq,
                           unsigned period_ns, std::vector<unsigned>& chanlist, comedi_cmd& cmd) {
  const auto nch = static_cast<unsigned>(chanlist.size());
  std::memset(&cmd, 0, sizeof cmd);
  if (comedi_get_cmd_generic_timed(dev, subdevice, &cmd, nch, period_ns) < 0) return false;
  cmd.chanlist = chanlist.data();
  cmd.chanlist_len = nch;
  cmd.scan_end_arg = nch;
  cmd.stop_src = TRIG_COUNT;
  cmd.stop_arg = static_cast<unsigned>(acq.scans);
  // comedilib rounds the conversion period to nearest, so on two timers channels × convert_arg
  // can exceed the scan period and a driver lengthens the scan to fit (its test inside
  // comedi_get_cmd_generic_timed already has); rounding down keeps the scan period asked for.
  if (cmd.scan_begin_src == TRIG_TIMER && cmd.convert_src == TRIG_TIMER) {
    cmd.scan_begin_arg = period_ns;
    cmd.convert_arg = std::max(1u, period_ns / nch);
  }
  // Without it many boards (cb_pcidas, ni_mio) hand data over only when their FIFO is half
  // full: a slow, short point would wait seconds for its first scan, or for ever.
  cmd.flags |= TRIG_WAKE_EOS;
  return true;
}

// The scan period the command runs at, in ns: the scan timer, or for scans that follow each other
// the conversion timer once per channel; 0 when an external signal paces it.
double command_scan_period_ns(const comedi_cmd& cmd) {
  if (cmd.scan_begin_src == TRIG_TIMER) return cmd.scan_begin_arg;
  if (cmd.scan_begin_src == TRIG_FOLLOW && cmd.convert_src == TRIG_TIMER)
    return static_cast<double>(cmd.convert_arg) * cmd.chanlist_len;
  return 0.0;
}

// The scan rate the tested command runs at, into p.rate_hz (which holds the rate asked for, of
// period period_ns), with a note when it is not the one asked for.
void use_tested_scan_period(const comedi_cmd& cmd, unsigned period_ns, Point& p) {
  const double asked_hz = p.rate_hz;
  const double period = command_scan_period_ns(cmd);
  if (cmd.scan_begin_src == TRIG_FOLLOW)
    p.notes.push_back("the board starts each scan when the last one ends; its conversion clock (" +
                      std::to_string(cmd.convert_arg) + " ns per channel) sets the scan rate");
  if (period <= 0.0) {
    p.notes.push_back("the board paces scans by an external signal: the rate is not known");
    return;
  }
  if (period == static_cast<double>(period_ns)) return;
  p.rate_hz = 1e9 / period;
  p.notes.push_back("the board adjusted the scan period from " + std::to_string(period_ns) +
                    " ns to " + std::to_string(std::llround(period)) + " ns (" +
                    short_number(p.rate_hz) + " Hz instead of " + short_number(asked_hz) + " Hz)");
}

// Makes the kernel's buffer hold the whole point when the board's limit allows (it never
// shrinks it); returns its size in bytes afterwards, 0 when the board does not say.
std::size_t enlarge_buffer(comedi_t* dev, unsigned subdevice, std::size_t point_bytes) {
  const int size = comedi_get_buffer_size(dev, subdevice);
  const int max = comedi_get_max_buffer_size(dev, subdevice);
  if (size < 0) return 0;
  const std::size_t want = std::min(point_bytes, max > 0 ? static_cast<std::size_t>(max) : 0);
  if (want > static_cast<std::size_t>(size)) {
    const int now = comedi_set_buffer_size(dev, subdevice, static_cast<unsigned>(want));
    if (now > 0) return static_cast<std::size_t>(now);
  }
  return static_cast<std::size_t>(size);
}

// The command's byte stream as samples: a read may end inside a sample, whose first bytes wait
// at the start of the buffer for the rest.
class SampleDecoder {
 public:
  explicit SampleDecoder(std::size_t sample_bytes) : sample_bytes_(sample_bytes) {}

  unsigned char* space() { return buf_.data() + carry_; }
  std::size_t space_size() const { return buf_.size() - carry_; }

  // Appends the whole samples of the n bytes just read into space() to raw, up to `total`.
  void decode(std::size_t n, std::size_t total, std::vector<std::uint32_t>& raw) {
    const std::size_t have = carry_ + n;
    const std::size_t whole = have / sample_bytes_;
    for (std::size_t i = 0; i < whole && raw.size() < total; ++i) {
      if (sample_bytes_ == sizeof(lsampl_t)) {
        lsampl_t v;
        std::memcpy(&v, buf_.data() + i * sample_bytes_, sizeof v);
        raw.push_back(v);
      } else {
        sampl_t v;
        std::memcpy(&v, buf_.data() + i * sample_bytes_, sizeof v);
        raw.push_back(v);
      }
    }
    carry_ = have - whole * sample_bytes_;
    std::memmove(buf_.data(), buf_.data() + whole * sample_bytes_, carry_);
  }

 private:
  std::size_t sample_bytes_;
  std::vector<unsigned char> buf_ = std::vector<unsigned char>(std::size_t{1} << 16);
  std::size_t carry_ = 0;  // bytes of a partial sample kept from the previous read
};

// What streaming a running command needs besides the point it fills.
struct Stream {
  comedi_t* dev;
  unsigned subdevice;
  const std::string& device;  // the device file, for messages
  std::size_t sample_bytes;   // sizeof(lsampl_t) on SDF_LSAMPL boards, else sizeof(sampl_t)
  double slack_s;             // ComediOptions::timeout_s
  std::size_t buffer_bytes;   // the kernel's buffer for the subdevice, 0 when unknown

  // The longest wait for data before Timeout, with scans_left scans still to come at rate_hz of
  // nch channels: the slack and two scan periods, plus the time a board that ignores
  // TRIG_WAKE_EOS takes to fill half of its FIFO (it hands data over only then) or, when
  // sooner, to finish the point. The FIFOs of the boards Comedi drives hold 512 to 4096
  // samples; the allowance takes the largest.
  double timeout_ms(double rate_hz, std::size_t nch, std::size_t scans_left) const {
    constexpr double kFifoHalfSamples = 2048;
    const double batch_s = kFifoHalfSamples / (rate_hz * static_cast<double>(nch));
    const double rest_s = static_cast<double>(scans_left) / rate_hz;
    return 1000.0 * (slack_s + 2.0 / rate_hz + std::min(batch_s, rest_s));
  }
};

std::string scans_so_far(const Point& p) {
  return std::to_string(p.raw.size() / p.channels.size()) + " of " + std::to_string(p.scans) +
         " scans";
}

// The kernel's buffer filled before the program read it: the advice names a size above the
// buffer's present one (comedi_config's --read-buffer is in kB; a smaller one would shrink it).
AcquisitionError overflow(int err, const Stream& stream, const Point& p) {
  AcquisitionError e = error_from_errno(err, stream.device, "read (after " + scans_so_far(p) + ")",
                                        comedi_strerror(err));
  if (stream.buffer_bytes == 0) return e;
  const std::size_t kb = stream.buffer_bytes / 1024;
  return AcquisitionError(e.kind(), e.device(), e.operation(), e.words(),
                          e.advice() + "; it holds " + std::to_string(kb) + " kB now, so ask for " +
                              std::to_string(std::max<std::size_t>(4 * kb, 4096)) +
                              " or more, up to the kernel's maximum buffer size");
}

// A failed read of the stream: n == 0 is the board ending the command early, n < 0 an errno.
AcquisitionError read_failure(long n, int err, const Stream& stream, const Point& p) {
  if (n == 0)
    return AcquisitionError(ErrorKind::Failed, stream.device, "read",
                            "the board ended the command after " + scans_so_far(p),
                            advice_for(ErrorKind::Failed, stream.device));
  if (err == EPIPE) return overflow(err, stream, p);
  return error_from_errno(err, stream.device, "read (after " + scans_so_far(p) + ")",
                          comedi_strerror(err));
}

// Reads the running command's samples into p.raw until the point is whole, reporting progress.
// Returns the failure that ends the point early (the caller stops the command). An exception
// from the progress callback stops the command here, then goes through untouched.
std::optional<AcquisitionError> stream_samples(const Stream& stream,
                                               const detail::ScanConversion& conv,
                                               std::stop_token stop,
                                               const ProgressCallback& progress, Point& p) {
  const std::size_t nch = p.channels.size();
  const std::size_t total = p.scans * nch;
  p.raw.reserve(total);
  SampleDecoder decoder(stream.sample_bytes);
  double waited_ms = 0.0;
  constexpr int kSliceMs = 100;  // how often a cancellation request is noticed while waiting
  const std::size_t report_every = progress_interval(p.rate_hz);
  std::size_t reported = 0;
  std::vector<double> last(nch);

  while (p.raw.size() < total) {
    if (stop.stop_requested()) return cancellation(stream.device, "acquisition");
    errno = 0;
    const long n = detail::comedi_read_stream(stream.dev, stream.subdevice, decoder.space(),
                                              decoder.space_size(), kSliceMs);
    const int err = errno;
    if (n < 0 && err == EAGAIN) {
      waited_ms += kSliceMs;
      if (waited_ms >= stream.timeout_ms(p.rate_hz, nch, p.scans - p.raw.size() / nch))
        return AcquisitionError(
            ErrorKind::Timeout, stream.device, "read",
            "no data for " + short_number(waited_ms / 1000.0) + " s after " + scans_so_far(p),
            advice_for(ErrorKind::Timeout, stream.device));
      continue;
    }
    if (n <= 0) return read_failure(n, err, stream, p);
    waited_ms = 0.0;
    decoder.decode(static_cast<std::size_t>(n), total, p.raw);
    const std::size_t done = p.raw.size() / nch;
    if (progress && done > 0 && (done - reported >= report_every || done == p.scans)) {
      reported = done;
      conv.scan_volts(p.raw, done - 1, last);
      try {
        progress({done, p.scans, last});
      } catch (...) {
        // A command left running makes every later command on the board fail with EBUSY.
        comedi_cancel(stream.dev, stream.subdevice);
        throw;
      }
    }
  }
  return std::nullopt;
}

// Starts the tested command; a TRIG_INT start (what comedilib chooses for a board without
// TRIG_NOW) waits for comedi_internal_trigger and would otherwise never deliver a scan.
void start_command(comedi_t* dev, unsigned subdevice, comedi_cmd& cmd, const std::string& device) {
  if (comedi_command(dev, &cmd) < 0) throw detail::comedi_error(device, "comedi_command");
  if (cmd.start_src == TRIG_INT && comedi_internal_trigger(dev, subdevice, cmd.start_arg) < 0) {
    AcquisitionError e = detail::comedi_error(device, "comedi_internal_trigger");
    comedi_cancel(dev, subdevice);
    throw e;
  }
}

}  // namespace

Point ComediDevice::acquire_by_command(std::stop_token stop, const ProgressCallback& progress) {
  std::vector<unsigned> chanlist = packed_channel_list(acq_);
  comedi_cmd cmd;
  const auto period_ns = static_cast<unsigned>(std::lround(1e9 / acq_.rate_hz));
  auto by_reads = [&](const std::string& why) {
    Point p = acquire_by_reads(stop, progress);
    p.notes.insert(p.notes.begin(), why + ": software-timed reads");
    return p;
  };
  if (!generic_timed_command(dev_, subdevice_, acq_, period_ns, chanlist, cmd))
    // The library's words now, before the reads change comedi_errno().
    return by_reads(std::string("the board offers no generic timed command (") +
                    comedi_strerror(comedi_errno()) + ")");
  const detail::CommandTestResult tested = detail::test_command(dev_, cmd, options_.path);
  // The rate is fine but the multiplexer cannot follow the list: reads can.
  if (tested.stage == 5) return by_reads(detail::refusal(tested));
  if (tested.stage != 0)
    // Stages 3 and 4 are the board's limits on timing; 1 and 2 a command it cannot run at all.
    throw AcquisitionError(ErrorKind::Unsupported, options_.path, "comedi_command_test",
                           detail::refusal(tested),
                           tested.stage >= 3 ? "The board refused a timed acquisition of " +
                                                   std::to_string(acq_.channels.size()) +
                                                   " channels at " + short_number(acq_.rate_hz) +
                                                   " Hz; try fewer channels or a lower rate"
                                             : advice_for(ErrorKind::Unsupported, options_.path));
  if (cmd.stop_src != TRIG_COUNT || cmd.stop_arg != acq_.scans)
    throw AcquisitionError(ErrorKind::Unsupported, options_.path, "comedi_command_test",
                           "the board cannot stop after " + std::to_string(acq_.scans) + " scans",
                           "Try fewer scans per point");

  Point p = new_point(true);
  use_tested_scan_period(cmd, period_ns, p);
  const detail::ScanConversion conv = calibration_->conversion(dev_, subdevice_, acq_, info_);
  p.converter = conv.description;
  const std::size_t sample_bytes = (flags_ & SDF_LSAMPL) ? sizeof(lsampl_t) : sizeof(sampl_t);
  const Stream stream{
      dev_,
      subdevice_,
      options_.path,
      sample_bytes,
      options_.timeout_s,
      enlarge_buffer(dev_, subdevice_, acq_.scans * chanlist.size() * sample_bytes)};

  p.started = std::chrono::system_clock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  start_command(dev_, subdevice_, cmd, options_.path);
  if (auto failure = stream_samples(stream, conv, stop, progress, p)) {
    // The board must be left able to run the next command (or, once gone, closed).
    if (failure->kind() == ErrorKind::DeviceGone)
      close();
    else
      comedi_cancel(dev_, subdevice_);
    throw *failure;
  }
  comedi_cancel(dev_, subdevice_);  // the command has stopped itself; this leaves the board idle
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  conv.finish(p);
  return p;
}

}  // namespace tl::daq
