// comedi_command_test until the board accepts a command, and what it refused when it does not.
#pragma once

#include <comedilib.h>

#include <string>

namespace tl::daq::detail {

// The outcome of letting the board adjust a command. stage is comedi_command_test's last answer:
// 0 accepted; 1 a trigger source it lacks; 2 sources that conflict; 3 an argument out of range;
// 4 arguments it had to adjust (timer rounding); 5 the channel list.
struct CommandTestResult {
  int stage = 0;
  // Every field the board changed over all passes: "convert_arg 8333 → 15000, ...".
  std::string adjusted;
};

// Runs comedi_command_test until it returns 0 (at most three passes: demo/cmd.c takes two, a
// third catches boards whose adjustments interact). Throws AcquisitionError when the test itself
// fails (comedi_errno: EBUSY, ENODEV, ...).
CommandTestResult test_command(comedi_t* dev, comedi_cmd& cmd, const std::string& device);

// What the board refused, for a person: "the board cannot scan this channel list (...)
// (comedi_command_test stage 5)", with the fields it changed.
std::string refusal(const CommandTestResult& result);

}  // namespace tl::daq::detail
