// The TOML vehicle file: the shipped examples, the schema, and errors with key and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <numbers>

#include "common/error.hpp"
#include "common/units.hpp"
#include "model/io/inp_reader.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/io/toml_vehicle.hpp"
#include "model/io/vehicle_file.hpp"
#include "tests/support/expect.hpp"

using namespace tl::model;

namespace {

const char* kSphere = R"(# a sphere
[vehicle]
name = "ball"
units = "in"
shape = "spheroid"
length = 4.0
diameter = 4.0
pivot = [2.0, 0.0, 0.0]

[panels]
around = 12
along = 10
)";

tl::InputError error_of(const std::string& text) {
  return tl::test::error_of([&] { parse_toml_vehicle(text, "bad.toml"); }, text);
}

std::string replace(const std::string& s, const std::string& from, const std::string& to) {
  return tl::test::replace_once(s, from, to);
}

}  // namespace

TEST(TomlVehicle, EveryShippedExampleLoadsAndMeshes) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TL_SOURCE_DIR "/examples")) {
    const auto ext = entry.path().extension();
    if (ext != ".toml" && ext != ".inp") continue;
    const std::string name = entry.path().filename().string();
    // Vehicle files only: other modules ship their own TOML (schedules, sessions) here too.
    if (ext == ".toml" && name.find("sphere") == std::string::npos &&
        name.find("spheroid") == std::string::npos && name.find("cylinder") == std::string::npos &&
        name.find("csdl") == std::string::npos) {
      continue;
    }
    SCOPED_TRACE(name);
    const Vehicle v = load_vehicle(entry.path().string());
    const Mesh m = panelize(v);
    EXPECT_EQ(m.size(), v.nt * v.nx);
    ++n;
  }
  EXPECT_GE(n, 8);  // sphere, spheroids 6 8 40, capped cylinder, elliptic, CSDL toml and inp
}

TEST(TomlVehicle, CsdlTomlIsTheSameBodyAsTheThesisInp) {
  const Vehicle t = read_toml_vehicle(TL_SOURCE_DIR "/examples/csdl666.toml");
  const Vehicle i = read_inp(TL_SOURCE_DIR "/examples/csdl666.inp");
  const auto& ot = std::get<Offsets>(t.shape);
  const auto& oi = std::get<Offsets>(i.shape);
  EXPECT_EQ(ot.x, oi.x);
  EXPECT_EQ(ot.r, oi.r);
  EXPECT_EQ(ot.bow.kind, oi.bow.kind);
  EXPECT_EQ(ot.stern.kind, oi.stern.kind);
  EXPECT_EQ(t.nt, i.nt);
  EXPECT_EQ(t.nx, i.nx);
  EXPECT_NEAR(*t.placement.wall_height, *i.placement.wall_height, 1e-15);
  EXPECT_NEAR(*t.density, *i.density, 1e-9);
  EXPECT_TRUE(t.pivot.isApprox(i.pivot));
  EXPECT_TRUE(t.velocity->isApprox(*i.velocity));
}

TEST(TomlVehicle, SphereInInchesIsConvertedToMetres) {
  const Vehicle v = parse_toml_vehicle(kSphere, "ball.toml");
  EXPECT_EQ(v.name, "ball");
  EXPECT_EQ(v.length_unit, "in");
  const auto& s = std::get<Spheroid>(v.shape);
  EXPECT_NEAR(s.length, 4 * 0.0254, 1e-15);
  EXPECT_NEAR(v.pivot.x(), 2 * 0.0254, 1e-15);
  EXPECT_EQ(v.nt, 12);
  EXPECT_EQ(v.nx, 10);
  EXPECT_FALSE(v.placement.wall_height);
  EXPECT_FALSE(v.velocity);
}

