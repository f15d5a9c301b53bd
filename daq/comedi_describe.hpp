// What `tunnellab devices` says of one Comedi device file: its board and its subdevices.
#pragma once

#include <string>

#include "daq/board_summary.hpp"

namespace tl::daq {

// Opens one Comedi device file and describes its board and subdevices (never throws: a
// failure to open is reported in BoardSummary::error).
BoardSummary describe_comedi_board(const std::string& path);

}  // namespace tl::daq
