// tunnellab calibrate end to end: the JSON it prints, the file it writes, and a refusal.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibration/calibration_file.hpp"
#include "calibration/cases_csv.hpp"
#include "tests/calibration/synthetic.hpp"
#include "tests/support/command.hpp"

namespace tl::calibration {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

using Run = tl::test::CommandResult;

Run run(const std::string& args, const fs::path&) { return tl::test::run_tunnellab(args); }

fs::path temp_dir() {
  auto d =
      fs::temp_directory_path() /
      ("tl_calcli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(CalibrateCommand, JsonHasTheReportAndTheFileLoads) {
  const auto dir = temp_dir();
  const std::string csv = std::string(TL_SOURCE_DIR) + "/examples/calibration/table-5.2-cases.csv";
  const auto r =
      run("calibrate --cases " + csv + " --json --out " + (dir / "cal.json").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["C"].size(), 6u);
  EXPECT_EQ(j["C"][0].size(), 6u);
  EXPECT_EQ(j["std_error"].size(), 6u);
  EXPECT_EQ(j["residual_rms"].size(), 6u);
  EXPECT_EQ(j["residual_max"].size(), 6u);
  EXPECT_GT(j["condition"].get<double>(), 1.0);
  EXPECT_EQ(j["cases"].get<int>(), 27);
  // Printed C is the file's C, in lb/V: the same fit the library does.
  const auto f = load_calibration(dir / "cal.json");
  const auto direct = fit_calibration(read_cases_csv(csv).cases);
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(j["C"][i][k].get<double>(), direct.C(i, k));
      EXPECT_EQ(f.report.C(i, k), direct.C(i, k));
    }
}

TEST(CalibrateCommand, PureForcesAreRefusedWritingNothing) {
  const auto dir = temp_dir();
  Schedule s = testing::table_5_2();
  s.sequences.resize(3);
  s.sequences.push_back(
      {"xy", Eigen::Vector3d(1, 1, 0).normalized(), Eigen::Vector3d::Zero(), {5, 10}, {}});
  CasesTable t;
  t.cases = testing::exact_cases(s, testing::known_C());
  { std::ofstream(dir / "pure.csv") << format_cases_csv(t); }
  const auto r = run(
      "calibrate --cases " + (dir / "pure.csv").string() + " --out " + (dir / "cal.json").string(),
      dir);
  EXPECT_NE(r.status, 0);
  EXPECT_THAT(r.err, HasSubstr("Mx, My, Mz are never loaded"));
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(fs::exists(dir / "cal.json"));
}

// One absurd cell used to give a NaN C, exit 0 and a checksummed file a later run refused.
TEST(CalibrateCommand, AbsurdValuesAreRefusedWritingNothing) {
  const auto dir = temp_dir();
  struct Edit {
    std::string name;
    std::function<void(LoadCases&)> apply;
    std::string says;
  };
  const std::vector<Edit> edits = {
      {"reading", [](LoadCases& c) { c[0].readings(0) = 1e308; }, "l1 = 1e+308 V is beyond"},
      {"load", [](LoadCases& c) { c[0].applied(0) = 1e200; }, "Fx = 1e+200 is beyond"},
      {"scaled",
       [](LoadCases& c) {
         for (auto& k : c) {
           k.readings *= 1e300;
           k.applied *= 1e300;
         }
       },
       "V is beyond any load cell's output"},
  };
  for (const Edit& e : edits) {
    CasesTable t;
    t.cases = testing::exact_cases(testing::table_5_2(), testing::known_C());
    e.apply(t.cases);
    const fs::path csv = dir / (e.name + ".csv"), out = dir / (e.name + ".json");
    { std::ofstream(csv) << format_cases_csv(t); }
    const auto r = run("calibrate --cases " + csv.string() + " --out " + out.string(), dir);
    EXPECT_EQ(r.status, 2) << e.name;
    EXPECT_THAT(r.err, HasSubstr(csv.string())) << e.name;
    EXPECT_THAT(r.err, HasSubstr(e.says)) << e.name;
    EXPECT_FALSE(fs::exists(out)) << e.name;
  }
}

TEST(CalibrateCommand, ABadCsvLineIsNamed) {
  const auto dir = temp_dir();
  {
    std::ofstream(dir / "bad.csv")
        << "case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz\na,1,2,3,4,5,6,1,2,3,4,5,oops\n";
  }
  const auto r = run("calibrate --cases " + (dir / "bad.csv").string(), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("bad.csv:2: mz: expected a finite number, got 'oops'"));
  const auto missing = run("calibrate --cases " + (dir / "missing.csv").string(), dir);
  EXPECT_EQ(missing.status, 2);  // bad input, like every other unreadable input
  EXPECT_THAT(missing.err, HasSubstr("missing.csv: cannot open the cases file"));
}

}  // namespace
}  // namespace tl::calibration
