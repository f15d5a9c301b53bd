// tunnellab's run_plot: hands `tunnellab plot` over to tunnellab-plot beside it (the same pid and
// arguments), so that Qt, Qwt and ICU load only when a figure is drawn, never at the start of
// every other command (issue 14: they were most of tunnellab's start-up).
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/plot_options.hpp"
#include "common/error.hpp"

namespace tl::app {

void run_plot(const PlotOptions&) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path folder = ec ? std::filesystem::path(".") : self.parent_path();
  const std::string drawer = (folder / "tunnellab-plot").string();
  std::vector<std::string> args = command_line_arguments();
  args.at(0) = drawer;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(drawer.c_str(), argv.data());  // returns only when it could not be started
  const int why = errno;
  throw StorageError("tunnellab plot draws its figures with " + drawer +
                     ", which could not be started (" + std::strerror(why) +
                     "): reinstall TunnelLab, or build it with the window (TL_BUILD_GUI=ON)");
}

}  // namespace tl::app
