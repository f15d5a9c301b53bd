// Keeping a rigid body's own BIE blocks across placements, after checking the motion is rigid.
#include "model/biem/body_block.hpp"

#include <Eigen/Geometry>
#include <algorithm>

namespace tl::model {
namespace {

std::vector<Eigen::Vector3d> corners_of(const Mesh& mesh) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(4 * static_cast<std::size_t>(mesh.size()));
  for (const Panel& p : mesh.panels())
    for (const auto& c : p.corners) out.push_back(c);
  return out;
}

}  // namespace

double BodyBlockCache::bytes(long panels) {
  const double half = 0.5 * static_cast<double>(panels);
  return 4.0 * 8.0 * half * half;
}

bool BodyBlockCache::matches(const Mesh& mesh, const MirrorMap& map,
                             const AssemblyOptions& options) const {
  if (far_field_ratio_ != options.far_field_ratio || partner_ != map.partner) return false;
  const std::vector<Eigen::Vector3d> now = corners_of(mesh);
  if (now.size() != corners_.size() || now.empty()) return false;
  const auto m = static_cast<Eigen::Index>(now.size());
  Eigen::Matrix3Xd from(3, m), to(3, m);
  double size = 0.0;
  for (Eigen::Index k = 0; k < m; ++k) {
    from.col(k) = corners_[static_cast<std::size_t>(k)];
    to.col(k) = now[static_cast<std::size_t>(k)];
    size = std::max(size, to.col(k).lpNorm<Eigen::Infinity>());
  }
  // The best rotation and translation (Kabsch/Umeyama, no scaling), then every corner checked:
  // a rigid placement agrees to rounding; 1e-12 of the size is far below any effect at 1e-9.
  const Eigen::Matrix4d t = Eigen::umeyama(from, to, false);
  const Eigen::Matrix3Xd moved = (t.topLeftCorner<3, 3>() * from).colwise() + t.topRightCorner<3, 1>();
  return (moved - to).lpNorm<Eigen::Infinity>() <= 1e-12 * std::max(size, 1.0);
}

const MirroredBlocks& BodyBlockCache::blocks(const Mesh& mesh, const MirrorMap& map,
                                             const AssemblyOptions& options) {
  if (!corners_.empty() && matches(mesh, map, options)) {
    ++reuses_;
    return blocks_;
  }
  blocks_ = mirrored_blocks(mesh, WallImages(mesh), map, BlockPart::body, options);
  corners_ = corners_of(mesh);
  partner_ = map.partner;
  far_field_ratio_ = options.far_field_ratio;
  return blocks_;
}

}  // namespace tl::model
