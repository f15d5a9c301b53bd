// tunnellab plot: Cs and Cm against gap/D for one run (one PNG and one SVG per pitch angle) or
// for a study's predictions (a curve per vehicle or per pitch).
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/unit_options.hpp"
#include "common/error.hpp"

#include "db/reader.hpp"
#include "model/geometry/panel_count.hpp"
#include "ui/plots/figure_export.hpp"
#include "ui/figures/run_figures.hpp"
#include "ui/figures/run_source.hpp"
#include "ui/figures/study_figures.hpp"
#include "study/study_file.hpp"

namespace {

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
  tl::app::UnitArgs units;
};

// The figures of one run, with the file stem of each.
std::vector<std::pair<std::string, tl::ui::CoefficientFigure>> run_plots(tl::db::Reader& reader,
                                                                       const PlotOptions& o) {
  std::optional<tl::model::PanelCount> panels;
  if (!o.panels.empty()) panels = tl::model::parse_panel_count(o.panels);
  tl::ui::RunSource src = tl::ui::read_run(reader, o.run, panels);
  src.input.coverage_factor = o.coverage;
  src.input.speed_unit = o.units.resolve().speed;  // a legend of several speeds names them
  for (const auto& m : src.messages) std::cerr << "tunnellab plot: " << m << '\n';
  std::vector<std::pair<std::string, tl::ui::CoefficientFigure>> out;
  for (auto& f : tl::ui::run_figures(src.input)) {  // InputError when the run has no points
    if (!f.has_prediction && f.coefficient == tl::ui::Coefficient::Cs)
      std::cerr << "tunnellab plot: " << tl::ui::pitch_caption(f.pitch_deg)
                << ": no prediction stored; plotting the measurements alone\n";
    out.emplace_back(f.stem, std::move(f.figure));
  }
  return out;
}

// The figures of a study's stored predictions.
std::vector<std::pair<std::string, tl::ui::CoefficientFigure>> study_plots(tl::db::Reader& reader,
                                                                         const PlotOptions& o) {
  const tl::ui::StudyFigureInput in = tl::ui::read_study_points(reader, tl::study::read_study(o.study));
  if (in.missing > 0)
    std::cerr << "tunnellab plot: " << in.missing << " of the study's "
              << in.missing + in.points.size()
              << " cases have no prediction in the notebook (not run yet, refused or failed)\n";
  std::vector<std::pair<std::string, tl::ui::CoefficientFigure>> out;
  for (auto& f : tl::ui::study_figures(in, o.curves == "pitch" ? tl::ui::StudyCurves::per_pitch
                                                               : tl::ui::StudyCurves::per_vehicle))
    out.emplace_back(f.stem, std::move(f.figure));
  return out;
}

void run_plot(const PlotOptions& o) {
  namespace fs = std::filesystem;
  tl::ui::ensure_application();  // offscreen: no window, no display needed

  // Read-only connections: plotting never migrates a database or holds a recorder up.
  tl::db::Reader reader(o.db);
  const auto figures = o.study.empty() ? run_plots(reader, o) : study_plots(reader, o);
  tl::ui::FigureFormat format{o.width_mm, o.height_mm, o.dpi};

  // Everything is rendered before anything is written: an error leaves the folder as it was.
  std::vector<std::pair<fs::path, QByteArray>> files;
  for (const auto& [stem, figure] : figures) {
    for (const auto& fmt : o.formats) {
      const fs::path path = fs::path(o.out) / (stem + "." + fmt);
      files.emplace_back(path, fmt == "png" ? tl::ui::render_png(figure, format)
                                            : tl::ui::render_svg(figure, format));
    }
  }
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) throw tl::StorageError(o.out + ": cannot create the output folder: " + ec.message());
  for (const auto& [path, bytes] : files) {
    tl::ui::write_file_atomically(path.string(), bytes);
    std::cout << path.string() << '\n';
  }
}

void add_plot_command(CLI::App& top) {
  auto opts = std::make_shared<PlotOptions>();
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
    run_plot(*opts);
  });
}

}  // namespace

TL_REGISTER_COMMAND(61, add_plot_command);
