// What the session tests share: a small vehicle, the example rig, scripts and a fresh store.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "session/crossflow.hpp"
#include "session/predictor.hpp"
#include "session/script.hpp"
#include "session/session.hpp"
#include "daq/mock_tunnel.hpp"
#include "db/store.hpp"

namespace tl::session::testing {

// A 6:1 spheroid of 0.6 m with a coarse mesh: the chain, not the panel code, is under test.
inline const char* kVehicle = R"([vehicle]
name = "spheroid 6:1"
units = "m"
shape = "spheroid"
length = 0.6
diameter = 0.1
section = "circular"
pivot = [0.3, 0.0, 0.0]
[panels]
around = 10
along = 20
)";

inline std::string rig_toml() {
  return "rig = \"" + std::string(TL_SOURCE_DIR) + "/examples/rig.toml\"\n";
}

// What the mock puts on the model, as coefficients: the BIEM prediction of the configuration
// plus the cross-flow term of the mock's settings (what a chain that loses nothing gives back).
struct Injected {
  double cs = 0, cm = 0;
  double cs_viscous = 0;  // the cross-flow part of cs alone
};
inline Injected injected_coefficients(const Predictor& predictor, const MockSettings& mock,
                                      double pitch_deg, double cs_pred, double cm_pred) {
  const double S = predictor.reference().frontal_area, L = predictor.reference().length;
  const Load6 visc =
      crossflow_load_per_q(predictor.profile(), predictor.vehicle().pivot, pitch_deg * M_PI / 180,
                           mock.crossflow_drag, mock.separation_station);
  return {cs_pred - visc(2) / S, cm_pred + visc(4) / (S * L), -visc(2) / S};
}

class SessionFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = std::filesystem::temp_directory_path() /
          ("tl_session_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "vehicle.toml") << kVehicle;
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  SessionScript script(const std::string& body) {
    const auto p = dir / "s.toml";
    std::ofstream(p) << body;
    return load_session_script(p);
  }
  // The thesis's Table 5.2 schedule, three weights per sequence (27 cases).
  SessionScript calibration_script() {
    return script("[session]\nkind = \"calibration\"\n" + rig_toml() +
                  "[calibration]\nschedule = \"" + TL_SOURCE_DIR +
                  "/examples/calibration/table-5.2.toml\"\n");
  }
  SessionScript tare_script() {
    return script("[session]\nkind = \"tare\"\n" + rig_toml() +
                  "[tare]\nspeeds = [4, 8, 12, 16, 20, 24]\n");
  }
  // A run of the spheroid; `run_keys` are lines of its [run] table beyond the vehicle.
  SessionScript run_script(const std::string& run_keys) {
    return script("[session]\nkind = \"run\"\n" + rig_toml() +
                  "[run]\nvehicle = \"vehicle.toml\"\n" + run_keys);
  }
  // The start of most chain tests: the mock tunnel of `run`'s rig calibrated with Table 5.2,
  // then `run` measured. Returns the run's outcome, and the calibration's id in *calibration.
  // With `mock` given, on that mock (a test that goes on using it afterwards).
  Outcome calibrate_and_measure(db::Store& store, const SessionScript& run,
                                db::Id* calibration = nullptr, daq::MockTunnel* on = nullptr) {
    const auto cal = calibration_script();
    std::optional<daq::MockTunnel> own;
    if (!on) on = &own.emplace(consistent_mock_config(run.header.mock, run.header.rig));
    daq::MockTunnel& mock = *on;
    const auto c = Session({store, mock, &mock}, cal.header, {})
                       .calibrate(std::get<CalibrationScript>(cal.body));
    if (calibration) *calibration = c.id;
    return Session({store, mock, &mock}, run.header, {}).measure(std::get<RunScript>(run.body));
  }
  db::Store open_store() {
    db::OpenOptions opts;
    opts.mode = db::OpenMode::CreateOrOpen;
    return db::Store(dir / "t.db", opts);
  }

  std::filesystem::path dir;
};

}  // namespace tl::session::testing
