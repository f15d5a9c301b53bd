// The two system calls a running command's data passes through: poll and read on the device file.
#pragma once

#include <cstddef>

namespace tl::daq::detail {

// poll(POLLIN) on fd for up to timeout_ms: 1 when readable (or the command has ended or failed,
// which read then reports), 0 when nothing came in time, -1 with errno. A device whose driver
// has been detached answers every poll with an empty mask, so it looks like 0 here, never like
// an error.
int poll_readable(int fd, int timeout_ms);

// read(2) of up to n bytes, retried on EINTR: > 0 bytes, 0 when the command has ended, -1 with
// errno (EPIPE: the kernel buffer overflowed; ENODEV: the driver was detached).
long read_available(int fd, void* buffer, std::size_t n);

// The file is its own library so that the link-time fake of comedilib can replace it with the
// kernel's behaviour of a scripted board.

}  // namespace tl::daq::detail
