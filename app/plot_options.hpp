// The options of `tunnellab plot`, and the drawing they ask for (in tunnellab-plot, which
// alone of the command-line programs loads Qt and Qwt).
#pragma once

#include <string>
#include <vector>

#include "app/unit_options.hpp"

namespace tl::app {

struct PlotOptions {
  std::string db;
  long long run = 0;
  std::string study;
  std::string curves = "vehicle";
  std::string out;
  std::vector<std::string> formats{"png", "svg"};
  std::string panels;
  double coverage = 2.0;
  double width_mm = 160.0, height_mm = 115.0;
  int dpi = 300;
  UnitArgs units;
};

// Draws and writes the figures. In tunnellab it hands the command over to tunnellab-plot
// (plot_exec.cpp); in tunnellab-plot it draws them (plot_draw.cpp).
void run_plot(const PlotOptions& options);

}  // namespace tl::app
