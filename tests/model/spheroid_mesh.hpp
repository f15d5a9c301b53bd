// Test-only meshes of spheroids in the panelizer's layout, built independently of model/ code.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "model/geometry/mesh.hpp"
#include "tests/model/reference/lamb.hpp"

namespace tl::model::testing {

// A prolate spheroid with semi-axes (a along x, b around), centre `centre`, in the layout of
// model/geometry/mesh.hpp: ring k spans the parametric angles β_k..β_{k+1} (β = π k/nx, cosine
// spacing in x, so spacing is non-uniform along the body), corners on the exact surface, pole
// rings triangles. Optionally pitched by `pitch` radians about +y through `pivot` (bow up for > 0).
// Normals, centroids and areas follow Appendix F (CENTER): the normal from the diagonals, the
// corners projected onto the plane through their mean, the area centroid of that flat panel.
inline Mesh spheroid_mesh(double a, double b, int nt, int nx,
                          const Eigen::Vector3d& centre = Eigen::Vector3d::Zero(),
                          double pitch = 0.0,
                          const Eigen::Vector3d& pivot = Eigen::Vector3d::Zero(),
                          std::optional<double> wall_height = std::nullopt) {
  using Eigen::Vector3d;
  const double pi = std::numbers::pi;
  const Eigen::Matrix3d rot = Eigen::AngleAxisd(pitch, Vector3d::UnitY()).toRotationMatrix();
  auto surface = [&](int k, int l) -> Vector3d {
    const double beta = pi * k / nx;
    const double theta = 2.0 * pi * l / nt;
    const double r = (k == 0 || k == nx) ? 0.0 : b * std::sin(beta);
    const Vector3d p =
        centre + Vector3d(-a * std::cos(beta), r * std::cos(theta), r * std::sin(theta));
    return pivot + rot * (p - pivot);
  };
  std::vector<Panel> panels(static_cast<size_t>(nt) * nx);
  for (int k = 0; k < nx; ++k) {
    for (int l = 0; l < nt; ++l) {
      Panel& p = panels[static_cast<size_t>(k) * nt + l];  // ring by ring, as Mesh::index
      p.corners = {surface(k, l), surface(k, l + 1), surface(k + 1, l + 1), surface(k + 1, l)};
      p.triangle = (k == 0 || k == nx - 1);
      const Vector3d d1 = p.corners[2] - p.corners[0];
      const Vector3d d2 = p.corners[3] - p.corners[1];
      const Vector3d cross = d1.cross(d2);
      p.normal = cross.normalized();
      p.area = 0.5 * cross.norm();
      p.surface_area = p.area;  // the flat panel stands for itself (corners on the surface)
      const Vector3d mean = 0.25 * (p.corners[0] + p.corners[1] + p.corners[2] + p.corners[3]);
      std::array<Vector3d, 4> q;
      for (int c = 0; c < 4; ++c)
        q[c] = p.corners[c] + p.normal * p.normal.dot(mean - p.corners[c]);
      // Area centroid of the flat quadrilateral (triangles (0,1,2) and (0,2,3); a collapsed
      // corner gives a zero-area triangle that drops out).
      const double a1 = 0.5 * (q[1] - q[0]).cross(q[2] - q[0]).dot(p.normal);
      const double a2 = 0.5 * (q[2] - q[0]).cross(q[3] - q[0]).dot(p.normal);
      p.centroid = (a1 * (q[0] + q[1] + q[2]) + a2 * (q[0] + q[2] + q[3])) / (3.0 * (a1 + a2));
      p.t1 = d1.normalized();
      p.t2 = p.normal.cross(p.t1);
    }
  }
  return Mesh(nt, nx, std::move(panels), pivot, wall_height);
}

inline Mesh sphere_mesh(double radius, int nt, int nx,
                        std::optional<double> wall_height = std::nullopt) {
  return spheroid_mesh(radius, radius, nt, nx, Eigen::Vector3d::Zero(), 0.0,
                       Eigen::Vector3d::Zero(), wall_height);
}

// Lamb's coefficients: the reference library owns them (tests/model/reference/lamb.hpp).
using reference::Lamb;
using reference::lamb_coefficients;

// Max over panels of | |V| − (1 + k1) U sqrt(1 − n_x²) | / U, at the surface point reached by
// scaling the centroid onto the ellipsoid, with that point's exact normal.
inline double spheroid_axial_speed_error(double a, double b, const Mesh& mesh,
                                         const Eigen::VectorXd& speed, double k1) {
  double worst = 0;
  for (int i = 0; i < mesh.size(); ++i) {
    const Eigen::Vector3d c = mesh.panel(i).centroid;
    const double s =
        1.0 / std::sqrt(std::pow(c.x() / a, 2) + (c.y() * c.y() + c.z() * c.z()) / (b * b));
    const Eigen::Vector3d q = s * c;
    const Eigen::Vector3d n =
        Eigen::Vector3d(q.x() / (a * a), q.y() / (b * b), q.z() / (b * b)).normalized();
    const double exact = (1.0 + k1) * std::sqrt(std::max(0.0, 1.0 - n.x() * n.x()));
    worst = std::max(worst, std::abs(speed(i) - exact));
  }
  return worst;
}

}  // namespace tl::model::testing
