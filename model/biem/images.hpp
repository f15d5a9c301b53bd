// The method of images for the tunnel wall (thesis §2.4): a body panel mirrored in z = -h, and a
// mesh's images made once per wall height.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/geometry/flat_panel.hpp"
#include "model/geometry/mesh.hpp"

namespace tl::model {

// A point mirrored in the wall plane z = -h: z' = -2h - z.
Eigen::Vector3d mirror_point(const Eigen::Vector3d& p, double wall_height);

// The image of a panel in the wall z = -h. Its vertices are mirrored and their order reversed,
// so that its normal is the mirror image of the panel's normal. With the same source strength
// and the same dipole strength on the image, the pair's potential is even in the wall plane
// and its normal velocity there is zero: G(p, q) + G(p, q') is the Neumann Green function of
// the half-space, and ∂/∂n_q of G(p, q') is the dipole along the mirrored normal at q'.
FlatPanel mirror_panel(const FlatPanel& panel, double wall_height);

// The images of every flat panel of a mesh in its wall, mirrored once and then shared by the
// assembly and every field-point evaluation of the same solve. Immutable; empty when the mesh
// has no wall.
class WallImages {
 public:
  explicit WallImages(const Mesh& mesh);

  bool empty() const { return panels_.empty(); }
  const std::optional<double>& wall_height() const { return wall_height_; }
  // panels()[j] is the image of mesh.flat_panels()[j].
  const std::vector<FlatPanel>& panels() const { return panels_; }

 private:
  std::optional<double> wall_height_;
  std::vector<FlatPanel> panels_;
};

}  // namespace tl::model
