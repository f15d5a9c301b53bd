// Runs the tunnellab executables as a person would, for the tests that drive them from outside.
#pragma once

#include <filesystem>
#include <string>

namespace tl::test {

struct CommandResult {
  int status = -1;  // the exit status; -1 when the program did not exit normally
  std::string out;  // stdout, or stdout and stderr interleaved when they were merged
  std::string err;  // stderr when it was kept apart
};

enum class Streams { Separate, Merged };

// `tunnellab ARGS` through the shell (ARGS may hold redirections and quotes).
CommandResult run_tunnellab(const std::string& args, Streams streams = Streams::Separate);

// Any shell command line, with its two streams kept apart or merged.
CommandResult run_shell(const std::string& command, Streams streams = Streams::Separate);

// The whole file as bytes ("" when it cannot be read: the test's assertion says what was wanted).
std::string file_text(const std::filesystem::path& file);

// A fresh scratch folder for this process and name, removed first if a crashed run left it.
std::filesystem::path scratch_dir(const std::string& name);

}  // namespace tl::test
