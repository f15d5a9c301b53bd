// comedilib's constants and error numbers in the program's terms, for the Comedi device's files.
#pragma once

#include <comedilib.h>

#include <string>

#include "daq/device.hpp"
#include "daq/errors.hpp"

namespace tl::daq::detail {

RangeInfo to_range_info(const comedi_range& range);

unsigned comedi_aref(Aref aref);  // AREF_* of a channel specification
int aref_flag(Aref aref);         // SDF_* of a subdevice that offers the reference

// The failure comedilib's last call reported (comedi_errno) on `device`.
AcquisitionError comedi_error(const std::string& device, std::string operation);

// comedi_open failed: what a person makes of it (no board, no permission, not a Comedi file).
AcquisitionError open_error(const std::string& path);

}  // namespace tl::daq::detail
