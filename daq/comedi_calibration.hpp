// How a Comedi board's counts become volts: its soft-calibration file, or the linear range of a
// board whose calibration DACs were set from its saved calibration (or have none).
#pragma once

#include <comedilib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "daq/comedi_device.hpp"

namespace tl::daq::detail {

// One channel's count-to-volts conversion.
struct Converter {
  bool polynomial = false;  // softcal polynomial; else comedi_to_phys
  comedi_polynomial_t poly{};
  mutable comedi_range range{};  // comedi_to_phys takes a non-const pointer
  lsampl_t maxdata = 0;

  double operator()(lsampl_t raw) const {
    return polynomial ? comedi_to_physical(raw, &poly) : comedi_to_phys(raw, &range, maxdata);
  }
};

// The converters of a scan's channels, in scan order, and what Point::converter says of them.
struct ScanConversion {
  std::vector<Converter> channels;
  // "softcal <file>", "linear, calibration <file> applied", "linear", or why it is uncalibrated
  std::string description;

  // Scan `scan` of scan-major counts in volts, one per channel, into `volts`.
  void scan_volts(const std::vector<std::uint32_t>& raw, std::size_t scan,
                  std::vector<double>& volts) const;
  // The point's volts from its counts, then its statistics.
  void finish(Point& point) const;
};

// What the board's calibration is, read once per open from the named file or comedilib's default
// path for the board: for a soft-calibrated board (SDF_SOFT_CALIBRATED) the polynomials that
// turn counts into volts; for a board with calibration DACs (a COMEDI_SUBD_CALIB subdevice, as
// NI E-series and cb_pcidas boards have) the DAC values comedi_calibrate saved, which the
// driver does not restore (NI boards reset them on attach). comedi_get_hardcal_converter is not
// used: it always succeeds with the range's nominal line, which is what comedi_to_phys gives.
class BoardCalibration {
 public:
  // Throws tl::InputError when a calibration file named in the options cannot be read.
  BoardCalibration(comedi_t* dev, unsigned subdevice_flags, const ComediOptions& options);
  ~BoardCalibration();
  BoardCalibration(const BoardCalibration&) = delete;
  BoardCalibration& operator=(const BoardCalibration&) = delete;

  // The conversion of each configured channel at the configured range; on a board with
  // calibration DACs, first writes them for the channels, range and reference
  // (comedi_apply_parsed_calibration, as comedi_apply_calibration does with the file). Throws
  // AcquisitionError when the board does not give the range.
  ScanConversion conversion(comedi_t* dev, unsigned subdevice, const AcquisitionConfig& config,
                            const DeviceInfo& info) const;

 private:
  bool soft_calibrated_ = false;
  bool has_caldacs_ = false;                // a calibration subdevice to apply a calibration to
  comedi_calibration_t* parsed_ = nullptr;  // the calibration file, when it could be read
  std::string path_;                        // of that file ("" when the board has none)
  std::string device_;                      // the device file, for messages
};

}  // namespace tl::daq::detail
