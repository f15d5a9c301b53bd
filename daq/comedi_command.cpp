// Board-timed acquisition: set up and test a Comedi command, stream its samples, stop it.
#include <comedilib.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "common/number_format.hpp"
#include "daq/comedi_calibration.hpp"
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
// configured scans; false when the board offers none (comedi_errno() says why).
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
  return true;
}

const char* cmdtest_message(int ret) {
  switch (ret) {
    case 1:
      return "invalid trigger source";
    case 2:
      return "trigger sources conflict";
    case 3:
      return "invalid trigger argument";
    case 4:
      return "trigger arguments conflict";
    case 5:
      return "invalid channel list";
    default:
      return "rejected";
  }
}

// Lets comedi_command_test adjust the command to what the board can do; throws Unsupported
// when it never settles or cannot stop after the configured scans.
void test_command(comedi_t* dev, comedi_cmd& cmd, const AcquisitionConfig& acq,
                  const std::string& device) {
  // comedi_command_test adjusts what it cannot do and says so; two passes are usually enough
  // (demo/cmd.c), a third catches boards whose adjustments interact.
  int ret = 0;
  for (int pass = 0; pass < 3; ++pass) {
    ret = comedi_command_test(dev, &cmd);
    if (ret < 0) throw detail::comedi_error(device, "comedi_command_test");
    if (ret == 0) break;
  }
  if (ret != 0)
    throw AcquisitionError(
        ErrorKind::Unsupported, device, "comedi_command_test", cmdtest_message(ret),
        "The board refused a timed acquisition of " + std::to_string(acq.channels.size()) +
            " channels at " + short_number(acq.rate_hz) +
            " Hz; try fewer channels or a lower rate");
  if (cmd.stop_src != TRIG_COUNT || cmd.stop_arg != acq.scans)
    throw AcquisitionError(ErrorKind::Unsupported, device, "comedi_command_test",
                           "the board cannot stop after " + std::to_string(acq.scans) + " scans",
                           "Try fewer scans per point");
}

// The scan rate the tested command runs at, into p.rate_hz (which holds the rate asked for, of
// period period_ns), with a note when it is not the one asked for.
void use_tested_scan_period(const comedi_cmd& cmd, unsigned period_ns, Point& p) {
  const double asked_hz = p.rate_hz;
  if (cmd.scan_begin_src == TRIG_TIMER && cmd.scan_begin_arg != period_ns &&
      cmd.scan_begin_arg > 0) {
    p.rate_hz = 1e9 / cmd.scan_begin_arg;
    p.notes.push_back("the board adjusted the scan period from " + std::to_string(period_ns) +
                      " ns to " + std::to_string(cmd.scan_begin_arg) + " ns (" +
                      short_number(p.rate_hz) + " Hz instead of " + short_number(asked_hz) +
                      " Hz)");
  } else if (cmd.scan_begin_src != TRIG_TIMER) {
    p.notes.push_back("the board paces scans by its conversion clock, not a scan timer");
  }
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
  const std::string& device;  // the device file, for messages
  std::size_t sample_bytes;   // sizeof(lsampl_t) on SDF_LSAMPL boards, else sizeof(sampl_t)
  double timeout_ms;          // the longest wait for data before Timeout
};

std::string scans_so_far(const Point& p) {
  return std::to_string(p.raw.size() / p.channels.size()) + " of " + std::to_string(p.scans) +
         " scans";
}

// A failed read of the stream: n == 0 is the board ending the command early, n < 0 an errno.
AcquisitionError read_failure(long n, int err, const Stream& stream, const Point& p) {
  if (n == 0)
    return AcquisitionError(ErrorKind::Failed, stream.device, "read",
                            "the board ended the command after " + scans_so_far(p),
                            advice_for(ErrorKind::Failed, stream.device));
  return error_from_errno(err, stream.device, "read (after " + scans_so_far(p) + ")",
                          comedi_strerror(err));
}

// Reads the running command's samples into p.raw until the point is whole, reporting progress.
// Returns the failure that ends the point early (the caller stops the command); an exception from
// the progress callback goes through untouched.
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
    const long n =
        detail::comedi_read_stream(stream.dev, decoder.space(), decoder.space_size(), kSliceMs);
    const int err = errno;
    if (n < 0 && err == EAGAIN) {
      waited_ms += kSliceMs;
      if (waited_ms >= stream.timeout_ms)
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
      progress({done, p.scans, last});
    }
  }
  return std::nullopt;
}

}  // namespace

Point ComediDevice::acquire_by_command(std::stop_token stop, const ProgressCallback& progress) {
  std::vector<unsigned> chanlist = packed_channel_list(acq_);
  comedi_cmd cmd;
  const auto period_ns = static_cast<unsigned>(std::lround(1e9 / acq_.rate_hz));
  if (!generic_timed_command(dev_, subdevice_, acq_, period_ns, chanlist, cmd)) {
    // The library's words now, before the reads change comedi_errno().
    const std::string note = std::string("the board offers no generic timed command (") +
                             comedi_strerror(comedi_errno()) + "): software-timed reads";
    Point p = acquire_by_reads(stop, progress);
    p.notes.insert(p.notes.begin(), note);
    return p;
  }
  test_command(dev_, cmd, acq_, options_.path);

  Point p = new_point(true);
  use_tested_scan_period(cmd, period_ns, p);
  const detail::ScanConversion conv = calibration_->conversion(dev_, subdevice_, acq_, info_);
  p.converter = conv.description;

  p.started = std::chrono::system_clock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  if (comedi_command(dev_, &cmd) < 0) throw detail::comedi_error(options_.path, "comedi_command");
  const Stream stream{dev_, options_.path,
                      (flags_ & SDF_LSAMPL) ? sizeof(lsampl_t) : sizeof(sampl_t),
                      options_.timeout_s * 1000.0 + 2000.0 / p.rate_hz};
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
