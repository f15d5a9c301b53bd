// tunnellab predict and sweep end to end: JSON keys and signs, VTK and CSV files, bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/command.hpp"

namespace fs = std::filesystem;

namespace {

using CliRun = tl::test::CommandResult;

CliRun tunnellab(const std::string& args) {
  return tl::test::run_tunnellab(args, tl::test::Streams::Merged);
}

std::string slurp(const fs::path& p) { return tl::test::file_text(p); }

const std::string kCsdl = TL_SOURCE_DIR "/examples/csdl666.inp";

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tl_cmd_predict_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(CmdPredict, JsonHasTheIssueKeysAndTheCsdlSignsOfSection45) {
  const CliRun r = tunnellab("predict " + kCsdl + " --json --gap-over-d 0.2");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"panels", "gap_over_d", "pitch_deg", "Cs", "Cm", "Cx", "Cy", "Cz",
                          "force", "moment", "added_mass", "residual", "timing_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["panels"], 900);
  EXPECT_NEAR(j["gap_over_d"].get<double>(), 0.2, 1e-9);
  EXPECT_GT(j["Cs"].get<double>(), 0.0);  // sucked towards the wall
  EXPECT_LT(j["Cm"].get<double>(), 0.0);  // bow forced towards the wall
  EXPECT_LT(j["residual"].get<double>(), 1e-10);
  // The force is Cs's in SI: F_z = −Cs ½ρU²S with the file's ρ (2 slug/ft³) and U (1 ft/s).
  const double q_s = 0.5 * j["density"].get<double>() * std::pow(j["speed"].get<double>(), 2) *
                     j["frontal_area"].get<double>();
  EXPECT_NEAR(j["force"][2].get<double>(), -j["Cs"].get<double>() * q_s, 1e-9 * q_s);
  EXPECT_NEAR(j["density"].get<double>(), 2.0 * 515.3788184, 1e-3);
  const auto& m = j["added_mass"];
  ASSERT_EQ(m.size(), 6u);
  for (int a = 0; a < 6; ++a) {
    ASSERT_EQ(m[a].size(), 6u);
    for (int b = 0; b < 6; ++b) EXPECT_DOUBLE_EQ(m[a][b].get<double>(), m[b][a].get<double>());
  }
  EXPECT_GT(m[2][2].get<double>(), m[0][0].get<double>());  // heave >> surge for a slender body
  for (const char* t : {"assemble", "solve", "post"})
    EXPECT_GE(j["timing_s"][t].get<double>(), 0.0);
}

TEST(CmdPredict, NoWallMeansNoSuctionAndNoDrag) {
  const CliRun r = tunnellab("predict " + kCsdl + " --json --no-wall");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["gap_over_d"].is_null());
  // Unbounded axial flow: no force on a closed body (d'Alembert). The 900-panel mesh leaves a
  // numerical drag from its blunt bow (measured 2.4e-3); doubling the rings along cuts it
  // ~8x (2.8e-4): the residue is discretization error, not physics.
  EXPECT_LT(std::abs(j["Cx"].get<double>()), 5e-3);
  EXPECT_LT(std::abs(j["Cs"].get<double>()), 1e-6);  // up-down symmetric mesh: rounding only
  // (ConvergenceHeavy.CsdlNumericalDragVanishesWithRingsAlong checks the convergence.)
}

