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
    const double v2 = velocity[i].squaredNorm() / (speed * speed);
    out.cp(i) = 1.0 - v2;
    // p − p∞ = ½ρU² Cp, and the constant part of Cp integrates to exactly zero over the true
    // closed surface, so only −½ρ|V|² is summed: over the panels' surface areas the discrete
    // Σ n A is zero only to discretization error, and would otherwise add a spurious force.
    const Eigen::Vector3d df = q * v2 * p.surface_area * p.normal;
    out.force += df;
    out.moment += (p.centroid - mesh.pivot()).cross(df);
  }
  return out;
}

}  // namespace tl::model
