// Builds the main window: its panes, menus and the connections between device, acquirer,
// views and wizard (the window's behaviour is in main_window.cpp).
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

#include "common/data_paths.hpp"
#include "common/version.hpp"
#include "ui/windows/database_browser.hpp"
#include "ui/plots/live_channel_plot.hpp"
#include "ui/windows/point_acquirer.hpp"
#include "ui/windows/run_view.hpp"
#include <QInputDialog>
#include <QMessageBox>

#include "ui/windows/calibration_wizard.hpp"
#include "ui/windows/script_choice.hpp"
#include "ui/windows/session_runner.hpp"
#include "ui/windows/window_log.hpp"

namespace tl::ui {

namespace {

// The last point's statistics, one row per channel.
QTableWidget* make_channel_table() {
  auto* channels = new QTableWidget(0, 5);
  channels->setHorizontalHeaderLabels(
      {"load cell", "mean (V)", "std (mV)", "p-p (mV)", "clipped"});
  channels->verticalHeader()->hide();
  channels->setEditTriggers(QAbstractItemView::NoEditTriggers);
  channels->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  channels->horizontalHeaderItem(3)->setToolTip("peak to peak: largest minus smallest sample");
  channels->horizontalHeaderItem(4)->setToolTip(
      "samples at either end of the converter's range (saturated)");
  channels->verticalHeader()->setDefaultSectionSize(22);
  channels->setMinimumHeight(7 * 22 + 6);  // the six load cells without scrolling
  channels->setMaximumHeight(9 * 22 + 6);
  return channels;
}

}  // namespace

MainWindow::MainWindow(Options options, QWidget* parent)
    : QMainWindow(parent), options_(std::move(options)) {
  setWindowTitle("TunnelLab");
  acquirer_ = new PointAcquirer(this);
  build_panes();
  build_menus();
  connect_panes();
  connect_acquirer();
  connect_session();
  show_initial_state();
}

void MainWindow::build_panes() {
  device_bar_ = new DeviceBar(options_.factory);
  device_bar_->set_device_name(options_.device);
  banner_ = new QLabel();
  banner_->setWordWrap(true);
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->hide();

  QWidget* acquisition = build_acquisition_pane();
  run_view_ = new RunView(RunView::Layout::PlotsAboveTable);
  auto* run_box = new QGroupBox("Current run");
  auto* run_layout = new QVBoxLayout(run_box);
  run_layout->addWidget(run_view_);

  auto* tunnel_split = new QSplitter(Qt::Horizontal);
  tunnel_split->addWidget(acquisition);
  tunnel_split->addWidget(run_box);
  tunnel_split->setStretchFactor(0, 2);
  tunnel_split->setStretchFactor(1, 3);

  browser_ = new DatabaseBrowser();
  tabs_ = new QTabWidget();
  tabs_->addTab(tunnel_split, "Tunnel");
  tabs_->addTab(browser_, "Database");

  auto* central = new QWidget();
  auto* box = new QVBoxLayout(central);
  box->setContentsMargins(6, 6, 6, 6);
  box->addWidget(device_bar_);
  box->addWidget(banner_);
  box->addWidget(tabs_, 1);
  setCentralWidget(central);
}

// The live channels, the point and session controls, the last point's statistics.
QWidget* MainWindow::build_acquisition_pane() {
  live_ = new LiveChannelPlot();
  live_->setMinimumSize(420, 240);
  take_ = new QPushButton("Take &point");
  const daq::AcquisitionConfig point;  // what the bar's device is configured with on Open
  take_->setToolTip(QString("Acquire one point (%1 scans at %2 Hz) from the open device")
                        .arg(point.scans)
                        .arg(point.rate_hz));
  cancel_ = new QPushButton("C&ancel point");
  cancel_->setToolTip("Stop the point in progress; nothing of it is kept");
  progress_ = new QProgressBar();
  progress_->setFormat("%v / %m scans");
  progress_->setValue(0);
  point_status_ = new QLabel("Open a device to take a point.");
  point_status_->setWordWrap(true);
  stop_session_ = new QPushButton("Stop &session");
  stop_session_->setToolTip(
      "Stop the session script: the point in progress is discarded, "
      "every stored point stays");
  stop_session_->setEnabled(false);
  auto* controls = new QHBoxLayout();
  controls->addWidget(take_);
  controls->addWidget(cancel_);
  controls->addWidget(stop_session_);
  channels_ = make_channel_table();

  auto* acq_box = new QGroupBox("Live load-cell channels");
  auto* acq = new QVBoxLayout(acq_box);
  acq->addWidget(live_, 1);
  acq->addLayout(controls);
  acq->addWidget(progress_);  // a row of its own: "500 / 500 scans" never wraps
  acq->addWidget(point_status_);
  acq->addWidget(channels_);
  return acq_box;
}

void MainWindow::build_menus() {
  auto* file = menuBar()->addMenu("&File");
  auto* open_db = file->addAction("&Open database…");
  open_db->setShortcut(QKeySequence::Open);
  connect(open_db, &QAction::triggered, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Open a TunnelLab database", {},
                                                   "TunnelLab databases (*.db);;All files (*)");
    if (!f.isEmpty()) open_database(f);
  });
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  auto* tunnel = menuBar()->addMenu("&Tunnel");
  tunnel->addAction("&Take point", this, &MainWindow::take_point, QKeySequence("Ctrl+T"));
  tunnel->addAction("&Cancel point", this, &MainWindow::cancel_point);
  tunnel->addSeparator();
  auto* run_script = tunnel->addAction("&Run a session script…", this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Session script",
                                                   script_folder(ScriptUse::Session),
                                                   "Session scripts (*.toml);;All files (*)");
    if (!f.isEmpty() && run_session_script(f)) remember_script(ScriptUse::Session, f);
  });
  run_script->setShortcut(QKeySequence("Ctrl+R"));
  tunnel->addAction("&Stop the session", this, &MainWindow::stop_session);
  tunnel->addAction("Ca&librate the balance…", this, &MainWindow::open_calibration_wizard);
  auto* help = menuBar()->addMenu("&Help");
  help->addAction("&About TunnelLab", this, [this] {
    const auto examples = examples_dir();
    QMessageBox::about(
        this, "About TunnelLab",
        QString("<b>TunnelLab %1</b><br>Forces and moments on an underwater vehicle near a "
                "wall: measured in the water tunnel, predicted by the panel code.<br><br>"
                "Example scripts: %2")
            .arg(tl::kVersion,
                 examples ? QString::fromStdString(examples->string()).toHtmlEscaped()
                          : QString("not found (neither installed nor in the source tree)")));
  });
}