TEST(TomlVehicle, PlacementAndFlowTables) {
  const Vehicle v = parse_toml_vehicle(
      std::string(kSphere) +
          "[placement]\nheight = 3.0\npitch = 5\n[flow]\nspeed = 12.0\ndensity = 1.94\n",
      "ball.toml");
  EXPECT_NEAR(*v.placement.wall_height, 3 * 0.0254, 1e-15);
  EXPECT_NEAR(v.placement.pitch, 5 * std::numbers::pi / 180, 1e-15);
  EXPECT_NEAR(v.velocity->x(), 12 * 0.0254, 1e-15);                    // in/s
  EXPECT_NEAR(*v.density, 1.94 * tl::units::kSlugPerCubicFoot, 1e-9);  // slug/ft3 default
  const Vehicle w = parse_toml_vehicle(
      std::string(kSphere) + "[flow]\ndensity = 998.2\ndensity_units = \"kg/m3\"\n", "ball.toml");
  EXPECT_EQ(*w.density, 998.2);
  const Vehicle g =
      parse_toml_vehicle(std::string(kSphere) + "[placement]\ngap_over_d = 0.3\n", "b.toml");
  EXPECT_EQ(*g.placement.gap_over_d, 0.3);
}

TEST(TomlVehicle, UnknownKeyIsAnErrorNamingKeyAndLine) {
  const auto e = error_of(replace(kSphere, "diameter = 4.0", "diamter = 4.0"));
  EXPECT_EQ(e.field(), "vehicle.diamter");
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("did you mean 'diameter'"), std::string::npos) << e.what();
  const auto t = error_of(std::string(kSphere) + "[placment]\nheight = 1\n");
  EXPECT_EQ(t.field(), "placment");
  EXPECT_EQ(t.line(), 13);  // kSphere has 12 lines
  EXPECT_EQ(error_of(std::string(kSphere) + "[placement]\npich = 4\n").field(), "placement.pich");
  // A key of another shape is refused too: it would be silently meaningless.
  EXPECT_EQ(error_of(replace(kSphere, "length = 4.0", "length = 4.0\nx = [0, 1]")).field(),
            "vehicle.x");
}

TEST(TomlVehicle, MissingAndMistypedValues) {
  EXPECT_EQ(error_of(replace(kSphere, "units = \"in\"\n", "")).field(), "vehicle.units");
  EXPECT_EQ(error_of(replace(kSphere, "\"in\"", "\"furlong\"")).field(), "vehicle.units");
  EXPECT_EQ(error_of(replace(kSphere, "\"spheroid\"", "\"banana\"")).field(), "vehicle.shape");
  EXPECT_EQ(error_of(replace(kSphere, "length = 4.0", "length = \"4\"")).field(), "vehicle.length");
  EXPECT_EQ(error_of(replace(kSphere, "length = 4.0", "length = -4.0")).field(), "vehicle.length");
  EXPECT_EQ(error_of(replace(kSphere, "around = 12", "around = 2")).field(), "panels.around");
  EXPECT_EQ(error_of(replace(kSphere, "around = 12", "around = 12.5")).field(), "panels.around");
  EXPECT_EQ(error_of(replace(kSphere, "along = 10", "along = 0")).field(), "panels.along");
  EXPECT_EQ(error_of(replace(kSphere, "along = 10\n", "")).field(), "panels.along");
  EXPECT_EQ(error_of(replace(kSphere, "pivot = [2.0, 0.0, 0.0]", "pivot = [2.0, 0.0]")).field(),
            "vehicle.pivot");
  const auto e = error_of(replace(kSphere, "length = 4.0", "length = nan"));
  EXPECT_EQ(e.field(), "vehicle.length");
  EXPECT_EQ(e.line(), 6);
  EXPECT_EQ(error_of(replace(kSphere, "diameter = 4.0", "diameter = inf")).field(),
            "vehicle.diameter");
  EXPECT_EQ(error_of(std::string(kSphere) + "[placement]\nheight = 1\ngap_over_d = 0.2\n").field(),
            "placement.gap_over_d");
  EXPECT_EQ(error_of(std::string(kSphere) + "[placement]\npitch = 90\n").field(),
            "placement.pitch");
}

