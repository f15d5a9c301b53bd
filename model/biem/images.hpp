// The method of images for the tunnel wall (thesis §2.4): a body panel mirrored in z = -h.
#pragma once

#include <Eigen/Core>

#include "model/biem/influence.hpp"

namespace tl::model {

// A point mirrored in the wall plane z = -h: z' = -2h - z.
Eigen::Vector3d mirror_point(const Eigen::Vector3d& p, double wall_height);

// The image of a panel in the wall z = -h. Its vertices are mirrored and their order reversed,
// so that its normal is the mirror image of the panel's normal. With the same source strength
// and the same dipole strength on the image, the pair's potential is even in the wall plane
// and its normal velocity there is zero: G(p, q) + G(p, q') is the Neumann Green function of
// the half-space, and ∂/∂n_q of G(p, q') is the dipole along the mirrored normal at q'.
FlatPanel mirror_panel(const FlatPanel& panel, double wall_height);

}  // namespace tl::model
