// tunnellab's run_plot: hands `tunnellab plot` over to tunnellab-plot beside it (the same pid and
// arguments), so that Qt, Qwt and ICU load only when a figure is drawn, never at the start of
// every other command (issue 14: they were most of tunnellab's start-up).
#include <cerrno>
#include <cstring>
#include <string>

#include "app/exec_sibling.hpp"
#include "app/plot_options.hpp"
#include "common/error.hpp"

namespace tl::app {

void run_plot(const PlotOptions&) {
  const std::string drawer = sibling_program("tunnellab-plot");
  if (drawer.empty())
    throw StorageError("tunnellab plot draws its figures with tunnellab-plot beside tunnellab, "
                       "but this program's own folder cannot be read (/proc/self/exe)");
  exec_with_same_arguments(drawer);  // returns only when it could not be started
  const int why = errno;
  throw StorageError("tunnellab plot draws its figures with " + drawer +
                     ", which could not be started (" + std::strerror(why) +
                     "): reinstall TunnelLab, or build it with the window (TL_BUILD_GUI=ON)");
}

}  // namespace tl::app
