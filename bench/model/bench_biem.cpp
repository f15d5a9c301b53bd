// bench_biem: BIEM stage times, peak memory and the speed-up over the exact dense path (a table).
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "model/biem/bie_system.hpp"
#include "model/biem/far_field.hpp"
#include "model/biem/system_matrix.hpp"
#include "model/biem/images.hpp"
#include "model/biem/influence.hpp"
#include "model/biem/mirror_symmetry.hpp"
#include "model/biem/solver.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/sweep.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/geometry_test_util.hpp"

namespace {

using namespace tl::model;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double peak_rss_gb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0 / 1e9;  // ru_maxrss is in kB on Linux
}

Vehicle sphere(int n, bool wall) {
  Vehicle v = testing::spheroid(1.0, 1.0, n, n);  // pivot at the centre
  v.name = "sphere";
  if (wall) v.placement.gap_over_d = 0.1;
  return v;
}

Vehicle csdl(int nt, int nx, double gap_over_d) {
  Vehicle v = load_vehicle(std::string(TL_SOURCE_DIR) + "/examples/csdl666.inp");
  v.nt = nt;
  v.nx = nx;
  v.placement.wall_height.reset();
  v.placement.gap_over_d = gap_over_d;
  return v;
}

// The exact dense path the fast ones are measured against: the full system, exact kernels,
// dense LU (the default GMRES's tolerance is one of the approximations measured).
PredictOptions exact_options(PredictOptions o) {
  o.mirror_symmetry = false;
  o.assembly.far_field_ratio = 0.0;
  o.solver = std::make_shared<DenseLuSolver>();
  return o;
}

// One predict() (7 right-hand sides) by the default path and, when asked, by the exact one.
void run(const std::string& name, const Vehicle& v, bool with_exact) {
  const auto t0 = Clock::now();
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  const double mesh_s = seconds_since(t0);
  PredictOptions o;
  o.reference = reference_for(profile);
  const Prediction p = predict(mesh, flow_for(v), o);
  const double total = mesh_s + p.timing.assemble + p.timing.solve + p.timing.post;
  const double rss = peak_rss_gb();
  std::string exact = "       -        -        -        -";
  if (with_exact) {
    const Prediction e = predict(mesh, flow_for(v), exact_options(o));
    const double e_total = mesh_s + e.timing.assemble + e.timing.solve + e.timing.post;
    // Differences from the exact path: Cs relative to |Cs| + |Cm| (Cs is zero unbounded, so
    // this is then an absolute difference), the added mass relative to its norm.
    const double scale = std::abs(e.coefficients.cs) + std::abs(e.coefficients.cm);
    const double d_cs = std::abs(p.coefficients.cs - e.coefficients.cs) / (scale > 1e-9 ? scale : 1.0);
    char buf[80];
    std::snprintf(buf, sizeof buf, "%8.3f %8.1f %8.1e %8.1e", e_total, e_total / total, d_cs,
                  (p.added_mass - e.added_mass).norm() / e.added_mass.norm());
    exact = buf;
  }
  std::printf("%-22s %6d %7.3f %8.3f %8.3f %7.3f %8.3f %7.2f %8.1e %9.5f %s\n", name.c_str(),
              p.panels, mesh_s, p.timing.assemble, p.timing.solve, p.timing.post, total, rss,
              p.residual, p.coefficients.cs, exact.c_str());
  std::fflush(stdout);
}

// The 84-case CSDL sweep of issue 14 (12 gaps x 7 pitches at 24 x 48), through sweep().
void run_sweep() {
  const Vehicle v = csdl(24, 48, 0.2);
  const Profile profile(v);
  PredictOptions o;
  o.reference = reference_for(profile);
  o.added_mass = false;  // as `tunnellab sweep`
  std::vector<double> gaps, pitches;
  for (int i = 1; i <= 12; ++i) gaps.push_back(0.05 * i);
  for (int i = -3; i <= 3; ++i) pitches.push_back(2.0 * i);
  const auto t0 = Clock::now();
  const auto rows = sweep(sweep_grid(pitches, gaps), sweep_meshes(v, profile), flow_for(v), o);
  const double total = seconds_since(t0);
  int reused = 0;
  for (const auto& r : rows) reused += r.body_block_reused ? 1 : 0;
  std::printf("CSDL sweep 24x48: %zu cases in %.3f s (%.4f s per case), body block reused in %d, "
              "peak RSS %.2f GB\n",
              rows.size(), total, total / static_cast<double>(rows.size()), reused, peak_rss_gb());
}

