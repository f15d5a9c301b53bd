// The calibration report as text: the full report of `tunnellab calibrate` and the short summary
// after a calibration session (the command line's and the GUI's).
#pragma once

#include <string>

#include "calibration/calibration_file.hpp"

namespace tl::calibration {

// Everything a balance engineer checks before trusting C: C and its standard errors, the
// residuals per component (with leave-one-out when there are enough cases), the cross-talk, the
// load-cell shares, the condition number of L and the worst case.
std::string report_text(const CalibrationFile& file);

struct SummaryOptions {
  // The summary stands alone (the GUI's report panel) rather than among a session's output
  // lines: its sentences start with a capital, its heading names the number of cases, and the
  // worst leave-one-out rms follows the condition number.
  bool standalone = false;
};

// The part read first: C with the rms residual of each row in % of its largest load, and the
// condition number of L.
std::string summary_text(const CalibrationFile& file, SummaryOptions options = {});

}  // namespace tl::calibration
