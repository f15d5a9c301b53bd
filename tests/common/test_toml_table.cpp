#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/closest_match.hpp"
#include "common/toml_table.hpp"

namespace {

tl::TomlTable top(const toml::table& t) { return tl::TomlTable(t, "s.toml", ""); }

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const tl::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(TomlTable, ATypoIsRefusedWithItsLineAndTheKeysExpected) {
  auto doc = tl::parse_toml("[run]\nspeed = 6.0\npich_deg = [0, 10]\n", "s.toml");
  auto run = top(doc).table("run");
  ASSERT_TRUE(run);
  EXPECT_DOUBLE_EQ(run->required<double>("speed"), 6.0);
  (void)run->numbers("pitch_deg");
  EXPECT_EQ(error_of([&] { run->finish(); }),
            "s.toml:3: run.pich_deg: unknown key (did you mean 'pitch_deg'?); expected one of: "
            "pitch_deg, speed");
}

TEST(TomlTable, AnUnknownKeyFarFromEveryKnownOneGetsNoGuess) {
  auto doc = tl::parse_toml("[run]\nspeed = 6.0\ncolour = \"red\"\n", "s.toml");
  auto run = top(doc).table("run");
  (void)run->required<double>("speed");
  (void)run->numbers("pitch_deg");  // asked for but absent: still a key this table knows
  EXPECT_EQ(error_of([&] {
    run->finish(); }),
            "s.toml:3: run.colour: unknown key; expected one of: pitch_deg, speed");
}

TEST(ClosestMatch, FindsNearMissesWithinTwoEditsOnly) {
  const std::vector<std::string> keys = {"length", "diameter", "pivot", "pitch_deg"};
  EXPECT_EQ(tl::closest_match("lenght", keys), "length");     // a swap: 2 edits
  EXPECT_EQ(tl::closest_match("diamter", keys), "diameter");  // a letter dropped
  EXPECT_EQ(tl::closest_match("pich_deg", keys), "pitch_deg");
  EXPECT_EQ(tl::closest_match("radius", keys), "");  // no near miss: no guess
  EXPECT_EQ(tl::edit_distance("", "abc"), 3u);
  EXPECT_EQ(tl::edit_distance("kitten", "sitting"), 3u);  // the textbook example
}

TEST(TomlTable, WrongTypesNameTheFieldAndWhatWasFound) {
  auto doc = tl::parse_toml("n = \"five\"\nxs = [1, \"a\"]\n", "s.toml");
  auto t = top(doc);
  EXPECT_EQ(error_of([&] { t.required<double>("n"); }),
            "s.toml:1: n: expected a number, found the string \"five\"");
  EXPECT_EQ(error_of([&] { t.numbers("xs"); }),
            "s.toml:2: xs[1]: expected a finite number, found the string \"a\"");
  EXPECT_EQ(error_of([&] { t.required<std::string>("missing"); }),
            "s.toml:1: missing: missing (this key is required)");
}

TEST(TomlTable, SyntaxErrorsCarryTheirLine) {
  std::string msg = error_of([] { tl::parse_toml("a = 1\nb = = 2\n", "bad.toml"); });
  EXPECT_EQ(msg.rfind("bad.toml:2: ", 0), 0u) << msg;
}

TEST(TomlTable, NonFiniteNumbersAreRefused) {
  auto doc = tl::parse_toml("x = nan\ny = inf\n", "s.toml");
  auto t = top(doc);
  EXPECT_NE(error_of([&] { t.required<double>("x"); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] { t.numbers("y"); }).find("finite"), std::string::npos);
}

TEST(TomlTable, ListsOfAGivenLengthVectorsAndRows) {
  auto doc = tl::parse_toml(
      "arm = [0, 0, 8]\nshort = [1, 2]\nrows = [[1, 2], [3, 4]]\nbad_row = [[1, 2], [3]]\n",
      "s.toml");
  auto t = top(doc);
  EXPECT_EQ(*t.vector3("arm"), Eigen::Vector3d(0, 0, 8));
  EXPECT_FALSE(t.vector3("absent"));
  EXPECT_EQ(error_of([&] { t.vector3("short"); }), "s.toml:2: short: expected 3 numbers, found 2");
  const auto rows = t.number_rows("rows", 2);
  ASSERT_TRUE(rows);
  EXPECT_EQ((*rows)[1], (std::vector<double>{3, 4}));
  EXPECT_EQ(error_of([&] { t.number_rows("bad_row", 2); }),
            "s.toml:4: bad_row[1]: expected 2 numbers, found 1");
  EXPECT_EQ(t.line("bad_row", 1), 4);
}

TEST(TomlTable, OnlyKeysRefusesATypoBeforeTheKeyItMisspells) {
  auto doc = tl::parse_toml("[[seq]]\nname = \"a\"\nwieghts = [1]\n", "s.toml");
  auto seqs = top(doc).tables("seq");
  ASSERT_EQ(seqs.size(), 1u);
  EXPECT_EQ(seqs[0].field("name"), "seq[0].name");
  seqs[0].rename("sequence 'a'");
  (void)seqs[0].required<std::string>("name");
  EXPECT_EQ(error_of([&] { seqs[0].only_keys({"weights"}); }),
            "s.toml:3: sequence 'a'.wieghts: unknown key (did you mean 'weights'?); expected one "
            "of: name, weights");
}