// The cost of one kernel evaluation, one thread: the exact flat-panel kernel and the far-field
// expansion, over field points 3–10 panel sizes away (the figure to beat: 140 ns).
void run_kernels() {
  using Eigen::Vector3d;
  const FlatPanel f = flat_panel(
      {Vector3d(0, 0, 0), Vector3d(0.1, 0.01, 0), Vector3d(0.1, 0.1, 0.01), Vector3d(0, 0.09, 0)}, 4);
  const PanelMultipole m = panel_multipole(f);
  const int n = 2000000;
  auto point = [](int i) {
    return Vector3d(0.01 * (i % 97), 0.013 * (i % 89) + 0.3, 0.02 * (i % 83) + 0.1);
  };
  double sink = 0.0;
  auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    const Influence c = influence(point(i), f);
    sink += c.source + c.dipole;
  }
  const double exact_ns = 1e9 * seconds_since(t0) / n;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    const Influence c = influence_far(point(i), m);
    sink += c.source + c.dipole;
  }
  const double far_ns = 1e9 * seconds_since(t0) / n;
  std::printf("kernel, one thread: exact %.1f ns, far field %.1f ns per evaluation (checksum %.6g)\n",
              exact_ns, far_ns, sink);
}

// The far field of a whole row, as the assembly uses it: the panels of a 4900-panel sphere at
// 400 of its centroids, one pair at a time (influence_far, the first round's) against the
// structure-of-arrays loop (FarFieldPanels::row, AVX2/FMA where the CPU has them), one thread,
// alternating three times in this run.
void run_far_rows() {
  const Vehicle v = sphere(70, false);
  const Mesh mesh = panelize(v, Profile(v));
  const std::vector<FlatPanel>& flat = mesh.flat_panels();
  std::vector<PanelMultipole> moments;
  for (const FlatPanel& f : flat) moments.push_back(panel_multipole(f));
  const FarFieldPanels soa(flat, AssemblyOptions{}.far_field_ratio);
  const int n = mesh.size(), rows = 400;
  std::vector<double> source(n), dipole(n), margin(n);
  double sink_pairs = 0.0, sink_rows = 0.0, worst = 0.0;
  for (int round = 0; round < 3; ++round) {
    auto t0 = Clock::now();
    for (int i = 0; i < rows; ++i) {
      const Eigen::Vector3d& p = mesh.panel(i * (n / rows)).centroid;
      for (int j = 0; j < n; ++j) {
        const Influence c = influence_far(p, moments[static_cast<std::size_t>(j)]);
        source[j] = c.source;
        dipole[j] = c.dipole;
      }
      for (int j = 0; j < n; ++j)
        if (!soa.near(p, j)) sink_pairs += source[j] + dipole[j];
    }
    const double pair_ns = 1e9 * seconds_since(t0) / (static_cast<double>(rows) * n);
    t0 = Clock::now();
    for (int i = 0; i < rows; ++i) {
      const Eigen::Vector3d& p = mesh.panel(i * (n / rows)).centroid;
      soa.row(p, source.data(), dipole.data(), margin.data());
      for (int j = 0; j < n; ++j)
        if (margin[j] > 0.0) sink_rows += source[j] + dipole[j];
    }
    const double row_ns = 1e9 * seconds_since(t0) / (static_cast<double>(rows) * n);
    worst = std::max(worst, std::abs(sink_rows - sink_pairs) / std::abs(sink_pairs));
    std::printf("far-field row, one thread, %d panels: per pair %.2f ns, vectorized row %.2f ns "
                "per evaluation (%.1fx; sums differ by %.1e relative)\n",
                n, pair_ns, row_ns, pair_ns / row_ns, worst);
  }
}

