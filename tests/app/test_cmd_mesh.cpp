// tunnellab mesh end to end: the JSON keys, the overrides, exit status 2 and no file on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/command.hpp"

namespace fs = std::filesystem;

namespace {

using CommandRun = tl::test::CommandResult;

CommandRun tunnellab(const std::string& args) {
  return tl::test::run_tunnellab(args, tl::test::Streams::Merged);
}

const std::string kCsdl = TL_SOURCE_DIR "/examples/csdl666.inp";

}  // namespace

TEST(CmdMesh, JsonHasTheIssueKeysInSI) {
  const CommandRun r = tunnellab("mesh " + kCsdl + " --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"panels", "area", "volume", "frontal_area", "length", "max_diameter",
                          "min_gap", "gap_over_d"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["panels"], 900);
  EXPECT_NEAR(j["length"].get<double>(), 27 * 0.3048, 1e-12);  // metres
  // H = 7 ft, R max = 2.250009 ft: the gap is 4.749991 ft.
  EXPECT_NEAR(j["min_gap"].get<double>(), 4.749991 * 0.3048, 1e-9);
  EXPECT_NEAR(j["gap_over_d"].get<double>(), 4.749991 / 4.500018, 1e-6);
}

TEST(CmdMesh, OverridesPanelsHeightGapAndPitch) {
  auto j =
      nlohmann::json::parse(tunnellab("mesh " + kCsdl + " --json --panels 20x40 --height 3").out);
  EXPECT_EQ(j["panels"], 800);
  EXPECT_NEAR(j["min_gap"].get<double>(), (3 - 2.250009) * 0.3048, 1e-9);  // --height in ft
  j = nlohmann::json::parse(tunnellab("mesh " + kCsdl + " --json --gap-over-d 0.2 --pitch 5").out);
  EXPECT_NEAR(j["gap_over_d"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(j["pitch"].get<double>(), 5 * 3.14159265358979 / 180, 1e-12);
  const CommandRun human = tunnellab("mesh " + kCsdl);
  EXPECT_EQ(human.status, 0);
  EXPECT_NE(human.out.find("900"), std::string::npos);
  EXPECT_NE(human.out.find("ft"), std::string::npos);
}

TEST(CmdMesh, BadInputExitsWithTwoAndWritesNoFile) {
  const fs::path dir = fs::temp_directory_path() / "tl_cmd_mesh_test";
  fs::create_directories(dir);
  const std::string vtk = (dir / "out.vtk").string();
  CommandRun r = tunnellab("mesh " + kCsdl + " --height 2 --vtk " + vtk);  // 2 ft < R max: in the wall
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("smallest gap"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(vtk));
  r = tunnellab("mesh " + kCsdl + " --panels 2x60 --vtk " + vtk);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_FALSE(fs::exists(vtk));
  r = tunnellab("mesh " + kCsdl + " --panels fifteen");
  EXPECT_EQ(r.status, 2) << r.out;
  r = tunnellab("mesh " + (dir / "nope.toml").string());
  EXPECT_EQ(r.status, 2) << r.out;
  r = tunnellab("mesh " + kCsdl + " --vtk " + vtk + " --tecplot " + (dir / "out.geo").string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(fs::exists(vtk));
  EXPECT_TRUE(fs::exists(dir / "out.geo"));
  fs::remove_all(dir);
}
