// `tunnellab plot` end to end: a stored run becomes one Cs and one Cm figure per pitch angle.
#include <gtest/gtest.h>

#include <QImage>
#include <QTemporaryDir>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/error.hpp"
#include "db/reader.hpp"
#include "db/store.hpp"
#include "tests/support/command.hpp"
#include "tests/ui/run_fixture.hpp"
#include "ui/plots/figure_export.hpp"
#include "ui/figures/run_figures.hpp"
#include "ui/figures/run_source.hpp"

namespace tl::ui {
namespace {

namespace fs = std::filesystem;

using Result = tl::test::CommandResult;

Result run_plot(const std::string& args) { return tl::test::run_tunnellab("plot " + args); }

class PlotCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    db_ = fs::path(dir_.path().toStdString()) / "lab.db";
    fixture_ = testing::make_fixture_db(db_);
    out_ = fs::path(dir_.path().toStdString()) / "plots";
  }
  std::string args(long long run) const {
    // 100 dpi: the same figure as at 300 dpi in a ninth of the pixels (the test stays fast).
    return "--db " + db_.string() + " --run " + std::to_string(run) + " --out " + out_.string() +
           " --dpi 100";
  }
  QTemporaryDir dir_;
  fs::path db_, out_;
  testing::Fixture fixture_;
};

TEST_F(PlotCommand, WritesACsAndACmFigurePerPitchInPngAndSvgAndListsThem) {
  const Result r = run_plot(args(fixture_.run));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* stem :
       {"cs_pitch0", "cs_pitch+10", "cs_pitch-10", "cm_pitch0", "cm_pitch+10", "cm_pitch-10"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = out_ / (std::string(stem) + ext);
      EXPECT_TRUE(fs::exists(f)) << f;
      EXPECT_NE(r.out.find(f.string()), std::string::npos) << "not listed: " << f;
    }
  // Nothing else: no temporary files left behind.
  EXPECT_EQ(std::distance(fs::directory_iterator(out_), fs::directory_iterator()), 12);
  // Kept for a person to look at (docs/img comes from here).
  const fs::path keep = TL_BINARY_DIR "/tests/ui/figures/plot";
  fs::create_directories(keep);
  for (const auto& f : fs::directory_iterator(out_))
    fs::copy_file(f.path(), keep / f.path().filename(), fs::copy_options::overwrite_existing);
  // The pitch without a prediction is named, and the measurements are still plotted.
  EXPECT_NE(r.err.find("pitch \u221210° (bow towards wall): no prediction stored"),
            std::string::npos)
      << r.err;
}

TEST_F(PlotCommand, DrawsTheStoredPointsWithTheirPrediction) {
  ASSERT_EQ(run_plot(args(fixture_.run)).status, 0);
  // The library's own rendering of the same stored run, pixel-tested in test_figure_render,
  // must be what the command wrote: same figure, same size, same pixels.
  db::Reader reader(db_);
  const RunSource src = read_run(reader, fixture_.run);
  const auto figures = run_figures(src.input);
  const auto it = std::find_if(figures.begin(), figures.end(),
                               [](const RunFigure& f) { return f.stem == "cs_pitch+10"; });
  ASSERT_NE(it, figures.end());
  ASSERT_TRUE(it->has_prediction);
  ASSERT_EQ(it->figure.measured.at(0).points.size(), 6u);
  // The stored values came through: measured = 0.9 × prediction at each gap.
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& m = it->figure.measured[0].points[i];
    EXPECT_NEAR(m.y, 0.9 * testing::fixture_cs(m.x, 10.0), 1e-12);
    EXPECT_EQ(m.u, testing::kFixtureUcs);
  }
  FigureGeometry g;
  const QImage want = render_image(it->figure, {160.0, 115.0, 100}, &g);
  const QImage got(QString::fromStdString((out_ / "cs_pitch+10.png").string()));
  ASSERT_EQ(got.size(), want.size());
  EXPECT_EQ(got.convertToFormat(QImage::Format_ARGB32),
            want.convertToFormat(QImage::Format_ARGB32));
  // And at a stored point the PNG shows the measured series' colour.
  const auto& p = it->figure.measured[0].points[2];
  const QRgb px = got.pixel(g.to_pixel(p.x, p.y).toPoint());
  EXPECT_EQ(QColor(px).name().toStdString(), "#0072b2");
}

