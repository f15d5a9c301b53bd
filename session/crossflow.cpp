// The cross-flow load: planform area and centroid aft of separation, force along the cross-flow.
#include "session/crossflow.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "model/geometry/placement.hpp"

namespace tl::session {

Load6 crossflow_load_per_q(const model::Profile& profile, const Eigen::Vector3d& pivot,
                           double pitch, double drag_coefficient, double separation_station) {
  // Planform seen by the cross-flow (width 2b in y) aft of separation, by the midpoint rule on
  // a fine grid: the profile is smooth and this is a model of the rig, not a measurement.
  const int n = 2000;
  const double x0 = profile.x_begin() + separation_station * profile.length();
  const double dx = (profile.x_end() - x0) / n;
  double area = 0.0, moment = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = x0 + (i + 0.5) * dx;
    const double w = 2.0 * profile.semi_axis_y(x) * dx;
    area += w;
    moment += w * x;
  }
  Load6 out = Load6::Zero();
  if (area <= 0.0 || pitch == 0.0) return out;
  const double xc = moment / area;

  // The body axis, bow to stern, is R(θ)·x̂; the onset flow's component across it is
  // U sin θ (sin θ, 0, cos θ), so the drag per q is C_dc A sin θ |sin θ| (sin θ, 0, cos θ).
  const double s = std::sin(pitch), c = std::cos(pitch);
  const Eigen::Vector3d force =
      drag_coefficient * area * s * std::abs(s) * Eigen::Vector3d(s, 0.0, c);
  const Eigen::Vector3d at = model::pitched(Eigen::Vector3d(xc, 0.0, 0.0), pivot, pitch);
  out << force, (at - pivot).cross(force);
  return out;
}

}  // namespace tl::session
