// The TOML schedule: f = (w·d, r × w·d), the Table 5.2 example calibrates, bad files are named.
#include <gmock/gmock.h>
#include <cmath>
#include <gtest/gtest.h>

#include "calibration/matrix_fit.hpp"
#include "calibration/schedule.hpp"
#include "common/error.hpp"
#include "tests/calibration/synthetic.hpp"

namespace tl::calibration {
namespace {

using ::testing::HasSubstr;

const std::string kExamples = std::string(TL_SOURCE_DIR) + "/examples/calibration/";

std::string parse_error(const std::string& text) {
  try {
    parse_schedule(text, "s.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Schedule, AppliedLoadIsTheWeightAlongTheLineAndItsMomentAboutTheCentre) {
  // Worked by hand: r × F with r = (0, 0, 8) in, F = (10, 0, 0) lb gives My = 8·10 = +80 lb·in.
  Load6 expected;
  expected << 10, 0, 0, 0, 80, 0;
  EXPECT_EQ(applied_load({"a", {1, 0, 0}, {0, 0, 8}, {}, {}}, 10.0), expected);
  // r = (0, 6, 0), F = (0, 0, −10): r × F = (6·(−10) − 0, 0, 0) = (−60, 0, 0).
  expected << 0, 0, -10, -60, 0, 0;
  EXPECT_EQ(applied_load({"b", {0, 0, -1}, {0, 6, 0}, {}, {}}, 10.0), expected);
  // r = (6, 0, 0), F = (0, 5, 0): Mz = 6·5 = +30.
  expected << 0, 5, 0, 0, 0, 30;
  EXPECT_EQ(applied_load({"c", {0, 1, 0}, {6, 0, 0}, {}, {}}, 5.0), expected);
}

// A schedule that states its units is read in them whatever the lab's; one that states none
// (or only its force) takes the rest from the lab's: 10 N at 0.2 m is then 2 N·m, where the
// thesis's default would read 10 lb at 0.2 in.
TEST(Schedule, UnitsItDoesNotStateAreTheLabsAndTheOnesItStatesAreKept) {
  const std::string sequence =
      "[[sequence]]\nname = \"1\"\ndirection = [1, 0, 0]\narm = [0, 0, 0.2]\nweights = [10]\n";
  const LoadUnits si = lab_load_units(
      {units::LabUnits{}.speed, *units::find_unit(units::Quantity::Force, "N"),
       *units::find_unit(units::Quantity::Moment, "N m"), units::LabUnits{}.length});
  EXPECT_EQ(si.force, "N");
  EXPECT_EQ(si.length, "m");
  const Schedule bare = parse_schedule(sequence, "s.toml", si);
  EXPECT_EQ(bare.units.component_unit(4), "N·m");
  EXPECT_DOUBLE_EQ(bare.units.load_to_si()(4), 1.0);
  const Schedule lb = parse_schedule("[units]\nforce = \"lb\"\n" + sequence, "s.toml", si);
  EXPECT_EQ(lb.units.force, "lb");   // stated: kept
  EXPECT_EQ(lb.units.length, "m");   // not stated: the lab's
  EXPECT_DOUBLE_EQ(lb.units.load_to_si()(0), 4.4482216152605);
  EXPECT_EQ(parse_schedule(sequence, "s.toml").units.force, "lb");  // no lab: the thesis's
  // A lab whose moment is not its force times a length cannot say what a bare file means.
  units::LabUnits mixed;
  mixed.force = *units::find_unit(units::Quantity::Force, "N");
  try {
    lab_load_units(mixed);  // N with lbf·in
    FAIL() << "N with lbf·in accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("lbf·in is not its force unit N times a length"));
  }
}

TEST(Schedule, Table52ExampleHasTheNineSequencesOfTheThesis) {
  const Schedule s = load_schedule(kExamples + "table-5.2.toml");
  ASSERT_EQ(s.sequences.size(), 9u);
  EXPECT_EQ(s.case_count(), 27u);
  EXPECT_EQ(s.units.force, "lb");
  EXPECT_EQ(s.units.length, "in");
  // The X marks of Table 5.2, sequence by sequence (Fx Fy Fz Mx My Mz).
  const int table[9][6] = {{1, 0, 0, 0, 0, 0}, {0, 1, 0, 0, 0, 0}, {0, 0, 1, 0, 0, 0},
                           {1, 0, 0, 0, 1, 0}, {1, 0, 0, 0, 0, 1}, {0, 1, 0, 1, 0, 0},
                           {0, 1, 0, 0, 0, 1}, {0, 0, 1, 1, 0, 0}, {0, 0, 1, 0, 1, 0}};
  for (int q = 0; q < 9; ++q) {
    EXPECT_EQ(s.sequences[static_cast<std::size_t>(q)].weights.size(), 3u);
    const Load6 f = applied_load(s.sequences[static_cast<std::size_t>(q)], 1.0);
    for (int c = 0; c < 6; ++c)
      EXPECT_EQ(f(c) != 0.0, table[q][c] == 1) << "sequence " << q + 1 << " component " << c;
  }
}

TEST(Schedule, Table52ExampleWithItsReadingsCalibrates) {
  const Schedule s = load_schedule(kExamples + "table-5.2.toml");
  ASSERT_TRUE(s.has_readings());
  const auto r = fit_calibration(recorded_cases(s));
  EXPECT_EQ(r.cases, 27);
  // The example readings carry 1 mV of noise on 0.25–1 V: residuals well under 1 % of full load.
  EXPECT_LT(r.residual_max_percent.maxCoeff(), 1.0);
  // And with exact readings of a known balance the same schedule gives C back exactly.
  const auto exact = fit_calibration(testing::exact_cases(s, testing::known_C()));
  EXPECT_LT((exact.C - testing::known_C()).norm() / testing::known_C().norm(), 1e-12);
}

TEST(Schedule, PureForcesExampleIsRefusedNamingMxMyMz) {
  const Schedule s = load_schedule(kExamples + "pure-forces.toml");
  const auto cases = testing::exact_cases(s, testing::known_C());
  ASSERT_TRUE(applied_loads_refusal(cases).has_value());
  EXPECT_THAT(*applied_loads_refusal(cases), HasSubstr("Mx, My, Mz are never loaded"));
  EXPECT_THROW(fit_calibration(cases), InputError);
}

TEST(Schedule, DirectionIsNormalisedAndReadingsAreKept) {
  const auto s = parse_schedule(R"(
[[sequence]]
name = "x"
direction = [2, 0, 0]
arm = [0, 0, 1]
weights = [1, 2]
readings = [[1, 2, 3, 4, 5, 6], [6, 5, 4, 3, 2, 1]]
)");
  EXPECT_EQ(s.sequences[0].direction, Eigen::Vector3d(1, 0, 0));
  ASSERT_TRUE(s.has_readings());
  EXPECT_EQ(recorded_cases(s)[1].readings(0), 6.0);
  EXPECT_EQ(recorded_cases(s)[1].applied(4), 2.0);  // My = 1 in × 2 lb
}

TEST(Schedule, BadFilesAreRefusedWithLineAndField) {
  EXPECT_THAT(parse_error("[[sequence]]\nname = \"a\"\ndirection = [1, 0, 0]\narm = [0, 0, 0]\n"),
              HasSubstr("s.toml:1: sequence 'a'.weights: is missing"));
  EXPECT_THAT(
      parse_error(
          "[[sequence]]\nname = \"a\"\ndirection = [0, 0, 0]\narm = [0, 0, 0]\nweights = [1]\n"),
      HasSubstr("s.toml:3: sequence 'a'.direction: must not be zero"));
  EXPECT_THAT(
      parse_error(
          "[[sequence]]\nname = \"a\"\ndirection = [1, 0]\narm = [0, 0, 0]\nweights = [1]\n"),
      HasSubstr("expected 3 numbers"));
  EXPECT_THAT(
      parse_error(
          "[[sequence]]\nname = \"a\"\ndirection = [1, 0, 0]\narm = [0, 0, 0]\nweights = [-1]\n"),
      HasSubstr("weights must be positive"));
  EXPECT_THAT(parse_error("[units]\nforce = \"kip\"\n[[sequence]]\n"),
              HasSubstr("unknown force unit 'kip' (expected N or lbf)"));
  EXPECT_THAT(parse_error("[[sequence]\n"), HasSubstr("s.toml:1"));
  EXPECT_THAT(parse_error("# nothing yet\n"), HasSubstr("no [[sequence]] tables"));
  EXPECT_THAT(parse_error("[[sequence]]\nname = \"a\"\ndirection = [1, 0, 0]\narm = [0, 0, 0]\n"
                          "weights = [1, 2]\nreadings = [[1, 2, 3, 4, 5, 6]]\n"),
              HasSubstr("sequence 'a'.readings: expected one row of six volts per weight (2)"));
}

TEST(Schedule, UnknownKeysAreRefusedWithTheKeyTheyResemble) {
  const std::string seq = "[[sequence]]\nname = \"x\"\ndirection = [1, 0, 0]\narm = [0, 0, 0]\n";
  EXPECT_THAT(parse_error(seq + "armm = [1, 2, 3]\nweights = [1, 2]\n"),
              HasSubstr("s.toml:5: sequence 'x'.armm: unknown key (did you mean 'arm'?)"));
  EXPECT_THAT(parse_error("[units]\nforce = \"lb\"\nlenght = \"in\"\n" + seq + "weights = [1]\n"),
              HasSubstr("s.toml:3: units.lenght: unknown key (did you mean 'length'?)"));
  EXPECT_THAT(parse_error("sequences = 3\n" + seq + "weights = [1]\n"),
              HasSubstr("s.toml:1: sequences: unknown key (did you mean 'sequence'?)"));
}

// Found by fuzz_schedule: the squares of a huge direction overflowed, so it was "normalised" to
// (0, 0, 0) and every case of the sequence applied no load at all.
TEST(Schedule, AHugeOrTinyDirectionIsStillAUnitPull) {
  for (const char* d : {"[1e300, 1e300, 0]", "[1e-200, 0, 1e-200]"}) {
    const auto s = parse_schedule(std::string("[[sequence]]\ndirection = ") + d +
                                  "\narm = [0, 0, 10]\nweights = [5]\n");
    // Both are the direction (1, 0, 1)/√2 or (1, 1, 0)/√2: one division off a unit vector.
    EXPECT_NEAR(s.sequences[0].direction.norm(), 1.0, 1e-15) << d;
    EXPECT_NEAR(s.sequences[0].direction.maxCoeff(), std::sqrt(0.5), 1e-15) << d;
  }
}

// Found by fuzz_schedule: weight × arm overflowed to an infinite moment, which the schedule
// planned as a load case to hang.
TEST(Schedule, AWeightWhoseLoadOverflowsIsRefusedNamingItsLine) {
  EXPECT_THAT(parse_error("[[sequence]]\nname = \"a\"\ndirection = [1, 0, 0]\n"
                          "arm = [0, 1e300, 10]\nweights = [\n  1,\n  1e300,\n]\n"),
              HasSubstr("s.toml:7: sequence 'a'.weights: the load of weight 1e+300 at arm "
                        "[0, 1e+300, 10] is not a finite number"));
}

TEST(Schedule, ReadingCountMustMatchTheCases) {
  EXPECT_THROW(cases_with_readings(testing::table_5_2(), std::vector<Load6>(26, Load6::Zero())),
               InputError);
  EXPECT_THROW(recorded_cases(testing::table_5_2()), InputError);  // no readings at all
}

}  // namespace
}  // namespace tl::calibration
