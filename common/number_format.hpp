// Numbers as text for people: fixed decimals, significant digits, a value ± its uncertainty.
#pragma once

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/units.hpp"

namespace tl {

// What a table shows in place of a number that is not finite.
inline constexpr const char* kNoNumber = "\u2014";  // "—"

// The shortest text that reads back as the same double (0.15, not 0.14999999999999999), for
// tables a program reads again: what a spreadsheet shows is what the database holds.
inline std::string format_round_trip(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// "%.*f": `decimals` digits after the point ("0.0198", "-12.50").
inline std::string format_fixed(double v, int decimals) {
  char buf[352];  // %.12f of the largest double fits
  std::snprintf(buf, sizeof buf, "%.*f", std::clamp(decimals, 0, 17), v);
  return buf;
}

// "%.*g": `digits` significant digits without trailing zeros ("0.15", "1e-07", "1234.5");
// six, printf's %g, unless asked otherwise.
inline std::string format_significant(double v, int digits = 6) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", std::clamp(digits, 1, 17), v);
  return buf;
}

// A number as an error message shows it: format_significant's six digits. (The name the
// readers' messages use.)
inline std::string short_number(double v) { return format_significant(v); }

// `digits` significant digits, or "—" when the value is not finite (a cell of a table).
inline std::string format_significant_or_dash(double v, int digits) {
  return std::isfinite(v) ? format_significant(v, digits) : kNoNumber;
}

// A memory size for messages: "24 GB", "3.2 GB", "0.41 GB".
inline std::string format_gigabytes(double bytes) {
  const double gb = bytes / 1e9;
  std::string s = gb >= 10.0 ? format_fixed(gb, 0)
                  : gb >= 1.0 ? format_fixed(gb, 1)
                              : format_significant(gb, 2);
  s.append(" GB");
  return s;
}

namespace detail {

// The decimals of the ± rule: those of u's second significant digit, at least `min_decimals`
// (CLI columns keep a constant width). Nothing without a usable u, or where fixed point would
// need more than 12 decimals or show more than seven digits of u (then: scientific).
inline bool pm_decimals(double u, int min_decimals, int& decimals) {
  if (!(std::isfinite(u) && u > 0)) return false;
  const int exponent = static_cast<int>(std::floor(std::log10(u)));
  decimals = std::max(min_decimals, 1 - exponent);
  return decimals <= 12 && exponent <= 6;
}

// format_fixed without "-0.000": a value that rounds to zero is shown as zero.
inline std::string fixed_without_minus_zero(double v, int decimals) {
  std::string s = format_fixed(v, decimals);
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

}  // namespace detail

// The ± rule: "0.512 ± 0.012" — u to two significant digits and the value to the same decimal
// place (GUM 7.2.6), with at least `min_decimals` decimals. A value that is not finite reads
// "—"; without a usable u (0, negative, not finite) the value stands alone, to `min_decimals`
// decimals if a minimum was asked for, else to four significant digits.
inline std::string format_pm(double v, double u, int min_decimals = 0) {
  if (!std::isfinite(v)) return kNoNumber;
  int decimals = 0;
  if (detail::pm_decimals(u, min_decimals, decimals))
    return detail::fixed_without_minus_zero(v, decimals) + " \u00b1 " + format_fixed(u, decimals);
  if (std::isfinite(u) && u > 0)  // beyond fixed point's comfort
    return format_significant(v, 3) + " \u00b1 " + format_significant(u, 2);
  return min_decimals > 0 ? detail::fixed_without_minus_zero(v, min_decimals)
                          : format_significant(v, 4);
}

// The value alone, to the digits format_pm(v, u, min_decimals) would give it: a prediction
// beside a measurement reads with the measurement's digits.
inline std::string format_like(double v, double u, int min_decimals = 0) {
  const std::string both = format_pm(v, u, min_decimals);
  return both.substr(0, both.find(" \u00b1 "));
}

// An SI value shown in a unit, with its name: "20.00 ft/s", "3.50 in", "-12.3 lbf".
inline std::string format_in(double si, const units::Unit& unit, int decimals = 2) {
  std::string text = format_fixed(unit.from_si(si), decimals);
  text.append(" ").append(unit.name);
  return text;
}

// "+ 0.0198" / "- 0.0198": a term of a polynomial written out.
inline std::string format_term(double v, int decimals) {
  return (v < 0 ? "- " : "+ ") + format_fixed(std::abs(v), decimals);
}

}  // namespace tl
