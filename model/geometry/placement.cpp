// Pitch about the pivot, the lowest point of the pitched surface, and the wall height from gap/D.
#include "model/geometry/placement.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace tl::model {

Eigen::Matrix3d pitch_rotation(double pitch) {
  // About +y by +pitch: x' = x cos + z sin, z' = -x sin + z cos, so a bow (x < pivot) goes up.
  return Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Vector3d pitched(const Eigen::Vector3d& p, const Eigen::Vector3d& pivot, double pitch) {
  return pivot + pitch_rotation(pitch) * (p - pivot);
}

LowestPoint lowest_point(const Profile& profile, const Eigen::Vector3d& pivot, double pitch) {
  const double s = std::sin(pitch), c = std::cos(pitch);
  // The lowest point of the section at station x lies at its bottom (z = -a) because
  // |pitch| < 90 degrees; after the rotation its height is this.
  auto z_of = [&](double x) {
    return pivot.z() - (x - pivot.x()) * s - (profile.semi_axis_z(x) + pivot.z()) * c;
  };
  const double x0 = profile.x_begin(), x1 = profile.x_end();
  // Dense sampling finds the basin (the outline has at most a few bumps between offsets); a
  // golden-section search then refines it to rounding.
  constexpr int kSamples = 4000;
  int best = 0;
  double zbest = z_of(x0);
  for (int i = 1; i <= kSamples; ++i) {
    const double z = z_of(x0 + (x1 - x0) * i / kSamples);
    if (z < zbest) {
      zbest = z;
      best = i;
    }
  }
  double a = x0 + (x1 - x0) * std::max(best - 1, 0) / kSamples;
  double b = x0 + (x1 - x0) * std::min(best + 1, kSamples) / kSamples;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double xa = b - g * (b - a), xb = a + g * (b - a);
  double za = z_of(xa), zb = z_of(xb);
  for (int it = 0; it < 100 && b - a > 1e-12 * (x1 - x0); ++it) {
    if (za < zb) {
      b = xb;
      xb = xa;
      zb = za;
      xa = b - g * (b - a);
      za = z_of(xa);
    } else {
      a = xa;
      xa = xb;
      za = zb;
      xb = a + g * (b - a);
      zb = z_of(xb);
    }
  }
  LowestPoint out{zbest, x0 + (x1 - x0) * best / kSamples};
  for (double x : {xa, xb}) {
    const double z = z_of(x);
    if (z < out.z) out = {z, x};
  }
  return out;
}

double wall_height_for_gap(const Profile& profile, const Eigen::Vector3d& pivot, double pitch,
                           double gap_over_d) {
  // gap = h + z_lowest, so h = gap - z_lowest.
  return gap_over_d * profile.max_diameter() - lowest_point(profile, pivot, pitch).z;
}

std::optional<double> resolve_wall_height(const Vehicle& vehicle, const Profile& profile) {
  const Placement& p = vehicle.placement;
  if (p.wall_height && p.gap_over_d) {
    throw InputError(vehicle.source, 0, "height", "give either the wall height or gap/D, not both");
  }
  std::optional<double> h = p.wall_height;
  if (p.gap_over_d) {
    if (!(*p.gap_over_d > 0.0) || !std::isfinite(*p.gap_over_d)) {
      throw InputError(vehicle.source, 0, "gap_over_d",
                       "must be a positive finite number, got " + short_number(*p.gap_over_d));
    }
    h = wall_height_for_gap(profile, vehicle.pivot, p.pitch, *p.gap_over_d);
  }
  if (h) {
    const double gap = *h + lowest_point(profile, vehicle.pivot, p.pitch).z;
    if (!(gap > 0.0)) {
      const double u = vehicle.unit_to_m;
      throw InputError(vehicle.source, 0, "height",
                       "the body " + std::string(gap == 0.0 ? "touches" : "crosses") +
                           " the wall: its smallest gap is " + short_number(gap / u) + " " +
                           vehicle.length_unit + " (wall height " + short_number(*h / u) + " " +
                           vehicle.length_unit + ", pitch " +
                           short_number(p.pitch * 180 / std::numbers::pi) +
                           " degrees); raise the height or reduce the pitch");
    }
  }
  return h;
}

}  // namespace tl::model
