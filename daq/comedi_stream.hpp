// The one step of command acquisition comedilib leaves to the program: wait for data, then read it.
#pragma once

#include <cstddef>

struct comedi_t_struct;

namespace tl::daq::detail {

// Waits up to timeout_ms for the board's data on comedi_fileno(dev), then reads up to n bytes.
// Returns the bytes read (> 0), 0 when the command has ended, or -1 with errno set: EAGAIN when
// nothing came in time, EPIPE on buffer overflow, ENODEV when the board is gone. A detached
// board never makes poll readable, so a wait that ends empty asks the driver (COMEDI_BUFINFO on
// the subdevice) whether it is still attached.
long comedi_read_stream(comedi_t_struct* dev, unsigned subdevice, void* buffer, std::size_t n,
                        int timeout_ms);

}  // namespace tl::daq::detail
