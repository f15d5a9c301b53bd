// Placing the body in the tunnel: pitch about the pivot, the wall height, the smallest gap.
#pragma once

#include <Eigen/Core>

#include "model/geometry/profile.hpp"

namespace tl::model {

// The rotation that pitches the body by `pitch` radians about +y (bow up for pitch > 0).
Eigen::Matrix3d pitch_rotation(double pitch);

// A body point (unpitched tunnel axes) moved to its pitched place about `pivot`.
Eigen::Vector3d pitched(const Eigen::Vector3d& p, const Eigen::Vector3d& pivot, double pitch);

// The lowest z of the actual pitched surface (the spline or analytic surface, not only the
// panel corners): min over x of pz - (x - px) sin(pitch) - (a(x) + pz) cos(pitch),
// found by dense sampling and golden-section refinement. Also the station where it occurs.
struct LowestPoint {
  double z = 0.0;       // m
  double x_body = 0.0;  // station (unpitched x) of the lowest point
};
LowestPoint lowest_point(const Profile& profile, const Eigen::Vector3d& pivot, double pitch);

// The wall height h that leaves the smallest gap (surface to wall) equal to gap_over_d * D.
double wall_height_for_gap(const Profile& profile, const Eigen::Vector3d& pivot, double pitch,
                           double gap_over_d);

// The h to use: placement.wall_height, or the one that gives placement.gap_over_d, or none.
// Throws tl::InputError (field "height"/"gap_over_d") when both are given or when the body
// would touch or cross the wall, stating the smallest gap.
std::optional<double> resolve_wall_height(const Vehicle& vehicle, const Profile& profile);

}  // namespace tl::model
