// The rendered figure shows what the figure says: points, bars at ±k·u, curves, legend text.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QPainter>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <cmath>

#include "common/error.hpp"
#include "ui/plots/coefficient_plot.hpp"
#include "ui/plots/figure_export.hpp"

namespace tl::ui {
namespace {

CoefficientFigure known_figure() {
  CoefficientFigure f;
  f.title = "Suction force coefficient vs. gap/D, pitch +10° (bow away from wall)";
  f.y_label = "Cs = F_wall / (½ρU²S)";
  f.note = "simulated data (mock tunnel)";
  f.measured.push_back(
      {"measured, run 3", {{0.25, 0.60, 0.03}, {0.50, 0.35, 0.02}, {1.00, 0.15, 0.02}}, -1});
  f.predicted.push_back({"potential flow (BIEM)",
                         {{0.1, 0.95}, {0.25, 0.72}, {0.5, 0.42}, {1.0, 0.18}, {1.5, 0.08}},
                         -1});
  return f;
}

// Antialiasing blends only edges; the inside of a symbol or a 2 px line is the exact colour.
// 24 per channel leaves room for colour-space rounding and nothing else.
bool near_colour(QRgb px, const QColor& c, int tol = 24) {
  return std::abs(qRed(px) - c.red()) <= tol && std::abs(qGreen(px) - c.green()) <= tol &&
         std::abs(qBlue(px) - c.blue()) <= tol;
}

QRgb pixel(const QImage& img, QPointF p) { return img.pixel(qRound(p.x()), qRound(p.y())); }

void save_for_viewing(const QImage& image, const char* name) {
  QDir().mkpath(TL_BINARY_DIR "/tests/ui/figures");
  image.save(QString(TL_BINARY_DIR "/tests/ui/figures/") + name);
}

// The device rows a vertical run of colour reaches, starting at the centre and stepping by dir.
int run_end(const QImage& img, int x, int y0, int dir, const QColor& c) {
  int y = y0;
  while (y + dir >= 0 && y + dir < img.height() && near_colour(img.pixel(x, y + dir), c, 60))
    y += dir;
  return y;
}

class FigureRender : public ::testing::Test {
 protected:
  void SetUp() override {
    figure_ = known_figure();
    image_ = render_image(figure_, format_, &geometry_);
  }
  CoefficientFigure figure_;
  FigureFormat format_;
  FigureGeometry geometry_;
  QImage image_;
};

TEST_F(FigureRender, HasThePaperSizeAndResolutionAsked) {
  // 160 mm × 115 mm at 300 dpi.
  EXPECT_EQ(image_.width(), qRound(160 / 25.4 * 300));
  EXPECT_EQ(image_.height(), qRound(115 / 25.4 * 300));
  EXPECT_NEAR(image_.dotsPerMeterX() * 0.0254, 300, 0.5);
  save_for_viewing(image_, "known.png");
}

TEST_F(FigureRender, DrawsEachMeasuredPointInItsSeriesColourAtItsDataPosition) {
  const QColor blue = CoefficientPlot::measured_colour(figure_, 0);
  for (const auto& p : figure_.measured[0].points) {
    const QPointF at = geometry_.to_pixel(p.x, p.y);
    ASSERT_TRUE(geometry_.canvas.contains(at));
    EXPECT_TRUE(near_colour(pixel(image_, at), blue))
        << "point (" << p.x << ", " << p.y << ") at pixel " << at.x() << "," << at.y();
  }
  // The colour test discriminates: an empty place in the canvas is not blue.
  EXPECT_FALSE(near_colour(pixel(image_, geometry_.to_pixel(1.3, 0.8)), blue));
}

TEST_F(FigureRender, DrawsErrorBarsThatEndAtPlusAndMinusTwoU) {
  const QColor blue = CoefficientPlot::measured_colour(figure_, 0);
  const auto& p = figure_.measured[0].points[0];  // u = 0.03: bars to 0.54 and 0.66
  const QPointF centre = geometry_.to_pixel(p.x, p.y);
  const int x = qRound(centre.x());
  const int top = run_end(image_, x, qRound(centre.y()), -1, blue);
  const int bottom = run_end(image_, x, qRound(centre.y()), +1, blue);
  const double want_top = geometry_.to_pixel(p.x, p.y + 2 * p.u).y();
  const double want_bottom = geometry_.to_pixel(p.x, p.y - 2 * p.u).y();
  // The bar's pen is 1.3 layout px wide (4 device px at 300 dpi): its end lies within half of
  // that plus one antialiased pixel of the data position. ±u would be off by about 30 px.
  const double tol = 0.65 * geometry_.scale() + 1.5;
  EXPECT_NEAR(top, want_top, tol);
  EXPECT_NEAR(bottom, want_bottom, tol);
  // The bar is longer than the symbol: a bar hidden under the symbol would fail here.
  EXPECT_GT(centre.y() - top, 4 * geometry_.scale());
  // The cap: colour to the left and right of the bar's end, where the bar itself is not.
  const int cap_dx = qRound(2.5 * geometry_.scale());
  EXPECT_TRUE(near_colour(image_.pixel(x - cap_dx, qRound(want_top)), blue, 60));
  EXPECT_TRUE(near_colour(image_.pixel(x + cap_dx, qRound(want_top)), blue, 60));
  EXPECT_FALSE(near_colour(image_.pixel(x - cap_dx, qRound(want_top) - cap_dx), blue, 60));
}

TEST_F(FigureRender, DrawsThePredictionAsALineThroughItsPoints) {
  const QColor line = CoefficientPlot::predicted_colour(figure_, 0);
  ASSERT_NE(line, CoefficientPlot::measured_colour(figure_, 0));
  // Midway between the computed points (0.5, 0.42) and (1.0, 0.18).
  EXPECT_TRUE(near_colour(pixel(image_, geometry_.to_pixel(0.75, 0.30)), line));
  EXPECT_TRUE(near_colour(pixel(image_, geometry_.to_pixel(1.25, 0.13)), line));
  EXPECT_FALSE(near_colour(pixel(image_, geometry_.to_pixel(0.75, 0.50)), line));
}

TEST(FigureRenderBand, DrawsThePredictionsErrorAsATintedBandAroundItsLine) {
  CoefficientFigure f = known_figure();
  for (auto& p : f.predicted[0].points) p.error = 0.05;
  FigureGeometry g;
  const QImage image = render_image(f, FigureFormat{}, &g);
  save_for_viewing(image, "band.png");
  const QColor line = CoefficientPlot::predicted_colour(f, 0);
  // The band's fill: the line's colour at alpha 60 over the white canvas.
  const double a = 60.0 / 255.0;
  const QColor tint(qRound(255 * (1 - a) + line.red() * a), qRound(255 * (1 - a) + line.green() * a),
                    qRound(255 * (1 - a) + line.blue() * a));
  // Midway between (0.5, 0.42) and (1.0, 0.18) the line is at 0.30: 0.03 above it lies inside
  // the ±0.05 band, 0.08 above it outside (where the figure without a band is white too).
  EXPECT_TRUE(near_colour(pixel(image, g.to_pixel(0.75, 0.33)), tint)) << "inside the band";
  EXPECT_TRUE(near_colour(pixel(image, g.to_pixel(0.75, 0.27)), tint)) << "inside, below";
  EXPECT_TRUE(near_colour(pixel(image, g.to_pixel(0.75, 0.38)), Qt::white)) << "outside the band";
  EXPECT_TRUE(near_colour(pixel(image, g.to_pixel(0.75, 0.30)), line));  // the line on top
  // Without errors there is no band at the same place.
  FigureGeometry g0;
  const QImage plain = render_image(known_figure(), FigureFormat{}, &g0);
  EXPECT_TRUE(near_colour(pixel(plain, g0.to_pixel(0.75, 0.33)), Qt::white));
}

// Checked for every kind of figure the program makes: a footer of two lines shifted the y scale
// 5 px away from the canvas (Qwt 6.1.4), and the points then read wrong against the ticks.
void expect_scales_match_canvas(const FigureGeometry& g) {
  // Within one layout pixel: Qwt lays out in whole pixels.
  EXPECT_NEAR(g.y_scale_lo, g.y_map.p1(), 1.0);
  EXPECT_NEAR(g.y_scale_hi, g.y_map.p2(), 1.0);
  EXPECT_NEAR(g.x_scale_lo, g.x_map.p1(), 1.0);
  EXPECT_NEAR(g.x_scale_hi, g.x_map.p2(), 1.0);
}

TEST_F(FigureRender, DrawsTheScalesWhereTheCanvasMapsTheData) {
  expect_scales_match_canvas(geometry_);
}

TEST(FigureRenderLayout, KeepsScalesOnTheCanvasWithALongWrappedTitle) {
  CoefficientFigure f = known_figure();
  f.title =
      "Pitch moment coefficient vs. gap/D, pitch \u221210° (bow towards wall), run 12, "
      "second speed";
  FigureGeometry g;
  save_for_viewing(render_image(f, {}, &g), "long_title.png");
  expect_scales_match_canvas(g);
}

TEST(FigureRenderLayout, KeepsScalesOnTheCanvasWithATitleOfTwoLines) {
  CoefficientFigure f = known_figure();
  f.title = "Pitch moment coefficient vs. gap/D\npitch \u221210° (bow towards wall)";
  FigureGeometry g;
  save_for_viewing(render_image(f, {}, &g), "two_line_title.png");
  expect_scales_match_canvas(g);
}

TEST(FigureRenderLayout, KeepsScalesOnTheCanvasWithANoteOfTwoLines) {
  CoefficientFigure f = known_figure();
  f.note =
      "run 1 · CSDL · 2026-12-13 · simulated data (mock tunnel)\nCm > 0 turns the bow away "
      "from the wall";
  FigureGeometry g;
  save_for_viewing(render_image(f, {}, &g), "two_line_note.png");
  expect_scales_match_canvas(g);
}

TEST_F(FigureRender, StartsTheAxesAtZeroForPositiveDataNearIt) {
  EXPECT_EQ(geometry_.y_map.s1(), 0.0);
  EXPECT_EQ(geometry_.x_map.s1(), 0.0);
  EXPECT_GE(geometry_.y_map.s2(), 0.95);
  EXPECT_GE(geometry_.x_map.s2(), 1.5);
}

TEST_F(FigureRender, DrawsTheLegendInTheEmptyTopRightCorner) {
  // The data fall from top left to bottom right: the top-right box holds nothing of theirs,
  // so any series colour found there belongs to the legend's symbol and line.
  ASSERT_EQ(best_legend_corner(figure_, {geometry_.x_map.s1(), geometry_.x_map.s2()},
                               {geometry_.y_map.s1(), geometry_.y_map.s2()}),
            LegendCorner::TopRight);
  const QRectF& c = geometry_.canvas;
  const QRect box(qRound(c.left() + 0.55 * c.width()), qRound(c.top()), qRound(0.45 * c.width()),
                  qRound(0.30 * c.height()));
  bool blue = false, line = false;
  for (int y = box.top(); y < box.bottom(); ++y)
    for (int x = box.left(); x < box.right(); ++x) {
      const QRgb px = image_.pixel(x, y);
      blue = blue || near_colour(px, CoefficientPlot::measured_colour(figure_, 0));
      line = line || near_colour(px, CoefficientPlot::predicted_colour(figure_, 0));
    }
  EXPECT_TRUE(blue) << "no measured-series symbol in the legend";
  EXPECT_TRUE(line) << "no prediction line in the legend";
}

TEST(FigureRenderLegend, NeverCoversAMeasuredPointWithALongLegend) {
  // A rising Cm curve with long legend texts (a real run): the legend once sat over the point at
  // gap/D 0.6 because its corner box was assumed 45 % wide.
  CoefficientFigure f;
  f.y_label = "Cm";
  f.measured.push_back({"measured, run 1",
                        {{0.15, -0.0120, 0.0001},
                         {0.2, -0.0096, 0.0001},
                         {0.3, -0.0066, 0.0001},
                         {0.4, -0.0047, 0.0001},
                         {0.6, -0.0027, 0.0001},
                         {0.8, -0.0017, 0.0001},
                         {1.0, -0.0012, 0.0001}},
                        -1});
  f.predicted.push_back({"potential flow (BIEM, 15\u00d760 panels)",
                         {{0.15, -0.0118},
                          {0.2, -0.0095},
                          {0.3, -0.0065},
                          {0.4, -0.0047},
                          {0.6, -0.0026},
                          {0.8, -0.0017},
                          {1.0, -0.0011}},
                         -1});
  FigureGeometry g;
  const QImage img = render_image(f, {}, &g);
  save_for_viewing(img, "long_legend.png");
  const QColor blue = CoefficientPlot::measured_colour(f, 0);
  for (const auto& p : f.measured[0].points)
    EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(p.x, p.y)), blue)) << "hidden: " << p.x;
}

