// comedilib's units, references and open errors in the program's terms.
#include "daq/comedi_terms.hpp"

#include <cerrno>

namespace tl::daq::detail {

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

}  // namespace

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

AcquisitionError comedi_error(const std::string& device, std::string operation) {
  const int e = comedi_errno();
  // The kernel's answer to a command on a subdevice another open file is running one on (it
  // cancels a command itself when the file that started it is closed).
  if (e == EBUSY)
    return AcquisitionError(ErrorKind::Failed, device, std::move(operation), comedi_strerror(e),
                            "Another program is acquiring from the board ('fuser -v " + device +
                                "' names it); stop it, then repeat the point");
  return error_from_errno(e, device, std::move(operation), comedi_strerror(e));
}

// ENODEV here means a device file with no board attached, which to a person is "no device",
// not "the device went away".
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
    advice =
        "This is not a Comedi device file; boards appear as /dev/comedi0, /dev/comedi1, ... "
        "('tunnellab devices' lists them, '--device mock' runs the simulated tunnel)";
  }
  return AcquisitionError(kind, path, "comedi_open", words, advice);
}

}  // namespace tl::daq::detail
