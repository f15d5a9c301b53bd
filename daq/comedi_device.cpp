// The Comedi board: open it, describe its analog input, check a configuration, and choose between
// board-timed commands (comedi_command.cpp) and software-timed reads (comedi_reads.cpp).
#include "daq/comedi_device.hpp"

#include <comedilib.h>

#include <climits>

#include "common/error.hpp"
#include "daq/comedi_calibration.hpp"
#include "daq/comedi_terms.hpp"

namespace tl::daq {

namespace {

// The analog input's channels, ranges and resolution; throws AcquisitionError when the board
// does not say.
DeviceInfo analog_input_info(comedi_t* dev, unsigned subdevice, unsigned flags,
                             const std::string& path) {
  DeviceInfo inf;
  inf.name = path;
  const char* drv = comedi_get_driver_name(dev);
  const char* brd = comedi_get_board_name(dev);
  inf.driver = drv ? drv : "";
  inf.board = brd ? brd : "";
  inf.subdevice = subdevice;
  inf.hardware_timed = (flags & SDF_CMD) != 0;
  const int nch = comedi_get_n_channels(dev, subdevice);
  if (nch < 0) throw detail::comedi_error(path, "comedi_get_n_channels");
  for (int ch = 0; ch < nch; ++ch) {
    ChannelInfo ci;
    ci.index = static_cast<unsigned>(ch);
    ci.maxdata = comedi_get_maxdata(dev, subdevice, static_cast<unsigned>(ch));
    if (ci.maxdata == 0) throw detail::comedi_error(path, "comedi_get_maxdata");
    const int nr = comedi_get_n_ranges(dev, subdevice, static_cast<unsigned>(ch));
    if (nr < 0) throw detail::comedi_error(path, "comedi_get_n_ranges");
    for (int r = 0; r < nr; ++r) {
      const comedi_range* rg =
          comedi_get_range(dev, subdevice, static_cast<unsigned>(ch), static_cast<unsigned>(r));
      if (!rg) throw detail::comedi_error(path, "comedi_get_range");
      ci.ranges.push_back(detail::to_range_info(*rg));
    }
    inf.channels.push_back(std::move(ci));
  }
  return inf;
}

}  // namespace

ComediDevice::ComediDevice(ComediOptions options) : options_(std::move(options)) {}

ComediDevice::~ComediDevice() { close(); }

void ComediDevice::open() {
  if (dev_) return;
  // With the default (NaN) behaviour comedi_to_phys turns the ends of the scale into NaN; we keep
  // numbers and flag those samples from their raw counts instead.
  comedi_set_global_oor_behavior(COMEDI_OOR_NUMBER);
  comedi_t* dev = comedi_open(options_.path.c_str());
  if (!dev) throw detail::open_error(options_.path);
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
    if (flags < 0) throw detail::comedi_error(options_.path, "comedi_get_subdevice_flags");
    flags_ = static_cast<unsigned>(flags);
    info_ = analog_input_info(dev, subdevice_, flags_, options_.path);
    calibration_ = std::make_unique<detail::BoardCalibration>(dev, flags_, options_);
  } catch (...) {
    close();
    throw;
  }
}

void ComediDevice::close() {
  calibration_.reset();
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
  if ((static_cast<int>(flags_) & detail::aref_flag(config.aref)) == 0)
    throw tl::InputError("", 0, "aref",
                         "the board's analog input does not offer the " +
                             std::string(to_string(config.aref)) + " reference");
}

void ComediDevice::configure(const AcquisitionConfig& config) {
  open();
  check_config(config);
  acq_ = config;
}

Point ComediDevice::new_point(bool hardware_timed) const {
  Point p;
  p.device = options_.path;
  p.channels = acq_.channels;
  for (const unsigned ch : acq_.channels) {
    p.ranges.push_back(info_.channels[ch].ranges[acq_.range]);
    p.maxdata.push_back(info_.channels[ch].maxdata);
  }
  p.rate_hz = acq_.rate_hz;
  p.hardware_timed = hardware_timed;
  p.scans = acq_.scans;
  return p;
}

Point ComediDevice::acquire(std::stop_token stop, const ProgressCallback& progress) {
  open();
  check_config(acq_);
  // Both paths share the point's header; each fills raw and its own notes.
  bool by_command = (flags_ & SDF_CMD) != 0;
  std::vector<std::string> notes;
  if (!by_command)
    notes.push_back(
        "the board has no command support (a DAS-16 has none without its DMA channel): "
        "software-timed reads");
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
  // The notes are what the notebook keeps of a point, so they say how its volts were made.
  p.notes.push_back("volts: " + p.converter);
  return p;
}

}  // namespace tl::daq
