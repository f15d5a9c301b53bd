// predict(): mesh + flow → potential, surface velocity, pressure, loads, coefficients, added mass.
#include "model/prediction/prediction.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "model/geometry/vehicle.hpp"
#include "model/biem/added_mass.hpp"
#include "model/biem/mirror_symmetry.hpp"
#include "model/biem/pressure_forces.hpp"
#include "model/biem/surface_velocity.hpp"

namespace tl::model {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

// The lowest panel corner (the one nearest the wall) and the panel it belongs to: one pass
// serves both the gap and the size of the panel that must resolve it.
struct LowestCorner {
  double z = std::numeric_limits<double>::infinity();
  int panel = 0;
};

LowestCorner lowest_corner(const Mesh& mesh) {
  LowestCorner out;
  for (int i = 0; i < mesh.size(); ++i)
    for (const auto& c : mesh.panel(i).corners)
      if (c.z() < out.z) out = {c.z(), i};
  return out;
}

// The flow in the gap changes over the gap's own width; panels ten times wider than it cannot
// follow it, and what they give is not a prediction (gap/D 1e-9 gave Cs 0.166 at 8x20 panels and
// 0.342 at 16x40, with no word said). A gap below a tenth of the size of the panel nearest the
// wall is refused; every case the accuracy tests resolve is far above it (the 16x16 sphere at
// gap/D 0.05: its bottom panel is about 0.1 x 0.2 D, radius 0.11 D, so the gap is about half its
// radius).
void check_gap_is_resolved(const Mesh& mesh, const LowestCorner& lowest) {
  constexpr double kMinGapOverPanelRadius = 0.1;
  const double gap = lowest.z + *mesh.wall_height();
  const double radius = mesh.flat_panels()[static_cast<std::size_t>(lowest.panel)].radius;
  if (gap >= kMinGapOverPanelRadius * radius) return;
  // Panel sizes scale as 1/count both ways: the counts that bring the nearest panel down.
  const double refine = kMinGapOverPanelRadius * radius / gap;
  const double around = std::ceil(mesh.nt() * refine), along = std::ceil(mesh.nx() * refine);
  std::string what = "the smallest gap to the wall, " + format_significant(gap, 3) +
                     " m, is less than a tenth of the panel next to it (" +
                     format_significant(radius, 3) +
                     " m from its centre to its corners): the panels cannot resolve the flow in "
                     "the gap, and the answer would not be a prediction; ";
  if (around * along <= static_cast<double>(kMaxPanels))
    what += "use about " + format_significant(around, 6) + "x" + format_significant(along, 6) +
            " panels or a larger gap";
  else
    what += "no mesh TunnelLab makes resolves it (it would need about " +
            format_significant(around * along, 2) + " panels): use a larger gap";
  throw InputError("", 0, "height", what);
}

void validate(const Mesh& mesh, const Flow& flow, const PredictOptions& options) {
  if (!flow.velocity.allFinite() || !(flow.velocity.norm() > 0.0) ||
      !std::isfinite(flow.velocity.norm()))
    throw InputError("", 0, "velocity", "the onset speed must be a positive finite number");
  if (mesh.wall_height() && flow.velocity.z() != 0.0)
    throw InputError("", 0, "velocity",
                     "the onset flow must be parallel to the wall (no z component) when there is "
                     "a wall: the wall images hold only for such a stream");
  if (!positive_finite(flow.density))
    throw InputError("", 0, "density", "the density must be a positive finite number");
  if (!positive_finite(options.reference.frontal_area))
    throw InputError("", 0, "frontal_area", "the reference area S must be positive");
  if (!positive_finite(options.reference.length))
    throw InputError("", 0, "length", "the reference length L must be positive");
  if (mesh.nt() < 3 || mesh.nx() < 2 || mesh.size() != mesh.nt() * mesh.nx())
    throw InputError("", 0, "panels",
                     "the mesh needs at least 3 panels around and 2 along, stored ring by ring "
                     "(got nt = " +
                         std::to_string(mesh.nt()) + ", nx = " + std::to_string(mesh.nx()) + ", " +
                         std::to_string(mesh.size()) + " panels)");
  if (!mesh.pivot().allFinite()) throw InputError("", 0, "pivot", "the pivot is not finite");
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panel(i);
    bool finite = p.centroid.allFinite() && p.normal.allFinite() && std::isfinite(p.area);
    for (const auto& c : p.corners) finite = finite && c.allFinite();
    if (!finite || !(p.area > 0.0))
      throw InputError("", 0, "panels",
                       "panel " + std::to_string(i) + " has a non-finite or zero-area geometry");
  }
  if (mesh.wall_height()) {
    if (!std::isfinite(*mesh.wall_height()))
      throw InputError("", 0, "height", "the wall height is not finite");
    const LowestCorner lowest = lowest_corner(mesh);
    const double gap = lowest.z + *mesh.wall_height();
    if (!(gap > 0.0)) {
      std::ostringstream s;
      // The panels' corners stand a little outside the true surface (they straddle it), so a
      // gap smaller than that lands here too, not only a wall inside the body.
      s << "the panelled body reaches or crosses the wall z = -" << *mesh.wall_height()
        << " m (smallest gap " << format_significant(gap, 3)
        << " m, measured on the panels' corners, which stand slightly outside the true "
           "surface): use a larger gap, or a wall further away";
      throw InputError("", 0, "height", s.str());
    }
    check_gap_is_resolved(mesh, lowest);
  }
}

