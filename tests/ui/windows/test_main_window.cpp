// The main window offscreen: a mock point acquired off the GUI thread, the run shown, errors in
// words, a point cancelled; and a screenshot to look at.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDir>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "daq/device_factory.hpp"
#include "db/reader.hpp"
#include "db/store.hpp"
#include "tests/ui/run_fixture.hpp"
#include "ui/plots/coefficient_plot.hpp"
#include "ui/windows/budget_table.hpp"
#include "ui/windows/database_browser.hpp"
#include "ui/plots/figure_export.hpp"
#include "ui/plots/live_channel_plot.hpp"
#include "ui/windows/main_window.hpp"
#include "ui/windows/point_acquirer.hpp"
#include "ui/windows/point_table_model.hpp"
#include "ui/windows/run_view.hpp"

namespace tl::ui {
namespace {

namespace fs = std::filesystem;

// A mock that paces itself (realtime) or runs flat out; both behind the same factory as the GUI.
DeviceBar::Factory mock_factory(bool realtime) {
  return [realtime](const std::string& name) {
    daq::DeviceOptions o;
    o.mock.realtime = realtime;
    return daq::make_device(name, o);
  };
}

class MainWindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ensure_application(); }
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    db_ = fs::path(dir_.path().toStdString()) / "lab.db";
    fixture_ = testing::make_fixture_db(db_);
  }
  QTemporaryDir dir_;
  fs::path db_;
  testing::Fixture fixture_;
};

TEST_F(MainWindowTest, TakesAMockPointOffTheGuiThreadAndShowsItsChannels) {
  MainWindow w({db_, "mock", mock_factory(false)});
  w.device_bar()->open_device();
  ASSERT_NE(w.device_bar()->device(), nullptr) << w.device_bar()->status_text().toStdString();
  EXPECT_TRUE(w.device_bar()->status_text().contains("Mock tunnel"));

  QSignalSpy done(w.acquirer(), &PointAcquirer::finished);
  w.take_point();
  EXPECT_TRUE(w.acquirer()->busy());
  // 500 scans of the unpaced mock take milliseconds; 10 s is for a loaded CI machine.
  ASSERT_TRUE(done.wait(10000));
  EXPECT_FALSE(w.acquirer()->busy());
  EXPECT_EQ(w.channel_table()->rowCount(), 6);
  EXPECT_EQ(w.channel_table()->item(0, 0)->text(), "l1");
  // The mock's zero offset of l1 is 0.12 V (MockConfig); noise σ 2 mV over 500 scans, hum 1 mV.
  EXPECT_NEAR(w.channel_table()->item(0, 1)->text().toDouble(), 0.12, 0.01);
  EXPECT_GT(w.live_plot()->samples(0).size(), 0);
  EXPECT_TRUE(w.banner_text().isEmpty()) << w.banner_text().toStdString();
}

TEST_F(MainWindowTest, FollowsTheNewestRunAndShowsItsPointsAndPlots) {
  MainWindow w({db_, "mock", mock_factory(false)});
  // The newest run is the fixture's empty run; the browser shows the full one when asked.
  w.browser()->select_run(fixture_.run);
  RunView* v = w.browser()->run_view();
  EXPECT_EQ(v->model()->rowCount(), 3 * fixture_.points_per_pitch);
  EXPECT_EQ(v->cs_plot()->figure().measured.size(), 3u);   // three pitch angles
  EXPECT_EQ(v->cs_plot()->figure().predicted.size(), 2u);  // none stored at −10°
  // The table shows the stored value with its uncertainty and the prediction beside it.
  const QString cs = v->model()->index(0, PointTableModel::Cs).data().toString();
  EXPECT_TRUE(cs.contains("±")) << cs.toStdString();
  EXPECT_NE(v->model()->index(0, PointTableModel::CsPred).data().toString(), "—");
}

