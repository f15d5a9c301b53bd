// Assembly of the influence matrix and right-hand sides, and the potential and velocity off the
// body.
#include "model/biem/bie_system.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "model/biem/openmp_policy.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;

// The kernels of one source of panels (the body's, or their wall images) with the far-field
// moments made once per assembly.
struct PanelSet {
  const std::vector<FlatPanel>* panels = nullptr;
  std::vector<PanelMultipole> far;  // empty when the far field is off
  std::vector<double> far_distance2;

  PanelSet(const std::vector<FlatPanel>& flat, double far_ratio) : panels(&flat) {
    if (far_ratio <= 0.0) return;
    far.reserve(flat.size());
    far_distance2.reserve(flat.size());
    for (const FlatPanel& f : flat) {
      far.push_back(panel_multipole(f));
      far_distance2.push_back(far_ratio * far_ratio * f.radius * f.radius);
    }
  }

  Influence at(const Vector3d& p, std::size_t j) const {
    const FlatPanel& f = (*panels)[j];
    if (!far.empty() && (p - f.centroid).squaredNorm() > far_distance2[j])
      return influence_far(p, far[j]);
    return influence(p, f);
  }
};

struct Kernels {
  PanelSet body;
  std::optional<PanelSet> image;
  Kernels(const Mesh& mesh, const WallImages& images, double far_ratio)
      : body(mesh.flat_panels(), far_ratio) {
    if (!images.empty()) image.emplace(images.panels(), far_ratio);
  }
};

// One row of the full equations at field point p = centroid of panel i: matrix_row(j) = 2π δ_ij
// − D_ij and source_row(j) = S_ij, each with panel j's wall image when there is one.
// `part` keeps only the body's panels (with the 2π of the diagonal) or only their images.
void full_row(const Mesh& mesh, const Kernels& kernels, int i, BlockPart part,
              Eigen::RowVectorXd& matrix_row, Eigen::RowVectorXd& source_row) {
  const int n = mesh.size();
  const Vector3d& p = mesh.panel(i).centroid;
  const bool body = part != BlockPart::images;
  const bool image = part != BlockPart::body && kernels.image;
  for (int j = 0; j < n; ++j) {
    Influence c;
    if (body) {
      c = kernels.body.at(p, static_cast<std::size_t>(j));
      // The collocation point lies on its own panel: principal value of the dipole is 0.
      if (i == j) c.dipole = 0.0;
    }
    if (image) {
      const Influence w = kernels.image->at(p, static_cast<std::size_t>(j));
      c.source += w.source;
      c.dipole += w.dipole;
    }
    matrix_row(j) = (body && i == j ? 2.0 * std::numbers::pi : 0.0) - c.dipole;
    source_row(j) = c.source;
  }
}

}  // namespace

BieSystem assemble(const Mesh& mesh, const WallImages& images, const Eigen::MatrixXd& sigma,
                   const AssemblyOptions& options) {
  const int n = mesh.size();
  const Kernels kernels(mesh, images, options.far_field_ratio);
  BieSystem system;
  system.matrix.resize(n, n);
  system.rhs.setZero(n, sigma.cols());
  // Rows are independent: each thread owns whole rows (field points).
  const double pairs = static_cast<double>(n) * n * (images.empty() ? 1.0 : 2.0);
#pragma omp parallel num_threads(threads_for(pairs))
  {
    Eigen::RowVectorXd matrix_row(n), source_row(n);
#pragma omp for schedule(dynamic, 16)
    for (int i = 0; i < n; ++i) {
      full_row(mesh, kernels, i, BlockPart::all, matrix_row, source_row);
      system.matrix.row(i) = matrix_row;
      system.rhs.row(i) = -source_row * sigma;
    }
  }
  return system;
}

MirroredBlocks mirrored_blocks(const Mesh& mesh, const WallImages& images, const MirrorMap& map,
                               BlockPart part, const AssemblyOptions& options) {
  const int n = mesh.size();
  const auto ne = static_cast<int>(map.even_panels.size());
  const auto no = static_cast<int>(map.odd_panels.size());
  const Kernels kernels(mesh, images, options.far_field_ratio);
  MirroredBlocks b;
  b.even_matrix.setZero(ne, ne);  // zero: the rows of self-mirrored panels have no odd row
  b.even_source.setZero(ne, ne);
  b.odd_matrix.setZero(no, no);
  b.odd_source.setZero(no, no);
  if (part == BlockPart::images && images.empty()) return b;
  // Only the representatives' rows are computed: the mirrored rows are the same numbers
  // permuted. Each full row is folded onto the even and the odd unknowns.
  const double sets = part == BlockPart::all && !images.empty() ? 2.0 : 1.0;
#pragma omp parallel num_threads(threads_for(sets * ne * n))
  {
    Eigen::RowVectorXd matrix_row(n), source_row(n);
    Eigen::RowVectorXd even_matrix(ne), even_source(ne), odd_matrix(no), odd_source(no);
#pragma omp for schedule(dynamic, 8)
    for (int r = 0; r < ne; ++r) {
      const int i = map.even_panels[static_cast<std::size_t>(r)];
      full_row(mesh, kernels, i, part, matrix_row, source_row);
      // Folded in a contiguous row of this thread's, then written once.
      even_matrix.setZero();
      even_source.setZero();
      for (int j = 0; j < n; ++j) {
        even_matrix(map.even_of[j]) += matrix_row(j);
        even_source(map.even_of[j]) += source_row(j);
      }
      b.even_matrix.row(r) = even_matrix;
      b.even_source.row(r) = even_source;
      const int o = map.odd_of[i];
      if (o < 0) continue;  // a panel that is its own mirror carries no odd unknown
      odd_matrix.setZero();
      odd_source.setZero();
      for (int j = 0; j < n; ++j) {
        if (map.odd_of[j] < 0) continue;
        odd_matrix(map.odd_of[j]) += map.odd_sign[j] * matrix_row(j);
        odd_source(map.odd_of[j]) += map.odd_sign[j] * source_row(j);
      }
      b.odd_matrix.row(o) = odd_matrix;
      b.odd_source.row(o) = odd_source;
    }
  }
  return b;
}

MirroredBieSystem mirrored_system(MirroredBlocks blocks, const MirrorSplit& sigma) {
  MirroredBieSystem s;
  s.even.rhs = -(blocks.even_source * sigma.even);
  s.odd.rhs = -(blocks.odd_source * sigma.odd);
  blocks.even_source.resize(0, 0);
  blocks.odd_source.resize(0, 0);
  s.even.matrix = blocks.even_matrix;  // to the column-major layout LAPACK takes
  blocks.even_matrix.resize(0, 0);
  s.odd.matrix = blocks.odd_matrix;
  return s;
}

MirroredBieSystem assemble_mirrored(const Mesh& mesh, const WallImages& images,
                                    const MirrorMap& map, const MirrorSplit& sigma,
                                    const AssemblyOptions& options) {
  return mirrored_system(mirrored_blocks(mesh, images, map, BlockPart::all, options), sigma);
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
