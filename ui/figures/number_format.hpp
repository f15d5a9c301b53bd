// Numbers as a person reads them in tables: a value with its uncertainty to matching digits.
#pragma once

#include <string>

namespace tl::ui {

// "0.512 ± 0.012": u rounded to two significant digits, the value to the same decimal place
// (GUM 7.2.6). Without a usable u (0, negative, not finite) the value gets `plain_digits`
// significant digits. Non-finite values read "—".
std::string format_with_uncertainty(double value, double u, int plain_digits = 4);

// A value to the decimal place format_with_uncertainty would give it with uncertainty u (a
// prediction beside a measurement reads with the same digits); plain digits without a u.
std::string format_like(double value, double u, int plain_digits = 4);

// A value with `digits` significant digits ("—" when not finite).
std::string format_value(double value, int digits = 4);

}  // namespace tl::ui
