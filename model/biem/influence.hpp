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

// A panel's multipole moments about its area centroid, for the far field: the area (monopole)
// and the second moment J = ∬ s sᵀ dS (s = q − centroid; the first moment is zero about the
// centroid). J lies in the panel's plane (J n = 0).
struct PanelMultipole {
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;
  double area = 0.0;
  double radius = 0.0;
  Eigen::Matrix3d second_moment = Eigen::Matrix3d::Zero();
};
PanelMultipole panel_multipole(const FlatPanel& panel);

// The far-field expansion of influence() to second order (monopole + quadrupole; the dipole
// term vanishes about the centroid): with r = p − centroid, d = |r|, z = n·r,
//   source ≈ A/d + (3 rᵀJr − d² tr J) / (2 d⁵),
//   dipole = −n·∇_p source ≈ A z/d³ + (15/2) rᵀJr z/d⁷ − (3/2) tr J z/d⁵  (n·J = 0).
// The first neglected term is the octupole: the relative error falls like (radius/distance)³
// (test_influence.cpp). Used only beyond AssemblyOptions::far_field_ratio; the assembly evaluates
// the same formula a whole row at a time (FarFieldPanels, far_field.hpp; tested to agree).
Influence influence_far(const Eigen::Vector3d& p, const PanelMultipole& panel);

}  // namespace tl::model
