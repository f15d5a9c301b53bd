// Reads a run through the db reader, fills the point table and redraws the overview plots.
#include "ui/windows/run_view.hpp"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QSplitter>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>

#include "db/reader.hpp"
#include "ui/plots/coefficient_plot.hpp"
#include "ui/windows/budget_table.hpp"
#include "ui/windows/point_table_model.hpp"
#include "ui/figures/run_source.hpp"

namespace tl::ui {

RunView::RunView(Layout layout, QWidget* parent) : QWidget(parent) {
  model_ = new PointTableModel(this);
  table_ = new QTableView();
  table_->setModel(model_);
  table_->verticalHeader()->hide();
  table_->setAlternatingRowColors(true);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  cs_ = new CoefficientPlot(nullptr, CoefficientPlot::LegendPlacement::Right);
  cm_ = new CoefficientPlot(nullptr, CoefficientPlot::LegendPlacement::Right);
  cs_->setToolTip("Cs = (force towards the wall) / (½ρU²S); bars ±2u");
  cm_->setToolTip("Cm = M / (½ρU²SL), > 0 when it turns the bow away from the wall; bars ±2u");
  for (auto* p : {cs_, cm_}) p->setMinimumSize(320, 220);
  budget_ = new BudgetTable();
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { show_budget_of_row(current.row()); });
  message_ = new QLabel();
  message_->setWordWrap(true);
  message_->setStyleSheet("color:#555;");

  // Beside the table: plots stacked; above the table: plots side by side.
  auto* plots = new QSplitter(layout == Layout::PlotsBesideTable ? Qt::Vertical : Qt::Horizontal);
  plots->addWidget(cs_);
  plots->addWidget(cm_);
  auto* split = new QSplitter(layout == Layout::PlotsBesideTable ? Qt::Horizontal : Qt::Vertical);
  // The selected point's budget under the table.
  auto* points = new QSplitter(Qt::Vertical);
  points->addWidget(table_);
  points->addWidget(budget_);
  points->setStretchFactor(0, 3);
  points->setStretchFactor(1, 2);
  if (layout == Layout::PlotsBesideTable) {
    split->addWidget(points);
    split->addWidget(plots);
    split->setStretchFactor(0, 2);
    split->setStretchFactor(1, 3);
  } else {
    split->addWidget(plots);
    split->addWidget(points);
    split->setStretchFactor(0, 3);
    split->setStretchFactor(1, 2);
  }
  auto* box = new QVBoxLayout(this);
  box->setContentsMargins(0, 0, 0, 0);
  box->addWidget(split, 1);
  box->addWidget(message_);

  timer_ = new QTimer(this);
  connect(timer_, &QTimer::timeout, this, &RunView::poll);
  clear();
}

RunView::~RunView() = default;

QString RunView::message() const { return message_->text(); }

void RunView::set_units(const units::LabUnits& lab) {
  model_->set_units(lab);
  redraw();
}

void RunView::clear() {
  timer_->stop();
  reader_.reset();
  run_.reset();
  vehicle_.reset();
  last_sequence_ = 0;
  reductions_.clear();
  budget_->show_reason("Select a point to see its uncertainty budget.");
  input_ = {};
  model_->set_rows({});
  redraw();
  message_->setText("No run shown.");
}

void RunView::show_input(const RunFigureInput& input) {
  timer_->stop();
  input_ = input;
  model_->set_rows(point_rows(input_));
  reductions_.clear();
  budget_->show_reason(
      "A point's uncertainty budget is shown for a run read from the database "
      "(the Database tab).");
  redraw();
  message_->setText(QString("Run %1: %2 points.").arg(input_.run_id).arg(input_.points.size()));
}