TEST(FigureRenderZero, DrawsAZeroLineWhenTheDataCrossZero) {
  CoefficientFigure f;
  f.y_label = "Cm";
  f.measured.push_back({"measured", {{0.2, -0.04, 0.002}, {1.0, 0.03, 0.002}}, -1});
  FigureGeometry g;
  const QImage img = render_image(f, {}, &g);
  save_for_viewing(img, "zero.png");
  EXPECT_LT(g.y_map.s1(), -0.04);
  EXPECT_GT(g.y_map.s2(), 0.03);
  // At x = 0.6 nothing else is drawn; the zero line is grey 0x808080.
  EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(0.6, 0.0)), QColor(0x80, 0x80, 0x80)));
  EXPECT_FALSE(near_colour(pixel(img, g.to_pixel(0.6, 0.015)), QColor(0x80, 0x80, 0x80)));
}

TEST(FigureRenderSeries, GivesEachMeasuredSeriesItsOwnColour) {
  CoefficientFigure f;
  f.y_label = "Cs";
  f.measured.push_back({"pitch 0°", {{0.3, 0.5, 0.01}}, -1});
  f.measured.push_back({"pitch +10°", {{0.6, 0.3, 0.01}}, -1});
  f.measured.push_back({"pitch -10°", {{0.9, 0.2, 0.01}}, 5});
  FigureGeometry g;
  const QImage img = render_image(f, {}, &g);
  save_for_viewing(img, "series.png");
  EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(0.3, 0.5)), series_colour(0)));
  EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(0.6, 0.3)), series_colour(1)));
  EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(0.9, 0.2)), series_colour(5)));
}

