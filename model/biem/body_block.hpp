// The body-on-body blocks of a rigid body's BIE system, kept across the cases of a sweep.
#pragma once

#include <vector>

#include "model/biem/bie_system.hpp"

namespace tl::model {

// A rigid body's influence on itself does not change when it is placed (docs/architecture.md,
// model/ item 3): the blocks made for one mesh serve every mesh that is a rigid motion of it
// (corner by corner, after the best rotation and translation, to 1e-12 of its size) with the
// same mirror map and far-field ratio. Any other mesh (another panel count, a mesher whose mesh
// depends on the gap) gets its own blocks, which then replace the kept ones: never wrong, only
// not sped up. Not thread-safe: one sweep at a time.
class BodyBlockCache {
 public:
  // The body's own mirrored blocks for this mesh: the kept ones, or new ones (then kept).
  const MirroredBlocks& blocks(const Mesh& mesh, const MirrorMap& map,
                               const AssemblyOptions& options);
  int reuses() const { return reuses_; }  // how many calls were served by the kept blocks

  // The memory the kept blocks take for `panels` panels: four (N/2)² matrices, bytes.
  static double bytes(long panels);

 private:
  bool matches(const Mesh& mesh, const MirrorMap& map, const AssemblyOptions& options) const;

  std::vector<Eigen::Vector3d> corners_;
  std::vector<int> partner_;
  double far_field_ratio_ = -1.0;
  MirroredBlocks blocks_;
  int reuses_ = 0;
};

}  // namespace tl::model
