// The recorder's identity from /proc, and whether the process it names still runs.
#include "db/recorder.hpp"

#include <unistd.h>

#include <climits>
#include <fstream>
#include <sstream>
#include <string_view>

namespace tl::db {
namespace {

std::string host_name() {
  char name[HOST_NAME_MAX + 1] = {};
  if (gethostname(name, sizeof name - 1) != 0) return {};
  return name;
}

// Field 22 (starttime) of /proc/PID/stat, or "" when the process does not exist. The command
// name (field 2) may hold spaces and parentheses, so the fields are counted after its last ')'.
std::string start_time_of(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return {};
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return {};
  std::istringstream rest(stat.substr(close + 1));
  std::string field;
  for (int k = 3; k <= 22; ++k)
    if (!(rest >> field)) return {};
  return field;
}

std::string value_of(const std::string& recorder, std::string_view key) {
  std::istringstream in(recorder);
  std::string word;
  while (in >> word)
    if (word.size() > key.size() && word.compare(0, key.size(), key) == 0 &&
        word[key.size()] == '=')
      return word.substr(key.size() + 1);
  return {};
}

}  // namespace

std::string this_recorder() {
  const long pid = static_cast<long>(::getpid());
  const std::string host = host_name(), start = start_time_of(pid);
  if (host.empty() || start.empty() || host.find(' ') != std::string::npos) return {};
  return "host=" + host + " pid=" + std::to_string(pid) + " start=" + start;
}

std::string recorder_host(const std::string& recorder) { return value_of(recorder, "host"); }

RecorderState recorder_state(const std::string& recorder) {
  const std::string host = recorder_host(recorder), pid = value_of(recorder, "pid"),
                    start = value_of(recorder, "start");
  if (host.empty() || pid.empty() || start.empty() || host != host_name())
    return RecorderState::ElsewhereOrUnknown;
  long number = 0;
  try {
    number = std::stol(pid);
  } catch (const std::exception&) {
    return RecorderState::ElsewhereOrUnknown;
  }
  return start_time_of(number) == start ? RecorderState::Alive : RecorderState::Gone;
}

}  // namespace tl::db
