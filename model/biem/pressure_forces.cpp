// Bernoulli pressure coefficients and the pressure integration over the panels.
#include "model/biem/pressure_forces.hpp"
#include "common/coefficients.hpp"

namespace tl::model {

PressureLoads pressure_loads(const Mesh& mesh, const std::vector<Eigen::Vector3d>& velocity,
                             double speed, double density) {
  const int n = mesh.size();
  PressureLoads out;
  out.cp.resize(n);
  out.force.setZero();
  out.moment.setZero();
  const double q = dynamic_pressure(density, speed);
  for (int i = 0; i < n; ++i) {
    const Panel& p = mesh.panel(i);
    out.cp(i) = 1.0 - velocity[i].squaredNorm() / (speed * speed);
    // −∬ p n dS with p − p∞ = ½ρU² Cp constant over the patch: the patch's vector area and
    // moment close over the body (true_surface.hpp), so p∞, or any constant, adds nothing.
    const double pressure = q * out.cp(i);
    out.force -= pressure * p.surface_vector;
    out.moment -= pressure * ((p.centroid - mesh.pivot()).cross(p.surface_vector) + p.surface_moment);
  }
  return out;
}

}  // namespace tl::model