TEST(CmdPredict, HumanOutputHasUnitsAndVtkHasThePanelFields) {
  const fs::path vtk = scratch("csdl.vtk");
  const CliRun r =
      tunnellab("predict " + kCsdl + " --panels 12x30 --height 4 --vtk " + vtk.string());
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* s : {"Cs", "Cm", "[N]", "added mass", "residual", "gap/D"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  const std::string text = slurp(vtk);
  for (const char* s : {"SCALARS phi", "SCALARS speed", "SCALARS Cp", "POLYGONS 360"})
    EXPECT_NE(text.find(s), std::string::npos) << s;
  fs::remove_all(vtk.parent_path());
}

TEST(CmdPredict, NoEstimatePrintsTheValuesPlainAndSaysSoOnce) {
  // Asked for no error, the coefficients are not "missing" one: the values alone, and the one
  // line that says why there is no ±.
  const CliRun r = tunnellab("predict " + kCsdl + " --panels 12x30 --height 4 --no-estimate");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("error missing"), std::string::npos) << r.out;
  const std::string why = "has its ±";
  ASSERT_NE(r.out.find(why), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("±"), r.out.find(why) + why.size() - std::string("±").size())
      << r.out;  // the only ± is the one in that line
  const auto first = r.out.find("not estimated (--no-estimate");
  ASSERT_NE(first, std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not estimated (--no-estimate", first + 1), std::string::npos) << r.out;
}

TEST(CmdPredict, BadInputExitsTwoWithTheFieldAndWritesNothing) {
  const fs::path vtk = scratch("never.vtk");
  struct Case {
    const char* args;
    const char* says;
  } cases[] = {
      {" --gap-over-d -0.1", "--gap-over-d"},
      {" --gap-over-d 0", "--gap-over-d"},
      {" --height 1", "wall"},  // R max = 2.25 ft: the wall would cut the body
      {" --panels 0x10", "panels"},
      {" --panels 15x-3", "panels"},
      {" --panels fifteen", "--panels"},
  };
  for (const Case& c : cases) {
    const CliRun r = tunnellab("predict " + kCsdl + c.args + " --vtk " + vtk.string());
    EXPECT_EQ(r.status, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << ": " << r.out;
    EXPECT_FALSE(fs::exists(vtk)) << c.args;
  }
  EXPECT_EQ(tunnellab("predict /nonexistent/vehicle.toml").status, 2);
  // 250000 panels would need 375 GB (the two mirror halves and LU's copy of one, 24 (N/2)²
  // bytes): refused before any allocation, with the sizes named.
  const CliRun big = tunnellab("predict " TL_SOURCE_DIR "/examples/sphere.toml --panels 500x500");
  EXPECT_EQ(big.status, 2) << big.out;
  EXPECT_NE(big.out.find("250000 panels need about 375 GB"), std::string::npos) << big.out;
  EXPECT_NE(big.out.find("use fewer panels"), std::string::npos) << big.out;
  fs::remove_all(vtk.parent_path());
}

const std::string kSphere = TL_SOURCE_DIR "/examples/sphere.toml";

TEST(CmdPredict, JsonGivesEachErrorBesideItsCoefficientAndTheExactAddedMassLiesInside) {
  const CliRun r = tunnellab("predict " + kSphere + " --no-wall --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["discretization_error"]["meshes"],
            nlohmann::json({"24x24", "16x24", "10x24", "24x20", "24x16"}));
  // The sphere's surge added mass is exactly ½ρV (ρ = 1000 kg/m³, D = 1 m): the 24x24 mesh is
  // ~1.7 % low, and its estimated error must hold that.
  const double exact = 0.5 * 1000.0 * std::numbers::pi / 6.0;
  ASSERT_TRUE(j["added_mass_error"][0][0].is_number()) << j["added_mass_error"];
  EXPECT_LE(std::abs(j["added_mass"][0][0].get<double>() - exact),
            j["added_mass_error"][0][0].get<double>());
  // No wall: Cs is zero by symmetry on every mesh, so its error is round-off, given, not null.
  ASSERT_TRUE(j["Cs_error"].is_number());
  EXPECT_LT(j["Cs_error"].get<double>(), 1e-10);
}

TEST(CmdPredict, AccuracyPicksTheMeshAndSaysWhich) {
  const CliRun r =
      tunnellab("predict " + kSphere + " --gap-over-d 0.5 --panels 12x12 --accuracy 10% --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  // 12x12 cannot carry two coarser meshes of 8 around: the search starts at 18x18, whose
  // estimate (±15 % today) is not enough, so a finer mesh is chosen.
  EXPECT_EQ(j["accuracy"]["tried"][0], "18x18");

  EXPECT_EQ(j["accuracy"]["chosen"], j["discretization_error"]["meshes"][0]);
  EXPECT_EQ(j["panels_around"].get<int>() * j["panels_along"].get<int>(), j["panels"].get<int>());
  ASSERT_TRUE(j["Cs_error"].is_number());
  EXPECT_LE(j["Cs_error"].get<double>(), 0.10 * j["Cs"].get<double>());
  EXPECT_DOUBLE_EQ(j["accuracy"]["asked"].get<double>(), 0.10);
  const CliRun human = tunnellab("predict " + kSphere + " --gap-over-d 0.5 --accuracy 10%");
  ASSERT_EQ(human.status, 0) << human.out;
  EXPECT_NE(human.out.find("chosen for 10 %"), std::string::npos) << human.out;
  EXPECT_NE(human.out.find("\u00b1"), std::string::npos) << human.out;  // Cs ± e
}

TEST(CmdPredict, AnAccuracyBadlyWrittenOrBeyondMemoryIsRefusedWithExitTwo) {
  for (const char* bad : {"0.5", "-1%", "abc", "0%", "100%"}) {
    const CliRun r = tunnellab("predict " + kSphere + " --accuracy " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("--accuracy"), std::string::npos) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("percentage"), std::string::npos) << bad << ": " << r.out;
  }
  // A millionth of a percent needs millions of panels: refused with the count and the memory.
  const CliRun far = tunnellab("predict " + kSphere + " --gap-over-d 0.5 --accuracy 1e-6%");
  EXPECT_EQ(far.status, 2) << far.out;
  EXPECT_NE(far.out.find("--accuracy: reaching 1e-06 % needs about"), std::string::npos) << far.out;
  EXPECT_TRUE(far.out.find(" GB") != std::string::npos ||
              far.out.find("panel limits") != std::string::npos) << far.out;
}

TEST(CmdSweep, EveryCombinationGoesToTheCsvInOrder) {
  const fs::path csv = scratch("sweep.csv");
  const CliRun r = tunnellab(
      "sweep " + kCsdl + " --panels 10x24 --gap-over-d 0.2,0.5 --pitch 0,2 --csv " + csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  // A one-vehicle study: the study's columns (study/study_table.hpp).
  EXPECT_EQ(line,
            "vehicle,vehicle_sha256,panels,pitch_deg,gap_over_d,height_m,Cs,Cs_error,Cm,Cm_error,"
            "Cx,Cx_error,Cz,Cz_error,status,seconds");
  int rows = 0;
  double cs_first = 0, cs_second = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 16u) << line;
    const double pitch = std::stod(cells[3]), gap = std::stod(cells[4]), cs = std::stod(cells[6]);
    if (rows == 1) {
      EXPECT_EQ(pitch, 0.0);
      EXPECT_EQ(gap, 0.2);
      cs_first = cs;
    }
    if (rows == 2) cs_second = cs;
    if (rows == 3) {
      EXPECT_EQ(pitch, 2.0);
    }
    EXPECT_EQ(cells[2], "10x24") << line;
    EXPECT_EQ(cells[14], "computed") << line;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_GT(cs_first, cs_second);  // closer to the wall, more suction
  // Not a terminal: no progress bar in the captured output.
  EXPECT_EQ(r.out.find("[#"), std::string::npos);
  fs::remove_all(csv.parent_path());
}

TEST(CmdSweep, BadListsExitTwoAndWriteNoCsv) {
  const fs::path csv = scratch("bad.csv");
  for (const char* gaps : {"0.2,abc", "0.5:0.1:0.1", "-0.1", "0.1:1:0"}) {
    const CliRun r =
        tunnellab("sweep " + kCsdl + " --gap-over-d " + gaps + " --csv " + csv.string());
    EXPECT_EQ(r.status, 2) << gaps << ": " << r.out;
    EXPECT_FALSE(fs::exists(csv)) << gaps;
  }
  fs::remove_all(csv.parent_path());
}

}  // namespace

namespace {

// The BIEM's OpenMP threads wait passively (libtl_passive_openmp_wait.so,
// model/biem/passive_openmp_wait.cpp) unless the user chose otherwise. libgomp reports what it
// read (OMP_DISPLAY_ENV); its wait policy line says PASSIVE for an unset policy too, so the
// spin count is what tells: 0 only when it read PASSIVE, 300000 by default (the first round's
// check of the policy line passed while libgomp spun).
TEST(CmdPredict, OpenMpWaitsPassivelyUnlessTheUserSetsThePolicy) {
  const std::string run = std::string(TL_BINARY_DIR "/app/tunnellab --version");
  const auto by_default =
      tl::test::run_shell("env -u OMP_WAIT_POLICY -u GOMP_SPINCOUNT OMP_DISPLAY_ENV=verbose " + run);
  ASSERT_EQ(by_default.status, 0) << by_default.err;
  EXPECT_NE(by_default.err.find("GOMP_SPINCOUNT = '0'"), std::string::npos) << by_default.err;
  const auto chosen = tl::test::run_shell(
      "env -u GOMP_SPINCOUNT OMP_WAIT_POLICY=active OMP_DISPLAY_ENV=verbose " + run);
  EXPECT_NE(chosen.err.find("OMP_WAIT_POLICY = 'ACTIVE'"), std::string::npos) << chosen.err;
  EXPECT_EQ(chosen.err.find("GOMP_SPINCOUNT = '0'"), std::string::npos) << chosen.err;
}

}  // namespace
