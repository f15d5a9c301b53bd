// The main window: device bar, live channels, the current run's points and plots, the database
// browser and the calibration wizard.
#pragma once

#include <QMainWindow>
#include <filesystem>
#include <memory>

#include "common/units.hpp"
#include "daq/point.hpp"
#include "ui/windows/device_bar.hpp"
#include "ui/figures/run_figures.hpp"

class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace tl::ui {

class DatabaseBrowser;
class LiveChannelPlot;
class PointAcquirer;
class RunView;
class SessionRunner;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  struct Options {
    std::filesystem::path database;  // shown in the browser and followed; may be empty
    QString device = "mock";         // preselected in the device bar
    DeviceBar::Factory factory = DeviceBar::default_factory();
  };
  explicit MainWindow(Options options, QWidget* parent = nullptr);
  ~MainWindow() override;

  DeviceBar* device_bar() const { return device_bar_; }
  LiveChannelPlot* live_plot() const { return live_; }
  RunView* run_view() const { return run_view_; }
  DatabaseBrowser* browser() const { return browser_; }
  QTableWidget* channel_table() const { return channels_; }
  PointAcquirer* acquirer() const { return acquirer_; }
  SessionRunner* session_runner() const { return session_; }
  QTabWidget* tabs() const { return tabs_; }
  QString banner_text() const;
  // The lab's units (tunnellab-gui --rig): the point tables show speeds in them; a session's
  // run is shown in its own script's rig's units while it runs.
  void set_lab_units(const units::LabUnits& lab);

 public slots:
  void take_point();
  void cancel_point();
  void open_database(const QString& path);
  void open_calibration_wizard();
  // Runs a session script (measurement, tare or calibration) into the open database, on the
  // device named in the device bar; the current run's table and plots follow it point by point.
  bool run_session_script(const QString& script);
  void stop_session();
  // A plain-language message in the banner: errors in red, notes in blue. Never exits.
  void show_message(const QString& text, bool is_error);

 signals:
  void point_acquired(std::shared_ptr<const tl::daq::Point> point);

 private:
  // The constructor's jobs, in the order it does them.
  void build_panes();
  QWidget* build_acquisition_pane();
  void build_menus();
  void connect_panes();
  void connect_acquirer();
  void connect_session();
  void show_initial_state();
  void show_device_after_session();  // the device bar says what the session did with the device

  void point_done(std::shared_ptr<const daq::Point> point);
  void point_failed(const QString& message, bool cancelled);
  // A point's mean, standard deviation, peak-to-peak and clipped samples per channel.
  void show_channel_stats(const daq::Point& point);
  void set_acquiring(bool on);
  void set_point_status(const QString& text);
  void update_actions();

  Options options_;
  DeviceBar* device_bar_;
  QLabel* banner_;
  LiveChannelPlot* live_;
  QPushButton* take_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* point_status_;
  QTableWidget* channels_;
  RunView* run_view_;
  DatabaseBrowser* browser_;
  QTabWidget* tabs_;
  PointAcquirer* acquirer_;
  SessionRunner* session_ = nullptr;
  QPushButton* stop_session_;
  RunFigureInput session_input_;
  int session_points_ = 0;  // points the running session acquired (zero readings included)
  units::LabUnits lab_units_;
};

}  // namespace tl::ui
