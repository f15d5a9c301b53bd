// tunnellab-plot's run_plot: the figures of a run or a study drawn with the window's Qwt figures,
// offscreen, and written as PNG and SVG.
#include <QByteArray>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/plot_options.hpp"
#include "common/error.hpp"
#include "db/reader.hpp"
#include "model/geometry/panel_count.hpp"
#include "study/study_file.hpp"
#include "ui/figures/run_figures.hpp"
#include "ui/figures/run_source.hpp"
#include "ui/figures/study_figures.hpp"
#include "ui/plots/figure_export.hpp"

namespace tl::app {
namespace {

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

}  // namespace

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

}  // namespace tl::app
