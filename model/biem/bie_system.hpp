// The discrete boundary-integral equation (thesis eqs 2.15-2.18) for the perturbation potential.
#pragma once

#include <Eigen/Core>

#include "model/biem/images.hpp"
#include "model/biem/influence.hpp"
#include "model/biem/mirror_symmetry.hpp"
#include "model/biem/solver.hpp"
#include "model/geometry/mesh.hpp"

namespace tl::model {

// Green's third identity with an interior potential of zero, collocated at panel centroids:
//   2π φ_i − Σ_j φ_j D_ij = − Σ_j σ_j S_ij,   σ_j = ∂φ/∂n on panel j,
// D_ij and S_ij the dipole and source potentials of panel j (plus its wall image) at centroid i.
// The right-hand sides are formed during assembly, so the source matrix is never stored.
struct BieSystem {
  SystemMatrix matrix;     // N x N: 2π I − D
  Eigen::MatrixXd rhs;     // N x m: − S σ for each column of the given σ
};

struct AssemblyOptions {
  // Use the second-order far-field expansion (influence_far) of a panel beyond this many of its
  // radii (0 = exact everywhere). tests/model/biem/test_far_field.cpp bounds the default's
  // effect on Cs, Cm and the added mass below 1e-4 relative.
  double far_field_ratio = 5.0;
};

// Assembles the matrix and one right-hand side per column of `sigma` (N x m normal velocities).
// `images` are WallImages(mesh) of this same mesh: with a wall, every panel's image is included.
BieSystem assemble(const Mesh& mesh, const WallImages& images, const Eigen::MatrixXd& sigma,
                   const AssemblyOptions& options = {});

// Which panels' influence a block holds: the body's own (with the 2π of the diagonal), their
// wall images', or both.
enum class BlockPart { all, body, images };

// The same equations split by the mesh's mirror symmetry (y = 0): the even part of φ solves
// even.matrix x = even.rhs on map.even_panels, the odd part odd.matrix x = odd.rhs on
// map.odd_panels (A_e = A_rr + A_rr', A_o = A_rr − A_rr' for the representatives r and their
// mirrors r'). `sigma` is split by split_even_odd(map, ·): each column gives one even and one
// odd right-hand side. Half the kernel evaluations of assemble(), two systems of half the size;
// the source matrices are multiplied into the right-hand sides row by row, never stored.
struct MirroredBieSystem {
  BieSystem even;
  BieSystem odd;
};
MirroredBieSystem assemble_mirrored(const Mesh& mesh, const WallImages& images,
                                    const MirrorMap& map, const MirrorSplit& sigma,
                                    BlockPart part = BlockPart::all,
                                    const AssemblyOptions& options = {});

// The folded blocks before any σ: the matrices 2πI − D and the source matrices S, even and odd.
// A rigid body's own block does not change when it is placed (docs/architecture.md, model/
// item 3), so a sweep keeps it (BodyBlockCache) and adds to it each case's images'
// (assemble_mirrored with BlockPart::images) and its S σ.
struct MirroredBlocks {
  SystemMatrix even_matrix, odd_matrix;
  SystemMatrix even_source, odd_source;
};
MirroredBlocks mirrored_blocks(const Mesh& mesh, const WallImages& images, const MirrorMap& map,
                               BlockPart part, const AssemblyOptions& options = {});

// The perturbation potential at a field point p in the fluid (4π φ(p) = Σ φ_j D_j(p) − Σ σ_j
// S_j(p), images included), and its gradient: the perturbation velocity there.
double field_potential(const Mesh& mesh, const WallImages& images, const Eigen::VectorXd& phi,
                       const Eigen::VectorXd& sigma, const Eigen::Vector3d& p);
Eigen::Vector3d field_velocity(const Mesh& mesh, const WallImages& images,
                               const Eigen::VectorXd& phi, const Eigen::VectorXd& sigma,
                               const Eigen::Vector3d& p);

}  // namespace tl::model
