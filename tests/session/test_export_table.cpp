// The exported table: one column list gives the CSV, its sidecar and the JSON, and what a
// reviewer needs (u's meaning, the vehicle, every coefficient's u, the provenance) is in them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "common/number_format.hpp"
#include "common/version.hpp"
#include "session/export_table.hpp"
#include "tests/db/db_fixtures.hpp"

namespace tl::session {
namespace {

using db::testing::TempDir;

struct Exported : ::testing::Test {
  TempDir dir;
  db::Store store{dir / "lab.tldb", db::OpenOptions{db::OpenMode::CreateOrOpen}};
  db::testing::Seeded ids = db::testing::seed(store);

  void SetUp() override {
    // zero, measurement, zero, measurement: the exported points are numbered 1 and 2.
    for (int s = 1; s <= 4; ++s) {
      db::PointRecord p = db::testing::make_point(ids.run, s, 6, 10);
      p.kind = s % 2 ? db::PointKind::Zero : db::PointKind::Measurement;
      if (p.kind == db::PointKind::Zero)
        store.add_point(p);
      else
        store.add_point(p, db::testing::make_reduction(s, ids.calibration, {ids.fit}));
    }
  }
};

TEST_F(Exported, CsvHasEveryCoefficientWithItsUncertaintyAndTheVehicle) {
  const ExportTable table = export_table(store.path(), ids.run);
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].point, 1);  // the measurement's number, not its sequence (2)
  EXPECT_EQ(table.rows[1].point, 2);
  std::ostringstream csv;
  write_csv(table, units::LabUnits{}, csv);
  std::istringstream lines(csv.str());
  std::string header, first;
  std::getline(lines, header);
  std::getline(lines, first);
  EXPECT_EQ(header,
            "run,point,vehicle,pitch_deg,gap_over_d,speed_ft_s,Cs,u_Cs,Cm,u_Cm,Cx,u_Cx,Cy,u_Cy,"
            "Cz,u_Cz,Cs_pred,Cs_pred_error,Cm_pred,Cm_pred_error,panels,calibration,run_status,"
            "quality");
  // make_reduction(2, ...): u_cx 0.001, cy 1e-3, u_cy 2e-4, u_cz 0.004, and the fixture vehicle.
  const db::ReductionRecord r = db::testing::make_reduction(2, ids.calibration);
  std::string expected_middle;
  for (double v : {r.cx, r.u_cx, r.cy, r.u_cy}) {
    expected_middle += ',';
    expected_middle += format_round_trip(v);
  }
  expected_middle += ',';
  EXPECT_NE(first.find(expected_middle), std::string::npos) << first;
  EXPECT_EQ(first.rfind(std::to_string(ids.run) + ",1,csdl,", 0), 0u) << first;
}

TEST_F(Exported, SidecarSaysWhatUIsAndWhereTheNumbersComeFrom) {
  const ExportTable table = export_table(store.path(), ids.run);
  std::ostringstream out;
  write_csv_sidecar(table, units::LabUnits{}, out);
  const auto j = nlohmann::json::parse(out.str());
  bool found_u = false;
  for (const auto& c : j["columns"])
    if (c["name"] == "u_Cs") {
      found_u = true;
      EXPECT_NE(c["meaning"].get<std::string>().find("k = 1"), std::string::npos) << c;
    }
  EXPECT_TRUE(found_u);
  const auto& p = j["provenance"];
  EXPECT_EQ(p["program"], std::string("tunnellab ") + kVersion);
  ASSERT_EQ(p["runs"].size(), 1u);
  EXPECT_EQ(p["runs"][0]["calibrations"][0]["id"], ids.calibration);
  EXPECT_EQ(p["runs"][0]["calibrations"][0]["name"], "balance-2026-12");
  EXPECT_EQ(p["runs"][0]["correction_fits"][0]["id"], ids.fit);
  EXPECT_EQ(p["runs"][0]["status"], "open");
  EXPECT_FALSE(j.contains("rows"));  // the rows are the CSV's
  // The JSON export is the sidecar with the rows, by the same column names.
  std::ostringstream json;
  write_json(table, units::LabUnits{}, json);
  const auto all = nlohmann::json::parse(json.str());
  ASSERT_EQ(all["rows"].size(), 2u);
  EXPECT_EQ(all["rows"][1]["point"], 2);
  EXPECT_TRUE(all["rows"][0]["Cs_pred"].is_null());  // no prediction stored: null, not 0
  EXPECT_EQ(all["columns"], j["columns"]);
}

// The lab's units reach the CSV's speed column and header and the sidecar's units; the
// notebook's m/s are divided by the unit's size and nothing else (a point's stored speed is
// 0.1·sequence + 1/3 m/s: in ft/s it is that over 0.3048 exactly, in m/s unchanged).
TEST_F(Exported, TheLabsUnitsNameTheSpeedColumnAndTheSidecar) {
  const ExportTable table = export_table(store.path(), ids.run);
  units::LabUnits si;
  si.speed = *units::find_unit(units::Quantity::Speed, "m/s");
  si.force = *units::find_unit(units::Quantity::Force, "N");
  si.moment = units::moment_of(si.force);
  si.length = *units::find_unit(units::Quantity::Length, "m");
  std::ostringstream json;
  write_json(table, si, json);
  const auto j = nlohmann::json::parse(json.str());
  EXPECT_EQ(j["units"],
            nlohmann::json({{"speed", "m/s"}, {"force", "N"}, {"moment", "N·m"}, {"length", "m"}}));
  const double stored = table.rows[0].speed_mps;
  EXPECT_EQ(j["rows"][0]["speed_m_s"].get<double>(), stored);
  bool named = false;
  for (const auto& c : j["columns"])
    if (c["name"] == "speed_m_s") named = c["unit"] == "m/s";
  EXPECT_TRUE(named) << j["columns"];
  std::ostringstream feet;
  write_json(table, units::LabUnits{}, feet);
  const auto f = nlohmann::json::parse(feet.str());
  EXPECT_EQ(f["units"]["speed"], "ft/s");
  EXPECT_EQ(f["units"]["moment"], "lbf·in");
  EXPECT_EQ(f["rows"][0]["speed_ft_s"].get<double>(), stored / 0.3048);
}

}  // namespace
}  // namespace tl::session
