// Building a mesh: its panels kept as given, the kernels' flat panels derived once.
#include "model/geometry/mesh.hpp"

#include <utility>

namespace tl::model {

Mesh::Mesh(int nt, int nx, std::vector<Panel> panels, const Eigen::Vector3d& pivot,
           std::optional<double> wall_height)
    : nt_(nt), nx_(nx), panels_(std::move(panels)), pivot_(pivot), wall_height_(wall_height) {
  flat_panels_.reserve(panels_.size());
  for (Panel& p : panels_) {
    // A panel built without a surface area (by hand, not by make_panel) stands for its own
    // flat area, rather than for nothing: the loads and the added mass integrate over it.
    if (!(p.surface_area > 0.0)) p.surface_area = p.area;
    if (p.surface_vector.isZero(0.0)) p.surface_vector = p.surface_area * p.normal;
    flat_panels_.push_back(flat_panel(p));
  }
}

}  // namespace tl::model
