// Added mass from the unit-motion potentials.
#include "model/biem/added_mass.hpp"

#include "model/biem/pressure_forces.hpp"

namespace tl::model {

Eigen::MatrixXd generalized_normals(const Mesh& mesh) {
  Eigen::MatrixXd n(mesh.size(), 6);
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panel(i);
    n.block<1, 3>(i, 0) = p.normal.transpose();
    n.block<1, 3>(i, 3) = (p.centroid - mesh.pivot()).cross(p.normal).transpose();
  }
  return n;
}

Matrix6 added_mass(const Mesh& mesh, const Eigen::MatrixXd& mode_potentials, double density) {
  // −ρ ∬ φ_i n_j dS: the kinetic energy of the fluid, −½ρ ∬ φ ∂φ/∂n dS with n into the fluid.
  const Matrix6 m = -density * mode_potentials.transpose() * surface_weights(mesh);
  return 0.5 * (m + m.transpose());
}

}  // namespace tl::model
