// A Qwt plot widget that draws one CoefficientFigure: the same picture on screen and in files.
#pragma once

#include <qwt_plot.h>

#include <QColor>

#include "ui/figures/coefficient_figure.hpp"

namespace tl::ui {

// Colour-blind-safe palette (Okabe & Ito) in the order series get them.
QColor series_colour(int index);

class CoefficientPlot : public QwtPlot {
 public:
  // In the canvas's emptiest corner (paper figures: full width for the data), or beside the
  // canvas (small on-screen plots, where a legend in the canvas would cover points).
  enum class LegendPlacement { InCanvas, Right };

  explicit CoefficientPlot(QWidget* parent = nullptr,
                           LegendPlacement legend = LegendPlacement::InCanvas);

  // Replaces everything drawn with the figure (throws tl::InputError from validate()).
  void set_figure(const CoefficientFigure& figure);
  const CoefficientFigure& figure() const { return figure_; }

  // The colour a series is drawn in: its own colour if set, else its position among all
  // series (measured first, then predicted).
  static QColor measured_colour(const CoefficientFigure& f, std::size_t i);
  static QColor predicted_colour(const CoefficientFigure& f, std::size_t i);

 private:
  CoefficientFigure figure_;
  LegendPlacement legend_;
};

}  // namespace tl::ui
