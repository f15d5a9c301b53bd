// Assembly of the influence matrix and right-hand sides, and the potential and velocity off the
// body.
#include "model/biem/bie_system.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace tl::model {
namespace {

using Eigen::Vector3d;

Influence influence_at(const Vector3d& p, const FlatPanel& panel, double far_ratio) {
  if (far_ratio > 0.0 && (p - panel.centroid).norm() > far_ratio * panel.radius)
    return influence_far(p, panel);
  return influence(p, panel);
}

}  // namespace

BieSystem assemble(const Mesh& mesh, const WallImages& images, const Eigen::MatrixXd& sigma,
                   const AssemblyOptions& options) {
  const int n = mesh.size();
  const std::vector<FlatPanel>& panels = mesh.flat_panels();
  const std::vector<FlatPanel>& mirrored = images.panels();
  const bool wall = !images.empty();
  const double far = options.far_field_ratio;
  const int m = static_cast<int>(sigma.cols());

  BieSystem system;
  system.matrix.resize(n, n);
  system.rhs.setZero(n, m);
  // Rows are independent: each thread owns whole rows (field points).
#pragma omp parallel for schedule(dynamic, 16)
  for (int i = 0; i < n; ++i) {
    const Vector3d& p = mesh.panel(i).centroid;
    Eigen::RowVectorXd source_row(n);
    for (int j = 0; j < n; ++j) {
      Influence c = influence_at(p, panels[j], far);
      // The collocation point lies on its own panel: principal value of the dipole is 0.
      if (i == j) c.dipole = 0.0;
      if (wall) {
        const Influence w = influence_at(p, mirrored[j], far);
        c.source += w.source;
        c.dipole += w.dipole;
      }
      system.matrix(i, j) = (i == j ? 2.0 * std::numbers::pi : 0.0) - c.dipole;
      source_row(j) = c.source;
    }
    system.rhs.row(i) = -source_row * sigma;
  }
  return system;
}

double field_potential(const Mesh& mesh, const WallImages& images, const Eigen::VectorXd& phi,
                       const Eigen::VectorXd& sigma, const Vector3d& p) {
  const std::vector<FlatPanel>& panels = mesh.flat_panels();
  double sum = 0.0;
  for (int j = 0; j < mesh.size(); ++j) {
    Influence c = influence(p, panels[j]);
    if (!images.empty()) {
      const Influence w = influence(p, images.panels()[j]);
      c.source += w.source;
      c.dipole += w.dipole;
    }
    sum += phi(j) * c.dipole - sigma(j) * c.source;
  }
  return sum / (4.0 * std::numbers::pi);
}

Vector3d field_velocity(const Mesh& mesh, const WallImages& images, const Eigen::VectorXd& phi,
                        const Eigen::VectorXd& sigma, const Vector3d& p) {
  const std::vector<FlatPanel>& panels = mesh.flat_panels();
  Vector3d sum = Vector3d::Zero();
  for (int j = 0; j < mesh.size(); ++j) {
    InfluenceGradient g = influence_gradient(p, panels[j]);
    if (!images.empty()) {
      const InfluenceGradient w = influence_gradient(p, images.panels()[j]);
      g.source += w.source;
      g.dipole += w.dipole;
    }
    sum += phi(j) * g.dipole - sigma(j) * g.source;
  }
  return sum / (4.0 * std::numbers::pi);
}

}  // namespace tl::model