// The point table's speed column names its unit and shows the stored speed in it: the
// fixture's 5 m/s is 16.40 ft/s (5/0.3048 = 16.404) by default, and 5.00 for a lab whose rig
// file (tunnellab-gui --rig) says m/s; a unit the table did not convert would show 5.00 ft/s.
TEST_F(MainWindowTest, PointTableShowsSpeedsInTheLabsUnitAndSaysWhichUnit) {
  MainWindow thesis({db_, "mock", mock_factory(false)});
  thesis.browser()->select_run(fixture_.run);
  const PointTableModel* m = thesis.browser()->run_view()->model();
  ASSERT_GT(m->rowCount(), 0);
  EXPECT_EQ(m->headerData(PointTableModel::Speed, Qt::Horizontal).toString(), "U (ft/s)");
  EXPECT_EQ(m->index(0, PointTableModel::Speed).data().toString(), "16.40");

  MainWindow si({db_, "mock", mock_factory(false)});
  units::LabUnits lab;
  lab.speed = *units::find_unit(units::Quantity::Speed, "m/s");
  si.set_lab_units(lab);
  si.browser()->select_run(fixture_.run);
  const PointTableModel* s = si.browser()->run_view()->model();
  EXPECT_EQ(s->headerData(PointTableModel::Speed, Qt::Horizontal).toString(), "U (m/s)");
  EXPECT_EQ(s->index(0, PointTableModel::Speed).data().toString(), "5.00");
  EXPECT_EQ(si.run_view()->model()->units().speed.name, "m/s");  // the tunnel tab's too
}

TEST_F(MainWindowTest, ShowsTheSelectedPointsUncertaintyBudgetLargestShareFirst) {
  RunView v(RunView::Layout::PlotsBesideTable);
  v.show_run(db_, fixture_.run, 0);
  EXPECT_TRUE(v.budget()->heading().contains("Select a point"));
  v.select_row(0);
  QTableWidget* t = v.budget()->table();
  ASSERT_EQ(t->rowCount(), 2) << v.budget()->heading().toStdString();
  // The fixture's budget: speed 0.008 and scatter 0.006 of u(Cs) = 0.01, 0.0012 and 0.0016 of
  // u(Cm) = 0.002, so shares of 64 and 36 % of u(Cs)² and 36 and 64 % of u(Cm)².
  EXPECT_EQ(t->item(0, 0)->text(), "speed");
  EXPECT_EQ(t->item(0, 3)->text(), "64.0 %");
  EXPECT_EQ(t->item(0, 5)->text(), "36.0 %");
  EXPECT_EQ(t->item(1, 0)->text(), "point_scatter");
  EXPECT_EQ(t->item(1, 3)->text(), "36.0 %");
  EXPECT_TRUE(t->item(0, 1)->text().contains("m/s"));
  EXPECT_TRUE(v.budget()->heading().contains("k = 1")) << v.budget()->heading().toStdString();
  EXPECT_TRUE(v.budget()->heading().contains("u(Cs) = 0.01"));

  // A reduction without a budget says why instead of showing an empty table.
  db::ReductionRecord old;
  old.u_cs = 0.01;
  v.budget()->show_point(7, old);
  EXPECT_EQ(t->rowCount(), 0);
  EXPECT_TRUE(v.budget()->heading().contains("reduced before budgets were stored"));
  db::ReductionRecord clipped;
  clipped.u_cs = std::nan("");
  v.budget()->show_point(8, clipped);
  EXPECT_TRUE(v.budget()->heading().contains("clipped"));
}

TEST_F(MainWindowTest, PicksUpPointsARecorderAddsWhileItFollowsARun) {
  RunView v(RunView::Layout::PlotsBesideTable);
  v.show_run(db_, fixture_.empty_run, 0);  // 0: no timer, the test polls
  EXPECT_EQ(v.model()->rowCount(), 0);
  testing::add_fixture_point(db_, fixture_.empty_run, 1, 0.3, 0.0);
  testing::add_fixture_point(db_, fixture_.empty_run, 2, 0.6, 0.0);
  v.poll();
  ASSERT_EQ(v.model()->rowCount(), 2);
  EXPECT_EQ(v.cs_plot()->figure().measured.at(0).points.size(), 2u);
  testing::add_fixture_point(db_, fixture_.empty_run, 3, 0.9, 0.0);
  v.poll();
  EXPECT_EQ(v.model()->rowCount(), 3);  // appended once, not duplicated
}