// The half systems' solve by LU and by GMRES (1e-10) side by side, 7 right-hand sides, with the
// wall: what the choice between them by size rests on.
void run_solvers(int n_side) {
  const Vehicle v = sphere(n_side, true);
  const Mesh mesh = panelize(v, Profile(v));
  const WallImages images(mesh);
  const auto map = detect_mirror_symmetry(mesh);
  if (!map) return;
  const Eigen::MatrixXd sigma = Eigen::MatrixXd::Random(mesh.size(), 7);
  const MirroredBieSystem s = assemble_mirrored(mesh, images, *map, split_even_odd(*map, sigma));
  for (int round = 0; round < 2; ++round) {
    auto t0 = Clock::now();
    const SolveResult lu_e = DenseLuSolver().solve(s.even.matrix, s.even.rhs);
    const SolveResult lu_o = DenseLuSolver().solve(s.odd.matrix, s.odd.rhs);
    const double lu_s = seconds_since(t0);
    t0 = Clock::now();
    const SolveResult gm_e = GmresSolver(1e-10).solve(s.even.matrix, s.even.rhs);
    const SolveResult gm_o = GmresSolver(1e-10).solve(s.odd.matrix, s.odd.rhs);
    const double gm_s = seconds_since(t0);
    const double diff = std::max((gm_e.x - lu_e.x).norm() / lu_e.x.norm(),
                                 (gm_o.x - lu_o.x).norm() / lu_o.x.norm());
    std::printf("half systems of the %d-panel sphere with the wall (%ld + %ld unknowns, 7 rhs): "
                "LU %.3f s, GMRES %.3f s (%d + %d iterations; %.1fx; solutions differ by %.1e)\n",
                mesh.size(), static_cast<long>(s.even.matrix.rows()),
                static_cast<long>(s.odd.matrix.rows()), lu_s, gm_s, gm_e.iterations,
                gm_o.iterations, lu_s / gm_s, diff);
  }
}

// The first touch of a 4900-panel sphere's two (N/2)² half matrices, row by row on every
// thread as the assembly writes them, in 4 KB pages and in huge pages, alternating.
void run_first_touch() {
  const Eigen::Index n = 2450;
  std::printf("first touch of two %ldx%ld matrices (%.0f MB), row by row on %d threads:", static_cast<long>(n),
              static_cast<long>(n), 2.0 * 8.0 * n * n / 1e6, omp_get_max_threads());
  for (int round = 0; round < 4; ++round) {
    const bool huge = round % 2 == 1;
    const auto t0 = Clock::now();
    // Eigen's own matrix takes plain malloc'ed 4 KB pages; SystemMatrix its advised storage.
    auto touch = [n](auto& a, auto& b) {
      a.resize(n, n);
      b.resize(n, n);
#pragma omp parallel for schedule(dynamic, 8)
      for (Eigen::Index r = 0; r < n; ++r) {
        a.row(r).setConstant(1.0);
        b.row(r).setConstant(1.0);
      }
    };
    if (huge) {
      SystemMatrix a, b;
      touch(a, b);
    } else {
      RowMajorMatrixXd a, b;
      touch(a, b);
    }
    std::printf(" %s %.3f s%s", huge ? "huge" : "4 KB", seconds_since(t0), round == 3 ? "\n" : ",");
  }
}

}  // namespace

int main(int argc, char** argv) {
  // --quick: the sizes up to ~2000 panels; --exact-up-to N: compare with the exact dense path
  // up to N panels (default 2100: beyond it the exact path takes minutes).
  // --sweep-only: only the 84-case sweep (for a profile of it).
  bool quick = false, sweep_only = false;
  int exact_up_to = 2100;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[a], "--sweep-only") == 0) sweep_only = true;
    else if (std::strcmp(argv[a], "--exact-up-to") == 0 && a + 1 < argc)
      exact_up_to = std::atoi(argv[++a]);
  }
  try {
    std::printf(
        "bench_biem: predict() with 7 right-hand sides (the stream and six unit motions); "
        "'exact' is the full dense system with exact kernels in the same run\n");
    std::printf("threads: %d OpenMP, %u hardware; OMP_WAIT_POLICY=%s\n", omp_get_max_threads(),
                std::thread::hardware_concurrency(),
                std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "(unset)");
    if (sweep_only) {
      run_sweep();
      return 0;
    }
    run_kernels();
    run_far_rows();
    run_first_touch();
    std::printf("%-22s %6s %7s %8s %8s %7s %8s %7s %8s %9s %8s %8s %8s %8s\n", "case", "panels",
                "mesh s", "assem s", "solve s", "post s", "total s", "peak GB", "residual", "Cs",
                "exact s", "speed-up", "dCs", "dm/m");
    run("CSDL 666, gap/D 0.2", csdl(15, 60, 0.2), true);
    const int sizes[] = {30, 45, 70, 100};
    const int count = quick ? 2 : 4;
    for (int i = 0; i < count; ++i) {
      const bool exact = sizes[i] * sizes[i] <= exact_up_to;
      run("sphere, unbounded", sphere(sizes[i], false), exact);
      run("sphere, gap/D 0.1", sphere(sizes[i], true), exact);
    }
    run_sweep();
    for (const int side : {30, 45, 70}) run_solvers(side);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_biem: %s\n", e.what());
    return 1;
  }
  return 0;
}
