// Assembling calibration::PointInput from a run's settings and one measured point.
#include "session/point_reduction.hpp"

#include "calibration/dynamometer.hpp"

namespace tl::session {

double speed_sigma(const ReductionBasis& basis, double speed_mps, double rpm) {
  if (rpm > 0 && basis.tunnel) return basis.tunnel->line.speed_sigma(rpm, basis.tunnel->rpm_sigma);
  if (basis.settings.speed_sigma_relative) return *basis.settings.speed_sigma_relative * speed_mps;
  return basis.settings.speed_sigma_mps;
}

calibration::PointInput point_input(const ReductionBasis& basis, const PointMeasurement& m,
                                    double rho) {
  const ReductionSettings& s = basis.settings;
  calibration::PointInput in;
  in.volts = m.now.mean;
  in.volts_sem = m.now.sem;
  in.zero_volts = m.zero.mean;
  in.zero_sem = m.zero.sem;
  in.balance = basis.balance;
  in.manometer.fluid_density = s.manometer_fluid_density_kgm3;
  in.manometer.height_unit = basis.manometer_unit_m;
  in.h = m.h;
  in.h0 = m.h0;
  in.sigma_h = in.sigma_h0 = basis.manometer_sigma;
  in.shaft_radius = s.shaft_radius_m;
  in.speed = {m.speed_mps, speed_sigma(basis, m.speed_mps, m.rpm)};
  in.deflection = basis.deflection;
  in.frame = calibration::DynamometerFrame::behind_wall(m.height_m, s.dynamometer_depth_m,
                                                        s.dynamometer_rotation,
                                                        s.dynamometer_offset_m);
  in.pivot = s.pivot_m;
  in.rho = rho;
  in.area = basis.area_m2;
  in.length = basis.length_m;
  in.gap_over_d = m.gap_over_d;
  in.pitch = m.pitch_rad;
  in.type_b = s.uncertainty;
  in.seconds_since_zero = m.seconds_since_zero;
  if (m.closing_zero) {
    const calibration::ZeroLine line = calibration::zero_between(
        {m.zero.mean, m.zero.sem}, {m.closing_zero->mean, m.closing_zero->sem},
        m.seconds_since_zero, m.closing_seconds, s.uncertainty.zero_drift_v_per_s);
    in.zero_volts = line.volts;
    in.zero_sem = line.sem;
    in.zero_departure_bound = line.departure_bound;
  }
  return in;
}

}  // namespace tl::session
