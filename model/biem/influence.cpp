// Exact constant source and dipole potentials of a flat polygon, and their gradients.
#include "model/biem/influence.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace tl::model {
namespace {

using Eigen::Vector3d;

// The solid angle of a triangle seen from p is −2 atan2(triple, denom), given the vectors r_k
// from p to its corners (counter-clockwise) and their lengths l_k, positive on the side its
// normal points to (van Oosterom & Strackee 1983); equal to Newman's geometric form of the
// constant dipole. This gives the atan2's two arguments (the triple product of the vectors to
// the vertices is negative on the normal side). Points exactly in the triangle's plane give 0
// only when they are outside it; the caller handles in-plane points.
struct HalfAngle {
  double sine, cosine;  // unnormalized: the half angle is atan2(sine, cosine)
};
HalfAngle triangle_half_angle(const Vector3d& r1, const Vector3d& r2, const Vector3d& r3,
                              double l1, double l2, double l3) {
  return {r1.dot(r2.cross(r3)),
          l1 * l2 * l3 + r1.dot(r2) * l3 + r1.dot(r3) * l2 + r2.dot(r3) * l1};
}

// A quadrilateral's solid angle from its two triangles' half angles with one atan2 of their
// product, as arg(z1 z2) = arg z1 + arg z2 while the sum stays inside (−π/2, π/2), which the
// positive real part of the product ensures (|Ω| < π: every point not right at the panel);
// nearer, where the sum may reach ±π and the product's argument would wrap, the two separately.
// The atan2s were a third of the exact kernel's time.
double quad_solid_angle(const HalfAngle& a, const HalfAngle& b) {
  const double re = a.cosine * b.cosine - a.sine * b.sine;
  if (re > 0.0) return -2.0 * std::atan2(a.sine * b.cosine + b.sine * a.cosine, re);
  return -2.0 * (std::atan2(a.sine, a.cosine) + std::atan2(b.sine, b.cosine));
}

}  // namespace

Influence influence(const Vector3d& p, const FlatPanel& f) {
  Influence out;
  // The vectors to the corners and their lengths, shared by the solid angle and the edge terms.
  std::array<Vector3d, 4> r;
  std::array<double, 4> l{};
  for (int k = 0; k < f.count; ++k) {
    r[k] = f.vertex[k] - p;
    l[k] = r[k].norm();
  }
  const double z = (p - f.centroid).dot(f.normal);
  // In the panel's plane the dipole potential is zero outside the panel and has the principal
  // value zero on it; the tolerance is far below any collocation distance of a real mesh.
  const bool in_plane = std::abs(z) <= 1e-10 * f.radius;
  if (!in_plane) {
    const HalfAngle first = triangle_half_angle(r[0], r[1], r[2], l[0], l[1], l[2]);
    if (f.count == 4)
      out.dipole = quad_solid_angle(first, triangle_half_angle(r[0], r[2], r[3], l[0], l[2], l[3]));
    else
      out.dipole = -2.0 * std::atan2(first.sine, first.cosine);
  }
  // Source (Newman 1986 eq. 3.10 in vector form): Σ_e q_e ln((r_a + r_b + d)/(r_a + r_b − d)) − z
  // Ω, q_e the signed in-plane distance of p's projection to edge e (positive inside).
  double sum = 0.0;
  for (int e = 0; e < f.count; ++e) {
    const int next = e + 1 == f.count ? 0 : e + 1;
    const double d = f.edge_length[e];
    const double q = r[e].dot(f.edge_normal[e]);
    const double s = l[e] + l[next];
    // s − d vanishes only on the edge itself, where q = 0 and the term's limit is 0.
    if (s - d > 1e-14 * d) sum += q * std::log((s + d) / (s - d));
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

PanelMultipole panel_multipole(const FlatPanel& f) {
  PanelMultipole m;
  m.centroid = f.centroid;
  m.normal = f.normal;
  m.area = f.area;
  m.radius = f.radius;
  // A triangle's second moment about a point o, with a, b, c its corners relative to o:
  // (A/12)(a aᵀ + b bᵀ + c cᵀ + (a + b + c)(a + b + c)ᵀ); the fan from vertex 0 covers the panel.
  for (int t = 1; t + 1 < f.count; ++t) {
    const Vector3d a = f.vertex[0] - f.centroid, b = f.vertex[t] - f.centroid,
                   c = f.vertex[t + 1] - f.centroid;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const Vector3d sum = a + b + c;
    m.second_moment += area / 12.0 *
                       (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                        sum * sum.transpose());
  }
  return m;
}

Influence influence_far(const Vector3d& p, const PanelMultipole& m) {
  const Vector3d r = p - m.centroid;
  const double d2 = r.squaredNorm();
  const double inv_d = 1.0 / std::sqrt(d2);
  const double inv_d2 = inv_d * inv_d;
  const double inv_d3 = inv_d * inv_d2;
  const double inv_d5 = inv_d3 * inv_d2;
  const double z = r.dot(m.normal);
  const double rjr = r.dot(m.second_moment * r);
  const double trace = m.second_moment.trace();
  Influence out;
  out.source = m.area * inv_d + 0.5 * (3.0 * rjr - d2 * trace) * inv_d5;
  out.dipole = m.area * z * inv_d3 + 7.5 * rjr * z * inv_d5 * inv_d2 - 1.5 * trace * z * inv_d5;
  return out;
}

}  // namespace tl::model
