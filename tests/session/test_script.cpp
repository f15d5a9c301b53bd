// Session scripts: what a correct script means, and what a tired user's mistakes are told.
#include <gtest/gtest.h>

#include "session/script.hpp"
#include "common/error.hpp"

using tl::session::parse_session_script;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_session_script(text, "/lab/s.toml");
  } catch (const tl::InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kRun = R"([session]
kind = "run"
operator = "ana"
[rig]
speed_unit = "ft/s"
[run]
vehicle = "model.toml"
panels = "12x40"
speed = 20.0
gap_over_d = [0.2, 0.5]
pitch_deg = [0, 10]
[[run.point]]
gap_over_d = 0.3
pitch_deg = -5
speed = 10
)";

}  // namespace

TEST(SessionScript, AGridIsTakenPitchByPitchThenTheExplicitPoints) {
  auto s = parse_session_script(kRun, "/lab/s.toml");
  const auto& run = std::get<tl::session::RunScript>(s.body);
  EXPECT_EQ(run.vehicle, std::filesystem::path("/lab/model.toml"));  // relative to the script
  EXPECT_EQ(run.panels_nt, 12);
  EXPECT_EQ(run.panels_nx, 40);
  ASSERT_EQ(run.points.size(), 5u);
  EXPECT_DOUBLE_EQ(run.points[1].gap_over_d, 0.5);
  EXPECT_DOUBLE_EQ(run.points[1].pitch_deg, 0.0);
  EXPECT_DOUBLE_EQ(run.points[2].pitch_deg, 10.0);
  EXPECT_DOUBLE_EQ(*run.points[0].speed, 20.0 * 0.3048);  // ft/s converted at the edge
  EXPECT_DOUBLE_EQ(*run.points[4].speed, 10.0 * 0.3048);
  EXPECT_EQ(run.points[4].line, 12);  // its [[run.point]] header
  EXPECT_EQ(s.header.operator_name, "ana");
  EXPECT_EQ(s.header.samples, 500u);  // the thesis's default
}

TEST(SessionScript, ATypoNamesItsLineAndKey) {
  std::string text = kRun;
  text.replace(text.find("pitch_deg = [0"), 9, "pich_deg");
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("/lab/s.toml:11: run.pich_deg: unknown key"), std::string::npos) << msg;
}

TEST(SessionScript, BadValuesAreExplained) {
  EXPECT_NE(error_of("[session]\nkind = \"rum\"\n")
                .find("s.toml:2: session.kind: expected \"calibration\", \"tare\" or \"run\""),
            std::string::npos);
  EXPECT_NE(error_of("kind = \"run\"\n").find("[session]"), std::string::npos);
  std::string bad_panels = kRun;
  bad_panels.replace(bad_panels.find("12x40"), 5, "12*40");
  EXPECT_NE(error_of(bad_panels).find("s.toml:8: run.panels: expected NTxNX"), std::string::npos);
  std::string negative = kRun;
  negative.replace(negative.find("[0.2, 0.5]"), 10, "[0.2, -0.5]");
  EXPECT_NE(error_of(negative).find("every gap/D must be positive"), std::string::npos);
  EXPECT_NE(error_of("[session]\nkind = \"tare\"\n[tare]\nspeeds = [4, 8]\n").find("at least 3"),
            std::string::npos);
  EXPECT_NE(error_of("[session]\nkind = \"run\"\n[run]\nvehicle = "
                     "\"v.toml\"\n[[run.point]]\ngap_over_d = 0.2\nrpm = 300\n")
                .find("tunnel calibration"),
            std::string::npos);
}

TEST(SessionScript, AnAccuracyIsAPercentageAndABadOneNamesItsLine) {
  std::string text = kRun;
  text.replace(text.find("panels = \"12x40\""), 16, "accuracy = \"0.5%\"");
  const auto s = parse_session_script(text, "/lab/s.toml");
  const auto& run = std::get<tl::session::RunScript>(s.body);
  ASSERT_TRUE(run.accuracy);
  EXPECT_DOUBLE_EQ(*run.accuracy, 0.005);
  EXPECT_EQ(run.accuracy_source.line, 8);
  for (const char* bad : {"0.5", "-1%", "abc"}) {
    std::string wrong = text;
    wrong.replace(wrong.find("0.5%"), 4, bad);
    const std::string msg = error_of(wrong);
    EXPECT_NE(msg.find("s.toml:8: run.accuracy: "), std::string::npos) << msg;
    EXPECT_NE(msg.find("expected a percentage"), std::string::npos) << msg;
  }
}

