// Shared helpers of the geometry tests: vehicles built in code, their figures, section polygons,
// orientation checks, slopes.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panel_frame.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/placement.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model::testing {

inline Vehicle spheroid(double length, double diameter, int nt, int nx) {
  Vehicle v;
  v.name = "spheroid";
  v.shape = Spheroid{length, diameter};
  v.pivot = Eigen::Vector3d(length / 2, 0, 0);
  v.nt = nt;
  v.nx = nx;
  return v;
}

inline Vehicle capped_cylinder(double length, double diameter, int nt, int nx) {
  Vehicle v = spheroid(length, diameter, nt, nx);
  v.shape = CappedCylinder{length, diameter};
  return v;
}

// The figures of the vehicle's own mesh.
inline MeshSummary summary_of(const Vehicle& v) {
  const Profile p(v);
  return summarize(v, p, panelize(v, p));
}

// The section of a/b = ratio with a = 1 at the corners' angles.
struct Section2d {
  double a = 1.0, b = 1.0;
  Eigen::Vector2d at(double phi) const { return {b * std::sin(phi), a * std::cos(phi)}; }
};

// The polygon's area over the ellipse's (corners run clockwise seen from +x: y from +z).
inline double area_ratio(double ratio, const std::vector<double>& phi) {
  const Section2d e{1.0, 1.0 / ratio};
  double twice = 0;
  for (std::size_t l = 0; l + 1 < phi.size(); ++l) {
    const Eigen::Vector2d p = e.at(phi[l]), q = e.at(phi[l + 1]);
    twice += q.x() * p.y() - p.x() * q.y();
  }
  return 0.5 * twice / (std::numbers::pi * e.a * e.b);
}

// Least-squares slope of log(y) against log(x): the convergence order when y is an error.
inline double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// True when the projected corners run counter-clockwise about the normal at every distinct
// corner: the panel is convex, not folded over, and its normal agrees with its corner order.
inline bool convex_and_consistent(const Panel& p) {
  const auto q = projected_corners(p);
  std::vector<Eigen::Vector3d> v;
  for (int i = 0; i < 4; ++i) {
    if (v.empty() || (q[i] - v.back()).norm() > 1e-12) v.push_back(q[i]);
  }
  if (v.size() > 1 && (v.front() - v.back()).norm() <= 1e-12) v.pop_back();
  if (v.size() < 3) return false;
  const int n = static_cast<int>(v.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d a = v[(i + 1) % n] - v[i];
    const Eigen::Vector3d b = v[(i + n - 1) % n] - v[i];
    if (!(a.cross(b).dot(p.normal) > 0.0)) return false;
  }
  return true;
}

// The panel centroid and normal taken back to the unpitched body axes.
inline void unpitch(const Panel& p, const Vehicle& v, Eigen::Vector3d& c, Eigen::Vector3d& n) {
  const Eigen::Matrix3d R = pitch_rotation(v.placement.pitch);
  c = v.pivot + R.transpose() * (p.centroid - v.pivot);
  n = R.transpose() * p.normal;
}

}  // namespace tl::model::testing
