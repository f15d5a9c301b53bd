// The far-field expansion of a whole set of panels at one field point, as one vectorized loop.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/geometry/flat_panel.hpp"

namespace tl::model {

// The panels' multipole data (PanelMultipole) as a structure of arrays, built once per set of
// panels (a mesh's, or its WallImages'), so that the kernel over all of them at one field point
// is a branch-free loop the compiler vectorizes.
class FarFieldPanels {
 public:
  FarFieldPanels() = default;  // no panels
  // `ratio`: a pair is near when the field point is within `ratio` panel radii of the centroid.
  FarFieldPanels(const std::vector<FlatPanel>& panels, double ratio);

  int size() const { return static_cast<int>(cx_.size()); }

  // source[j] and dipole[j] for every panel j: influence_far(p, panel_multipole(panel j)) to
  // rounding (the same formula, in another order of operations). Every j, near or not: the
  // caller replaces the near ones (near()), whose values here are meaningless (infinite
  // at the panel's own centroid).
  // margin[j] = d² − (ratio · radius_j)²: ≤ 0 exactly where near(p, j) holds (the same
  // arithmetic), so that the caller finds the near pairs in one pass over one array.
  void row(const Eigen::Vector3d& p, double* source, double* dipole, double* margin) const;

  // Whether the pair (p, panel j) is near (the exact kernel's), the one test every caller uses.
  bool near(const Eigen::Vector3d& p, int j) const {
    const double x = p.x() - cx_[j], y = p.y() - cy_[j], z = p.z() - cz_[j];
    return x * x + y * y + z * z <= near_distance2_[j];
  }

 private:
  std::vector<double> cx_, cy_, cz_;                  // area centroid
  std::vector<double> nx_, ny_, nz_;                  // unit normal
  std::vector<double> area_, trace_;                  // monopole; trace of the second moment
  std::vector<double> jxx_, jxy_, jxz_, jyy_, jyz_, jzz_;  // the second moment J
  std::vector<double> near_distance2_;                // (ratio · radius)²
};

}  // namespace tl::model
