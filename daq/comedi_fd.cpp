// poll and read on a Comedi device file, retried when a signal interrupts them.
#include "daq/comedi_fd.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace tl::daq::detail {

int poll_readable(int fd, int timeout_ms) {
  pollfd pfd{fd, POLLIN, 0};
  int r;
  do {
    r = ::poll(&pfd, 1, timeout_ms);
  } while (r < 0 && errno == EINTR);
  if (r < 0) return -1;
  return r > 0 && pfd.revents != 0 ? 1 : 0;
}

long read_available(int fd, void* buffer, std::size_t n) {
  ssize_t got;
  do {
    got = ::read(fd, buffer, n);
  } while (got < 0 && errno == EINTR);
  return static_cast<long>(got);
}

}  // namespace tl::daq::detail
