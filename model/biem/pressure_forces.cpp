// Bernoulli pressure coefficients and the pressure integration over the panels.
#include "model/biem/pressure_forces.hpp"

#include "common/coefficients.hpp"

namespace tl::model {

Eigen::MatrixXd surface_weights(const Mesh& mesh) {
  Eigen::MatrixXd w(mesh.size(), 6);
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panel(i);
    w.block<1, 3>(i, 0) = p.surface_vector.transpose();
    w.block<1, 3>(i, 3) =
        ((p.centroid - mesh.pivot()).cross(p.surface_vector) + p.surface_moment).transpose();
  }
  return w;
}

PressureLoads pressure_loads(const Mesh& mesh, const std::vector<Eigen::Vector3d>& velocity,
                             double speed, double density) {
  const int n = mesh.size();
  PressureLoads out;
  out.cp.resize(n);
  for (int i = 0; i < n; ++i) out.cp(i) = 1.0 - velocity[i].squaredNorm() / (speed * speed);
  // −∬ p n dS with p − p∞ = ½ρU² Cp constant over each patch: the weights close over the body,
  // so p∞, or any constant, adds nothing.
  const Eigen::VectorXd load =
      -dynamic_pressure(density, speed) * surface_weights(mesh).transpose() * out.cp;
  out.force = load.head<3>();
  out.moment = load.tail<3>();
  return out;
}

}  // namespace tl::model
