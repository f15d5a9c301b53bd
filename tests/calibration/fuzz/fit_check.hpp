// What the calibration fuzz targets do with cases a reader accepted: fit them and check the report.
#pragma once

#include <string>

#include "calibration/load_case.hpp"
#include "calibration/matrix_fit.hpp"
#include "tests/support/fuzz_invariants.hpp"

namespace tl::calibration::fuzz {

inline void require_finite_cases(const LoadCases& cases) {
  for (const LoadCase& c : cases) {
    tl::fuzz::require_finite(c.readings, "the readings of case '" + c.name + "'");
    tl::fuzz::require_finite(c.applied, "the applied load of case '" + c.name + "'");
  }
}

// Every number of a report a user could read, store or reduce with (checked here one by one,
// not through report_refusal, which is what is under test).
inline void require_finite_report(const CalibrationReport& r) {
  using tl::fuzz::require_finite;
  require_finite(r.C, "C");
  require_finite(r.residuals, "the residuals");
  require_finite(r.residual_rms, "residual_rms");
  require_finite(r.residual_max, "residual_max");
  require_finite(r.max_applied, "max_applied");
  require_finite(r.residual_rms_percent, "residual_rms_percent");
  require_finite(r.residual_max_percent, "residual_max_percent");
  require_finite(r.residual_covariance, "residual_covariance");
  require_finite(r.gram_inverse, "gram_inverse");
  require_finite(r.std_error, "std_error");
  require_finite(r.condition, "condition");
  require_finite(r.sensitivity, "sensitivity");
  require_finite(r.cross_talk, "cross_talk");
  require_finite(r.cell_share, "cell_share");
  if (r.has_leave_one_out) {
    require_finite(r.loo_residuals, "loo_residuals");
    require_finite(r.loo_rms, "loo_rms");
    require_finite(r.loo_max, "loo_max");
    require_finite(r.loo_rms_percent, "loo_rms_percent");
  }
}

// What `tunnellab calibrate` does next with accepted cases: the fit either refuses with
// tl::InputError (the caller checks that it names the file) or gives a report that is finite.
inline void fit_and_check(const LoadCases& cases, const std::string& source) {
  require_finite_cases(cases);
  require_finite_report(fit_calibration(cases, source));
}

}  // namespace tl::calibration::fuzz
