// The units' owner: exact factors, every spelling a lab types, and refusals that list the names.
#include <gtest/gtest.h>

#include "common/units.hpp"

namespace tl::units {
namespace {

// The exact definitions (international foot, avoirdupois pound, standard gravity).
TEST(Units, ExactDefinitions) {
  EXPECT_DOUBLE_EQ(kFoot, 12 * kInch);
  EXPECT_DOUBLE_EQ(kPound, 0.45359237 * kGravity);
  // 1 slug = 1 lbf·s²/ft
  EXPECT_NEAR(kSlug, kPound / kFoot, 1e-12);
  EXPECT_EQ(length_unit("furlong"), std::nullopt);
  EXPECT_DOUBLE_EQ(*length_unit("in"), 0.0254);
}

// 20 ft/s is 6.096 m/s exactly (the international foot); a knot is 1852 m an hour. The
// conversions are one multiplication or division, so they hold to the last bit or two.
TEST(Units, SpeedsConvertExactly) {
  const Unit fps = parse_unit(Quantity::Speed, "ft/s", "rig.toml", 3, "rig.speed_unit");
  EXPECT_DOUBLE_EQ(fps.in_si(20.0), 6.096);
  EXPECT_DOUBLE_EQ(fps.from_si(6.096), 20.0);
  EXPECT_DOUBLE_EQ(find_unit(Quantity::Speed, "kn")->in_si(3600.0), 1852.0);
  EXPECT_DOUBLE_EQ(find_unit(Quantity::Speed, "m/s")->in_si(6.1), 6.1);
}

// Every keyboard spelling of a moment names the same unit, shown one way.
TEST(Units, MomentSpellingsAreOneUnit) {
  for (const char* n : {"N·m", "N*m", "N m", "N.m", "Nm"})
    EXPECT_EQ(find_unit(Quantity::Moment, n), (Unit{"N·m", 1.0})) << n;
  for (const char* n : {"lbf·in", "lbf*in", "lbf in", "lb·in", "lb*in", "lb in"})
    EXPECT_EQ(find_unit(Quantity::Moment, n)->name, "lbf·in") << n;
  EXPECT_DOUBLE_EQ(find_unit(Quantity::Moment, "lbf·in")->to_si, 4.4482216152605 * 0.0254);
  EXPECT_DOUBLE_EQ(find_unit(Quantity::Moment, "lbf·ft")->to_si, 4.4482216152605 * 0.3048);
  EXPECT_EQ(find_unit(Quantity::Force, "lb")->name, "lbf");
  // A moment is not a force, nor a speed a length.
  EXPECT_EQ(find_unit(Quantity::Force, "N·m"), std::nullopt);
  EXPECT_EQ(find_unit(Quantity::Length, "ft/s"), std::nullopt);
}

TEST(Units, AnUnknownUnitNamesTheKeyAndTheAcceptedNames) {
  try {
    parse_unit(Quantity::Speed, "mph", "rig.toml", 7, "rig.speed_unit");
    FAIL() << "mph accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "rig.toml");
    EXPECT_EQ(e.line(), 7);
    EXPECT_EQ(e.field(), "rig.speed_unit");
    EXPECT_NE(std::string(e.what()).find("'mph'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ft/s, m/s, kn or in/s"), std::string::npos) << e.what();
  }
  EXPECT_EQ(accepted_units(Quantity::Moment), "N·m, lbf·in or lbf·ft");
  EXPECT_EQ(accepted_units(Quantity::Force), "N or lbf");
}

// The thesis's tunnel where nothing is chosen; a moment unit splits into force and length.
TEST(Units, LabDefaultsAreTheThesisTunnel) {
  const LabUnits lab;
  EXPECT_EQ(lab.speed.name, "ft/s");
  EXPECT_EQ(lab.load_component(2).name, "lbf");
  EXPECT_EQ(lab.load_component(4).name, "lbf·in");
  const auto parts = moment_parts(lab.moment);
  ASSERT_TRUE(parts);
  EXPECT_EQ(parts->force, "lbf");
  EXPECT_EQ(parts->length, "in");
}

}  // namespace
}  // namespace tl::units
