// Renders a CoefficientPlot offscreen through QwtPlotRenderer into PNG and SVG bytes.
#include "ui/plots/figure_export.hpp"

#include <qwt_plot_renderer.h>

#include <QApplication>
#include <QBuffer>
#include <QPainter>
#include <QSvgGenerator>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "ui/plots/coefficient_plot.hpp"

namespace tl::ui {
namespace {

constexpr double kMmPerInch = 25.4;

// QwtPlotRenderer computes the canvas maps internally; this records them for FigureGeometry.
class RecordingRenderer : public QwtPlotRenderer {
 public:
  explicit RecordingRenderer(FigureGeometry* g) : geometry_(g) {
    setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, false);
    setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, false);
    setLayoutFlag(QwtPlotRenderer::FrameWithScales, false);
  }

 protected:
  void renderCanvas(const QwtPlot* plot, QPainter* painter, const QRectF& canvas_rect,
                    const QwtScaleMap* maps) const override {
    if (geometry_) {
      geometry_->to_device = painter->worldTransform();
      geometry_->canvas = geometry_->to_device.mapRect(canvas_rect);
      geometry_->x_map = maps[QwtPlot::xBottom];
      geometry_->y_map = maps[QwtPlot::yLeft];
    }
    QwtPlotRenderer::renderCanvas(plot, painter, canvas_rect, maps);
  }

  // The same arithmetic as QwtPlotRenderer::renderScale: the scale draw starts startDist into
  // the scale rectangle and is as long as the rectangle less both border distances.
  void renderScale(const QwtPlot* plot, QPainter* painter, int axis, int start_dist, int end_dist,
                   int base_dist, const QRectF& rect) const override {
    if (geometry_) {
      if (axis == QwtPlot::yLeft) {
        geometry_->y_scale_hi = rect.y() + start_dist;
        geometry_->y_scale_lo = rect.y() + rect.height() - end_dist;
      } else if (axis == QwtPlot::xBottom) {
        geometry_->x_scale_lo = rect.x() + start_dist;
        geometry_->x_scale_hi = rect.x() + rect.width() - end_dist;
      }
    }
    QwtPlotRenderer::renderScale(plot, painter, axis, start_dist, end_dist, base_dist, rect);
  }

 private:
  FigureGeometry* geometry_;
};

QSize pixel_size(const FigureFormat& f) {
  if (!(f.width_mm > 0 && f.height_mm > 0 && f.dpi > 0))
    throw InputError("", 0, "figure format", "width, height and dpi must be positive");
  return QSize(qRound(f.width_mm / kMmPerInch * f.dpi), qRound(f.height_mm / kMmPerInch * f.dpi));
}

// The plot widget is laid out at its own logical DPI; the renderer scales it to the device.
void prepare(CoefficientPlot& plot, const CoefficientFigure& figure, const FigureFormat& f) {
  // Sized first: the legend's corner depends on how much of the canvas its text takes.
  const double dpi = plot.logicalDpiX() > 0 ? plot.logicalDpiX() : 96.0;
  plot.resize(qRound(f.width_mm / kMmPerInch * dpi), qRound(f.height_mm / kMmPerInch * dpi));
  plot.set_figure(figure);
  plot.replot();
}

}  // namespace

void ensure_application() {
  if (QApplication::instance()) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  // Qt warns on stderr when XDG_RUNTIME_DIR is unset (ssh, cron, CI); a command-line tool that
  // only draws has no use for it, so the warning is kept off the person's terminal.
  static const QtMessageHandler previous = qInstallMessageHandler(
      [](QtMsgType type, const QMessageLogContext& context, const QString& message) {
        if (message.startsWith("QStandardPaths: XDG_RUNTIME_DIR not set")) return;
        if (previous) previous(type, context, message);
      });
  static int argc = 1;
  static char name[] = "tunnellab";
  static char* argv[] = {name, nullptr};
  // Never destroyed: a QApplication torn down among the exit-time destructors outlives Qt's own
  // thread storage and crashes once a window existed. The process ends; the OS reclaims it.
  static QApplication* app = new QApplication(argc, argv);
  (void)app;
}

QImage render_image(const CoefficientFigure& figure, const FigureFormat& format,
                    FigureGeometry* geometry) {
  const QSize size = pixel_size(format);
  ensure_application();
  CoefficientPlot plot;
  prepare(plot, figure, format);

  QImage image(size, QImage::Format_ARGB32);
  const int dots_per_metre = qRound(format.dpi / kMmPerInch * 1000.0);
  image.setDotsPerMeterX(dots_per_metre);
  image.setDotsPerMeterY(dots_per_metre);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::TextAntialiasing);
  RecordingRenderer(geometry).render(&plot, &painter, QRectF(QPointF(0, 0), QSizeF(size)));
  painter.end();
  return image;
}

QByteArray render_png(const CoefficientFigure& figure, const FigureFormat& format) {
  const QImage image = render_image(figure, format);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) throw StorageError("could not encode the figure as PNG");
  return bytes;
}

QByteArray render_svg(const CoefficientFigure& figure, const FigureFormat& format,
                      FigureGeometry* geometry) {
  const QSize size = pixel_size(format);
  ensure_application();
  CoefficientPlot plot;
  prepare(plot, figure, format);

  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  QSvgGenerator svg;
  svg.setOutputDevice(&buffer);
  svg.setTitle(QString::fromUtf8(figure.title.c_str()));
  svg.setDescription(QString::fromUtf8(figure.note.c_str()));
  svg.setResolution(format.dpi);
  svg.setSize(size);
  svg.setViewBox(QRect(QPoint(0, 0), size));
  QPainter painter(&svg);
  RecordingRenderer(geometry).render(&plot, &painter, QRectF(QPointF(0, 0), QSizeF(size)));
  painter.end();
  return bytes;
}

void write_file_atomically(const std::string& path, const QByteArray& bytes) {
  tl::write_file_atomically(path, std::string_view(bytes.constData(), bytes.size()));
}

}  // namespace tl::ui
