// Exact potentials of a constant source and a constant normal dipole over one flat panel (Newman
// 1986).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "model/geometry/mesh.hpp"

namespace tl::model {

// A panel reduced to what the kernels need: its projected (flat) polygon, counter-clockwise
// about `normal` (so the normal points into the fluid), with the edge data computed once.
struct FlatPanel {
  std::array<Eigen::Vector3d, 4> vertex;  // the first `count` are used
  int count = 4;                          // 3 for a pole triangle, 4 for a quadrilateral
  Eigen::Vector3d centroid;
  Eigen::Vector3d normal;  // unit
  double area = 0.0;
  double radius = 0.0;  // largest centroid-to-vertex distance (the far-field criterion)
  // Per edge e (vertex e -> vertex e+1): unit in-plane outward normal and length.
  std::array<Eigen::Vector3d, 4> edge_normal;
  std::array<double, 4> edge_length{};
};

// The flat panel of a mesh panel: its corners projected onto the plane through its centroid
// normal to its normal (Appendix F, CENTER/QPLANE); a collapsed corner is dropped.
FlatPanel flat_panel(const Panel& panel);

// A flat panel from a polygon given counter-clockwise about the side the normal should face
// (3 or 4 vertices, assumed coplanar).
FlatPanel flat_panel(const std::array<Eigen::Vector3d, 4>& vertices, int count);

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
