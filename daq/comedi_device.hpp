// A Comedi board (comedilib) behind the Device interface: timed commands, softcal/hardcal volts.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "daq/device.hpp"

struct comedi_t_struct;  // comedilib's opaque device handle (comedi_t)

namespace tl::daq {

namespace detail {
class BoardCalibration;
}

struct ComediOptions {
  std::string path = "/dev/comedi0";
  std::string
      calibration_file;    // for soft-calibrated boards; "" = comedi_get_default_calibration_path
  double timeout_s = 2.0;  // wait for data beyond what the rate and a FIFO account for, then Timeout
};

// The analog-input subdevice of one Comedi board. Acquisition is board-timed by command when the
// subdevice supports commands; otherwise (no SDF_CMD, or no generic timed command) it falls back
// to software-timed comedi_data_read, and says so in Point::notes.
class ComediDevice : public Device {
 public:
  explicit ComediDevice(ComediOptions options);
  ~ComediDevice() override;
  ComediDevice(const ComediDevice&) = delete;
  ComediDevice& operator=(const ComediDevice&) = delete;

  void open() override;
  void close() override;
  bool is_open() const override { return dev_ != nullptr; }
  DeviceInfo info() override;
  void configure(const AcquisitionConfig& config) override;
  const AcquisitionConfig& config() const override { return acq_; }
  Point acquire(std::stop_token stop = {}, const ProgressCallback& progress = {}) override;

 private:
  void check_config(const AcquisitionConfig& config) const;
  Point new_point(bool hardware_timed) const;  // what a point says of its channels, both ways
  // Board-timed (comedi_command.cpp); falls back to reads when the board offers no such command.
  Point acquire_by_command(std::stop_token stop, const ProgressCallback& progress);
  // Software-timed (comedi_reads.cpp).
  Point acquire_by_reads(std::stop_token stop, const ProgressCallback& progress);
  void read_scan(std::size_t scan, std::vector<std::uint32_t>& raw);

  ComediOptions options_;
  AcquisitionConfig acq_;
  comedi_t_struct* dev_ = nullptr;
  std::unique_ptr<detail::BoardCalibration> calibration_;  // read once per open
  unsigned subdevice_ = 0;
  unsigned flags_ = 0;  // comedi_get_subdevice_flags
  DeviceInfo info_;
};

}  // namespace tl::daq
