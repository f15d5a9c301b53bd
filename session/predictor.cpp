// Placing the vehicle at a gap and pitch, panelling it and solving the BIEM problem.
#include "session/predictor.hpp"

#include <cmath>

#include "common/coefficients.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/placement.hpp"
#include "model/prediction/discretization_error.hpp"
#include "model/prediction/prediction.hpp"

namespace tl::session {

Predictor::Predictor(model::Vehicle vehicle, int nt, int nx)
    : vehicle_([&] {
        if (nt > 0) vehicle.nt = nt;
        if (nx > 0) vehicle.nx = nx;
        model::validate(vehicle);
        return vehicle;
      }()),
      profile_(vehicle_),
      meshes_(vehicle_, profile_) {}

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

namespace {

// Coefficients do not depend on U or ρ; solve at the file's values (or 1 m/s, 1000 kg/m³).
model::Flow session_flow(const model::Vehicle& vehicle) {
  model::Flow flow;
  flow.velocity = Eigen::Vector3d(vehicle.speed().value_or(1.0), 0.0, 0.0);
  flow.density = vehicle.density.value_or(1000.0);
  return flow;
}

double error_or_nan(const model::ErrorEstimate& e) {
  return e.error.value_or(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace

model::MeshForCount Predictor::meshes_at(double gap_over_d, double pitch) const {
  model::Placement at;
  at.gap_over_d = gap_over_d;
  at.pitch = pitch;
  return [this, at](model::PanelCount c) { return meshes_(c, at); };
}

model::AccuracyChoice Predictor::mesh_for_accuracy(double accuracy, double gap_over_d, double pitch,
                                                   const model::AccuracySource& where) const {
  model::PredictOptions options;
  options.reference = reference();
  return model::predict_to_accuracy(meshes_at(gap_over_d, pitch), {vehicle_.nt, vehicle_.nx},
                                    accuracy, session_flow(vehicle_), options, where);
}

void Predictor::check(double gap_over_d, double pitch) const {
  model::PredictOptions options;
  options.reference = reference();
  model::check_input(meshes_at(gap_over_d, pitch)({vehicle_.nt, vehicle_.nx}),
                     session_flow(vehicle_), options);
}

PredictedLoads Predictor::predict(double gap_over_d, double pitch,
                                  model::NestedBodyBlocks* kept,
                                  const model::ErrorEstimateOptions& estimate) const {
  const model::Flow flow = session_flow(vehicle_);
  const double U = flow.velocity.norm();
  model::PredictOptions options;
  options.reference = reference();
  const model::MeshForCount mesh_for = meshes_at(gap_over_d, pitch);
  const model::PredictionWithError estimated =
      model::predict_with_error(mesh_for, {vehicle_.nt, vehicle_.nx}, flow, options, estimate, kept);
  const model::Prediction& p = estimated.finest;
  const model::Mesh mesh = mesh_for({vehicle_.nt, vehicle_.nx});

  PredictedLoads out;
  out.error = {error_or_nan(estimated.cs), error_or_nan(estimated.cx),
               std::numeric_limits<double>::quiet_NaN(), error_or_nan(estimated.cz),
               error_or_nan(estimated.cm)};
  out.error_method = estimated.method;
  if (!estimated.cs.why.empty()) {
    out.error_method.append(": ");
    out.error_method.append(estimated.cs.why);
  }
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
