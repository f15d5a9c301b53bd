// The board's soft-calibration file, each channel's converter, and the volts of a point.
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
    : soft_calibrated_((subdevice_flags & SDF_SOFT_CALIBRATED) != 0), device_(options.path) {
  if (!soft_calibrated_) return;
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
                         "not a readable Comedi calibration file (make one with "
                         "'comedi_soft_calibrate -f " +
                             options.path + "')");
}

BoardCalibration::~BoardCalibration() {
  if (parsed_) comedi_cleanup_calibration(parsed_);
}

ScanConversion BoardCalibration::conversion(comedi_t* dev, unsigned subdevice,
                                            const AcquisitionConfig& config,
                                            const DeviceInfo& info) const {
  ScanConversion out;
  bool all_poly = true, any_poly = false;
  for (const unsigned ch : config.channels) {
    Converter c;
    c.maxdata = info.channels[ch].maxdata;
    const comedi_range* rg = comedi_get_range(dev, subdevice, ch, config.range);
    if (!rg) throw comedi_error(device_, "comedi_get_range");
    c.range = *rg;
    if (soft_calibrated_) {
      c.polynomial =
          parsed_ && comedi_get_softcal_converter(subdevice, ch, config.range, COMEDI_TO_PHYSICAL,
                                                  parsed_, &c.poly) == 0;
    } else {
      c.polynomial = comedi_get_hardcal_converter(dev, subdevice, ch, config.range,
                                                  COMEDI_TO_PHYSICAL, &c.poly) == 0;
    }
    all_poly = all_poly && c.polynomial;
    any_poly = any_poly || c.polynomial;
    out.channels.push_back(c);
  }
  if (soft_calibrated_) {
    if (all_poly)
      out.description = "softcal " + path_;
    else
      out.description =
          std::string(any_poly ? "softcal (some channels) " : "linear ") +
          "(uncalibrated: the board is soft-calibrated but " +
          (path_.empty() ? std::string("has no calibration file")
                         : "'" + path_ + "' has no entry for every channel and range") +
          "; run 'comedi_soft_calibrate -f " + device_ + "')";
  } else {
    out.description =
        all_poly ? "hardcal" : (any_poly ? "hardcal (some channels), linear" : "linear");
  }
  return out;
}

}  // namespace tl::daq::detail
