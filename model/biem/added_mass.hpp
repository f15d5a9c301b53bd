// The 6x6 added-mass matrix from the six unit-motion potentials (same influence matrix).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/load.hpp"
#include "model/geometry/mesh.hpp"

namespace tl::model {

// The generalized normals (n, (r − pivot) × n) of every panel, N x 6: the normal velocity of
// the body surface for a unit velocity in each of surge, sway, heave, roll, pitch, yaw.
Eigen::MatrixXd generalized_normals(const Mesh& mesh);

// m_ij = −ρ Σ_k φ_i,k w_j,k, with φ_i the potential of unit motion i (∂φ_i/∂n = n_i, normal
// into the fluid) and w = surface_weights(mesh) (pressure_forces.hpp). Kg for translations, kg·m
// for couplings, kg·m² for rotations, about mesh.pivot(). Symmetrized: the discrete matrix is
// symmetric only to discretization error.
Matrix6 added_mass(const Mesh& mesh, const Eigen::MatrixXd& mode_potentials, double density);

}  // namespace tl::model
