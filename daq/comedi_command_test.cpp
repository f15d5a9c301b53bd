// The board's verdict on a command: comedi_command_test's passes, its stage and the fields it
// changed.
#include "daq/comedi_command_test.hpp"

#include "daq/comedi_terms.hpp"

namespace tl::daq::detail {

namespace {

std::string trigger_name(unsigned src) {
  switch (src) {
    case TRIG_NONE:
      return "none";
    case TRIG_NOW:
      return "now";
    case TRIG_FOLLOW:
      return "follow";
    case TRIG_TIME:
      return "time";
    case TRIG_TIMER:
      return "timer";
    case TRIG_COUNT:
      return "count";
    case TRIG_EXT:
      return "ext";
    case TRIG_INT:
      return "int";
    case TRIG_OTHER:
      return "other";
    default:
      return std::to_string(src);
  }
}

// Appends "name before → after" to `out` when the board changed the field.
void note_change(std::string& out, const char* name, unsigned before, unsigned after, bool source) {
  if (before == after) return;
  if (!out.empty()) out += ", ";
  out += name;
  out += ' ';
  out += source ? trigger_name(before) : std::to_string(before);
  out += " → ";
  out += source ? trigger_name(after) : std::to_string(after);
}

void note_changes(std::string& out, const comedi_cmd& a, const comedi_cmd& b) {
  note_change(out, "start_src", a.start_src, b.start_src, true);
  note_change(out, "start_arg", a.start_arg, b.start_arg, false);
  note_change(out, "scan_begin_src", a.scan_begin_src, b.scan_begin_src, true);
  note_change(out, "scan_begin_arg", a.scan_begin_arg, b.scan_begin_arg, false);
  note_change(out, "convert_src", a.convert_src, b.convert_src, true);
  note_change(out, "convert_arg", a.convert_arg, b.convert_arg, false);
  note_change(out, "scan_end_src", a.scan_end_src, b.scan_end_src, true);
  note_change(out, "scan_end_arg", a.scan_end_arg, b.scan_end_arg, false);
  note_change(out, "stop_src", a.stop_src, b.stop_src, true);
  note_change(out, "stop_arg", a.stop_arg, b.stop_arg, false);
  note_change(out, "flags", a.flags, b.flags, false);
}

}  // namespace

CommandTestResult test_command(comedi_t* dev, comedi_cmd& cmd, const std::string& device) {
  CommandTestResult result;
  for (int pass = 0; pass < 3; ++pass) {
    const comedi_cmd before = cmd;
    const int ret = comedi_command_test(dev, &cmd);
    if (ret < 0) throw comedi_error(device, "comedi_command_test");
    note_changes(result.adjusted, before, cmd);
    result.stage = ret;
    // Stages 1, 2 and 5 are refusals the board does not repair; testing again changes nothing.
    if (ret == 0 || ret == 1 || ret == 2 || ret == 5) break;
  }
  return result;
}

std::string refusal(const CommandTestResult& r) {
  std::string s;
  switch (r.stage) {
    case 1:
      s = "the board lacks a trigger source the command needs";
      break;
    case 2:
      s = "the command's trigger sources conflict on this board";
      break;
    case 3:
      s = "a command argument is outside what the board can do";
      break;
    case 4:
      s = "the board kept adjusting the command's timing";
      break;
    case 5:
      s = "the board cannot scan this channel list (many boards scan only consecutive channels, "
          "counting upwards, all at one range)";
      break;
    default:
      s = "the board refused the command";
      break;
  }
  s += " (comedi_command_test stage " + std::to_string(r.stage);
  if (!r.adjusted.empty()) s += "; it changed " + r.adjusted;
  s += ')';
  return s;
}

}  // namespace tl::daq::detail
