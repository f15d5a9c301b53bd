// tunnellab plot: Cs and Cm against gap/D for one run (one PNG and one SVG per pitch angle) or
// for a study's predictions (a curve per vehicle or per pitch). The command line only: the
// drawing is tunnellab-plot's (plot_options.hpp), so that tunnellab itself never loads Qt.
#include <memory>
#include <string>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/plot_options.hpp"
#include "app/unit_options.hpp"
#include "common/error.hpp"

namespace {

void add_plot_command(CLI::App& top) {
  auto opts = std::make_shared<tl::app::PlotOptions>();
  CLI::App* cmd = top.add_subcommand(
      "plot", "Plot Cs and Cm against gap/D per pitch, measured beside predicted (PNG and SVG)");
  using tl::app::Exit;
  tl::app::set_help(
      *cmd, {"One figure per coefficient and pitch angle: the measured points with error bars "
             "beside the potential-flow prediction, like the thesis's Figures 5.7-5.20; or a "
             "study's predictions (tunnellab study). Prints the files it wrote. A run measured "
             "at several speeds has a series per speed, its legend naming U in the speed unit. " +
                 tl::app::units_note(true),
             {{"tunnellab plot --db lab.tldb --run 3 --out plots",
               "run 3's figures as PNG and SVG in plots/"},
              {"tunnellab plot --db lab.tldb --study examples/studies/small.toml --out plots",
               "a study's predictions from the notebook: a curve per vehicle, a figure per pitch"},
              {"tunnellab plot --db lab.tldb --run 3 --out plots --format svg --coverage 1",
               "SVG only, error bars of one standard uncertainty"}},
             {Exit::Ok, Exit::Failure, Exit::BadInput}});
  cmd->add_option("--db", opts->db, "the database (opened read-only)")
      ->type_name("FILE")
      ->required();
  auto* run = cmd->add_option("--run", opts->run, "run id (see 'tunnellab db runs')")
      ->type_name("ID");
  auto* study = cmd->add_option("--study", opts->study,
                                "a study file: plot its predictions from the notebook instead "
                                "of a run (tunnellab study)")
                    ->type_name("FILE");
  run->excludes(study);
  cmd->add_option("--curves", opts->curves,
                  "with --study: one curve per vehicle (a figure per pitch) or per pitch (a "
                  "figure per vehicle)")
      ->type_name("BY")
      ->check(CLI::IsMember({"vehicle", "pitch"}))
      ->capture_default_str();
  cmd->add_option("--out", opts->out, "folder for the figures (created if missing)")
      ->type_name("DIR")
      ->required();
  cmd->add_option("--format", opts->formats, "file formats")
      ->type_name("FORMAT,...")
      ->delimiter(',')
      ->check(CLI::IsMember({"png", "svg"}))
      ->capture_default_str();
  cmd->add_option("--panels", opts->panels,
                  "BIEM panel count NTxNX of the predictions to plot (default: as the run "
                  "recorded it)")
      ->type_name("NTxNX");
  cmd->add_option("--coverage", opts->coverage,
                  "error bars are ±k·u, u the standard uncertainty (2: about 95 %)")
      ->type_name("K")
      ->check(tl::app::positive_number())
      ->capture_default_str();
  cmd->add_option("--width-mm", opts->width_mm, "figure width")
      ->type_name("MM")
      ->check(CLI::Range(30.0, 1000.0).description("30 to 1000"))
      ->capture_default_str();
  cmd->add_option("--height-mm", opts->height_mm, "figure height")
      ->type_name("MM")
      ->check(CLI::Range(30.0, 1000.0).description("30 to 1000"))
      ->capture_default_str();
  tl::app::add_unit_options(*cmd, opts->units, {tl::units::Quantity::Speed});
  cmd->add_option("--dpi", opts->dpi, "resolution of the PNG files")
      ->type_name("DPI")
      ->check(CLI::Range(50, 1200).description("50 to 1200"))
      ->capture_default_str();
  cmd->callback([opts] {
    if (opts->run == 0 && opts->study.empty())
      throw tl::InputError("", 0, "--run", "give the run to plot (--run N) or a study (--study FILE)");
    tl::app::run_plot(*opts);
  });
}

}  // namespace

TL_REGISTER_COMMAND(61, add_plot_command);