TEST(FigureFiles, PngDecodesToTheRenderedSize) {
  const QByteArray png = render_png(known_figure());
  const QImage back = QImage::fromData(png, "PNG");
  ASSERT_FALSE(back.isNull());
  EXPECT_EQ(back.size(), QSize(qRound(160 / 25.4 * 300), qRound(115 / 25.4 * 300)));
}

TEST(FigureFiles, SvgIsWellFormedXmlWithThePaperSizeAndTheLegendText) {
  const QByteArray svg = render_svg(known_figure());
  QDir().mkpath(TL_BINARY_DIR "/tests/ui/figures");
  QFile out(TL_BINARY_DIR "/tests/ui/figures/known.svg");
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(svg);
  out.close();

  // Qt writes one <text> per script run ("(½", "ρ", "U²S)"), in drawing order: joined, the
  // runs give back each string drawn.
  QXmlStreamReader xml(svg);
  QString text;
  double width_mm = 0;
  while (!xml.atEnd()) {
    xml.readNext();
    if (xml.isStartElement() && xml.name() == QLatin1String("svg"))
      width_mm = xml.attributes().value("width").toString().remove("mm").toDouble();
    if (xml.isStartElement() && xml.name() == QLatin1String("text")) text += xml.readElementText();
  }
  ASSERT_FALSE(xml.hasError()) << xml.errorString().toStdString();
  EXPECT_NEAR(width_mm, 160.0, 0.5);
  for (const char* want :
       {"measured, run 3 (bars ±2u)", "potential flow (BIEM)", "Cs = F_wall / (½ρU²S)", "gap/D",
        "simulated data (mock tunnel)", "pitch +10° (bow away from wall)"})
    EXPECT_TRUE(text.contains(QString::fromUtf8(want))) << "missing text: " << want;
}

