// The water tunnel's speed from its pump RPM: the tunnel's calibration line and its uncertainty.
#pragma once

#include <cmath>

namespace tl {

// U = k·RPM + U0 (TORDATA recorded the RPM; the speed came from the tunnel's calibration). The
// mock tunnel simulates its water speed with it; a session converts recorded RPMs with it.
struct TunnelSpeedCalibration {
  double k = 0.0;        // m/s per rev/min
  double u0 = 0.0;       // m/s
  double sigma_k = 0.0;  // standard uncertainties of the calibration itself
  double sigma_u0 = 0.0;

  double speed(double rpm) const { return k * rpm + u0; }
  // σ_U from σ_rpm and the calibration's own uncertainties (independent).
  double speed_sigma(double rpm, double sigma_rpm) const {
    return std::sqrt(k * k * sigma_rpm * sigma_rpm + rpm * rpm * sigma_k * sigma_k +
                     sigma_u0 * sigma_u0);
  }
};

}  // namespace tl