void RunView::show_run(const std::filesystem::path& database, db::Id run_id, int poll_ms) {
  clear();
  try {
    database_ = database;
    reader_ = std::make_unique<db::Reader>(database);
    const auto snapshot = reader_->run_snapshot(run_id);
    if (!snapshot) {
      std::string text = db::no_such_text(db::RecordKind::Run, run_id, database,
                                          reader_->ids(db::RecordKind::Run));
      text[0] = 'T';
      message_->setText(QString::fromStdString(text + "."));
      return;
    }
    run_ = snapshot->run;
    vehicle_ = reader_->vehicle(run_->vehicle_id);
    RunSource src;
    src.input = run_input(snapshot->run, snapshot->points);
    add_predictions(*reader_, vehicle_, snapshot->run, std::nullopt, src);
    for (const auto& p : snapshot->points)
      last_sequence_ = std::max(last_sequence_, p.point.sequence);
    keep_reductions(snapshot->points);
    input_ = src.input;
    model_->set_rows(point_rows(input_));
    redraw();
    QString text = QString("Run %1 (%2): %3 reduced points.")
                       .arg(run_id)
                       .arg(QString::fromStdString(std::string(db::to_string(run_->status))))
                       .arg(input_.points.size());
    if (run_->kind != db::RunKind::Measurement)
      text = QString(
                 "Run %1 is a %2 session (%3): its %4 readings are stored as they were taken "
                 "('tunnellab db points' lists them); it has no coefficients to plot.")
                 .arg(run_id)
                 .arg(QString::fromStdString(std::string(db::to_string(run_->kind))))
                 .arg(QString::fromStdString(std::string(db::to_string(run_->status))))
                 .arg(snapshot->points.size());
    for (const auto& m : src.messages) text += " " + QString::fromStdString(m) + ".";
    message_->setText(text);
    if (run_->status == db::RunStatus::Open && poll_ms > 0) timer_->start(poll_ms);
  } catch (const std::exception& e) {
    message_->setText(QString("Could not read the run: %1").arg(e.what()));
    emit error(message_->text());
  }
}

void RunView::poll() {
  if (!reader_ || !run_) return;
  try {
    const auto fresh = reader_->points_after(run_->id, last_sequence_);
    if (fresh.empty()) {
      const auto now = reader_->run(run_->id);
      if (now && now->status != db::RunStatus::Open) show_run(database_, run_->id, 0);
      return;
    }
    RunSource src;
    src.input = run_input(*run_, fresh);
    for (const auto& p : fresh) last_sequence_ = std::max(last_sequence_, p.point.sequence);
    keep_reductions(fresh);
    for (const auto& p : src.input.points) input_.points.push_back(p);
    // A new point may widen a pitch's gap/D range, so the curves are read again whole.
    src.input = input_;
    add_predictions(*reader_, vehicle_, *run_, std::nullopt, src);
    input_.predictions = src.input.predictions;
    model_->set_rows(point_rows(input_));
    redraw();
    message_->setText(QString("Run %1: %2 reduced points, following as they are recorded.")
                          .arg(run_->id)
                          .arg(input_.points.size()));
  } catch (const std::exception& e) {
    timer_->stop();
    message_->setText(QString("Stopped following the run: %1").arg(e.what()));
    emit error(message_->text());
  }
}

void RunView::keep_reductions(const std::vector<db::PointWithReduction>& points) {
  for (const auto& p : points)
    if (p.point.kind == db::PointKind::Measurement && p.reduction)
      reductions_[p.point.number] = *p.reduction;
}

void RunView::select_row(int row) { table_->selectRow(row); }

void RunView::show_budget_of_row(int row) {
  if (row < 0 || row >= static_cast<int>(model_->rows().size())) {
    budget_->show_reason("Select a point to see its uncertainty budget.");
    return;
  }
  const int number = model_->rows()[static_cast<std::size_t>(row)].point.number;
  const auto it = reductions_.find(number);
  if (it == reductions_.end()) {
    budget_->show_reason(
        QString("Point %1's uncertainty budget is shown for a run read from the database.")
            .arg(number));
    return;
  }
  budget_->show_point(number, it->second);
}

void RunView::redraw() {
  input_.speed_unit = model_->units().speed;  // the plots' legends speak the table's unit
  // On screen the axis titles stay short (the definitions are in the tooltips) so that they fit
  // a plot a few centimetres high.
  auto compact = [&](Coefficient c) {
    CoefficientFigure f = run_overview(input_, c);
    const bool cs = c == Coefficient::Cs;
    f.y_label = cs ? "Cs" : "Cm";
    if (!run_ && input_.run_id == 0 && input_.state == RunState::Complete)
      f.when_empty = "No run shown";
    f.title = std::string(cs ? "Cs" : "Cm") + " vs. gap/D";
    if (input_.run_id > 0 || input_.state != RunState::Complete) f.title += ", " + run_name(input_);
    return f;
  };
  cs_->set_figure(compact(Coefficient::Cs));
  cm_->set_figure(compact(Coefficient::Cm));
}

}  // namespace tl::ui
