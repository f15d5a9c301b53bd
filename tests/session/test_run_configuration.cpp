// The run configuration: what the recorder writes is what reprocessing and the views read back,
// and the forms older runs were written in are still read.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "calibration/dynamometer.hpp"
#include "common/error.hpp"
#include "session/run_configuration.hpp"

namespace tl::session {
namespace {

RunConfiguration example() {
  RunConfiguration c;
  c.script = "run.toml";
  c.vehicle = "vehicle.toml";
  c.panels = model::PanelCount{24, 48};
  c.samples = 500;
  c.rate_hz = 100;
  c.speed_unit = "ft/s";
  c.water_density = 998.2;
  c.shaft_radius_m = 0.01905;
  c.dynamometer_depth_m = 0.15;
  c.simulated = true;
  ReductionSettings r;
  r.dynamometer_depth_m = 0.15;
  // A rotation other than the default, so that reading it back is not the default by chance.
  r.dynamometer_rotation = Eigen::Matrix3d::Identity();
  r.shaft_radius_m = 0.01905;
  r.manometer_fluid_density_kgm3 = 1000.0;
  r.manometer_sigma_m = 0.00127;
  r.speed_sigma_relative = 0.01;
  r.pivot_m = {0.1, 0.0, -0.02};
  r.water_density_kgm3 = 998.2;
  c.reduction = r;
  return c;
}

TEST(RunConfiguration, WhatIsWrittenIsReadBack) {
  const RunConfiguration c = example();
  const RunConfiguration back = parse_run_configuration(to_json_text(c), "run 1");
  EXPECT_EQ(back.script, c.script);
  EXPECT_EQ(back.vehicle, c.vehicle);
  ASSERT_TRUE(back.panels);
  EXPECT_EQ(back.panels->around, 24);
  EXPECT_EQ(back.panels->along, 48);
  EXPECT_EQ(back.samples, 500u);
  EXPECT_EQ(back.rate_hz, 100);
  EXPECT_EQ(back.speed_unit, "ft/s");
  EXPECT_TRUE(back.simulated);
  ASSERT_TRUE(back.reduction);
  const auto& r = *back.reduction;
  EXPECT_EQ(r.dynamometer_depth_m, 0.15);
  EXPECT_EQ(r.dynamometer_rotation, Eigen::Matrix3d::Identity());
  EXPECT_EQ(r.manometer_fluid_density_kgm3, 1000.0);
  EXPECT_EQ(r.manometer_sigma_m, 0.00127);
  ASSERT_TRUE(r.speed_sigma_relative);
  EXPECT_EQ(*r.speed_sigma_relative, 0.01);
  EXPECT_EQ(r.pivot_m, Eigen::Vector3d(0.1, 0.0, -0.02));
  ASSERT_TRUE(r.water_density_kgm3);
  EXPECT_EQ(*r.water_density_kgm3, 998.2);
}

// The keys the notebook has always held keep their names (docs/database.md).
TEST(RunConfiguration, KeepsTheStoredKeyNames) {
  const auto j = nlohmann::json::parse(to_json_text(example()));
  for (const char* key : {"script", "vehicle", "panels_nt", "panels_nx", "samples", "rate_hz",
                          "speed_unit", "water_density", "shaft_radius_m",
                          "dynamometer_depth_m", "simulated", "reduction"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"dynamometer_depth_m", "shaft_radius_m", "manometer_fluid_density_kgm3",
                          "manometer_sigma_m", "speed_sigma_relative", "pivot_m",
                          "water_density_kgm3"})
    EXPECT_TRUE(j["reduction"].contains(key)) << key;
}

// A run recorded before 2026-12-13: a run-wide speed σ, no rotation, no water density.
TEST(RunConfiguration, ReadsAnOldRunWithItsDefaults) {
  const auto c = parse_run_configuration(
      R"({"panels": {"around": 15, "along": 60},
          "reduction": {"dynamometer_depth_m": 0.2, "speed_sigma_mps": 0.05}})",
      "run 7 configuration_json");
  ASSERT_TRUE(c.panels);
  EXPECT_EQ(c.panels->around, 15);
  ASSERT_TRUE(c.reduction);
  EXPECT_EQ(c.reduction->speed_sigma_mps, 0.05);
  EXPECT_FALSE(c.reduction->speed_sigma_relative);
  EXPECT_FALSE(c.reduction->water_density_kgm3);
  EXPECT_TRUE(c.reduction->dynamometer_rotation.isApprox(
      calibration::DynamometerFrame::default_rotation()));
  EXPECT_NEAR(c.reduction->shaft_radius_m, 0.75 * 0.0254, 1e-15);  // the thesis's shaft
  EXPECT_EQ(c.reduction->pivot_m, Eigen::Vector3d::Zero());
}

TEST(RunConfiguration, RefusesWhatCannotBeReducedNamingTheKey) {
  try {
    parse_run_configuration(R"({"reduction": {"dynamometer_depth_m": "deep"}})", "run 3");
    FAIL() << "a depth that is not a number was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "reduction.dynamometer_depth_m");
    EXPECT_EQ(e.file(), "run 3");
  }
  EXPECT_THROW(parse_run_configuration(R"({"reduction": {}})", "run 3"), InputError);
  EXPECT_THROW(parse_run_configuration("not json", "run 3"), InputError);
  EXPECT_THROW(parse_run_configuration("[1, 2]", "run 3"), InputError);
  EXPECT_THROW(
      parse_run_configuration(R"({"reduction": {"dynamometer_depth_m": 0.1, "pivot_m": [1, 2]}})",
                              "run 3"),
      InputError);
  // Without a reduction it is a run that cannot be reduced again, not a broken one.
  EXPECT_FALSE(parse_run_configuration(R"({"vehicle": "v.toml"})", "run 3").reduction);
}

TEST(RunConfiguration, ThePanelCountAloneIsReadLeniently) {
  EXPECT_FALSE(recorded_panel_count(R"({"reduction": {"dynamometer_depth_m": "deep"}})"));
  const auto p = recorded_panel_count(R"({"panels_nt": 12, "panels_nx": 30, "reduction": 5})");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->around, 12);
  EXPECT_EQ(p->along, 30);
}

TEST(RecordedPanelCount, ReadsBothFormsAndNothingElse) {
  const auto session =
      recorded_panel_count(R"({"vehicle": "x", "panels": {"around": 15, "along": 60}})");
  ASSERT_TRUE(session);
  EXPECT_EQ(session->around, 15);
  EXPECT_EQ(session->along, 60);
  const auto nested = recorded_panel_count(R"({"prediction": {"panels_nt": 24, "panels_nx": 40}})");
  ASSERT_TRUE(nested);
  EXPECT_EQ(nested->along, 40);
  EXPECT_FALSE(recorded_panel_count(R"({"panels": 900})"));
  EXPECT_FALSE(recorded_panel_count("not json"));
  EXPECT_FALSE(recorded_panel_count(""));
}

}  // namespace
}  // namespace tl::session
