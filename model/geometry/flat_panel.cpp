// The kernels' flat polygon of a panel: projected vertices, area centroid, edge normals, radius.
#include "model/geometry/flat_panel.hpp"

#include <algorithm>

namespace tl::model {

using Eigen::Vector3d;

FlatPanel flat_panel(const std::array<Vector3d, 4>& vertices, int count) {
  FlatPanel f;
  f.count = count;
  for (int i = 0; i < 4; ++i) f.vertex[i] = vertices[i];
  // Area vector of the polygon (exact for a planar polygon, the mean plane otherwise).
  Vector3d area_vector = Vector3d::Zero();
  for (int i = 1; i + 1 < count; ++i)
    area_vector += 0.5 * (vertices[i] - vertices[0]).cross(vertices[i + 1] - vertices[0]);
  const double twice = area_vector.norm();
  f.normal = area_vector / twice;
  Vector3d mean = Vector3d::Zero();
  for (int i = 0; i < count; ++i) mean += vertices[i];
  mean /= count;
  // Project onto the plane through the vertex mean (Appendix F, CENTER).
  for (int i = 0; i < count; ++i)
    f.vertex[i] = vertices[i] + f.normal * f.normal.dot(mean - vertices[i]);
  // Area centroid: the area-weighted centroids of the fan triangles.
  Vector3d centroid = Vector3d::Zero();
  double area = 0.0;
  for (int i = 1; i + 1 < count; ++i) {
    const double a =
        0.5 * (f.vertex[i] - f.vertex[0]).cross(f.vertex[i + 1] - f.vertex[0]).dot(f.normal);
    centroid += a * (f.vertex[0] + f.vertex[i] + f.vertex[i + 1]) / 3.0;
    area += a;
  }
  f.area = area;
  f.centroid = centroid / area;
  f.radius = 0.0;
  for (int e = 0; e < count; ++e) {
    const Vector3d& a = f.vertex[e];
    const Vector3d& b = f.vertex[(e + 1) % count];
    const Vector3d along = b - a;
    f.edge_length[e] = along.norm();
    f.edge_normal[e] = along.cross(f.normal) / f.edge_length[e];
    f.radius = std::max(f.radius, (a - f.centroid).norm());
  }
  return f;
}

FlatPanel flat_panel(const Panel& panel) {
  // A pole triangle repeats one corner; drop the repeat but keep the cyclic order.
  std::array<Vector3d, 4> v;
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const Vector3d& c = panel.corners[i];
    const Vector3d& previous = panel.corners[(i + 3) % 4];
    const double scale =
        (panel.corners[2] - panel.corners[0]).norm() + (panel.corners[3] - panel.corners[1]).norm();
    if ((c - previous).norm() <= 1e-12 * scale) continue;
    v[count++] = c;
  }
  if (count < 3) {
    // Degenerate (all corners coincide pairwise): keep the quadrilateral; the area check in
    // predict() rejects it with a clear message.
    return flat_panel(panel.corners, 4);
  }
  for (int i = count; i < 4; ++i) v[i] = v[count - 1];
  return flat_panel(v, count);
}

}  // namespace tl::model
