// How a Comedi board's counts become volts: its soft-calibration file, its hardware calibration,
// or the linear range.
#pragma once

#include <comedilib.h>

#include <cstdint>
#include <string>
#include <vector>

#include "daq/comedi_device.hpp"

namespace tl::daq::detail {

// One channel's count-to-volts conversion.
struct Converter {
  bool polynomial = false;  // softcal or hardcal polynomial; else comedi_to_phys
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
  std::string description;  // "softcal <file>", "hardcal", "linear", or why it is uncalibrated

  // Scan `scan` of scan-major counts in volts, one per channel, into `volts`.
  void scan_volts(const std::vector<std::uint32_t>& raw, std::size_t scan,
                  std::vector<double>& volts) const;
  // The point's volts from its counts, then its statistics.
  void finish(Point& point) const;
};

// What the board's calibration is, read once per open: nothing to read for a hardware-calibrated
// board; for a soft-calibrated one, the named file or comedilib's default path for the board.
class BoardCalibration {
 public:
  // Throws tl::InputError when a calibration file named in the options cannot be read.
  BoardCalibration(comedi_t* dev, unsigned subdevice_flags, const ComediOptions& options);
  ~BoardCalibration();
  BoardCalibration(const BoardCalibration&) = delete;
  BoardCalibration& operator=(const BoardCalibration&) = delete;

  // The conversion of each configured channel at the configured range. Throws AcquisitionError
  // when the board does not give the range.
  ScanConversion conversion(comedi_t* dev, unsigned subdevice, const AcquisitionConfig& config,
                            const DeviceInfo& info) const;

 private:
  bool soft_calibrated_ = false;
  comedi_calibration_t* parsed_ = nullptr;  // the soft-calibration file, when it could be read
  std::string path_;                        // of that file ("" when the board has none)
  std::string device_;                      // the device file, for messages
};

}  // namespace tl::daq::detail
