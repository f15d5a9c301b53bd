// The board's calibration file (softcal polynomials or DAC values), each channel's converter,
// and the volts of a point.
#include "daq/comedi_calibration.hpp"

#include <cstdlib>

#include "common/error.hpp"
#include "daq/comedi_terms.hpp"

namespace tl::daq::detail {

void ScanConversion::scan_volts(const std::vector<std::uint32_t>& raw, std::size_t scan,
                                std::vector<double>& volts) const {
  const std::size_t nch = channels.size();
  for (std::size_t k = 0; k < nch; ++k) volts[k] = channels[k](raw[scan * nch + k]);
}

void ScanConversion::finish(Point& point) const {
  const std::size_t nch = point.channels.size();
  point.volts.resize(point.raw.size());
  for (std::size_t i = 0; i < point.raw.size(); ++i)
    point.volts[i] = channels[i % nch](point.raw[i]);
  point.stats = summarize(point);
}

BoardCalibration::BoardCalibration(comedi_t* dev, unsigned subdevice_flags,
                                   const ComediOptions& options)
    : soft_calibrated_((subdevice_flags & SDF_SOFT_CALIBRATED) != 0),
      has_caldacs_(!soft_calibrated_ &&
                   comedi_find_subdevice_by_type(dev, COMEDI_SUBD_CALIB, 0) >= 0),
      device_(options.path) {
  if (!soft_calibrated_ && !has_caldacs_) return;  // trimmed by potentiometers, like the DAS-16
  path_ = options.calibration_file;
  if (path_.empty()) {
    if (char* p = comedi_get_default_calibration_path(dev)) {
      path_ = p;
      std::free(p);
    }
  }
  parsed_ = path_.empty() ? nullptr : comedi_parse_calibration_file(path_.c_str());
  if (!parsed_ && !options.calibration_file.empty())
    throw tl::InputError(options.calibration_file, 0, "",
                         std::string("not a readable Comedi calibration file (make one with '") +
                             (soft_calibrated_ ? "comedi_soft_calibrate" : "comedi_calibrate") +
                             " -f " + options.path + "')");
}

BoardCalibration::~BoardCalibration() {
  if (parsed_) comedi_cleanup_calibration(parsed_);
}

namespace {

// What a conversion says when some or all of its channels are not calibrated: why, and the
// comedilib tool that makes the missing calibration.
std::string uncalibrated(const std::string& first, const std::string& path, bool parsed,
                         const char* tool, const std::string& device) {
  return first + "(uncalibrated: " +
         (parsed ? "'" + path + "' has no entry for every channel, range and reference"
                 : (path.empty() ? std::string("the board has no calibration file")
                                 : "no calibration file at " + path)) +
         "; run 'sudo " + tool + " -f " + device + "')";
}

}  // namespace

ScanConversion BoardCalibration::conversion(comedi_t* dev, unsigned subdevice,
                                            const AcquisitionConfig& config,
                                            const DeviceInfo& info) const {
  ScanConversion out;
  const unsigned aref = comedi_aref(config.aref);
  bool all = true, any = false;  // calibrated channels
  for (const unsigned ch : config.channels) {
    Converter c;
    c.maxdata = info.channels[ch].maxdata;
    const comedi_range* rg = comedi_get_range(dev, subdevice, ch, config.range);
    if (!rg) throw comedi_error(device_, "comedi_get_range");
    c.range = *rg;
    bool calibrated = false;
    if (soft_calibrated_) {
      c.polynomial =
          parsed_ && comedi_get_softcal_converter(subdevice, ch, config.range, COMEDI_TO_PHYSICAL,
                                                  parsed_, &c.poly) == 0;
      calibrated = c.polynomial;
    } else if (has_caldacs_ && parsed_) {
      // Writing the same DAC values again for the next point changes nothing on the board.
      calibrated =
          comedi_apply_parsed_calibration(dev, subdevice, ch, config.range, aref, parsed_) == 0;
    }
    all = all && calibrated;
    any = any || calibrated;
    out.channels.push_back(c);
  }
  if (soft_calibrated_)
    out.description = all ? "softcal " + path_
                          : uncalibrated(any ? "softcal (some channels) " : "linear ", path_,
                                         parsed_ != nullptr, "comedi_soft_calibrate", device_);
  else if (has_caldacs_)
    out.description =
        all ? "linear, calibration " + path_ + " applied"
            : uncalibrated(any ? "linear, calibration applied to some channels " : "linear ", path_,
                           parsed_ != nullptr, "comedi_calibrate", device_);
  else
    out.description = "linear";
  return out;
}

}  // namespace tl::daq::detail
