// Pressure from Bernoulli and its integration into a force and a moment (thesis §3.5, Appendix C).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/geometry/mesh.hpp"

namespace tl::model {

struct PressureLoads {
  Eigen::VectorXd cp;  // per panel, 1 − |V|²/U²
  // p = ½ρU² Cp constant on each panel, integrated over the true patch it stands for
  // (Panel::surface_vector a = ∬ n dS and surface_moment m = ∬ (r − c) × n dS):
  Eigen::Vector3d force;   // N: F = −Σ p a
  Eigen::Vector3d moment;  // N·m about mesh.pivot(): M = −Σ p ((c − pivot) × a + m)
};

// The generalized normals integrated over each panel's true patch, N x 6: (a, (c − pivot) × a
// + m), the weights of ∬ f n dS and ∬ f (r − pivot) × n dS for f constant on each panel. Each
// column sums to zero over a closed body (true_surface.hpp), so a constant integrates to zero.
Eigen::MatrixXd surface_weights(const Mesh& mesh);

PressureLoads pressure_loads(const Mesh& mesh, const std::vector<Eigen::Vector3d>& velocity,
                             double speed, double density);

}  // namespace tl::model
