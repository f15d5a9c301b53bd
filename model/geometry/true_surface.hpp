// The panels against the true surface: corners moved out so the panels straddle it, and the
// area of the surface each panel stands for.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "model/geometry/profile.hpp"

namespace tl::model {

// The corner grid of a body of revolution (or of elliptic sections) in the unpitched body frame:
// corner(k, l), k = 0..nx (stations, poles at both ends), l = 0..nt (l = nt repeats l = 0).
struct CornerGrid {
  int nt = 0, nx = 0;
  std::vector<Eigen::Vector3d> corner;  // (nx + 1) * (nt + 1), ring by ring
  Eigen::Vector3d& at(int k, int l) { return corner[static_cast<std::size_t>(k * (nt + 1) + l)]; }
  const Eigen::Vector3d& at(int k, int l) const {
    return corner[static_cast<std::size_t>(k * (nt + 1) + l)];
  }
};

// Flat panels with their corners on a convex surface lie inside it: each panel's centroid, where
// the BIEM collocates and integrates, is a sagitta ≈ (κ₁h₁² + κ₂h₂²)/8 below the surface, so
// the panelled body is thinner and farther from the wall than the true one. Cs near a wall is
// about seven times as sensitive to that depth as to the radius itself (docs/biem.md,
// "Where the error came from"), which made it the largest error of the method.
//
// This moves every corner outward along its mean panel normal by the mean depth of the panels
// around it (the pole corners along the axis), a few times over, so that the panel centroids
// land on the true surface (the profile's, sections (y/b)² + (z/a)² = 1) to a small fraction
// of the sagitta. The grid stays a mirror image of itself about y = 0 exactly (corner (k, nt −
// l) is set to the mirror of corner (k, l)) and depends on the profile and panel counts only,
// never on the placement. Returns the largest remaining |depth| over the panels, over the
// largest panel radius.
double offset_to_collocate_on_surface(const Profile& profile, CornerGrid& grid);

// The panels the panelizer uses: every corner halfway between its place on the surface
// (`on_surface`, the inscribed grid) and its place in `collocated` (after
// offset_to_collocate_on_surface), so that each flat panel straddles its patch, its centroid
// about as far inside the surface as its corners are outside. Why halfway: the BIEM's solve on
// flat panels errs by an amount linear in where the panels sit, and measured on the sphere near
// the wall against the image series (48 x 48, gap/D 0.1, the exact φ's gradient to 0.04 %) it
// was −0.84 % with the corners on the surface and +0.83 % with the centroids on it; halfway it
// is −0.04 %, and the L/D 6 spheroid near the wall, not used to choose, is then +0.06 % at
// 40 x 80 against the MFS (docs/biem.md, "Where the error came from").
void straddle_surface(const CornerGrid& on_surface, CornerGrid& collocated);

// The signed distance along the unit vector `n` from `p` to the true surface: t with p + t n on
// it (> 0 when p is inside), searched within |t| <= reach; 0 when the surface is not crossed.
double depth_below_surface(const Profile& profile, const Eigen::Vector3d& p,
                           const Eigen::Vector3d& n, double reach);

// The true surface under the quadrilateral (or pole triangle) with these corners on it: its
// area, its vector area ∬ n dS and its moment ∬ (r − about) × n dS.
struct SurfacePatch {
  double area = 0.0;
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// The bilinear patch through the corners is cut into m × m pieces whose corners are projected
// onto the surface in their section plane (x kept, (y, z) scaled onto the section ellipse); the
// pieces' areas, vector areas and moments are summed for m = 2 and 4 and Richardson-combined
// ((16 P₄ − P₂)/15), which leaves O(h⁴). A piece's vector area and moment are those of its two
// flat triangles, which depend only on its corners; neighbouring patches cut their common edge
// at the same points, so over a closed body the pieces close and the vector areas and the
// moments sum to zero to round-off, at every m: the pressure integral of a constant is then
// exactly zero (Panel::surface_vector, surface_moment).
SurfacePatch surface_patch(const Profile& profile, const std::array<Eigen::Vector3d, 4>& corners,
                           const Eigen::Vector3d& about);

}  // namespace tl::model
