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
    // p − p∞ = ½ρU² Cp; the constant p∞ adds nothing over a closed surface.
    const Eigen::Vector3d df = -q * out.cp(i) * p.area * p.normal;
    out.force += df;
    out.moment += (p.centroid - mesh.pivot()).cross(df);
  }
  return out;
}

}  // namespace tl::model