TEST_F(MainWindowTest, ReReadsAFollowedRunWhenItEndsAndDrawsTheCurveAddedLast) {
  RunView v(RunView::Layout::PlotsBesideTable);
  v.show_run(db_, fixture_.empty_run, 0);
  testing::add_fixture_point(db_, fixture_.empty_run, 1, 0.3, 0.0);
  testing::add_fixture_point(db_, fixture_.empty_run, 2, 0.9, 0.0);
  v.poll();
  // The fixture's predictions at 0° lie every 0.2 from 0.2 to 1.2: 0.4, 0.6 and 0.8 are within
  // the measured 0.3-0.9.
  EXPECT_EQ(v.input().predictions.size(), 3u);

  // The session adds its curve, then marks the run complete.
  db::Store store(db_);
  db::PredictionRecord p;
  p.vehicle_sha256 =
      db::Reader(db_).vehicle(store.run(fixture_.empty_run)->vehicle_id)->geometry_sha256;
  p.panels_nt = 24;
  p.panels_nx = 40;
  p.gap_over_d = 0.5;
  p.cs = 0.123;
  store.add_prediction(p);
  store.finish_run(fixture_.empty_run, db::RunStatus::Complete);
  v.poll();
  ASSERT_EQ(v.input().predictions.size(), 4u);
  EXPECT_TRUE(std::any_of(v.input().predictions.begin(), v.input().predictions.end(),
                          [](const RunPrediction& r) { return r.cs == 0.123; }));
  EXPECT_TRUE(v.message().contains("complete")) << v.message().toStdString();
  EXPECT_EQ(v.model()->rowCount(), 2);  // read again whole: the points once each
}

TEST_F(MainWindowTest, ShowsAMissingBoardInWordsAndKeepsRunning) {
  MainWindow w({db_, "/dev/comedi_does_not_exist", mock_factory(false)});
  w.device_bar()->open_device();
  EXPECT_EQ(w.device_bar()->device(), nullptr);
  EXPECT_TRUE(w.banner_text().contains("Could not open /dev/comedi_does_not_exist"))
      << w.banner_text().toStdString();
  w.take_point();  // nothing open: a message, not a crash
  EXPECT_TRUE(w.banner_text().contains("No device is open")) << w.banner_text().toStdString();
}

TEST_F(MainWindowTest, CancelsAPointInProgressAndKeepsNothingOfIt) {
  MainWindow w({db_, "mock", mock_factory(true)});  // paced: 500 scans take 5 s
  w.device_bar()->open_device();
  QSignalSpy failed(w.acquirer(), &PointAcquirer::failed);
  QSignalSpy done(w.acquirer(), &PointAcquirer::finished);
  w.take_point();
  QTest::qWait(300);
  const auto t0 = std::chrono::steady_clock::now();
  w.cancel_point();
  ASSERT_TRUE(failed.wait(5000));
  // Cancelled well before the 4.7 s the point still had to run: 2.5 s leaves room for a loaded
  // 2-core CI machine and is still far from a cancel that waited for the point to end.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(2500));
  EXPECT_TRUE(failed.at(0).at(1).toBool());  // cancelled, not failed
  EXPECT_EQ(done.count(), 0);
  EXPECT_EQ(w.channel_table()->rowCount(), 0);
  EXPECT_TRUE(w.banner_text().isEmpty());  // a cancel is not an error
}

TEST_F(MainWindowTest, ScreenshotForTheDocs) {
  MainWindow w({db_, "mock", mock_factory(false)});
  w.resize(1500, 900);
  w.device_bar()->open_device();
  QSignalSpy done(w.acquirer(), &PointAcquirer::finished);
  w.take_point();
  ASSERT_TRUE(done.wait(10000));
  w.run_view()->show_run(db_, fixture_.run, 0);
  w.show();
  QApplication::processEvents();
  const QImage shot = w.grab().toImage();
  EXPECT_EQ(shot.size(), QSize(1500, 900));
  QDir().mkpath(TL_BINARY_DIR "/tests/ui/figures");
  shot.save(TL_BINARY_DIR "/tests/ui/figures/main_window.png");
  w.tabs()->setCurrentIndex(1);
  w.browser()->select_run(fixture_.run);
  QApplication::processEvents();
  w.grab().toImage().save(TL_BINARY_DIR "/tests/ui/figures/database_browser.png");
}

}  // namespace
}  // namespace tl::ui
