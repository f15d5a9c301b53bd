// Exact potentials of a constant source and a constant normal dipole over one flat panel (Newman
// 1986).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/geometry/flat_panel.hpp"

namespace tl::model {

// Potentials at a field point p of unit-strength constant distributions over the panel:
//   source = ∬ 1/R dS, dipole = ∬ ∂(1/R)/∂n_q dS = ∬ (p - q)·n / R³ dS  (R = |p - q|).
// `dipole` is the solid angle the panel subtends at p, positive on the side the normal points
// to; it is 0 for p in the panel's plane (the principal value on the panel itself).
struct Influence {
  double source = 0.0;
  double dipole = 0.0;
};
Influence influence(const Eigen::Vector3d& p, const FlatPanel& panel);

// The gradients of the same two potentials with respect to the field point p (the velocity
// they induce, up to the strength). Singular on the panel's edges; not for points on the panel.
struct InfluenceGradient {
  Eigen::Vector3d source = Eigen::Vector3d::Zero();
  Eigen::Vector3d dipole = Eigen::Vector3d::Zero();
};
InfluenceGradient influence_gradient(const Eigen::Vector3d& p, const FlatPanel& panel);

// The far-field (point source and point dipole at the centroid) approximation of influence(),
// whose relative error falls like (radius / distance)²; used only beyond far_field_ratio.
Influence influence_far(const Eigen::Vector3d& p, const FlatPanel& panel);

}  // namespace tl::model
