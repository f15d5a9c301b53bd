// Port–starboard symmetry of a mesh about y = 0, detected on its corners, and the even/odd split
// of the BIE system it allows (half the unknowns in each of two independent systems).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/geometry/mesh.hpp"

namespace tl::model {

// Which panel is which panel's mirror image in the plane y = 0. The even unknowns (φ_j' = φ_j)
// live on the representatives (one of each mirror pair, and every panel that is its own
// mirror); the odd unknowns (φ_j' = −φ_j) only on the representatives of true pairs, since an
// odd field vanishes on a panel that is its own mirror.
struct MirrorMap {
  std::vector<int> partner;       // partner[i]: the panel that is i's mirror image
  std::vector<int> even_of;       // even_of[i]: the even unknown of i's pair (0..even_count-1)
  std::vector<int> odd_of;        // odd_of[i]: the odd unknown of i's pair, −1 for self-mirrors
  std::vector<double> odd_sign;   // +1 on the representative, −1 on its partner, 0 self-mirror
  std::vector<int> even_panels;   // the representative panel of each even unknown
  std::vector<int> odd_panels;    // the representative panel of each odd unknown
};

// The map when every panel's mirror image is the panel (k, nt − 1 − l) of the same ring (the
// panelizer's layout, docs/architecture.md item 2), checked corner by corner to 1e-12 of the
// mesh's size; none for a mesh that is not symmetric (a yawed or unsymmetric body) or is laid
// out otherwise. Flow-independent: the right-hand sides are split, never assumed even or odd.
std::optional<MirrorMap> detect_mirror_symmetry(const Mesh& mesh);

// Columns of `full` (N x m, one value per panel) split into their even and odd parts,
// restricted to the representatives: even (even_count x m), odd (odd_count x m).
struct MirrorSplit {
  Eigen::MatrixXd even;
  Eigen::MatrixXd odd;
};
MirrorSplit split_even_odd(const MirrorMap& map, const Eigen::MatrixXd& full);

// The full N x m field from the even and odd solutions: x_i = even(even_of[i]) + sign_i odd(...).
Eigen::MatrixXd join_even_odd(const MirrorMap& map, const Eigen::MatrixXd& even,
                              const Eigen::MatrixXd& odd);

}  // namespace tl::model
