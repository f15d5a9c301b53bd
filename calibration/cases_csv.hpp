// Load cases as CSV: `case,l1,l2,l3,l4,l5,l6,fx,fy,fz,mx,my,mz` (volts; the lab's load units).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "calibration/load_case.hpp"

namespace tl::calibration {

struct CasesTable {
  LoadUnits units;  // the lab's unless a "# units: force=N length=m" comment line says otherwise
  LoadCases cases;
};

// Blank lines and lines starting with '#' are skipped. Errors are tl::InputError with the file,
// the line number and the column name (a missing column, a non-number, a wrong field count,
// a duplicate case name). A unit the file does not state is `unstated`'s: the lab's units
// (lab_load_units), lb and in by default.
CasesTable parse_cases_csv(std::string_view text, const std::string& file_name = "<cases>",
                           const LoadUnits& unstated = {});
CasesTable read_cases_csv(const std::filesystem::path& path, const LoadUnits& unstated = {});

std::string format_cases_csv(const CasesTable& table);

}  // namespace tl::calibration
