// One flat panel from its four corners (Appendix F, CENTER): normal, projection, centroid, frame.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "model/geometry/mesh.hpp"

namespace tl::model {

// Builds a Panel from corners ordered so that (c2 - c0) x (c3 - c1) points out of the body.
// As in CENTER: the normal is that of the diagonals; the corners are projected onto the plane
// through their average with that normal; t1 runs along the diagonal 0 -> 2, t2 = n x t1; the
// centroid and the area are those of the projected (flat) panel. Two coincident corners make a
// triangle. Throws tl::NumericalError for a degenerate panel (zero diagonal cross product).
Panel make_panel(const std::array<Eigen::Vector3d, 4>& corners);

// The corners projected onto the panel's plane (what the area and centroid refer to).
std::array<Eigen::Vector3d, 4> projected_corners(const Panel& panel);

}  // namespace tl::model
