// Exact constant source and dipole potentials of a flat polygon, and their gradients.
#include "model/biem/influence.hpp"

#include <cmath>
#include <numbers>

namespace tl::model {
namespace {

using Eigen::Vector3d;

// The signed solid angle of triangle (a, b, c) seen from p, positive on the side its
// counter-clockwise normal points to (van Oosterom & Strackee 1983); equal to Newman's
// geometric form of the constant dipole. Points exactly in the triangle's plane give 0 here
// only when they are outside it; the caller handles in-plane points.
double triangle_solid_angle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                            const Vector3d& c) {
  const Vector3d r1 = a - p, r2 = b - p, r3 = c - p;
  const double l1 = r1.norm(), l2 = r2.norm(), l3 = r3.norm();
  const double triple = r1.dot(r2.cross(r3));
  const double denom = l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1;
  // The triple product of the vectors to the vertices is negative on the normal side.
  return -2.0 * std::atan2(triple, denom);
}

}  // namespace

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
  FlatPanel f = flat_panel(v, count);
  // Keep the mesh's own normal orientation if the corner order were ever ambiguous.
  return f;
}

Influence influence(const Vector3d& p, const FlatPanel& f) {
  Influence out;
  const double z = (p - f.centroid).dot(f.normal);
  // In the panel's plane the dipole potential is zero outside the panel and has the principal
  // value zero on it; the tolerance is far below any collocation distance of a real mesh.
  const bool in_plane = std::abs(z) <= 1e-10 * f.radius;
  if (!in_plane) {
    out.dipole = triangle_solid_angle(p, f.vertex[0], f.vertex[1], f.vertex[2]);
    if (f.count == 4) out.dipole += triangle_solid_angle(p, f.vertex[0], f.vertex[2], f.vertex[3]);
  }
  // Source (Newman 1986 eq. 3.10 in vector form): Σ_e q_e ln((r_a + r_b + d)/(r_a + r_b − d)) − z
  // Ω, q_e the signed in-plane distance of p's projection to edge e (positive inside).
  double sum = 0.0;
  double ra = (p - f.vertex[0]).norm();
  for (int e = 0; e < f.count; ++e) {
    const Vector3d& a = f.vertex[e];
    const Vector3d& b = f.vertex[(e + 1) % f.count];
    const double rb = (p - b).norm();
    const double d = f.edge_length[e];
    const double q = (a - p).dot(f.edge_normal[e]);
    const double s = ra + rb;
    // s − d vanishes only on the edge itself, where q = 0 and the term's limit is 0.
    if (s - d > 1e-14 * d) sum += q * std::log((s + d) / (s - d));
    ra = rb;
  }
  out.source = sum - z * out.dipole;
  return out;
}

InfluenceGradient influence_gradient(const Vector3d& p, const FlatPanel& f) {
  InfluenceGradient g;
  const Influence here = influence(p, f);
  // ∇ ∬ 1/R = −Σ_e ν_e L_e − Ω n (divergence theorem in the plane; ∂/∂z of ∬ 1/R is −Ω).
  // ∇Ω is minus the Biot–Savart sum of a unit vortex ring around the edges.
  Vector3d source = -here.dipole * f.normal;
  Vector3d dipole = Vector3d::Zero();
  for (int e = 0; e < f.count; ++e) {
    const Vector3d& a = f.vertex[e];
    const Vector3d& b = f.vertex[(e + 1) % f.count];
    const Vector3d r1 = p - a, r2 = p - b;
    const double l1 = r1.norm(), l2 = r2.norm();
    const double d = f.edge_length[e];
    const double s = l1 + l2;
    if (s - d > 1e-14 * d) source -= f.edge_normal[e] * std::log((s + d) / (s - d));
    const Vector3d c = r1.cross(r2);
    const double c2 = c.squaredNorm();
    if (c2 > 1e-24 * d * d * d * d) dipole -= c / c2 * (b - a).dot(r1 / l1 - r2 / l2);
  }
  g.source = source;
  g.dipole = dipole;
  return g;
}

Influence influence_far(const Vector3d& p, const FlatPanel& f) {
  const Vector3d r = p - f.centroid;
  const double d = r.norm();
  return {f.area / d, f.area * r.dot(f.normal) / (d * d * d)};
}

}  // namespace tl::model
