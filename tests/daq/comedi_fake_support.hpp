// What the Comedi device's tests against the fake share: the volts of a linear conversion, a
// six-channel configuration, and the AcquisitionError a call throws.
#pragma once

#include <comedilib.h>
#include <gtest/gtest.h>

#include <cstddef>

#include "daq/device.hpp"
#include "daq/errors.hpp"

namespace tl::daq {

// The volts comedi_to_phys gives for a count: min + span · raw / maxdata (linear, uncalibrated).
inline double linear_volts(lsampl_t raw, double min, double max, lsampl_t maxdata) {
  return min + (max - min) * static_cast<double>(raw) / static_cast<double>(maxdata);
}

inline AcquisitionConfig six_channels(std::size_t scans, double rate_hz = 100.0) {
  AcquisitionConfig c;
  c.scans = scans;
  c.rate_hz = rate_hz;
  return c;
}

template <class F>
AcquisitionError expect_acquisition_error(F&& f) {
  try {
    f();
  } catch (const AcquisitionError& e) {
    return e;
  }
  ADD_FAILURE() << "no AcquisitionError was thrown";
  return AcquisitionError(ErrorKind::Failed, "", "", "", "");
}

}  // namespace tl::daq
