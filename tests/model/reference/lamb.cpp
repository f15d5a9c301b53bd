// Lamb's spheroid coefficients and the Munk moment from their closed forms.
#include "tests/model/reference/lamb.hpp"

#include <cmath>
#include <numbers>

namespace tl::model::reference {

Lamb lamb_coefficients(double a, double b) {
  const double e = std::sqrt(1.0 - (b * b) / (a * a));
  const double log_term = std::log((1.0 + e) / (1.0 - e));
  const double alpha0 = 2.0 * (1.0 - e * e) / (e * e * e) * (0.5 * log_term - e);
  const double beta0 = 1.0 / (e * e) - (1.0 - e * e) / (2.0 * e * e * e) * log_term;
  const double e2 = e * e;
  const double k_rot =
      e2 * e2 * (beta0 - alpha0) / ((2.0 - e2) * (2.0 * e2 - (2.0 - e2) * (beta0 - alpha0)));
  return {alpha0 / (2.0 - alpha0), beta0 / (2.0 - beta0), k_rot};
}

double munk_moment(double a, double b, double pitch, double speed, double density) {
  const Lamb k = lamb_coefficients(a, b);
  const double volume = 4.0 / 3.0 * std::numbers::pi * a * b * b;
  return 0.5 * density * speed * speed * volume * (k.k2 - k.k1) * std::sin(2.0 * pitch);
}

}  // namespace tl::model::reference
