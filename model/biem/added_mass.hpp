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

// The weights of ∬ φ (n, (r − pivot) × n) dS over the true patches, N x 6, for φ given at each
// panel's foot on the true surface (Panel::surface_depth): on each patch, φ is the least-squares
// quadratic in the panel's plane coordinates (u, v) through the feet of its 3 x 3 neighbours
// (at a pole ring, the two rings beyond it), integrated against the patch's moments
// (Panel::surface_vector_moments, surface_moment_moments). Second order where the midpoint
// rule, φ constant over the patch (surface_weights), is first: on the 24 x 24 sphere the exact
// potential integrates to −0.02 % where the midpoint rule gives −0.47 % (docs/biem.md). A panel
// without moments, or a mesh of fewer than 3 x 3, keeps the midpoint rule. The quadratic fits a
// constant exactly, so each column still sums to zero over a closed body.
Eigen::MatrixXd potential_weights(const Mesh& mesh);

// m_ij = −ρ ∬ φ_i n_j dS, with φ_i the potential of unit motion i (∂φ_i/∂n = n_i, normal into
// the fluid), taken to the true surface from the centroid as φ_i + δ ∂φ_i/∂n (δ =
// Panel::surface_depth) and integrated with potential_weights(mesh). Kg for translations, kg·m
// for couplings, kg·m² for rotations, about mesh.pivot(). Symmetrized: the discrete matrix is
// symmetric only to discretization error.
Matrix6 added_mass(const Mesh& mesh, const Eigen::MatrixXd& mode_potentials, double density);

}  // namespace tl::model
