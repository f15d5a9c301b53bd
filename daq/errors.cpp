// Device failures: errno to kind, and what a person at the tunnel should do about each kind.
#include "daq/errors.hpp"

#include <cerrno>

namespace tl::daq {

std::string_view to_string(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::NoDevice:
      return "no device";
    case ErrorKind::NoPermission:
      return "no permission";
    case ErrorKind::Overflow:
      return "buffer overflow";
    case ErrorKind::DeviceGone:
      return "device gone";
    case ErrorKind::Timeout:
      return "timeout";
    case ErrorKind::Cancelled:
      return "cancelled";
    case ErrorKind::Unsupported:
      return "unsupported";
    case ErrorKind::Failed:
      return "failed";
  }
  return "failed";
}

namespace {
std::string compose(const std::string& device, const std::string& operation,
                    const std::string& words, const std::string& advice) {
  std::string s = device.empty() ? std::string() : device + ": ";
  if (!operation.empty()) s += operation + ": ";
  s += words;
  if (!advice.empty()) s += ". " + advice;
  return s;
}
}  // namespace

AcquisitionError::AcquisitionError(ErrorKind kind, std::string device, std::string operation,
                                   std::string words, std::string advice)
    : tl::DeviceError(compose(device, operation, words, advice)),
      kind_(kind),
      device_(std::move(device)),
      operation_(std::move(operation)),
      words_(std::move(words)),
      advice_(std::move(advice)) {}

ErrorKind kind_from_errno(int err) {
  switch (err) {
    case ENOENT:
    case ENXIO:
      return ErrorKind::NoDevice;
    case EACCES:
    case EPERM:
      return ErrorKind::NoPermission;
    case EPIPE:
      return ErrorKind::Overflow;
    case ENODEV:
      return ErrorKind::DeviceGone;
    case ETIMEDOUT:
      return ErrorKind::Timeout;
    case ECANCELED:
      return ErrorKind::Cancelled;
    case EOPNOTSUPP:
      return ErrorKind::Unsupported;
    default:
      return ErrorKind::Failed;
  }
}

std::string advice_for(ErrorKind kind, std::string_view device) {
  const std::string dev(device.empty() ? "the device" : device);
  switch (kind) {
    case ErrorKind::NoDevice:
      // das16's options are the I/O base, an unused IRQ and the DMA channel (1 or 3); without
      // the DMA channel the driver offers no commands and every point is software-timed.
      return "Check that the board is in the computer and its Comedi driver is loaded and "
             "configured (ls /dev/comedi*; a legacy ISA board such as the Dash-16 needs "
             "'sudo comedi_config " +
             dev +
             " das16 <io-base>,0,<dma-channel>', e.g. 0x300,0,3 as its jumpers are set). "
             "'tunnellab devices' lists what is present; '--device mock' runs the simulated "
             "tunnel instead";
    case ErrorKind::NoPermission:
      return "Add yourself to the iocard group: sudo adduser $USER iocard, then log in again "
             "(or ask whoever administers this computer)";
    case ErrorKind::Overflow:
      return "The board's buffer filled up before the program read it, so samples were lost and "
             "the point was discarded. Repeat the point; if it happens again lower the rate or the "
             "channel count, close other busy programs, or give the board a larger buffer than it "
             "has now ('sudo comedi_config --read-buffer <kB> " +
             dev + "')";
    case ErrorKind::DeviceGone:
      return "The board disappeared during the point (unplugged, or its driver was unloaded); "
             "the point was discarded and the points recorded before it are kept. Reconnect the "
             "board and repeat the point";
    case ErrorKind::Timeout:
      return "No data came from the board in time. Check that no other program is using it and "
             "that its clock or trigger is not wired to something else, then repeat the point";
    case ErrorKind::Cancelled:
      return "The point was cancelled; nothing was recorded for it";
    case ErrorKind::Unsupported:
      return "Choose a channel, range or rate the board offers ('tunnellab devices' lists them)";
    case ErrorKind::Failed:
      return "Repeat the point; if it keeps failing, test the board with 'comedi_test -f " + dev +
             "'";
  }
  return {};
}

AcquisitionError cancellation(std::string device, std::string operation) {
  std::string advice = advice_for(ErrorKind::Cancelled, device);
  return AcquisitionError(ErrorKind::Cancelled, std::move(device), std::move(operation),
                          "cancelled", std::move(advice));
}

AcquisitionError error_from_errno(int err, std::string device, std::string operation,
                                  std::string words) {
  const ErrorKind kind = kind_from_errno(err);
  std::string advice = advice_for(kind, device);
  return AcquisitionError(kind, std::move(device), std::move(operation), std::move(words),
                          std::move(advice));
}

}  // namespace tl::daq
