// Building a mesh: its panels kept as given, the kernels' flat panels derived once.
#include "model/geometry/mesh.hpp"

#include <utility>

namespace tl::model {

Mesh::Mesh(int nt, int nx, std::vector<Panel> panels, const Eigen::Vector3d& pivot,
           std::optional<double> wall_height)
    : nt_(nt), nx_(nx), panels_(std::move(panels)), pivot_(pivot), wall_height_(wall_height) {
  flat_panels_.reserve(panels_.size());
  for (const Panel& p : panels_) flat_panels_.push_back(flat_panel(p));
}

}  // namespace tl::model
