// tunnellab-plot: `tunnellab plot` with the drawing linked in. tunnellab execs it for that one
// command (plot_exec.cpp), so that only this program loads Qt and Qwt.
#include "app/command.hpp"

int main(int argc, char** argv) { return tl::app::run_command_line(argc, argv); }
