// Mirror images of panels in the tunnel wall.
#include "model/biem/images.hpp"

namespace tl::model {

Eigen::Vector3d mirror_point(const Eigen::Vector3d& p, double wall_height) {
  return {p.x(), p.y(), -2.0 * wall_height - p.z()};
}

FlatPanel mirror_panel(const FlatPanel& panel, double wall_height) {
  // A mirror reverses handedness: mirrored vertices in reversed order are counter-clockwise
  // about the mirrored normal.
  std::array<Eigen::Vector3d, 4> v;
  for (int i = 0; i < panel.count; ++i)
    v[i] = mirror_point(panel.vertex[panel.count - 1 - i], wall_height);
  for (int i = panel.count; i < 4; ++i) v[i] = v[panel.count - 1];
  return flat_panel(v, panel.count);
}

WallImages::WallImages(const Mesh& mesh) : wall_height_(mesh.wall_height()) {
  if (!wall_height_) return;
  panels_.reserve(mesh.flat_panels().size());
  for (const FlatPanel& f : mesh.flat_panels()) panels_.push_back(mirror_panel(f, *wall_height_));
}

}  // namespace tl::model
