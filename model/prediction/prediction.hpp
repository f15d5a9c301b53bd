// One call from a placed panel mesh and a flow to the potential, pressures, loads and added mass.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/load.hpp"
#include "model/biem/bie_system.hpp"
#include "model/biem/body_block.hpp"
#include "model/biem/coefficients.hpp"
#include "model/geometry/mesh.hpp"
#include "model/biem/solver.hpp"

namespace tl::model {

// The onset stream seen by the body (SI): U = |velocity|.
struct Flow {
  Eigen::Vector3d velocity = Eigen::Vector3d::UnitX();  // m/s, along the tunnel axis
  double density = 1000.0;                              // kg/m³
};

struct PredictOptions {
  Reference reference;     // S and L for the coefficients (required, > 0)
  bool added_mass = true;  // also solve the six unit-motion problems (same factorization)
  AssemblyOptions assembly;
  std::shared_ptr<const LinearSolver> solver;  // null = default_solver()
  // Solve the even and odd halves separately when the mesh is checked to be its own mirror
  // image in y = 0 (exact: the same answer as the full system to rounding); false forces the
  // full dense system (the reference the fast paths are tested and benchmarked against).
  bool mirror_symmetry = true;
  // Keeps the body-on-body blocks of a mirrored solve for the next call with a rigid motion of
  // the same mesh, which then assembles only the wall images' part (exact: the same numbers).
  // sweep() makes one when none is given; null = assemble everything every time.
  std::shared_ptr<BodyBlockCache> body_block;
  // The memory the solve may use, bytes; none = what the machine has (available_memory()).
  // predict() refuses a mesh whose dense solve would need more (tests inject a small one).
  std::optional<double> memory_limit;
};

struct Timing {
  double assemble = 0.0;  // s
  double solve = 0.0;     // s
  double post = 0.0;      // s: velocities, pressures, loads, added mass
};

struct Prediction {
  int panels = 0;
  Eigen::VectorXd phi;                               // perturbation potential per panel, m²/s
  Eigen::VectorXd sigma;                             // ∂φ/∂n = −U·n per panel, m/s
  std::vector<Eigen::Vector3d> velocity;             // total surface velocity per panel, m/s
  Eigen::VectorXd speed;                             // |V| per panel, m/s
  Eigen::VectorXd cp;                                // per panel
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, tunnel axes
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // N·m about mesh.pivot()
  Coefficients coefficients;
  Matrix6 added_mass = Matrix6::Zero();  // SI, about mesh.pivot() (zero when not asked)
  double residual = 0.0;                 // relative residual of the solve
  double rcond = 0.0;                    // reciprocal condition estimate (0 when unknown)
  bool mirrored = false;                 // solved as two mirror-symmetric halves
  bool body_block_reused = false;        // the body's own blocks came from options.body_block
  Timing timing;
};

// The memory the dense solve of `panels` panels needs, bytes: the influence matrix and its LU
// copy (8 N² bytes each; the wall's images add to the same entries, not to the size), plus
// the right-hand sides, solutions and panels, O(N). `mirrored`: the two half systems of a
// mirror-symmetric mesh, each (N/2)², with their LU copies: half the full system's.
double dense_solve_bytes(long panels, int right_hand_sides, bool mirrored = false);

// The memory this process can have: the physical memory (sysconf) or, when lower, the
// address-space limit (ulimit -v); `what` says which, for messages. 0 bytes when unknown.
struct MemoryLimit {
  double bytes = 0.0;
  std::string what;  // "this machine has 24 GB", "ulimit -v allows this process 4 GB"
};
MemoryLimit available_memory();

// Throws tl::InputError for a bad flow (zero speed, a component towards a wall), reference or
// mesh (no panels, NaN coordinates, a wall that cuts the body, too many panels for memory) and
// tl::NumericalError when the system cannot be solved reliably or any result is not finite.
Prediction predict(const Mesh& mesh, const Flow& flow, const PredictOptions& options);

// What predict() refuses in its input (flow, reference, mesh, wall, a gap the panels cannot
// resolve) without solving anything, so that a session can check every configuration before
// its first point. The memory is not checked here: it depends on the path the solve takes.
void check_input(const Mesh& mesh, const Flow& flow, const PredictOptions& options);

// The smallest distance from the mesh (its panel corners) to the wall; none without a wall.
std::optional<double> mesh_wall_gap(const Mesh& mesh);

}  // namespace tl::model
