// Device failures as the rest of the program sees them: a kind, the library's words and what to do.
#pragma once

#include <string>
#include <string_view>

#include "common/error.hpp"

namespace tl::daq {

enum class ErrorKind {
  NoDevice,      // the device file does not exist (or no board answers there)
  NoPermission,  // the device file exists but this user may not open it
  Overflow,      // the board's buffer overflowed during a point (EPIPE): samples were lost
  DeviceGone,    // the device disappeared mid-point (ENODEV): unplugged, driver detached
  Timeout,       // the board delivered no data within the expected time
  Cancelled,     // the caller cancelled the point in progress
  Unsupported,   // the board cannot do what was asked (no analog input, rate, channel)
  Failed,        // any other failure of the library or the system
};

std::string_view to_string(ErrorKind kind);

// A failed device operation. The point in progress (if any) is discarded; nothing recorded before
// is touched; the Device can be opened again. what() = "<device>: <operation>: <library words>.
// <advice>".
class AcquisitionError : public tl::DeviceError {
 public:
  AcquisitionError(ErrorKind kind, std::string device, std::string operation, std::string words,
                   std::string advice);

  ErrorKind kind() const { return kind_; }
  const std::string& device() const { return device_; }
  const std::string& operation() const { return operation_; }
  const std::string& words() const { return words_; }    // the library's (or system's) own words
  const std::string& advice() const { return advice_; }  // what a person should do about it

 private:
  ErrorKind kind_;
  std::string device_, operation_, words_, advice_;
};

// The kind an errno value (as comedi_errno() or errno reports it) stands for.
ErrorKind kind_from_errno(int err);

// What to do about a failure of this kind, for a person at the tunnel.
std::string advice_for(ErrorKind kind, std::string_view device);

// The point in progress was stopped on the caller's request (Cancelled, with its advice).
AcquisitionError cancellation(std::string device, std::string operation);

// An AcquisitionError from an errno value and the library's words for it (comedi_strerror).
AcquisitionError error_from_errno(int err, std::string device, std::string operation,
                                  std::string words);

}  // namespace tl::daq
