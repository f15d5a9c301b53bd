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
