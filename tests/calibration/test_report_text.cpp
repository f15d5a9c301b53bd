// The calibration report's text: the full report and the short summary in both its layouts.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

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
  EXPECT_EQ(c_rows(s),
            c_rows(summary_text(
                testing::sample_calibration_file())));  // the command line's, to the letter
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
