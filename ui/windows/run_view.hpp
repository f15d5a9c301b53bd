// One run as a table of points beside its Cs and Cm plots; follows a run while it is recorded.
#pragma once

#include <QWidget>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "db/records.hpp"
#include "ui/figures/run_figures.hpp"

class QLabel;
class QTableView;
class QTimer;

namespace tl::db {
class Reader;
}  // namespace tl::db

namespace tl::ui {

class CoefficientPlot;
class PointTableModel;

class RunView : public QWidget {
  Q_OBJECT
 public:
  enum class Layout { PlotsBesideTable, PlotsAboveTable };
  explicit RunView(Layout layout, QWidget* parent = nullptr);
  ~RunView() override;

  // Shows a run from a database (read-only). While the run is open, new points are polled for
  // every poll_ms and appended (a reader never holds a recorder up); when it ends, it is read
  // once more whole (the session adds the prediction curves last). Errors become the message.
  void show_run(const std::filesystem::path& database, db::Id run_id, int poll_ms = 1500);
  // Shows points handed over directly (an in-process session), replacing what is shown.
  void show_input(const RunFigureInput& input);
  void clear();
  // Polls once now (tests call it instead of waiting for the timer).
  void poll();

  const RunFigureInput& input() const { return input_; }
  PointTableModel* model() const { return model_; }
  CoefficientPlot* cs_plot() const { return cs_; }
  CoefficientPlot* cm_plot() const { return cm_; }
  QString message() const;

 signals:
  void error(const QString& message);

 private:
  void redraw();
  RunFigureInput input_;
  std::filesystem::path database_;
  std::unique_ptr<db::Reader> reader_;
  std::optional<db::RunRecord> run_;
  std::optional<db::VehicleRecord> vehicle_;
  int last_sequence_ = 0;
  PointTableModel* model_;
  QTableView* table_;
  CoefficientPlot* cs_;
  CoefficientPlot* cm_;
  QLabel* message_;
  QTimer* timer_;
};

}  // namespace tl::ui
