// Software-timed acquisition: one comedi_data_read per channel, each scan paced by the clock.
#include <comedilib.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "common/number_format.hpp"
#include "daq/comedi_calibration.hpp"
#include "daq/comedi_device.hpp"
#include "daq/comedi_terms.hpp"

namespace tl::daq {

namespace {

using Clock = std::chrono::steady_clock;

// The multiplexer's settling time before each software-timed conversion. A switched channel
// settles in a few µs from a low-impedance source such as the dynamometer's bridge amplifiers,
// and the boards convert in 5 (NI E) to 15 µs (DAS-16); 20 µs is a generous margin (the
// kernel's INSN_WAIT accepts less than 100 µs) and costs 0.12 ms a scan of six channels,
// nothing at software-timed rates.
constexpr unsigned kSettlingNs = 20'000;

// Sleeps until `due`, waking often enough to notice a stop request; false when one came.
bool wait_until(Clock::time_point due, const std::stop_token& stop) {
  while (Clock::now() < due) {
    if (stop.stop_requested()) break;
    std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
  }
  return !stop.stop_requested();
}

// The scans that started more than one period late, and the worst of them.
struct Lateness {
  std::size_t late = 0;
  double worst_s = 0.0;

  void add(double lag_s, double period_s) {
    if (lag_s > period_s) {
      ++late;
      worst_s = std::max(worst_s, lag_s);
    }
  }
  void note(double rate_hz, Point& p) const {
    if (late > 0)
      p.notes.push_back(std::to_string(late) + " scans started more than one period late (worst " +
                        short_number(worst_s * 1000.0) + " ms): the computer could not keep " +
                        short_number(rate_hz) + " Hz by software timing");
  }
};

}  // namespace

void ComediDevice::read_scan(std::size_t scan, std::vector<std::uint32_t>& raw) {
  const unsigned aref = detail::comedi_aref(acq_.aref);
  for (const unsigned ch : acq_.channels) {
    lsampl_t d = 0;
    // comedi_data_read_delayed switches the multiplexer, waits, then converts: a plain
    // comedi_data_read converts at once and reads the previous channel's voltage into this one.
    if (comedi_data_read_delayed(dev_, subdevice_, ch, acq_.range, aref, &d, kSettlingNs) < 0) {
      AcquisitionError e = detail::comedi_error(
          options_.path, "comedi_data_read_delayed (scan " + std::to_string(scan + 1) + " of " +
                             std::to_string(acq_.scans) + ")");
      if (e.kind() == ErrorKind::DeviceGone) close();
      throw e;
    }
    raw.push_back(d);
  }
}

Point ComediDevice::acquire_by_reads(std::stop_token stop, const ProgressCallback& progress) {
  Point p = new_point(false);
  const detail::ScanConversion conv = calibration_->conversion(dev_, subdevice_, acq_, info_);
  p.converter = conv.description;
  p.raw.reserve(acq_.scans * acq_.channels.size());
  p.started = std::chrono::system_clock::now();
  const auto wall0 = Clock::now();
  const std::chrono::duration<double> period(1.0 / acq_.rate_hz);
  const std::size_t report_every = progress_interval(acq_.rate_hz);
  Lateness lateness;
  std::vector<double> last(acq_.channels.size());

  for (std::size_t s = 0; s < acq_.scans; ++s) {
    const auto due =
        wall0 + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(s));
    if (!wait_until(due, stop)) throw cancellation(options_.path, "acquisition");
    lateness.add(std::chrono::duration<double>(Clock::now() - due).count(), period.count());
    read_scan(s, p.raw);
    if (progress && ((s + 1) % report_every == 0 || s + 1 == acq_.scans)) {
      conv.scan_volts(p.raw, s, last);
      progress({s + 1, acq_.scans, last});
    }
  }
  lateness.note(acq_.rate_hz, p);
  p.elapsed_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  conv.finish(p);
  return p;
}

}  // namespace tl::daq