TEST_F(PlotCommand, RefusesARunWithoutPointsAndWritesNothing) {
  const Result r = run_plot(args(fixture_.empty_run));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no reduced measurement points"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(PlotCommand, NamesAMissingRun) {
  const Result r = run_plot(args(999));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("there is no run 999"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(PlotCommand, RefusesABadPanelCountNamingTheOption) {
  const Result r = run_plot(args(fixture_.run) + " --panels 24by40");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--panels"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out_));
}

TEST_F(PlotCommand, PlotsMeasurementsAloneForAPanelCountWithoutPredictions) {
  const Result r = run_plot(args(fixture_.run) + " --panels 12x20 --format png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out_ / "cs_pitch0.png"));
  EXPECT_FALSE(fs::exists(out_ / "cs_pitch0.svg"));
  EXPECT_NE(r.err.find("pitch 0°: no prediction stored"), std::string::npos) << r.err;
}

TEST_F(PlotCommand, DrawsEveryStoredPredictionOfAPitchWithinItsMeasuredRange) {
  // What a session's prediction curve adds between the measured gaps, and what must stay out.
  std::string sha;
  {
    db::Reader reader(db_);
    sha = reader.vehicle(reader.run(fixture_.run)->vehicle_id)->geometry_sha256;
  }
  db::Store store(db_);
  auto add = [&](double gap, double pitch_deg, int nt, double cs, const char* version = "") {
    db::PredictionRecord p;
    p.vehicle_sha256 = sha;
    p.panels_nt = nt;
    p.panels_nx = 40;
    p.gap_over_d = gap;
    p.pitch_rad = pitch_deg * M_PI / 180;
    p.cs = cs;
    p.program_version = version;
    store.add_prediction(p);
  };
  add(0.5, 0.0, 24, 0.5);          // between measured gaps 0.2 and 1.2 at 0°: drawn
  add(1.5, 0.0, 24, 9.0);          // beyond the largest measured gap: not drawn
  add(0.1, 0.0, 24, 9.0);          // nearer the wall than any point: not drawn
  add(0.4, -10.0, 24, 0.4);        // a pitch that had no prediction: now drawn
  add(0.5, 20.0, 24, 9.0);         // a pitch without points: not drawn
  add(0.6, 0.0, 12, 9.0);          // another panel count: not drawn
  add(0.2, 0.0, 24, 0.25, "9.9");  // a newer prediction of a measured configuration: it wins

  db::Reader reader(db_);
  const RunSource src = read_run(reader, fixture_.run);
  auto at = [&](double pitch_deg) {
    std::vector<RunPrediction> out;
    for (const auto& p : src.input.predictions)
      if (std::abs(p.pitch_deg - pitch_deg) < 1e-9) out.push_back(p);
    return out;
  };
  const int n = fixture_.points_per_pitch;
  const auto zero = at(0.0);
  ASSERT_EQ(zero.size(), static_cast<std::size_t>(n + 1));
  for (const auto& p : zero) {
    EXPECT_NE(p.cs, 9.0) << "gap " << p.gap_over_d;
    if (std::abs(p.gap_over_d - 0.2) < 1e-12) {
      EXPECT_EQ(p.cs, 0.25);
    }
  }
  EXPECT_TRUE(std::is_sorted(zero.begin(), zero.end(), [](const auto& a, const auto& b) {
    return a.gap_over_d < b.gap_over_d;
  }));
  EXPECT_EQ(at(10.0).size(), static_cast<std::size_t>(n));
  ASSERT_EQ(at(-10.0).size(), 1u);
  EXPECT_EQ(at(-10.0)[0].cs, 0.4);
  EXPECT_TRUE(at(20.0).empty());
  EXPECT_EQ(src.input.predictions.size(), static_cast<std::size_t>(2 * n + 2));
}

}  // namespace
}  // namespace tl::ui
