// CENTER (Appendix F): the flat panel through four corners, its centroid, area and local frame.
#include "model/geometry/panel_frame.hpp"

#include <Eigen/Geometry>

#include "common/error.hpp"

namespace tl::model {

Panel make_panel(const std::array<Eigen::Vector3d, 4>& c) {
  Panel p;
  p.corners = c;
  const Eigen::Vector3d d1 = c[2] - c[0];
  const Eigen::Vector3d d2 = c[3] - c[1];
  const Eigen::Vector3d cross = d1.cross(d2);
  const double scale = d1.norm() * d2.norm();
  // The diagonals of a real panel are far from parallel; a cross product this small relative
  // to their lengths means collapsed corners, and the normal would be noise.
  if (!(cross.norm() > 1e-12 * scale) || !(scale > 0.0)) {
    throw NumericalError("degenerate panel: its diagonals are parallel or of zero length");
  }
  p.normal = cross.normalized();
  p.t1 = d1.normalized();
  p.t2 = p.normal.cross(p.t1);
  // The projected quadrilateral has the same diagonals (they are perpendicular to n), so its
  // area is half their cross product.
  p.area = 0.5 * cross.norm();
  p.surface_area = p.area;
  // A flat panel's vector area is that of its skew quadrilateral (½ d1 × d2 depends only on the
  // corners), and its moment about its own centroid is zero.
  p.surface_vector = 0.5 * cross;
  p.surface_moment.setZero();

  const auto q = projected_corners(p);
  // Centroid of the flat polygon: area-weighted centroids of the triangles (q0 q1 q2), (q0 q2 q3),
  // with signed areas along n (a triangle panel has one of them of zero area).
  const double a1 = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]).dot(p.normal);
  const double a2 = 0.5 * (q[2] - q[0]).cross(q[3] - q[0]).dot(p.normal);
  const Eigen::Vector3d g1 = (q[0] + q[1] + q[2]) / 3.0;
  const Eigen::Vector3d g2 = (q[0] + q[2] + q[3]) / 3.0;
  const double a = a1 + a2;
  p.centroid = std::abs(a) > 0.0 ? Eigen::Vector3d((a1 * g1 + a2 * g2) / a)
                                 : Eigen::Vector3d((q[0] + q[1] + q[2] + q[3]) / 4.0);
  p.triangle = false;
  for (int i = 0; i < 4; ++i) {
    if ((c[i] - c[(i + 1) % 4]).norm() <= 1e-12 * std::sqrt(scale)) p.triangle = true;
  }
  return p;
}

std::array<Eigen::Vector3d, 4> projected_corners(const Panel& panel) {
  const auto& c = panel.corners;
  const Eigen::Vector3d mean = (c[0] + c[1] + c[2] + c[3]) / 4.0;
  std::array<Eigen::Vector3d, 4> q;
  for (int i = 0; i < 4; ++i) q[i] = c[i] + panel.normal * panel.normal.dot(mean - c[i]);
  return q;
}

}  // namespace tl::model
