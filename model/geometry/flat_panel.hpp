// A panel as the influence kernels see it: its projected polygon with the edge data they use.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "model/geometry/panel_frame.hpp"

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

}  // namespace tl::model
