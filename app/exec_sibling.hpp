// Handing the command line over to another TunnelLab program installed beside this one.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "app/command.hpp"

namespace tl::app {

// The path of `program` in this executable's own folder (found through /proc/self/exe, so a
// symlink on PATH leads to the real installation), or empty when that folder is unknown.
inline std::string sibling_program(const std::string& program) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : (self.parent_path() / program).string();
}

// Replaces this process by `path` with the same arguments (run_command_line's, argv[0] its
// own): the same pid, so a launcher or a shell keeps it. Returns only when it could not be
// started, with errno set by execv.
inline void exec_with_same_arguments(const std::string& path) {
  std::vector<std::string> args = command_line_arguments();
  args.at(0) = path;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(path.c_str(), argv.data());
}

}  // namespace tl::app
