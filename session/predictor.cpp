// Placing the vehicle at a gap and pitch, panelling it and solving the BIEM problem.
#include "session/predictor.hpp"

#include <cmath>

#include "common/coefficients.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/placement.hpp"
#include "model/prediction/prediction.hpp"

namespace tl::session {

Predictor::Predictor(model::Vehicle vehicle, int nt, int nx)
    : vehicle_([&] {
        if (nt > 0) vehicle.nt = nt;
        if (nx > 0) vehicle.nx = nx;
        model::validate(vehicle);
        return vehicle;
      }()),
      profile_(vehicle_) {}

std::vector<double> prediction_curve_gaps(double lo, double hi, int n) {
  std::vector<double> gaps;
  if (n <= 0 || !(lo > 0) || !(lo < hi)) return gaps;
  const double ratio = std::log(hi / lo);
  for (int k = 1; k <= n; ++k) gaps.push_back(lo * std::exp(ratio * k / (n + 1)));
  return gaps;
}

model::Reference Predictor::reference() const {
  return {profile_.frontal_area(), profile_.length()};
}

double Predictor::wall_height(double gap_over_d, double pitch) const {
  return model::wall_height_for_gap(profile_, vehicle_.pivot, pitch, gap_over_d);
}

double Predictor::gap_over_d(double h, double pitch) const {
  // The smallest gap is linear in h: h − wall_height(0) above the wall, over D.
  return (h - wall_height(0.0, pitch)) / profile_.max_diameter();
}

Load6 Predictor::per_q_from(const model::Coefficients& c) const {
  const auto ref = reference();
  return load_per_q(c, ref.frontal_area, ref.length);
}

PredictedLoads Predictor::predict(double gap_over_d, double pitch) const {
  model::Vehicle placed = vehicle_;
  placed.placement = {};
  placed.placement.gap_over_d = gap_over_d;
  placed.placement.pitch = pitch;
  const model::Mesh mesh = model::panelize(placed, profile_);

  // Coefficients do not depend on U or ρ; solve at the file's values (or 1 m/s, 1000 kg/m³).
  model::Flow flow;
  const double U = vehicle_.speed().value_or(1.0);
  flow.velocity = Eigen::Vector3d(U, 0.0, 0.0);
  flow.density = vehicle_.density.value_or(1000.0);
  model::PredictOptions options;
  options.reference = reference();
  const model::Prediction p = model::predict(mesh, flow, options);

  PredictedLoads out;
  out.gap_over_d = gap_over_d;
  out.pitch = pitch;
  out.wall_height = *mesh.wall_height();
  out.coefficients = p.coefficients;
  const double q = dynamic_pressure(flow.density, U);
  out.per_q << p.force / q, p.moment / q;
  out.added_mass = p.added_mass;
  out.residual = p.residual;
  out.assemble_s = p.timing.assemble;
  out.solve_s = p.timing.solve;
  out.post_s = p.timing.post;
  out.panels_nt = vehicle_.nt;
  out.panels_nx = vehicle_.nx;
  return out;
}

}  // namespace tl::session
