// Offscreen rendering of a coefficient figure to PNG and SVG at a paper-figure size.
#pragma once

#include <qwt_scale_map.h>

#include <QByteArray>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QTransform>
#include <string>

#include "ui/figures/coefficient_figure.hpp"

namespace tl::ui {

// Physical size and resolution. The default fits one column-and-a-half of a journal page or a
// thesis page width, with fonts (9–11 pt) that stay readable when printed at that size.
struct FigureFormat {
  double width_mm = 160.0;
  double height_mm = 115.0;
  int dpi = 300;
};

// Where the plot canvas and its axes ended up in the rendered image, so that tests (and
// anyone overlaying marks) can find the device pixel of a data point.
struct FigureGeometry {
  QRectF canvas;      // in image pixels
  QwtScaleMap x_map;  // data → layout coordinates
  QwtScaleMap y_map;
  QTransform to_device;  // layout → image pixels
  // Where the axis scales put their lowest and highest values (layout coordinates): the scale
  // drawn beside the canvas must agree with the canvas mapping, or a reader misreads the data.
  double x_scale_lo = 0, x_scale_hi = 0;  // pixel of x_map.s1() and x_map.s2() on the x scale
  double y_scale_lo = 0, y_scale_hi = 0;  // pixel of y_map.s1() and y_map.s2() on the y scale
  QPointF to_pixel(double x, double y) const {
    return to_device.map(QPointF(x_map.transform(x), y_map.transform(y)));
  }
  // Image pixels per layout pixel (layout is at the plot widget's logical DPI, 96 offscreen).
  double scale() const { return to_device.m11(); }
};

// Creates a QApplication on the offscreen platform when none exists yet (command-line use);
// a program that already has one (the GUI) keeps it. Call from the main thread.
void ensure_application();

// Renders the figure into an image of the format's size and DPI (white background).
QImage render_image(const CoefficientFigure& figure, const FigureFormat& format = {},
                    FigureGeometry* geometry = nullptr);

// Encoded files in memory: PNG, and SVG through QSvgGenerator (vector, sized in mm).
QByteArray render_png(const CoefficientFigure& figure, const FigureFormat& format = {});
// The SVG's view box is the PNG's pixel grid; geometry (when given) is in view-box units.
QByteArray render_svg(const CoefficientFigure& figure, const FigureFormat& format = {},
                      FigureGeometry* geometry = nullptr);

// Writes bytes to path atomically (temporary file in the same folder, then rename): either the
// whole file appears or nothing changes (common/atomic_file.hpp). Throws tl::InputError naming
// the path.
void write_file_atomically(const std::string& path, const QByteArray& bytes);

}  // namespace tl::ui
