// One flat panel (Appendix F, CENTER) and how it is built from its four corners.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace tl::model {

// Corners are ordered so that (c[2]-c[0]) x (c[3]-c[1]) points out of the body into the fluid.
// At the poles a panel is a triangle: two of its corners coincide (the thesis collapses the
// pole edge).
struct Panel {
  std::array<Eigen::Vector3d, 4> corners;  // as meshed (not yet projected)
  Eigen::Vector3d centroid;                // area centroid of the projected panel
  Eigen::Vector3d normal;                  // unit, outward (into the fluid)
  Eigen::Vector3d t1;                      // unit, in the panel plane, along corner 0 -> 2
  Eigen::Vector3d t2;                      // normal x t1
  double area = 0.0;                       // of the projected (flat) panel
  // The true surface the panel stands for (the flat panel unless the mesher knows better,
  // panelizer.cpp): its area, its vector area ∬ n dS (outward) and its moment about the
  // centroid, ∬ (r − centroid) × n dS. The loads and the added mass integrate the pressure and
  // the potential over the vector area and the moment, whose sums over a closed body are zero,
  // so that a constant gives exactly no force and no moment (docs/biem.md).
  double surface_area = 0.0;                                 // m²
  Eigen::Vector3d surface_vector = Eigen::Vector3d::Zero();  // m²
  Eigen::Vector3d surface_moment = Eigen::Vector3d::Zero();  // m³
  bool triangle = false;                                     // two corners coincide
};

// Builds a Panel from corners ordered so that (c2 - c0) x (c3 - c1) points out of the body.
// As in CENTER: the normal is that of the diagonals; the corners are projected onto the plane
// through their average with that normal; t1 runs along the diagonal 0 -> 2, t2 = n x t1; the
// centroid and the area are those of the projected (flat) panel. Two coincident corners make a
// triangle. Throws tl::NumericalError for a degenerate panel (zero diagonal cross product).
Panel make_panel(const std::array<Eigen::Vector3d, 4>& corners);

// The corners projected onto the panel's plane (what the area and centroid refer to).
std::array<Eigen::Vector3d, 4> projected_corners(const Panel& panel);

}  // namespace tl::model
