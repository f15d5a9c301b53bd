// Formats values and uncertainties for tables and status lines.
#include "ui/figures/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tl::ui {

std::string format_value(double value, int digits) {
  if (!std::isfinite(value)) return "\u2014";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", std::max(digits, 1), value);
  return buf;
}

std::string format_with_uncertainty(double value, double u, int plain_digits) {
  if (!std::isfinite(value)) return "\u2014";
  if (!(std::isfinite(u) && u > 0)) return format_value(value, plain_digits);
  // The decimal place of u's second significant digit.
  const int exponent = static_cast<int>(std::floor(std::log10(u)));
  const int decimals = std::max(0, 1 - exponent);
  char buf[96];
  if (decimals > 12 || exponent > 6) {  // out of fixed-point's comfort: scientific
    std::snprintf(buf, sizeof buf, "%.3g \u00b1 %.2g", value, u);
  } else {
    const double scale = std::pow(10.0, decimals);
    const double v = std::round(value * scale) / scale;
    const double ur = std::round(u * scale) / scale;
    std::snprintf(buf, sizeof buf, "%.*f \u00b1 %.*f", decimals, v == 0.0 ? 0.0 : v, decimals, ur);
  }
  return buf;
}

std::string format_like(double value, double u, int plain_digits) {
  const std::string both = format_with_uncertainty(value, u, plain_digits);
  const auto pm = both.find(" \u00b1 ");
  return pm == std::string::npos ? both : both.substr(0, pm);
}

}  // namespace tl::ui
