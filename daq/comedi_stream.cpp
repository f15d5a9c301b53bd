// Waiting for and reading a running command's data, and noticing a board that has gone away.
#include "daq/comedi_stream.hpp"

#include <comedilib.h>

#include <cerrno>

#include "daq/comedi_fd.hpp"

namespace tl::daq::detail {

long comedi_read_stream(comedi_t_struct* dev, unsigned subdevice, void* buffer, std::size_t n,
                        int timeout_ms) {
  const int fd = comedi_fileno(dev);
  if (fd < 0) {
    errno = ENODEV;
    return -1;
  }
  const int r = poll_readable(fd, timeout_ms);
  if (r < 0) return -1;
  if (r == 0) {
    // The kernel answers every ioctl of a detached device with ENODEV (comedi_fops.c), and
    // comedi_get_buffer_contents is one; a board that is merely slow answers it.
    if (comedi_get_buffer_contents(dev, subdevice) < 0 && comedi_errno() == ENODEV) {
      errno = ENODEV;
      return -1;
    }
    errno = EAGAIN;
    return -1;
  }
  return read_available(fd, buffer, n);
}

}  // namespace tl::daq::detail