// Refuses, before anything is allocated, a mesh whose solve would need more memory than
// the process may have.
void check_memory(const Mesh& mesh, const PredictOptions& options, bool mirrored) {
  const int columns = options.added_mass ? 7 : 1;
  double need = dense_solve_bytes(mesh.size(), columns, mirrored);
  if (mirrored && options.body_block) need += BodyBlockCache::bytes(mesh.size());
  const MemoryLimit limit =
      options.memory_limit ? MemoryLimit{*options.memory_limit,
                                         "the limit given is " + format_gigabytes(*options.memory_limit)}
                           : available_memory();
  if (limit.bytes > 0.0 && need > limit.bytes) {
    throw InputError("", 0, "panels",
                     std::to_string(mesh.size()) + " panels need about " + format_gigabytes(need) +
                         " for the dense influence matrices; " + limit.what + ": use fewer panels");
  }
}

// The potentials for every column of sigma: the two mirror halves when `map` is given, else
// the full system.
SolveResult solve_potentials(const Mesh& mesh, const WallImages& images,
                             const std::optional<MirrorMap>& map, const Eigen::MatrixXd& sigma,
                             const PredictOptions& options, Prediction& out) {
  Timing& timing = out.timing;
  const auto solver = options.solver ? options.solver : default_solver();
  auto t0 = Clock::now();
  if (!map) {
    const BieSystem system = assemble(mesh, images, sigma, options.assembly);
    timing.assemble = seconds_since(t0);
    t0 = Clock::now();
    SolveResult solved = solver->solve(system.matrix, system.rhs);
    timing.solve = seconds_since(t0);
    return solved;
  }
  const MirrorSplit split = split_even_odd(*map, sigma);
  MirroredBieSystem system;
  if (options.body_block) {
    const int reused = options.body_block->reuses();
    system = assemble_mirrored(mesh, images, *map, split, BlockPart::images, options.assembly);
    const MirroredBlocks& body = options.body_block->blocks(mesh, *map, options.assembly);
    out.body_block_reused = options.body_block->reuses() > reused;
    system.even.matrix += body.even_matrix;
    system.odd.matrix += body.odd_matrix;
    system.even.rhs.noalias() -= body.even_source * split.even;
    system.odd.rhs.noalias() -= body.odd_source * split.odd;
  } else {
    system = assemble_mirrored(mesh, images, *map, split, BlockPart::all, options.assembly);
  }
  timing.assemble = seconds_since(t0);
  t0 = Clock::now();
  const HalfSolutions halves = solve_side_by_side(*solver, system.even.matrix, system.even.rhs,
                                                  system.odd.matrix, system.odd.rhs);
  const SolveResult& even = halves.even;
  const SolveResult& odd = halves.odd;
  SolveResult both;
  both.x = join_even_odd(*map, even.x, odd.x);
  // The full matrix is block-diagonal in the even/odd basis: its residual and its condition
  // are those of the worse half.
  both.residual = std::max(even.residual, odd.residual);
  both.rcond = std::min(even.rcond, odd.rcond);
  both.iterations = std::max(even.iterations, odd.iterations);
  timing.solve = seconds_since(t0);
  return both;
}