TEST(TomlVehicle, ZeroSpeedAndUncuttableSectionsNameTheirKeyAndLine) {
  // kSphere is 12 lines; [flow] is line 13, speed line 14.
  for (const char* bad : {"0", "0.0", "-1.0"}) {
    const auto e = error_of(std::string(kSphere) + "[flow]\nspeed = " + bad + "\n");
    EXPECT_EQ(e.field(), "flow.speed") << bad;
    EXPECT_EQ(e.line(), 14) << bad;
  }
  const std::string flat =
      replace(kSphere, "pivot = [2.0, 0.0, 0.0]",
              "pivot = [2.0, 0.0, 0.0]\nsection = \"elliptic\"\naxis_ratio = 0.1");
  EXPECT_NO_THROW(parse_toml_vehicle(flat, "flat.toml"));  // 12 around: cut well
  const auto e = error_of(replace(flat, "around = 12", "around = 6"));
  EXPECT_EQ(e.field(), "panels.around");
  EXPECT_EQ(e.line(), 13);
  EXPECT_NE(std::string(e.what()).find("use 8 panels around"), std::string::npos) << e.what();
}

TEST(TomlVehicle, OffsetsErrors) {
  const std::string off = R"([vehicle]
units = "m"
shape = "offsets"
x = [0.0, 1.0, 2.0, 3.0]
r = [0.0, 0.5, 0.4, 0.0]
bow_slope = "vertical"
stern_slope = 15.0
[panels]
around = 8
along = 8
)";
  EXPECT_NO_THROW(parse_toml_vehicle(off, "o.toml"));
  const Vehicle v = parse_toml_vehicle(off, "o.toml");
  EXPECT_EQ(std::get<Offsets>(v.shape).stern.kind, EndCondition::Kind::slope);
  EXPECT_EQ(std::get<Offsets>(v.shape).stern.degrees, 15.0);
  EXPECT_EQ(v.pivot.x(), 1.5);  // default pivot: mid-length on the axis

  const auto x = error_of(replace(off, "[0.0, 1.0, 2.0, 3.0]", "[0.0, 1.0,\n 1.0, 3.0]"));
  EXPECT_EQ(x.field(), "vehicle.x[3]");
  EXPECT_EQ(x.line(), 5);  // the line of the offending value
  EXPECT_EQ(error_of(replace(off, "0.5, 0.4", "0.5, -0.4")).field(), "vehicle.r[3]");
  EXPECT_EQ(error_of(replace(off, "0.5, 0.4, 0.0]", "0.5, 0.4]")).field(), "vehicle.r");
  EXPECT_EQ(error_of(replace(off, "[0.0, 0.5", "[0.1, 0.5")).field(), "vehicle.r");  // not closed
  EXPECT_EQ(error_of(replace(off, "\"vertical\"", "\"upright\"")).field(), "vehicle.bow_slope");
  EXPECT_EQ(error_of(replace(off, "15.0", "90.0")).field(), "vehicle.stern_slope");
  EXPECT_EQ(error_of(replace(off, "\"m\"", "\"m\"\nsection = \"elliptic\"")).field(),
            "vehicle.axis_ratio");
}

TEST(TomlVehicle, SyntaxErrorsEmptyAndBinary) {
  const auto e = error_of("[vehicle]\nname = \"unterminated\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("not valid TOML"), std::string::npos);
  EXPECT_NE(std::string(error_of("").what()).find("empty"), std::string::npos);
  EXPECT_NE(std::string(error_of(std::string("[vehicle]\0\x01", 11)).what()).find("binary"),
            std::string::npos);
  EXPECT_EQ(error_of("[panels]\naround = 8\nalong = 8\n").field(), "[vehicle]");
}

// The same rule as for a .inp (model/geometry/vehicle.cpp owns it): the dynamometer holds the
// model inside its hull, in its plane of symmetry.
TEST(TomlVehicle, APivotOutsideTheHullIsRefused) {
  const auto aft = error_of(replace(kSphere, "pivot = [2.0, 0.0, 0.0]", "pivot = [5.0, 0.0, 0.0]"));
  EXPECT_EQ(aft.field(), "pivot");
  EXPECT_THAT(aft.what(), ::testing::HasSubstr("outside the hull, which runs from x = 0 to 4 in"));
  const auto side = error_of(replace(kSphere, "pivot = [2.0, 0.0, 0.0]", "pivot = [2.0, 1.0, 0.0]"));
  EXPECT_THAT(side.what(), ::testing::HasSubstr("plane of symmetry"));
}
