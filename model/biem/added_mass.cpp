// Added mass from the unit-motion potentials, integrated to second order over the true patches.
#include "model/biem/added_mass.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>

#include "model/biem/pressure_forces.hpp"

namespace tl::model {

Eigen::MatrixXd generalized_normals(const Mesh& mesh) {
  Eigen::MatrixXd n(mesh.size(), 6);
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panel(i);
    n.block<1, 3>(i, 0) = p.normal.transpose();
    n.block<1, 3>(i, 3) = (p.centroid - mesh.pivot()).cross(p.normal).transpose();
  }
  return n;
}

namespace {

bool has_moments(const Panel& p) {
  for (const Eigen::Vector3d& m : p.surface_vector_moments)
    if (!m.isZero(0.0)) return true;
  return false;
}

Eigen::Vector3d foot(const Panel& p) { return p.centroid + p.surface_depth * p.normal; }

}  // namespace

Eigen::MatrixXd potential_weights(const Mesh& mesh) {
  const Eigen::MatrixXd midpoint = surface_weights(mesh);
  const int nt = mesh.nt(), nx = mesh.nx();
  if (nt < 3 || nx < 3) return midpoint;
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(mesh.size(), 6);
  for (int k = 0; k < nx; ++k) {
    for (int l = 0; l < nt; ++l) {
      const int i = mesh.index(k, l);
      const Panel& p = mesh.panel(i);
      if (!has_moments(p)) {
        w.row(i) += midpoint.row(i);
        continue;
      }
      // The 3 x 3 neighbours (the two rings beyond a pole ring, across no pole), their feet in
      // the panel's (u, v) scaled by its size, and the least-squares quadratic through them.
      const double h = std::sqrt(p.surface_area);
      const Eigen::Vector3d origin = foot(p);
      const int k0 = std::clamp(k - 1, 0, nx - 3);
      std::array<int, 9> stencil{};
      Eigen::Matrix<double, 9, 6> a;
      for (int r = 0; r < 9; ++r) {
        const int j = mesh.index(k0 + r / 3, l - 1 + r % 3);
        stencil[static_cast<std::size_t>(r)] = j;
        const Eigen::Vector3d d = foot(mesh.panel(j)) - origin;
        const double u = d.dot(p.t1) / h, v = d.dot(p.t2) / h;
        a.row(r) << 1.0, u, v, u * u, v * v, u * v;
      }
      const Eigen::Matrix<double, 6, 9> fit = a.completeOrthogonalDecomposition().pseudoInverse();
      // The quadratic's six coefficients integrated against the patch: the constant over the
      // vector area and its moment (surface_weights' row), the others over the moments.
      Eigen::Matrix<double, 6, 6> moments;  // row e: the weight of coefficient e, (n, r × n)
      moments.row(0) = midpoint.row(i);
      const double scale[5] = {h, h, h * h, h * h, h * h};
      for (int e = 0; e < 5; ++e) {
        const std::size_t s = static_cast<std::size_t>(e);
        const Eigen::Vector3d vec = p.surface_vector_moments[s] / scale[e];
        const Eigen::Vector3d rot =
            (p.centroid - mesh.pivot()).cross(vec) + p.surface_moment_moments[s] / scale[e];
        moments.row(e + 1) << vec.transpose(), rot.transpose();
      }
      const Eigen::Matrix<double, 9, 6> to_stencil = fit.transpose() * moments;
      for (int r = 0; r < 9; ++r) w.row(stencil[static_cast<std::size_t>(r)]) += to_stencil.row(r);
    }
  }
  return w;
}

Matrix6 added_mass(const Mesh& mesh, const Eigen::MatrixXd& mode_potentials, double density) {
  // −ρ ∬ φ_i n_j dS: the kinetic energy of the fluid, −½ρ ∬ φ ∂φ/∂n dS with n into the fluid,
  // with φ taken from the centroids, where it was solved for, to the true surface below them by
  // its known normal derivative (the generalized normal): φ + δ ∂φ/∂n.
  Eigen::MatrixXd on_surface = mode_potentials;
  const Eigen::MatrixXd normals = generalized_normals(mesh);
  for (int i = 0; i < mesh.size(); ++i)
    on_surface.row(i) += mesh.panel(i).surface_depth * normals.row(i);
  const Matrix6 m = -density * on_surface.transpose() * potential_weights(mesh);
  return 0.5 * (m + m.transpose());
}

}  // namespace tl::model
