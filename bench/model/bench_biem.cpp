// bench_biem: time of BIEM assembly, solve and post-processing against panel count (a table).
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <thread>

#include "model/geometry/panelizer.hpp"
#include "model/biem/openmp_policy.hpp"
#include "model/prediction/prediction.hpp"
#include "model/geometry/profile.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/vehicle_prediction.hpp"

namespace {

using namespace tl::model;

struct Case {
  std::string name;
  Vehicle vehicle;
};

Vehicle sphere(int n, bool wall) {
  Vehicle v;
  v.name = "sphere";
  v.shape = Spheroid{1.0, 1.0};
  v.pivot = Eigen::Vector3d(0.5, 0.0, 0.0);
  v.nt = n;
  v.nx = n;
  if (wall) v.placement.gap_over_d = 0.1;
  return v;
}

void run(const std::string& name, const Vehicle& v) {
  const auto t0 = std::chrono::steady_clock::now();
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  const double mesh_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  PredictOptions o;
  o.reference = reference_for(profile);
  const Prediction p = predict(mesh, flow_for(v), o);
  const double total = mesh_s + p.timing.assemble + p.timing.solve + p.timing.post;
  std::printf("%-22s %7d %9.3f %10.3f %9.3f %9.3f %9.3f %10.1e %9.5f\n", name.c_str(), p.panels,
              mesh_s, p.timing.assemble, p.timing.solve, p.timing.post, total, p.residual,
              p.coefficients.cs);
  std::fflush(stdout);
}

}  // namespace

TL_PASSIVE_OPENMP_WAIT;  // as tunnellab does

int main(int argc, char** argv) {
  // --quick: only the two smallest sizes (a smoke run); default: the full table.
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  try {
    std::printf(
        "bench_biem: BIEM time against panel count (predict(): 7 right-hand sides: the "
        "stream and six unit motions)\n");
    std::printf("threads: %d OpenMP (assembly, surface gradient); %u hardware\n",
                omp_get_max_threads(), std::thread::hardware_concurrency());
    std::printf("%-22s %7s %9s %10s %9s %9s %9s %10s %9s\n", "case", "panels", "mesh s",
                "assemble s", "solve s", "post s", "total s", "residual", "Cs");
    const int sizes[] = {20, 40, 60, 80};
    const int count = quick ? 2 : 4;
    for (int i = 0; i < count; ++i) {
      run("sphere, unbounded", sphere(sizes[i], false));
      run("sphere, gap/D 0.1", sphere(sizes[i], true));
    }
    Vehicle csdl = load_vehicle(std::string(TL_SOURCE_DIR) + "/examples/csdl666.inp");
    csdl.nt = 15;
    csdl.nx = 60;
    csdl.placement.wall_height.reset();
    csdl.placement.gap_over_d = 0.2;
    run("CSDL 666, gap/D 0.2", csdl);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_biem: %s\n", e.what());
    return 1;
  }
  return 0;
}