// A point set by RPM runs at the speed the rig's tunnel calibration gives; one that is not a
// positive number is refused where the point is written, not when the session reaches it.
TEST(SessionScript, AnRpmWhoseSpeedIsNotPositiveIsRefusedNamingItsLine) {
  const std::string run = "[run]\nvehicle = \"v.toml\"\n[[run.point]]\ngap_over_d = 0.2\n";
  // U = 0.01·10 − 100 ft/s = −99.9 ft/s.
  const std::string below = error_of("[session]\nkind = \"run\"\n[rig.tunnel]\nper_rpm = 0.01\n"
                                     "offset = -100\n" + run + "rpm = 10\n");
  EXPECT_NE(below.find("/lab/s.toml:10: run.point[0].rpm: the rig's tunnel calibration ([rig.tunnel]) "
                       "gives -99.9 ft/s at this RPM; expected a positive speed"),
            std::string::npos)
      << below;
  // 1e300 ft/s per RPM at 1e300 RPM overflows.
  const std::string huge = error_of("[session]\nkind = \"run\"\n[rig.tunnel]\nper_rpm = 1e300\n" +
                                    run + "rpm = 1e300\n");
  EXPECT_NE(huge.find("s.toml:9: run.point[0].rpm: the rig's tunnel calibration"), std::string::npos) << huge;
}

// A standard deviation below zero is no noise model and no uncertainty.
TEST(SessionScript, NegativeSigmasOfTheRigAreRefused) {
  const std::string tare = "[tare]\nspeeds = [4, 8, 12]\n";
  const std::string noise =
      error_of("[session]\nkind = \"tare\"\n[rig.mock]\nnoise_v = -0.002\n" + tare);
  EXPECT_NE(noise.find("/lab/s.toml:4: rig.mock.noise_v: must not be negative"), std::string::npos)
      << noise;
  for (const char* key : {"sigma_per_rpm", "sigma_offset", "rpm_sigma"}) {
    const std::string msg = error_of("[session]\nkind = \"tare\"\n[rig.tunnel]\nper_rpm = 0.03\n" +
                                     std::string(key) + " = -1\n" + tare);
    EXPECT_NE(msg.find("/lab/s.toml:5: rig.tunnel." + std::string(key) + ": must not be negative"),
              std::string::npos)
        << msg;
  }
}

// A hum is an amplitude and a frequency: both magnitudes. A negative one was accepted.
TEST(SessionScript, NegativeHumOfTheMockIsRefusedNamingTheField) {
  const std::string tare = "[tare]\nspeeds = [4, 8, 12]\n";
  for (const char* key : {"hum_v", "hum_hz"}) {
    const std::string msg =
        error_of("[session]\nkind = \"tare\"\n[rig.mock]\n" + std::string(key) + " = -1\n" + tare);
    EXPECT_NE(msg.find("/lab/s.toml:4: rig.mock." + std::string(key) + ": must not be negative"),
              std::string::npos)
        << msg;
  }
}

TEST(SessionScript, TheRigIsReadInItsUnits) {
  auto s = parse_session_script(R"([session]
kind = "tare"
[rig]
length_unit = "in"
shaft_radius = 0.5
[rig.manometer]
unit = "cm"
[rig.mock]
seed = 9
[tare]
speeds = [4, 8, 12]
)",
                                "/lab/t.toml");
  EXPECT_DOUBLE_EQ(s.header.rig.shaft_radius, 0.5 * 0.0254);
  EXPECT_DOUBLE_EQ(s.header.rig.manometer.height_unit, 0.01);
  EXPECT_EQ(s.header.mock.config.seed, 9u);
  EXPECT_EQ(std::get<tl::session::TareScript>(s.body).speeds.size(), 3u);
}

// The lab's units from the rig: a script in m/s is read in m/s (6.096 m/s stays 6.096, where
// the default ft/s would make it 1.858); a force alone brings its own moment; every view gets
// the same set, and file_units keeps how the files were written.
TEST(SessionScript, TheRigsUnitsAreTheLabsForInputAndForEveryView) {
  auto s = parse_session_script(R"([session]
kind = "tare"
[rig]
speed_unit = "m/s"
force_unit = "N"
length_unit = "mm"
[tare]
speeds = [1.2192, 6.096, 7.3152]
)",
                                "/lab/t.toml");
  const auto& lab = s.header.rig.units;
  EXPECT_EQ(lab.speed.name, "m/s");
  EXPECT_EQ(lab.force.name, "N");
  EXPECT_EQ(lab.moment.name, "N·m");  // from force_unit = "N"
  EXPECT_EQ(lab.length.name, "mm");
  EXPECT_EQ(s.header.rig.file_units, lab);
  EXPECT_DOUBLE_EQ(std::get<tl::session::TareScript>(s.body).speeds[1], 6.096);
}

TEST(SessionScript, AnUnknownUnitInTheRigNamesItsLineKeyAndTheAcceptedNames) {
  const std::string msg = error_of(R"([session]
kind = "tare"
[rig]
speed_unit = "m/s"
moment_unit = "kg*m"
[tare]
speeds = [4, 8, 12]
)");
  EXPECT_NE(msg.find("/lab/s.toml:5: rig.moment_unit: unknown moment unit 'kg*m' (expected N·m, "
                     "lbf·in or lbf·ft)"),
            std::string::npos)
      << msg;
}
