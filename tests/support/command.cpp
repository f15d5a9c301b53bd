// One way to run a program and collect its output: temporary files, not pipes, so a program that
// writes a lot to both streams can never block on a full pipe.
#include "tests/support/command.hpp"

#include "common/read_file.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>

namespace tl::test {

namespace fs = std::filesystem;

std::string file_text(const fs::path& file) { return read_file_if_readable(file).value_or(""); }

fs::path scratch_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("tl_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CommandResult run_shell(const std::string& command, Streams streams) {
  static std::atomic<int> counter{0};
  const fs::path dir = scratch_dir("command_" + std::to_string(counter++));
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const std::string redirect = streams == Streams::Merged
                                   ? " >'" + out.string() + "' 2>&1"
                                   : " >'" + out.string() + "' 2>'" + err.string() + "'";
  // A group, so that redirections inside `command` still apply to the program they follow.
  const int raw = std::system(("{ " + command + "; }" + redirect).c_str());
  CommandResult r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = file_text(out);
  if (streams == Streams::Separate) r.err = file_text(err);
  fs::remove_all(dir);
  return r;
}

CommandResult run_tunnellab(const std::string& args, Streams streams) {
  return run_shell(std::string(TL_BINARY_DIR "/app/tunnellab ") + args, streams);
}

}  // namespace tl::test
