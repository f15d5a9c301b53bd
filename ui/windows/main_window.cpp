// What the main window does: points, messages, the database, sessions (its layout is in
// main_window_layout.cpp).
#include "ui/windows/main_window.hpp"

#include <QAction>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/windows/database_browser.hpp"
#include "ui/plots/live_channel_plot.hpp"
#include "common/number_format.hpp"
#include "ui/windows/point_acquirer.hpp"
#include "ui/windows/run_view.hpp"
#include <QInputDialog>
#include <QMessageBox>

#include "session/script.hpp"
#include "ui/windows/calibration_wizard.hpp"
#include "ui/windows/session_runner.hpp"
#include "ui/windows/window_log.hpp"

namespace tl::ui {

namespace {

QString number_text(double v, int decimals) {
  return QString::fromStdString(format_fixed(v, decimals));
}

}  // namespace

QString MainWindow::banner_text() const {
  return banner_->isHidden() ? QString() : banner_->text();
}

void MainWindow::set_point_status(const QString& text) {
  point_status_->setText(text);
  log_shown("point", text);
}

void MainWindow::show_message(const QString& text, bool is_error) {
  log_shown(is_error ? "error" : "note", text);
  banner_->setText((is_error ? "⚠ " : "") + text);
  banner_->setStyleSheet(is_error ? "background:#fdecea; color:#8b1a1a; padding:6px; "
                                    "border:1px solid #f5c2c0; border-radius:3px;"
                                  : "background:#e8f1fb; color:#0b3d6e; padding:6px; "
                                    "border:1px solid #bcd6f2; border-radius:3px;");
  banner_->show();
  statusBar()->showMessage(text, 10000);
}

void MainWindow::update_actions() {
  const bool open = device_bar_->device() != nullptr;
  const bool in_session = session_ && session_->busy();
  stop_session_->setEnabled(in_session);
  const bool busy = acquirer_->busy() || in_session;
  take_->setEnabled(open && !busy);
  cancel_->setEnabled(busy);
  device_bar_->set_busy(busy);
  if (!open && !busy)
    set_point_status("Open a device to take a point.");
  else if (open && !busy && progress_->value() == 0)
    set_point_status("Ready: press Take point.");
}

void MainWindow::set_acquiring(bool on) {
  if (on) {
    progress_->setValue(0);
    set_point_status("Acquiring…");
  }
  update_actions();
}

void MainWindow::take_point() {
  daq::Device* d = device_bar_->device();
  if (!d) {
    show_message("No device is open: choose 'mock' or a Comedi device and press Open.", true);
    return;
  }
  const auto& cfg = d->config();
  live_->start(LiveChannelPlot::channel_names(cfg.channels), cfg.scans, cfg.rate_hz);
  progress_->setMaximum(static_cast<int>(cfg.scans));
  if (!acquirer_->acquire(*d)) return;  // one point at a time
  banner_->hide();
  set_acquiring(true);
}

void MainWindow::cancel_point() {
  if (!acquirer_->busy()) return;
  acquirer_->cancel();
  set_point_status("Cancelling…");
}

void MainWindow::point_done(std::shared_ptr<const daq::Point> point) {
  set_acquiring(false);
  show_channel_stats(*point);
  set_point_status(QString("Point taken: %1 scans at %2 Hz in %3 s.")
                             .arg(point->scans)
                             .arg(point->rate_hz)
                             .arg(number_text(point->elapsed_s, 1)));
  statusBar()->showMessage("Point taken.", 5000);
  emit point_acquired(point);
}

void MainWindow::show_channel_stats(const daq::Point& point) {
  const auto& stats = point.stats;
  channels_->setRowCount(static_cast<int>(stats.size()));
  const QStringList names = LiveChannelPlot::channel_names(point.channels);
  std::size_t out_of_range = 0;
  for (int i = 0; i < static_cast<int>(stats.size()); ++i) {
    const auto& s = stats[static_cast<std::size_t>(i)];
    out_of_range += s.out_of_range;
    auto cell = [&](int col, const QString& text) {
      auto* item = new QTableWidgetItem(text);
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      channels_->setItem(i, col, item);
    };
    cell(0, i < 6 ? QString("l%1").arg(i + 1) : names.value(i));
    cell(1, number_text(s.mean_v, 4));
    cell(2, number_text(s.std_v * 1e3, 2));
    cell(3, number_text((s.max_v - s.min_v) * 1e3, 1));
    cell(4, QString::number(s.out_of_range));
  }
  if (out_of_range > 0)
    show_message(QString("%1 samples of this point were at the end of the converter's range "
                         "(saturated): check the load-cell amplifiers and the input range.")
                     .arg(out_of_range),
                 true);
}

void MainWindow::point_failed(const QString& message, bool cancelled) {
  set_acquiring(false);
  progress_->setValue(0);
  if (cancelled) {
    set_point_status("Point cancelled: nothing of it was kept.");
    statusBar()->showMessage("Point cancelled.", 5000);
    return;
  }
  set_point_status("The point failed and was discarded.");
  show_message("The point was discarded. " + message, true);
}

void MainWindow::set_lab_units(const units::LabUnits& lab) {
  lab_units_ = lab;
  if (!session_->busy()) run_view_->set_units(lab);
  browser_->run_view()->set_units(lab);
}

void MainWindow::open_database(const QString& path) {
  options_.database = path.toStdString();
  if (!browser_->open_database(options_.database)) return;
  // The tunnel tab follows the newest run: a recorder in another process shows up live.
  const auto* runs = browser_->runs_table();
  long long newest = 0;
  for (int i = 0; i < runs->rowCount(); ++i)
    newest = std::max(newest, runs->item(i, 0)->data(Qt::UserRole).toLongLong());
  run_view_->set_units(lab_units_);  // a session's own units were its run's
  if (newest > 0) run_view_->show_run(options_.database, newest);
}

bool MainWindow::run_session_script(const QString& script) {
  if (session_->busy() || acquirer_->busy()) {
    show_message("A point or a session is in progress: stop it first.", true);
    return false;
  }
  if (options_.database.empty()) {
    const QString f = QFileDialog::getSaveFileName(this, "Database to store the session in", {},
                                                   "TunnelLab databases (*.db)");
    if (f.isEmpty()) return false;
    options_.database = f.toStdString();
  }
  // The session opens the device itself (with the rig's consistent mock settings): the bar's
  // device is closed first so that a board is never opened twice.
  const QString device = device_bar_->device_name();
  device_bar_->close_device();
  session_points_ = 0;
  SessionRunner::Request r;
  r.script = script.toStdString();
  r.database = options_.database;
  r.device = device.toStdString();
  // The mock sets its own speed, height and weights: no one needs to press OK for it. A real
  // tunnel always asks (the session prompts for what a person must do).
  r.interactive = device != "mock";
  r.realtime_mock = false;
  session_input_ = {};
  session_input_.simulated = device == "mock";
  // A run is open until the session's end shows the stored run; other sessions show no run.
  run_view_->set_units(lab_units_);
  try {
    const session::SessionHeader header = session::load_session_script(r.script).header;
    if (header.kind == session::SessionKind::Run) session_input_.state = RunState::Open;
    run_view_->set_units(header.rig.units);  // the units the session itself speaks
  } catch (const std::exception&) {
    // The session reads the script itself and reports what is wrong with it.
  }
  run_view_->show_input(session_input_);
  if (!session_->start(r)) return false;
  device_bar_->show_session_state(
      QString("%1 is in use by the session script, which opened it itself.").arg(device), true);
  banner_->hide();
  set_point_status("Session running: " + script);
  update_actions();
  return true;
}

void MainWindow::stop_session() {
  if (session_->busy()) {
    session_->answer_prompt(false);
    session_->stop();
    set_point_status("Stopping the session after the point in progress…");
  }
}

void MainWindow::open_calibration_wizard() {
  if (acquirer_->busy() || session_->busy()) {
    show_message("A point or a session is in progress: stop it first.", true);
    return;
  }
  const QString device = device_bar_->device_name();
  device_bar_->close_device();
  // No script named: the wizard offers the installed ones and the last one used.
  auto* wizard = new CalibrationWizard(
      {}, options_.database.empty() ? "tunnellab.db" : options_.database, device.toStdString(),
      this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &QWizard::finished, this, [this] { browser_->refresh(); });
  wizard->open();
}

}  // namespace tl::ui
