// The Comedi board: open, describe, and acquire by command (or by software-timed reads), in volts.
#include "daq/comedi_device.hpp"

#include <comedilib.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "daq/comedi_stream.hpp"

namespace tl::daq {

struct ComediDevice::Converter {
  bool polynomial = false;  // softcal or hardcal polynomial; else comedi_to_phys
  comedi_polynomial_t poly{};
  mutable comedi_range range{};  // comedi_to_phys takes a non-const pointer
  lsampl_t maxdata = 0;

  double operator()(lsampl_t raw) const {
    return polynomial ? comedi_to_physical(raw, &poly) : comedi_to_phys(raw, &range, maxdata);
  }
};

namespace {

std::string unit_name(unsigned unit) {
  switch (unit) {
    case UNIT_volt:
      return "V";
    case UNIT_mA:
      return "mA";
    default:
      return "";
  }
}

RangeInfo to_range_info(const comedi_range& r) { return {r.min, r.max, unit_name(r.unit)}; }

unsigned comedi_aref(Aref a) {
  switch (a) {
    case Aref::Ground:
      return AREF_GROUND;
    case Aref::Common:
      return AREF_COMMON;
    case Aref::Differential:
      return AREF_DIFF;
    case Aref::Other:
      return AREF_OTHER;
  }
  return AREF_GROUND;
}

int aref_flag(Aref a) {
  switch (a) {
    case Aref::Ground:
      return SDF_GROUND;
    case Aref::Common:
      return SDF_COMMON;
    case Aref::Differential:
      return SDF_DIFF;
    case Aref::Other:
      return SDF_OTHER;
  }
  return SDF_GROUND;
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

std::string subdevice_type_name(int type) {
  switch (type) {
    case COMEDI_SUBD_UNUSED:
      return "unused";
    case COMEDI_SUBD_AI:
      return "analog input";
    case COMEDI_SUBD_AO:
      return "analog output";
    case COMEDI_SUBD_DI:
      return "digital input";
    case COMEDI_SUBD_DO:
      return "digital output";
    case COMEDI_SUBD_DIO:
      return "digital I/O";
    case COMEDI_SUBD_COUNTER:
      return "counter";
    case COMEDI_SUBD_TIMER:
      return "timer";
    case COMEDI_SUBD_MEMORY:
      return "memory";
    case COMEDI_SUBD_CALIB:
      return "calibration";
    case COMEDI_SUBD_PROC:
      return "processor";
    case COMEDI_SUBD_SERIAL:
      return "serial";
    case COMEDI_SUBD_PWM:
      return "pwm";
    default:
      return "type " + std::to_string(type);
  }
}

// comedi_open failed: errno says why. ENODEV here means a device file with no board attached,
// which to a person is "no device", not "the device went away".
AcquisitionError open_error(const std::string& path) {
  const int e = comedi_errno();
  const std::string words = comedi_strerror(e);
  ErrorKind kind = kind_from_errno(e);
  if (kind == ErrorKind::DeviceGone) kind = ErrorKind::NoDevice;
  std::string advice = advice_for(kind, path);
  if (e == ENODEV) advice = "The device file exists but no board is attached to it. " + advice;
  // /dev/null, a plain file, a serial port: opened, but it does not answer Comedi's ioctls.
  if (e == ENOTTY || e == EINVAL) {
    kind = ErrorKind::NoDevice;
    advice = "This is not a Comedi device file; boards appear as /dev/comedi0, /dev/comedi1, ... "
             "('tunnellab devices' lists them, '--device mock' runs the simulated tunnel)";
  }
  return AcquisitionError(kind, path, "comedi_open", words, advice);
}

// Numbers in this file's messages, as every message shows them.
std::string fmt(double v) { return short_number(v); }

}  // namespace

ComediDevice::ComediDevice(ComediOptions options) : options_(std::move(options)) {}

ComediDevice::~ComediDevice() { close(); }

AcquisitionError ComediDevice::error(std::string operation) const {
  const int e = comedi_errno();
  return error_from_errno(e, options_.path, std::move(operation), comedi_strerror(e));
}

void ComediDevice::open() {
  if (dev_) return;
  // With the default (NaN) behaviour comedi_to_phys turns the ends of the scale into NaN; we keep
  // numbers and flag those samples from their raw counts instead.
  comedi_set_global_oor_behavior(COMEDI_OOR_NUMBER);
  comedi_t* dev = comedi_open(options_.path.c_str());
  if (!dev) throw open_error(options_.path);
  dev_ = dev;
  try {
    const int sd = comedi_find_subdevice_by_type(dev, COMEDI_SUBD_AI, 0);
    if (sd < 0)
      throw AcquisitionError(
          ErrorKind::Unsupported, options_.path, "comedi_find_subdevice_by_type",
          "the board has no analog-input subdevice",
          "Name the board that reads the load cells ('tunnellab devices' lists them)");
    subdevice_ = static_cast<unsigned>(sd);
    const int flags = comedi_get_subdevice_flags(dev, subdevice_);
    if (flags < 0) throw error("comedi_get_subdevice_flags");
    flags_ = static_cast<unsigned>(flags);

    DeviceInfo inf;
    inf.name = options_.path;
    const char* drv = comedi_get_driver_name(dev);
    const char* brd = comedi_get_board_name(dev);
    inf.driver = drv ? drv : "";
    inf.board = brd ? brd : "";
    inf.subdevice = subdevice_;
    inf.hardware_timed = (flags_ & SDF_CMD) != 0;
    const int nch = comedi_get_n_channels(dev, subdevice_);
    if (nch < 0) throw error("comedi_get_n_channels");
    for (int ch = 0; ch < nch; ++ch) {
      ChannelInfo ci;
      ci.index = static_cast<unsigned>(ch);
      ci.maxdata = comedi_get_maxdata(dev, subdevice_, static_cast<unsigned>(ch));
      if (ci.maxdata == 0) throw error("comedi_get_maxdata");
      const int nr = comedi_get_n_ranges(dev, subdevice_, static_cast<unsigned>(ch));
      if (nr < 0) throw error("comedi_get_n_ranges");
      for (int r = 0; r < nr; ++r) {
        const comedi_range* rg =
            comedi_get_range(dev, subdevice_, static_cast<unsigned>(ch), static_cast<unsigned>(r));
        if (!rg) throw error("comedi_get_range");
        ci.ranges.push_back(to_range_info(*rg));
      }
      inf.channels.push_back(std::move(ci));
    }
    info_ = std::move(inf);

    if (flags_ & SDF_SOFT_CALIBRATED) {
      std::string path = options_.calibration_file;
      if (path.empty()) {
        if (char* p = comedi_get_default_calibration_path(dev)) {
          path = p;
          std::free(p);
        }
      }
      calibration_path_ = path;
      calibration_ = path.empty() ? nullptr : comedi_parse_calibration_file(path.c_str());
      if (!calibration_ && !options_.calibration_file.empty())
        throw tl::InputError(options_.calibration_file, 0, "",
                             "not a readable Comedi calibration file (make one with "
                             "'comedi_soft_calibrate -f " +
                                 options_.path + "')");
    }
  } catch (...) {
    close();
    throw;
  }
}

void ComediDevice::close() {
  if (calibration_) {
    comedi_cleanup_calibration(static_cast<comedi_calibration_t*>(calibration_));
    calibration_ = nullptr;
  }
  if (dev_) {
    comedi_close(dev_);
    dev_ = nullptr;
  }
}

DeviceInfo ComediDevice::info() {
  open();
  return info_;
}

void ComediDevice::check_config(const AcquisitionConfig& config) const {
  // The board's own limit on the rate is found by comedi_command_test at acquisition time.
  validate_config(config, info_, 1e9);
  if ((static_cast<int>(flags_) & aref_flag(config.aref)) == 0)
    throw tl::InputError("", 0, "aref",
                         "the board's analog input does not offer the " +
                             std::string(to_string(config.aref)) + " reference");
}

void ComediDevice::configure(const AcquisitionConfig& config) {
  open();
  check_config(config);
  acq_ = config;
}

std::vector<ComediDevice::Converter> ComediDevice::converters(const AcquisitionConfig& config,
                                                              std::string& description) {
  std::vector<Converter> out;
  bool all_poly = true, any_poly = false;
  for (const unsigned ch : config.channels) {
    Converter c;
    c.maxdata = info_.channels[ch].maxdata;
    const comedi_range* rg = comedi_get_range(dev_, subdevice_, ch, config.range);
    if (!rg) throw error("comedi_get_range");
    c.range = *rg;
    if (flags_ & SDF_SOFT_CALIBRATED) {
      c.polynomial = calibration_ &&
                     comedi_get_softcal_converter(subdevice_, ch, config.range, COMEDI_TO_PHYSICAL,
                                                  static_cast<comedi_calibration_t*>(calibration_),
                                                  &c.poly) == 0;
    } else {
      c.polynomial = comedi_get_hardcal_converter(dev_, subdevice_, ch, config.range,
                                                  COMEDI_TO_PHYSICAL, &c.poly) == 0;
    }
    all_poly = all_poly && c.polynomial;
    any_poly = any_poly || c.polynomial;
    out.push_back(c);
  }
  if (flags_ & SDF_SOFT_CALIBRATED) {
    if (all_poly)
      description = "softcal " + calibration_path_;
    else
      description = std::string(any_poly ? "softcal (some channels) " : "linear ") +
                    "(uncalibrated: the board is soft-calibrated but " +
                    (calibration_path_.empty()
                         ? std::string("has no calibration file")
                         : "'" + calibration_path_ + "' has no entry for every channel and range") +
                    "; run 'comedi_soft_calibrate -f " + options_.path + "')";
  } else {
    description = all_poly ? "hardcal" : (any_poly ? "hardcal (some channels), linear" : "linear");
  }
  return out;
}

void ComediDevice::finish(Point& point, const std::vector<Converter>& conv) const {
  const std::size_t nch = point.channels.size();
  point.volts.resize(point.raw.size());
  for (std::size_t i = 0; i < point.raw.size(); ++i) point.volts[i] = conv[i % nch](point.raw[i]);
  point.stats = summarize(point);
}

Point ComediDevice::acquire(std::stop_token stop, const ProgressCallback& progress) {
  open();
  check_config(acq_);
  // Both paths share the point's header; each fills raw and its own notes.
  bool by_command = (flags_ & SDF_CMD) != 0;
  std::vector<std::string> notes;
  if (!by_command) notes.push_back("the board has no command support: software-timed reads");
  if (by_command && comedi_get_read_subdevice(dev_) != static_cast<int>(subdevice_) &&
      comedi_set_read_subdevice(dev_, subdevice_) < 0) {
    by_command = false;
    notes.push_back("the analog input is not the board's read subdevice: software-timed reads");
  }
  if (by_command && 1e9 / acq_.rate_hz > static_cast<double>(UINT_MAX)) {
    by_command = false;
    notes.push_back("the scan period is too long for a board-timed command: software-timed reads");
  }
  Point p = by_command ? acquire_by_command(stop, progress) : acquire_by_reads(stop, progress);
  p.notes.insert(p.notes.begin(), notes.begin(), notes.end());
  return p;
}

Point ComediDevice::acquire_by_command(std::stop_token stop, const ProgressCallback& progress) {
  const std::size_t nch = acq_.channels.size();
  const unsigned aref = comedi_aref(acq_.aref);
  std::vector<unsigned> chanlist;
  for (const unsigned ch : acq_.channels) chanlist.push_back(CR_PACK(ch, acq_.range, aref));

  comedi_cmd cmd;
  std::memset(&cmd, 0, sizeof cmd);
  const auto period_ns = static_cast<unsigned>(std::lround(1e9 / acq_.rate_hz));
  if (comedi_get_cmd_generic_timed(dev_, subdevice_, &cmd, static_cast<unsigned>(nch), period_ns) <
      0) {
    // The library's words now, before the reads change comedi_errno().
    const std::string note = std::string("the board offers no generic timed command (") +
                             comedi_strerror(comedi_errno()) + "): software-timed reads";
    Point p = acquire_by_reads(stop, progress);
    p.notes.insert(p.notes.begin(), note);
    return p;
  }
  cmd.chanlist = chanlist.data();
  cmd.chanlist_len = static_cast<unsigned>(nch);
  cmd.scan_end_arg = static_cast<unsigned>(nch);
  cmd.stop_src = TRIG_COUNT;
  cmd.stop_arg = static_cast<unsigned>(acq_.scans);

  // comedi_command_test adjusts what it cannot do and says so; two passes are usually enough
  // (demo/cmd.c), a third catches boards whose adjustments interact.
  int ret = 0;
  for (int pass = 0; pass < 3; ++pass) {
    ret = comedi_command_test(dev_, &cmd);
    if (ret < 0) throw error("comedi_command_test");
    if (ret == 0) break;
  }
  if (ret != 0)
    throw AcquisitionError(
        ErrorKind::Unsupported, options_.path, "comedi_command_test", cmdtest_message(ret),
        "The board refused a timed acquisition of " + std::to_string(nch) + " channels at " +
            fmt(acq_.rate_hz) + " Hz; try fewer channels or a lower rate");
  if (cmd.stop_src != TRIG_COUNT || cmd.stop_arg != acq_.scans)
    throw AcquisitionError(ErrorKind::Unsupported, options_.path, "comedi_command_test",
                           "the board cannot stop after " + std::to_string(acq_.scans) + " scans",
                           "Try fewer scans per point");

  Point p;
  p.device = options_.path;
  p.channels = acq_.channels;
  for (const unsigned ch : acq_.channels) {
    p.ranges.push_back(info_.channels[ch].ranges[acq_.range]);
    p.maxdata.push_back(info_.channels[ch].maxdata);
  }
  p.rate_hz = acq_.rate_hz;
  p.hardware_timed = true;
  p.scans = acq_.scans;
  if (cmd.scan_begin_src == TRIG_TIMER && cmd.scan_begin_arg != period_ns &&
      cmd.scan_begin_arg > 0) {
    p.rate_hz = 1e9 / cmd.scan_begin_arg;
    p.notes.push_back("the board adjusted the scan period from " + std::to_string(period_ns) +
                      " ns to " + std::to_string(cmd.scan_begin_arg) + " ns (" + fmt(p.rate_hz) +
                      " Hz instead of " + fmt(acq_.rate_hz) + " Hz)");
  } else if (cmd.scan_begin_src != TRIG_TIMER) {
    p.notes.push_back("the board paces scans by its conversion clock, not a scan timer");
  }
  std::vector<Converter> conv = converters(acq_, p.converter);

  p.started = std::chrono::system_clock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  if (comedi_command(dev_, &cmd) < 0) throw error("comedi_command");

  // From here on, any exit must stop the command so that the board can be used again.
  auto fail = [&](AcquisitionError e) -> AcquisitionError {
    if (e.kind() == ErrorKind::DeviceGone) {
      close();
    } else {
      comedi_cancel(dev_, subdevice_);
    }
    return e;
  };

  const std::size_t bytes_per_sample = (flags_ & SDF_LSAMPL) ? sizeof(lsampl_t) : sizeof(sampl_t);
  const std::size_t total = acq_.scans * nch;
  p.raw.reserve(total);
  std::vector<unsigned char> buf(std::size_t{1} << 16);
  std::size_t carry = 0;  // bytes of a partial sample kept from the previous read
  const double timeout_ms = options_.timeout_s * 1000.0 + 2000.0 / p.rate_hz;
  double waited_ms = 0.0;
  constexpr int kSliceMs = 100;  // how often a cancellation request is noticed while waiting
  const std::size_t report_every =
      std::max<std::size_t>(1, static_cast<std::size_t>(p.rate_hz / 20.0));
  std::size_t reported = 0;
  std::vector<double> last(nch);

  while (p.raw.size() < total) {
    if (stop.stop_requested())
      throw fail(AcquisitionError(ErrorKind::Cancelled, options_.path, "acquisition", "cancelled",
                                  advice_for(ErrorKind::Cancelled, options_.path)));
    errno = 0;
    const long n =
        detail::comedi_read_stream(dev_, buf.data() + carry, buf.size() - carry, kSliceMs);
    if (n < 0) {
      const int e = errno;
      if (e == EAGAIN) {
        waited_ms += kSliceMs;
        if (waited_ms >= timeout_ms)
          throw fail(AcquisitionError(ErrorKind::Timeout, options_.path, "read",
                                      "no data for " + fmt(waited_ms / 1000.0) + " s after " +
                                          std::to_string(p.raw.size() / nch) + " of " +
                                          std::to_string(acq_.scans) + " scans",
                                      advice_for(ErrorKind::Timeout, options_.path)));
        continue;
      }
      const std::string where = "read (after " + std::to_string(p.raw.size() / nch) + " of " +
                                std::to_string(acq_.scans) + " scans)";
      throw fail(error_from_errno(e, options_.path, where, comedi_strerror(e)));
    }
    if (n == 0)
      throw fail(AcquisitionError(ErrorKind::Failed, options_.path, "read",
                                  "the board ended the command after " +
                                      std::to_string(p.raw.size() / nch) + " of " +
                                      std::to_string(acq_.scans) + " scans",
                                  advice_for(ErrorKind::Failed, options_.path)));
    waited_ms = 0.0;
    const std::size_t have = carry + static_cast<std::size_t>(n);
    const std::size_t whole = have / bytes_per_sample;
    for (std::size_t i = 0; i < whole && p.raw.size() < total; ++i) {
      if (bytes_per_sample == sizeof(lsampl_t)) {
        lsampl_t v;
        std::memcpy(&v, buf.data() + i * bytes_per_sample, sizeof v);
        p.raw.push_back(v);
      } else {
        sampl_t v;
        std::memcpy(&v, buf.data() + i * bytes_per_sample, sizeof v);
        p.raw.push_back(v);
      }
    }
    carry = have - whole * bytes_per_sample;
    std::memmove(buf.data(), buf.data() + whole * bytes_per_sample, carry);
    const std::size_t done = p.raw.size() / nch;
    if (progress && done > 0 && (done - reported >= report_every || done == acq_.scans)) {
      reported = done;
      for (std::size_t k = 0; k < nch; ++k) last[k] = conv[k](p.raw[(done - 1) * nch + k]);
      progress({done, acq_.scans, last});
    }
  }
  comedi_cancel(dev_, subdevice_);  // the command has stopped itself; this leaves the board idle
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  finish(p, conv);
  return p;
}

Point ComediDevice::acquire_by_reads(std::stop_token stop, const ProgressCallback& progress) {
  const std::size_t nch = acq_.channels.size();
  const unsigned aref = comedi_aref(acq_.aref);
  Point p;
  p.device = options_.path;
  p.channels = acq_.channels;
  for (const unsigned ch : acq_.channels) {
    p.ranges.push_back(info_.channels[ch].ranges[acq_.range]);
    p.maxdata.push_back(info_.channels[ch].maxdata);
  }
  p.rate_hz = acq_.rate_hz;
  p.hardware_timed = false;
  p.scans = acq_.scans;
  std::vector<Converter> conv = converters(acq_, p.converter);
  p.raw.reserve(acq_.scans * nch);
  p.started = std::chrono::system_clock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  const std::chrono::duration<double> period(1.0 / acq_.rate_hz);
  const std::size_t report_every =
      std::max<std::size_t>(1, static_cast<std::size_t>(acq_.rate_hz / 20.0));
  std::size_t late = 0;
  double worst_late_s = 0.0;
  std::vector<double> last(nch);

  for (std::size_t s = 0; s < acq_.scans; ++s) {
    const auto due = wall0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 period * static_cast<double>(s));
    while (std::chrono::steady_clock::now() < due) {
      if (stop.stop_requested()) break;
      std::this_thread::sleep_until(
          std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
    }
    if (stop.stop_requested())
      throw AcquisitionError(ErrorKind::Cancelled, options_.path, "acquisition", "cancelled",
                             advice_for(ErrorKind::Cancelled, options_.path));
    const double lag =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - due).count();
    if (lag > period.count()) {
      ++late;
      worst_late_s = std::max(worst_late_s, lag);
    }
    for (std::size_t k = 0; k < nch; ++k) {
      lsampl_t d = 0;
      if (comedi_data_read(dev_, subdevice_, acq_.channels[k], acq_.range, aref, &d) < 0) {
        AcquisitionError e = error("comedi_data_read (scan " + std::to_string(s + 1) + " of " +
                                   std::to_string(acq_.scans) + ")");
        if (e.kind() == ErrorKind::DeviceGone) close();
        throw e;
      }
      p.raw.push_back(d);
    }
    if (progress && ((s + 1) % report_every == 0 || s + 1 == acq_.scans)) {
      for (std::size_t k = 0; k < nch; ++k) last[k] = conv[k](p.raw[s * nch + k]);
      progress({s + 1, acq_.scans, last});
    }
  }
  if (late > 0)
    p.notes.push_back(std::to_string(late) + " scans started more than one period late (worst " +
                      fmt(worst_late_s * 1000.0) + " ms): the computer could not keep " +
                      fmt(acq_.rate_hz) + " Hz by software timing");
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  finish(p, conv);
  return p;
}

BoardSummary describe_comedi_board(const std::string& path) {
  BoardSummary b;
  b.path = path;
  comedi_t* dev = comedi_open(path.c_str());
  if (!dev) {
    b.error = open_error(path).what();
    return b;
  }
  const char* drv = comedi_get_driver_name(dev);
  const char* brd = comedi_get_board_name(dev);
  b.driver = drv ? drv : "";
  b.board = brd ? brd : "";
  const int n = comedi_get_n_subdevices(dev);
  for (int i = 0; i < n; ++i) {
    SubdeviceSummary s;
    s.index = static_cast<unsigned>(i);
    s.type = subdevice_type_name(comedi_get_subdevice_type(dev, s.index));
    const int nch = comedi_get_n_channels(dev, s.index);
    s.channels = nch > 0 ? static_cast<unsigned>(nch) : 0;
    const int flags = comedi_get_subdevice_flags(dev, s.index);
    s.commands = flags >= 0 && (flags & SDF_CMD);
    if (nch > 0) {
      s.maxdata = comedi_get_maxdata(dev, s.index, 0);
      const int nr = comedi_get_n_ranges(dev, s.index, 0);
      for (int r = 0; r < nr; ++r)
        if (const comedi_range* rg = comedi_get_range(dev, s.index, 0, static_cast<unsigned>(r)))
          s.ranges.push_back(to_range_info(*rg));
    }
    b.subdevices.push_back(std::move(s));
  }
  if (n < 0) b.error = std::string("comedi_get_n_subdevices: ") + comedi_strerror(comedi_errno());
  comedi_close(dev);
  return b;
}

}  // namespace tl::daq