TEST(FigureFiles, SvgDrawnBackShowsThePointsAndBarsWhereItsGeometrySays) {
  const CoefficientFigure f = known_figure();
  FigureGeometry g;
  const QByteArray svg = render_svg(f, {}, &g);
  QSvgRenderer renderer(svg);
  ASSERT_TRUE(renderer.isValid());
  QImage img(renderer.viewBox().size(), QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter painter(&img);
  renderer.render(&painter);
  painter.end();
  save_for_viewing(img, "known_svg_rasterized.png");
  const QColor blue = CoefficientPlot::measured_colour(f, 0);
  for (const auto& p : f.measured[0].points)
    EXPECT_TRUE(near_colour(pixel(img, g.to_pixel(p.x, p.y)), blue)) << p.x;
  const auto& p = f.measured[0].points[0];
  const QPointF c = g.to_pixel(p.x, p.y);
  const int top = run_end(img, qRound(c.x()), qRound(c.y()), -1, blue);
  EXPECT_NEAR(top, g.to_pixel(p.x, p.y + 2 * p.u).y(), 0.65 * g.scale() + 1.5);
}

TEST(FigureFiles, AtomicWriteReplacesWholeFilesAndLeavesNothingBehindOnFailure) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const std::string path = dir.filePath("cs.png").toStdString();
  write_file_atomically(path, "first");
  write_file_atomically(path, "second");
  QFile f(QString::fromStdString(path));
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), QByteArray("second"));
  EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);

  const std::string missing = dir.filePath("no/such/dir/cs.png").toStdString();
  try {
    write_file_atomically(missing, "x");
    FAIL() << "writing into a missing directory succeeded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST(FigureFiles, RefusesAFigureWithANonFiniteValueBeforeDrawing) {
  CoefficientFigure f = known_figure();
  f.measured[0].points[1].y = std::nan("");
  EXPECT_THROW(render_png(f), InputError);
}

}  // namespace
}  // namespace tl::ui
