// Assembly of the influence matrix and right-hand sides, and the potential and velocity off the
// body.
#include "model/biem/bie_system.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "model/biem/far_field.hpp"
#include "model/biem/system_matrix.hpp"
#include "model/biem/openmp_policy.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;

// The kernels of one source of panels (the body's, or their wall images) at one field point,
// with the far-field data made once per assembly.
struct PanelSet {
  const std::vector<FlatPanel>* panels = nullptr;
  bool use_far = false;
  FarFieldPanels far;  // empty when the far field is off

  PanelSet(const std::vector<FlatPanel>& flat, double far_ratio)
      : panels(&flat),
        use_far(far_ratio > 0.0),
        far(use_far ? FarFieldPanels(flat, far_ratio) : FarFieldPanels()) {}

  // source[j], dipole[j] of every panel j at p: the far field for all of them in one vectorized
  // pass, which also gives each pair's margin from the near distance, then the exact kernel for
  // the near pairs (a few per row) in a second one. `margin`: n doubles of scratch.
  void row(const Vector3d& p, double* source, double* dipole, double* margin) const {
    const auto n = static_cast<int>(panels->size());
    if (use_far) far.row(p, source, dipole, margin);
    for (int j = 0; j < n; ++j) {
      if (use_far && margin[j] > 0.0) continue;
      const Influence c = influence(p, (*panels)[static_cast<std::size_t>(j)]);
      source[j] = c.source;
      dipole[j] = c.dipole;
    }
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

// One thread's rows: the full row and the kernels of each set of panels at one field point.
struct RowScratch {
  Eigen::RowVectorXd matrix, source;
  Eigen::VectorXd set_source, set_dipole, margin;
  explicit RowScratch(int n) : matrix(n), source(n), set_source(n), set_dipole(n), margin(n) {}
};

// One row of the full equations at field point p = centroid of panel i: matrix(j) = 2π δ_ij
// − D_ij and source(j) = S_ij, each with panel j's wall image when there is one.
// `part` keeps only the body's panels (with the 2π of the diagonal) or only their images.
void full_row(const Mesh& mesh, const Kernels& kernels, int i, BlockPart part, RowScratch& s) {
  const Vector3d& p = mesh.panel(i).centroid;
  s.matrix.setZero();
  s.source.setZero();
  if (part != BlockPart::images) {
    kernels.body.row(p, s.set_source.data(), s.set_dipole.data(), s.margin.data());
    // The collocation point lies on its own panel: principal value of the dipole is 0.
    s.set_dipole(i) = 0.0;
    s.matrix -= s.set_dipole.transpose();
    s.source += s.set_source.transpose();
    s.matrix(i) += 2.0 * std::numbers::pi;
  }
  if (part != BlockPart::body && kernels.image) {
    kernels.image->row(p, s.set_source.data(), s.set_dipole.data(), s.margin.data());
    s.matrix -= s.set_dipole.transpose();
    s.source += s.set_source.transpose();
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
    RowScratch row(n);
#pragma omp for schedule(dynamic, 16)
    for (int i = 0; i < n; ++i) {
      full_row(mesh, kernels, i, BlockPart::all, row);
      system.matrix.row(i) = row.matrix;
      system.rhs.row(i) = -row.source * sigma;
    }
  }
  return system;
}

namespace {

// A full row folded onto the even and the odd unknowns, ring by ring. detect_mirror_symmetry's
// map pairs panel l of ring k with nt − 1 − l and numbers the unknowns in panel order: ring k's
// even unknowns are k ⌈nt/2⌉ + l and its odd ones k ⌊nt/2⌋ + l, for l < nt/2 (plus the even one
// of the panel on y = 0 when nt is odd). A short loop per ring that the compiler vectorizes;
// the map's index arrays, followed panel by panel, were scattered adds as costly as the kernels.
void fold_row(const double* row, int nt, int nx, double* even, double* odd) {
  const int he = (nt + 1) / 2, ho = nt / 2;
  for (int k = 0; k < nx; ++k) {
    const double* r = row + static_cast<std::ptrdiff_t>(k) * nt;
    double* e = even + static_cast<std::ptrdiff_t>(k) * he;
    double* o = odd + static_cast<std::ptrdiff_t>(k) * ho;
    for (int l = 0; l < ho; ++l) {
      e[l] = r[l] + r[nt - 1 - l];
      o[l] = r[l] - r[nt - 1 - l];
    }
    if (he > ho) e[ho] = r[ho];
  }
}

// The representatives' rows of the full equations, each folded onto the even and the odd
// unknowns (the mirrored rows are the same numbers permuted, so only these are computed), and
// handed to `use(r, even matrix row, even source row, o, odd matrix row, odd source row)`: o is
// the row's odd unknown, −1 for a panel that is its own mirror (no odd row). The rows are this
// thread's own contiguous buffers; `use` runs on the assembling threads, once per r.
template <typename Use>
void fold_rows(const Mesh& mesh, const WallImages& images, const MirrorMap& map, BlockPart part,
               const AssemblyOptions& options, Use&& use) {
  const int n = mesh.size(), nt = mesh.nt(), nx = mesh.nx();
  const auto ne = static_cast<int>(map.even_panels.size());
  const auto no = static_cast<int>(map.odd_panels.size());
  if (ne != ((nt + 1) / 2) * nx || no != (nt / 2) * nx)
    throw std::logic_error("fold_rows: the mirror map is not detect_mirror_symmetry's layout");
  const Kernels kernels(mesh, images, options.far_field_ratio);
  const double sets = part == BlockPart::all && !images.empty() ? 2.0 : 1.0;
#pragma omp parallel num_threads(threads_for(sets * ne * n))
  {
    RowScratch row(n);
    const Eigen::RowVectorXd& matrix_row = row.matrix;
    const Eigen::RowVectorXd& source_row = row.source;
    Eigen::RowVectorXd even_matrix(ne), even_source(ne), odd_matrix(no), odd_source(no);
#pragma omp for schedule(dynamic, 8)
    for (int r = 0; r < ne; ++r) {
      const int i = map.even_panels[static_cast<std::size_t>(r)];
      full_row(mesh, kernels, i, part, row);
      fold_row(matrix_row.data(), nt, nx, even_matrix.data(), odd_matrix.data());
      fold_row(source_row.data(), nt, nx, even_source.data(), odd_source.data());
      use(r, even_matrix, even_source, map.odd_of[i], odd_matrix, odd_source);
    }
  }
}

}  // namespace

// Every even row is some r's and every odd row some representative's (odd_panels ⊂
// even_panels), so the blocks are written whole and need no zeroing: each page is first touched
// by the thread that fills it, not by one thread before the others start, and in huge pages.
MirroredBlocks mirrored_blocks(const Mesh& mesh, const WallImages& images, const MirrorMap& map,
                               BlockPart part, const AssemblyOptions& options) {
  const auto ne = static_cast<Eigen::Index>(map.even_panels.size());
  const auto no = static_cast<Eigen::Index>(map.odd_panels.size());
  MirroredBlocks b;
  b.even_matrix.resize(ne, ne);
  b.even_source.resize(ne, ne);
  b.odd_matrix.resize(no, no);
  b.odd_source.resize(no, no);
  fold_rows(mesh, images, map, part, options,
            [&](int r, const Eigen::RowVectorXd& em, const Eigen::RowVectorXd& es, int o,
                const Eigen::RowVectorXd& om, const Eigen::RowVectorXd& os) {
              b.even_matrix.row(r) = em;
              b.even_source.row(r) = es;
              if (o < 0) return;
              b.odd_matrix.row(o) = om;
              b.odd_source.row(o) = os;
            });
  return b;
}

MirroredBieSystem assemble_mirrored(const Mesh& mesh, const WallImages& images,
                                    const MirrorMap& map, const MirrorSplit& sigma,
                                    BlockPart part, const AssemblyOptions& options) {
  const auto ne = static_cast<Eigen::Index>(map.even_panels.size());
  const auto no = static_cast<Eigen::Index>(map.odd_panels.size());
  MirroredBieSystem s;
  if (part == BlockPart::images && images.empty()) {
    s.even.matrix.setZero(ne, ne);
    s.odd.matrix.setZero(no, no);
    s.even.rhs.setZero(ne, sigma.even.cols());
    s.odd.rhs.setZero(no, sigma.odd.cols());
    return s;
  }
  s.even.matrix.resize(ne, ne);
  s.odd.matrix.resize(no, no);
  s.even.rhs.resize(ne, sigma.even.cols());
  s.odd.rhs.resize(no, sigma.odd.cols());
  fold_rows(mesh, images, map, part, options,
            [&](int r, const Eigen::RowVectorXd& em, const Eigen::RowVectorXd& es, int o,
                const Eigen::RowVectorXd& om, const Eigen::RowVectorXd& os) {
              s.even.matrix.row(r) = em;
              s.even.rhs.row(r).noalias() = -(es * sigma.even);
              if (o < 0) return;
              s.odd.matrix.row(o) = om;
              s.odd.rhs.row(o).noalias() = -(os * sigma.odd);
            });
  return s;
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
