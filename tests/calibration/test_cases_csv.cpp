// The load-case CSV: the sample reads, every kind of bad line is named by line and column.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "calibration/cases_csv.hpp"
#include "common/error.hpp"

namespace tl::calibration {
namespace {

using ::testing::HasSubstr;

const std::string kHeader = "case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz\n";

std::string parse_error(const std::string& text) {
  try {
    parse_cases_csv(text, "c.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CasesCsv, ReadsTheSampleFile) {
  const auto t =
      read_cases_csv(std::string(TL_SOURCE_DIR) + "/examples/calibration/table-5.2-cases.csv");
  ASSERT_EQ(t.cases.size(), 27u);
  EXPECT_EQ(t.units.force, "lb");
  EXPECT_EQ(t.cases[0].name, "1-5");
  EXPECT_DOUBLE_EQ(t.cases[0].applied(0), 5.0);
  EXPECT_DOUBLE_EQ(t.cases[0].readings(2), 0.250082);
}

TEST(CasesCsv, ColumnsMayComeInAnyOrderAndUnitsLineIsRead) {
  const auto t = parse_cases_csv(
      "# units: force=N length=m\n"
      "fx,fy,fz,mx,my,mz,case,l1,l2,l3,l4,l5,l6\n"
      "1,2,3,4,5,6,a,0.1,0.2,0.3,0.4,0.5,0.6\r\n");
  EXPECT_EQ(t.units.force, "N");
  EXPECT_EQ(t.units.length, "m");
  EXPECT_EQ(t.cases[0].name, "a");
  EXPECT_DOUBLE_EQ(t.cases[0].applied(5), 6.0);
  EXPECT_DOUBLE_EQ(t.cases[0].readings(5), 0.6);
}

TEST(CasesCsv, AByteOrderMarkFromASpreadsheetIsIgnored) {
  // Excel's "CSV UTF-8" starts with EF BB BF; left in, the header's first name is not "case".
  const auto t = parse_cases_csv("\xEF\xBB\xBF" + kHeader + "a,1,2,3,4,5,6,1,2,3,4,5,6\n", "c.csv");
  ASSERT_EQ(t.cases.size(), 1u);
  EXPECT_EQ(t.cases[0].name, "a");
}

// A case name typed in a Windows spreadsheet saved as "CSV" (Windows-1252) is decoded, so the
// report's JSON and the notebook get the name the operator typed (issue 18).
TEST(CasesCsv, ANonUtf8CaseNameIsDecoded) {
  const auto t = parse_cases_csv(kHeader + "Fx 5 lb \xB1 arm\x96" "A,1,2,3,4,5,6,1,2,3,4,5,6\n", "c.csv");
  ASSERT_EQ(t.cases.size(), 1u);
  EXPECT_EQ(t.cases[0].name, "Fx 5 lb \u00B1 arm\u2013A");
}

TEST(CasesCsv, BadLinesNameTheLineAndColumn) {
  EXPECT_THAT(parse_error(kHeader + "a,1,2,3,4,5,6,1,2,3,4,5,6\nb,1,2,3,4,5,6,1,x2,3,4,5,6\n"),
              HasSubstr("c.csv:3: fy: expected a finite number, got 'x2'"));
  EXPECT_THAT(parse_error(kHeader + "a,1,2,3,4,5,6,1,2,3,4,5\n"),
              HasSubstr("c.csv:2: expected 13 comma-separated fields, found 12"));
  EXPECT_THAT(parse_error(kHeader + "a,1,2,3,4,5,6,1,2,3,4,5,6\na,1,2,3,4,5,6,1,2,3,4,5,6\n"),
              HasSubstr("c.csv:3: case: case 'a' appears twice"));
  EXPECT_THAT(parse_error("case,l1,l2,l3,l4,l5,fx,fy,fz,mx,my,mz\n"),
              HasSubstr("c.csv:1: l6: column is missing"));
  EXPECT_THAT(parse_error("case,l1,l2,l3,l4,l5,l6,l7,fx,fy,fz,mx,my,mz\n"),
              HasSubstr("c.csv:1: l7: unknown column"));
  EXPECT_THAT(parse_error(kHeader + "a,1,2,3,nan,5,6,1,2,3,4,5,6\n"),
              HasSubstr("c.csv:2: l4: expected a finite number"));
  EXPECT_THAT(parse_error(kHeader + "a,1,2,3,,5,6,1,2,3,4,5,6\n"), HasSubstr("c.csv:2: l4"));
  EXPECT_THAT(parse_error("# units: force=kip\n" + kHeader), HasSubstr("c.csv:1: force unit"));
  EXPECT_THAT(parse_error(kHeader), HasSubstr("no cases"));
  EXPECT_THAT(parse_error("\n# nothing\n"), HasSubstr("no header line"));
}

TEST(CasesCsv, FormatThenParseGivesTheSameCasesExactly) {
  CasesTable t;
  t.units = {"N", "m"};
  for (int k = 0; k < 3; ++k) {
    LoadCase c;
    c.name = "case " + std::to_string(k);
    c.readings = Load6::Random();
    c.applied = Load6::Random() * 100.0;
    t.cases.push_back(c);
  }
  const auto back = parse_cases_csv(format_cases_csv(t));
  ASSERT_EQ(back.cases.size(), 3u);
  EXPECT_EQ(back.units.force, "N");
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.cases[static_cast<std::size_t>(k)].name,
              t.cases[static_cast<std::size_t>(k)].name);
    EXPECT_EQ(back.cases[static_cast<std::size_t>(k)].readings,
              t.cases[static_cast<std::size_t>(k)].readings);
    EXPECT_EQ(back.cases[static_cast<std::size_t>(k)].applied,
              t.cases[static_cast<std::size_t>(k)].applied);
  }
}

}  // namespace
}  // namespace tl::calibration