void require_finite(bool ok, const char* what) {
  if (!ok) throw NumericalError(std::string("BIEM: the ") + what + " is not finite");
}

}  // namespace

double dense_solve_bytes(long panels, int right_hand_sides, bool mirrored) {
  const double n = static_cast<double>(panels);
  // Per panel: the mesh and flat panels (~600 B), the source row of each assembling thread, and
  // σ, the right-hand sides, the solution and the residual (4 × 8 B per right-hand side; the
  // mirrored halves hold an even and an odd copy of each, on half the panels). The matrices:
  // the system (full, or its two halves) and LU's working copy of one of them; the source
  // matrices are multiplied into the right-hand sides as they are made, never stored.
  const double half = n / 2.0;
  const double matrices = mirrored ? 3.0 * 8.0 * half * half : 2.0 * 8.0 * n * n;
  return matrices + n * (600.0 + 32.0 * right_hand_sides);
}

MemoryLimit available_memory() {
  MemoryLimit out;
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) {
    out.bytes = static_cast<double>(pages) * static_cast<double>(page);
    out.what = "this machine has " + format_gigabytes(out.bytes);
  }
  rlimit as{};
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY) {
    const double cap = static_cast<double>(as.rlim_cur);
    if (out.bytes <= 0.0 || cap < out.bytes) {
      out.bytes = cap;
      out.what = "this process may use " + format_gigabytes(cap) + " (ulimit -v)";
    }
  }
  return out;
}

std::optional<double> mesh_wall_gap(const Mesh& mesh) {
  if (!mesh.wall_height()) return std::nullopt;
  return lowest_corner(mesh).z + *mesh.wall_height();
}

void check_input(const Mesh& mesh, const Flow& flow, const PredictOptions& options) {
  validate(mesh, flow, options);
}

Prediction predict(const Mesh& mesh, const Flow& flow, const PredictOptions& options) {
  validate(mesh, flow, options);
  const int n = mesh.size();
  const double speed = flow.velocity.norm();
  Prediction out;
  out.panels = n;

  const std::optional<MirrorMap> map =
      options.mirror_symmetry ? detect_mirror_symmetry(mesh) : std::nullopt;
  check_memory(mesh, options, map.has_value());
  out.mirrored = map.has_value();

  const int columns = options.added_mass ? 7 : 1;
  Eigen::MatrixXd sigma(n, columns);
  for (int i = 0; i < n; ++i) sigma(i, 0) = -flow.velocity.dot(mesh.panel(i).normal);
  const Eigen::MatrixXd modes = options.added_mass ? generalized_normals(mesh) : Eigen::MatrixXd();
  if (options.added_mass) sigma.rightCols(6) = modes;
  const SolveResult solved =
      solve_potentials(mesh, WallImages(mesh), map, sigma, options, out);
  out.residual = solved.residual;
  out.rcond = solved.rcond;

  const auto t0 = Clock::now();
  out.phi = solved.x.col(0);
  out.sigma = sigma.col(0);
  out.velocity = surface_velocity(mesh, out.phi, flow.velocity);
  out.speed.resize(n);
  for (int i = 0; i < n; ++i) out.speed(i) = out.velocity[i].norm();
  const PressureLoads loads = pressure_loads(mesh, out.velocity, speed, flow.density);
  out.cp = loads.cp;
  out.force = loads.force;
  out.moment = loads.moment;
  out.coefficients = coefficients(out.force, out.moment, speed, flow.density, options.reference);
  if (options.added_mass)
    out.added_mass = added_mass(mesh, solved.x.rightCols(6), flow.density);
  require_finite(out.phi.allFinite() && out.speed.allFinite(), "surface solution");
  require_finite(out.force.allFinite() && out.moment.allFinite(), "force or moment");
  require_finite(out.added_mass.allFinite(), "added-mass matrix");
  out.timing.post = seconds_since(t0);
  return out;
}

}  // namespace tl::model
