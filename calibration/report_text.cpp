// The calibration report and its short summary, laid out for a fixed-width font.
#include "calibration/report_text.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/load.hpp"
#include "common/number_format.hpp"

namespace tl::calibration {
namespace {

// `text` padded on the left to `width` characters.
std::string right_aligned(const std::string& text, int width) {
  return text.size() < static_cast<std::size_t>(width)
             ? std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text
             : text;
}

// Every number of both texts is written by these two, from the one number formatter.
// `digits` significant digits, right-aligned in `width` (what an ostream prints after
// std::setw(width) << std::setprecision(digits)).
std::string significant(double v, int digits, int width = 0) {
  return right_aligned(format_significant(v, digits), width);
}

std::string decimals(double v, int places) { return format_fixed(v, places); }

std::string load_name(int i) { return std::string(kLoadNames[static_cast<std::size_t>(i)]); }

// A 6 × 6 table: a header of column names, then one row per row name.
template <class RowName, class ColumnName, class Cell>
void table(std::ostream& os, RowName row_name, ColumnName column_name, Cell cell) {
  os << "       ";
  for (int j = 0; j < 6; ++j) os << std::setw(12) << column_name(j);
  os << '\n';
  for (int i = 0; i < 6; ++i) {
    os << "  " << std::setw(3) << row_name(i) << "  ";
    for (int j = 0; j < 6; ++j) os << ' ' << cell(i, j);
    os << '\n';
  }
}

std::string cell_name(int j) { return std::string("l").append(std::to_string(j + 1)); }

void residuals(std::ostream& os, const CalibrationReport& r, const LoadUnits& u) {
  os << "        unit       rms        max   rms %max   max %max";
  if (r.has_leave_one_out) os << "    LOO rms   LOO %max";
  os << '\n';
  for (int i = 0; i < 6; ++i) {
    os << "  " << std::setw(3) << load_name(i) << std::setw(8) << u.component_unit(i)
       << significant(r.residual_rms(i), 5, 11) << significant(r.residual_max(i), 5, 11)
       << significant(r.residual_rms_percent(i), 3, 10)
       << significant(r.residual_max_percent(i), 3, 10);
    if (r.has_leave_one_out)
      os << significant(r.loo_rms(i), 5, 11) << significant(r.loo_rms_percent(i), 3, 10);
    os << '\n';
  }
  if (!r.has_leave_one_out)
    os << "  (no leave-one-out check: it needs at least 7 cases, each removable)\n";
}

// The largest |residual| per case, so a bad weight or a slipped line stands out.
std::string worst_case(const CalibrationFile& f) {
  const auto& r = f.report;
  int worst = 0;
  double worst_ratio = 0.0;
  for (int k = 0; k < r.cases; ++k)
    for (int i = 0; i < 6; ++i) {
      const double ratio =
          r.max_applied(i) > 0 ? std::abs(r.residuals(k, i)) / r.max_applied(i) : 0;
      if (ratio > worst_ratio) worst_ratio = ratio, worst = k;
    }
  return "Worst case: '" + f.cases[static_cast<std::size_t>(worst)].name + "' (" +
         significant(100.0 * worst_ratio, 3) + " % of the largest load on a component)\n";
}

}  // namespace

std::string report_text(const CalibrationFile& f) {
  const auto& r = f.report;
  const auto& u = f.units;
  std::ostringstream os;
  os << "Calibration from " << f.source << ": " << r.cases << " cases, " << r.dof
     << " degrees of freedom per row\n\n";
  os << "C (f = C·l; rows Fx..Fz in " << u.force << "/V, Mx..Mz in " << u.force << "·" << u.length
     << "/V):\n";
  table(os, load_name, cell_name, [&](int i, int j) { return significant(r.C(i, j), 5, 11); });
  os << "\nStandard error of each c_ij (σ²(L Lᵀ)⁻¹ per row):\n";
  table(os, load_name, cell_name,
        [&](int i, int j) { return significant(r.std_error(i, j), 3, 11); });
  os << "\nResiduals (fit − applied) per component:\n";
  residuals(os, r, u);
  os << "\nCross-talk of the calibrated balance (% of the primary; column = pure load applied):\n";
  table(os, load_name, load_name,
        [&](int i, int j) { return significant(r.cross_talk(i, j), 3, 11); });
  os << "\nLoad-cell share of each pure load (% of the cell carrying most; column = load):\n";
  table(os, cell_name, load_name,
        [&](int i, int j) { return significant(r.cell_share(i, j), 3, 11); });
  os << "\nCondition number of L: " << significant(r.condition, 4) << '\n';
  os << worst_case(f);
  return os.str();
}

std::string summary_text(const CalibrationFile& file, SummaryOptions options) {
  const auto& r = file.report;
  const auto& u = file.units;
  std::string s = options.standalone ? "Calibration" : "calibration";
  s += " matrix C (" + u.force + "/V, " + u.force + "·" + u.length + "/V)";
  if (options.standalone) s += ", " + std::to_string(r.cases) + " cases";
  s += ":\n";
  for (int i = 0; i < 6; ++i) {
    s += "  " + load_name(i);
    // Standalone, in a fixed-width panel, the columns line up; among a session's output lines
    // they stay as compact as the command line has always printed them.
    for (int j = 0; j < 6; ++j) {
      const std::string cell = decimals(r.C(i, j), 5);
      const int pad = options.standalone ? 12 - static_cast<int>(cell.size()) : 2;
      s.append(static_cast<std::size_t>(std::max(pad, 1)), ' ');
      s += cell;
    }
    s += "   rms residual " + decimals(r.residual_rms_percent(i), 3) + " % of max load\n";
  }
  s += options.standalone ? "Condition" : "condition";
  s += " number of L: " + decimals(r.condition, 1) + "\n";
  if (options.standalone && r.has_leave_one_out)
    s +=
        "Leave-one-out rms, worst component: " + decimals(r.loo_rms_percent.maxCoeff(), 3) + " %\n";
  return s;
}

}  // namespace tl::calibration
