// Which process records a run, and whether it still lives: how an open run is told from one
// whose recorder was killed, lost its terminal or its machine.
#pragma once

#include <string>

namespace tl::db {

// "host=NAME pid=N start=T": the host, the process and its start time since boot (field 22 of
// /proc/PID/stat, so a pid reused after the recorder died is not taken for it). Empty when
// /proc cannot say (then nothing can be told about the recorder later either).
std::string this_recorder();

enum class RecorderState {
  Alive,        // the process is running on this machine
  Gone,         // it was on this machine and has ended (kill -9, a lost terminal, a crash)
  ElsewhereOrUnknown,  // another machine's, or a run recorded before recorders were noted
};

// What became of the recorder a run names (its RunRecord::recorder).
RecorderState recorder_state(const std::string& recorder);

// The host name in a recorder text, or "" when it has none.
std::string recorder_host(const std::string& recorder);

}  // namespace tl::db