// The buttons, the device bar and the panes' errors.
void MainWindow::connect_panes() {
  connect(take_, &QPushButton::clicked, this, &MainWindow::take_point);
  connect(cancel_, &QPushButton::clicked, this, &MainWindow::cancel_point);
  connect(device_bar_, &DeviceBar::device_opened, this, [this](daq::Device* d) {
    banner_->hide();
    // The strip chart's empty axis is the range the device converts, as configured.
    const auto info = d->info();
    const unsigned range = d->config().range;
    if (!info.channels.empty() && range < info.channels.front().ranges.size()) {
      const auto& r = info.channels.front().ranges[range];
      live_->set_input_range(r.min, r.max);
    }
    update_actions();
  });
  connect(device_bar_, &DeviceBar::device_closed, this, [this] { update_actions(); });
  connect(device_bar_, &DeviceBar::error, this,
          [this](const QString& m) { show_message(m, true); });
  connect(browser_, &DatabaseBrowser::error, this,
          [this](const QString& m) { show_message(m, true); });
  connect(run_view_, &RunView::error, this, [this](const QString& m) { show_message(m, true); });
  connect(stop_session_, &QPushButton::clicked, this, &MainWindow::stop_session);
}

void MainWindow::connect_acquirer() {
  connect(acquirer_, &PointAcquirer::progress, this,
          [this](qulonglong done, qulonglong total, QVector<double> scan) {
            progress_->setMaximum(static_cast<int>(total));
            progress_->setValue(static_cast<int>(done));
            if (done > 0) live_->add_scan(done - 1, scan);
          });
  connect(acquirer_, &PointAcquirer::finished, this, &MainWindow::point_done);
  connect(acquirer_, &PointAcquirer::failed, this, &MainWindow::point_failed);
}

