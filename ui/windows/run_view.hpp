// One run as a table of points beside its Cs and Cm plots; follows a run while it is recorded.
#pragma once

#include <QWidget>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "common/units.hpp"
#include "db/records.hpp"
#include "ui/figures/run_figures.hpp"

class QLabel;
class QTableView;
class QTimer;

namespace tl::db {
class Reader;
}  // namespace tl::db

namespace tl::ui {

class BudgetTable;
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
  // The units its table shows speeds in (the lab's rig file, or the running script's rig).
  void set_units(const units::LabUnits& lab);
  // Polls once now (tests call it instead of waiting for the timer).
  void poll();

  const RunFigureInput& input() const { return input_; }
  PointTableModel* model() const { return model_; }
  CoefficientPlot* cs_plot() const { return cs_; }
  CoefficientPlot* cm_plot() const { return cm_; }
  BudgetTable* budget() const { return budget_; }
  // Selects a row of the point table, as a click does (tests).
  void select_row(int row);
  QString message() const;

 signals:
  void error(const QString& message);

 private:
  void redraw();
  void keep_reductions(const std::vector<db::PointWithReduction>& points);
  void show_budget_of_row(int row);
  RunFigureInput input_;
  std::filesystem::path database_;
  std::unique_ptr<db::Reader> reader_;
  std::optional<db::RunRecord> run_;
  std::optional<db::VehicleRecord> vehicle_;
  int last_sequence_ = 0;
  std::map<int, db::ReductionRecord> reductions_;  // by point number: the budgets to show
  PointTableModel* model_;
  QTableView* table_;
  BudgetTable* budget_;
  CoefficientPlot* cs_;
  CoefficientPlot* cm_;
  QLabel* message_;
  QTimer* timer_;
};

}  // namespace tl::ui
