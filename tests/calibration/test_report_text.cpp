// The calibration report's text: the full report and the short summary in both its layouts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "calibration/report_text.hpp"
#include "tests/calibration/synthetic.hpp"

namespace tl::calibration {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// The six rows of C between the heading and the condition number.
std::string c_rows(const std::string& s) {
  const auto begin = s.find('\n') + 1;
  return s.substr(begin, s.find("ondition number") - 1 - begin);
}

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// The rows' words: the same numbers and labels, whatever the spacing between them.
std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// Where the first number of each row ends: the columns line up when these are all equal.
std::vector<std::size_t> first_column_ends(const std::string& rows) {
  std::vector<std::size_t> ends;
  std::istringstream in(rows);
  for (std::string line; std::getline(in, line);) {
    const auto start = line.find_first_not_of(' ', line.find_first_of(' ', 2));
    ends.push_back(line.find(' ', start));
  }
  return ends;
}

TEST(ReportText, TheSummaryAmongSessionLinesIsCRowsAndTheCondition) {
  const std::string s = summary_text(testing::sample_calibration_file());
  EXPECT_THAT(s, StartsWith("calibration matrix C (lb/V, lb·in/V):\n  Fx  "));
  EXPECT_THAT(s, HasSubstr(" % of max load\ncondition number of L: "));
  EXPECT_THAT(s, Not(HasSubstr("Leave-one-out")));
  EXPECT_EQ(lines(s), 8);
}

TEST(ReportText, TheStandaloneSummaryNamesTheCasesAndTheLeaveOneOutCheck) {
  const std::string s = summary_text(testing::sample_calibration_file(), {.standalone = true});
  EXPECT_THAT(s, StartsWith("Calibration matrix C (lb/V, lb·in/V), 27 cases:\n"));
  EXPECT_THAT(s, HasSubstr("\nCondition number of L: "));
  EXPECT_THAT(s, HasSubstr("\nLeave-one-out rms, worst component: "));
  // The command line's numbers, word for word; in its own panel the columns line up.
  const std::string rows = c_rows(s);
  EXPECT_EQ(words(rows), words(c_rows(summary_text(testing::sample_calibration_file()))));
  const auto ends = first_column_ends(rows);
  ASSERT_EQ(ends.size(), 6u);
  EXPECT_TRUE(std::all_of(ends.begin(), ends.end(), [&](std::size_t e) { return e == ends[0]; }))
      << rows;
}

TEST(ReportText, TheFullReportHasEveryTableAndTheWorstCase) {
  const std::string r = report_text(testing::sample_calibration_file());
  EXPECT_THAT(r,
              StartsWith("Calibration from synthetic: 27 cases, 21 degrees of freedom per row\n"));
  for (const char* part : {"C (f = C·l; rows Fx..Fz in lb/V, Mx..Mz in lb·in/V):",
                           "Standard error of each c_ij", "    LOO rms   LOO %max", "Cross-talk",
                           "Load-cell share", "Condition number of L: ", "Worst case: '"})
    EXPECT_THAT(r, HasSubstr(part));
}

}  // namespace
}  // namespace tl::calibration