// A session script's progress, points, prompts and end.
void MainWindow::connect_session() {
  session_ = new SessionRunner(this);
  connect(session_, &SessionRunner::progress, this,
          [this](qulonglong done, qulonglong total, QVector<double> scan) {
            progress_->setMaximum(static_cast<int>(total));
            progress_->setValue(static_cast<int>(done));
            live_->report(done, total, scan);
          });
  connect(session_, &SessionRunner::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(session_, &SessionRunner::point_acquired, this,
          [this](std::shared_ptr<const daq::Point> p) {
            ++session_points_;
            show_channel_stats(*p);
          });
  connect(session_, &SessionRunner::point_done, this, [this](const session::PointReport& r) {
    set_point_status(QString("Point %1 of %2 stored.").arg(r.index).arg(r.total));
    if (r.kind != "measurement") return;
    session_input_.points.push_back(
        {r.index, r.pitch_deg, r.gap_over_d, r.speed_mps, r.cs, r.u_cs, r.cm, r.u_cm});
    if (r.cs_pred && r.cm_pred)
      session_input_.predictions.push_back({r.pitch_deg, r.gap_over_d, *r.cs_pred, *r.cm_pred});
    run_view_->show_input(session_input_);
  });
  connect(session_, &SessionRunner::prompt, this, [this](const QString& what) {
    auto* box = new QMessageBox(QMessageBox::Information, "TunnelLab", what,
                                QMessageBox::Ok | QMessageBox::Cancel, this);
    box->setInformativeText("Press OK when it is done; Cancel stops the session.");
    box->setDefaultButton(QMessageBox::Ok);  // Enter: done; Esc: Cancel
    box->setAttribute(Qt::WA_DeleteOnClose);
    connect(box, &QMessageBox::finished, this,
            [this](int result) { session_->answer_prompt(result == QMessageBox::Ok); });
    box->open();
  });
  connect(session_, &SessionRunner::number_wanted, this, [this](const QString& what) {
    auto* dialog = new QInputDialog(this);
    dialog->setLabelText(what);
    dialog->setInputMode(QInputDialog::DoubleInput);
    dialog->setDoubleDecimals(3);
    dialog->setDoubleRange(-1e6, 1e6);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QInputDialog::finished, this, [this, dialog](int result) {
      session_->answer_number(result == QDialog::Accepted
                                  ? std::optional<double>(dialog->doubleValue())
                                  : std::nullopt);
    });
    dialog->open();
  });
  connect(session_, &SessionRunner::finished, this,
          [this](bool complete, qlonglong id, QString kind, QString summary, QString) {
            show_device_after_session();
            update_actions();
            show_message(summary, !complete);
            browser_->refresh();
            if (kind == "run" && id > 0) run_view_->show_run(options_.database, id);
          });
  connect(session_, &SessionRunner::failed, this, [this](const QString& m) {
    show_device_after_session();
    update_actions();
    show_message("The session stopped: " + m, true);
  });
}

void MainWindow::show_initial_state() {
  connect(statusBar(), &QStatusBar::messageChanged, this,
          [](const QString& m) { log_shown("status", m); });
  resize(1400, 860);
  const QString db = QString::fromStdString(options_.database.string());
  std::error_code ec;
  if (!db.isEmpty() && !std::filesystem::exists(options_.database, ec)) {
    // As `tunnellab record --db` does: a session creates the database it is given.
    show_message(QString("%1 does not exist yet: the first session or calibration will create "
                         "it there.")
                     .arg(db),
                 false);
  } else {
    statusBar()->showMessage("Ready.");
  }
  if (!db.isEmpty()) open_database(db);
  update_actions();
}

void MainWindow::show_device_after_session() {
  device_bar_->show_session_state(
      QString("The session took %2 readings on %1 (zero readings included) and closed it. "
              "Press Open to take points by hand.")
          .arg(device_bar_->device_name())
          .arg(session_points_),
      false);
}

MainWindow::~MainWindow() = default;

}  // namespace tl::ui
