// The structure-of-arrays far field and its loop, cloned for AVX2/FMA and dispatched at run time.
#include "model/biem/far_field.hpp"

#include <cmath>

#include "model/biem/influence.hpp"

namespace tl::model {
namespace {

// The build is baseline x86-64 (it must run on any x86-64); the clones for x86-64-v4 (AVX-512)
// and x86-64-v3 (AVX2, FMA) are chosen by the loader on machines that have them: eight or four
// pairs per instruction instead of two. v4 against v3 on the Zen 5 development VM, bench_biem's
// far-field row (with the near test) during a build: 9.1-9.3 against 9.9-12.3 ns per pair.
// This file is compiled with -fno-math-errno (model/CMakeLists.txt): otherwise sqrt keeps a
// scalar errno path and the loop is not vectorized.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define TL_FAR_FIELD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define TL_FAR_FIELD_CLONES
#endif

struct Arrays {
  const double *cx, *cy, *cz, *nx, *ny, *nz, *area, *trace, *jxx, *jxy, *jxz, *jyy, *jyz, *jzz,
      *near_distance2;
};

// influence_far()'s formula over all panels; see influence.hpp for the expansion.
TL_FAR_FIELD_CLONES
void far_row(double px, double py, double pz, const Arrays& a, int n, double* __restrict source,
             double* __restrict dipole, double* __restrict margin) {
  for (int j = 0; j < n; ++j) {
    const double rx = px - a.cx[j], ry = py - a.cy[j], rz = pz - a.cz[j];
    // d = 0 (the panel's own centroid) gives infinities here; such a pair is always near and
    // replaced by the caller, and a branch would stop the vectorization.
    const double d2 = rx * rx + ry * ry + rz * rz;
    margin[j] = d2 - a.near_distance2[j];
    const double inv_d = 1.0 / std::sqrt(d2);
    const double inv_d2 = inv_d * inv_d;
    const double inv_d3 = inv_d * inv_d2;
    const double inv_d5 = inv_d3 * inv_d2;
    const double z = rx * a.nx[j] + ry * a.ny[j] + rz * a.nz[j];
    const double rjr = a.jxx[j] * rx * rx + a.jyy[j] * ry * ry + a.jzz[j] * rz * rz +
                       2.0 * (a.jxy[j] * rx * ry + a.jxz[j] * rx * rz + a.jyz[j] * ry * rz);
    const double tr = a.trace[j];
    source[j] = a.area[j] * inv_d + 0.5 * (3.0 * rjr - d2 * tr) * inv_d5;
    dipole[j] = a.area[j] * z * inv_d3 + 7.5 * rjr * z * inv_d5 * inv_d2 - 1.5 * tr * z * inv_d5;
  }
}

}  // namespace

FarFieldPanels::FarFieldPanels(const std::vector<FlatPanel>& panels, double ratio) {
  const std::size_t n = panels.size();
  for (auto* v : {&cx_, &cy_, &cz_, &nx_, &ny_, &nz_, &area_, &trace_, &jxx_, &jxy_, &jxz_, &jyy_,
                  &jyz_, &jzz_, &near_distance2_})
    v->reserve(n);
  for (const FlatPanel& f : panels) {
    const PanelMultipole m = panel_multipole(f);  // the one owner of the moments
    cx_.push_back(m.centroid.x());
    cy_.push_back(m.centroid.y());
    cz_.push_back(m.centroid.z());
    nx_.push_back(m.normal.x());
    ny_.push_back(m.normal.y());
    nz_.push_back(m.normal.z());
    area_.push_back(m.area);
    trace_.push_back(m.second_moment.trace());
    jxx_.push_back(m.second_moment(0, 0));
    jxy_.push_back(m.second_moment(0, 1));
    jxz_.push_back(m.second_moment(0, 2));
    jyy_.push_back(m.second_moment(1, 1));
    jyz_.push_back(m.second_moment(1, 2));
    jzz_.push_back(m.second_moment(2, 2));
    near_distance2_.push_back(ratio * ratio * m.radius * m.radius);
  }
}

void FarFieldPanels::row(const Eigen::Vector3d& p, double* source, double* dipole,
                         double* margin) const {
  const Arrays a{cx_.data(),  cy_.data(),   cz_.data(),    nx_.data(),  ny_.data(),
                 nz_.data(),  area_.data(), trace_.data(), jxx_.data(), jxy_.data(),
                 jxz_.data(), jyy_.data(),  jyz_.data(),   jzz_.data(), near_distance2_.data()};
  far_row(p.x(), p.y(), p.z(), a, size(), source, dipole, margin);
}

}  // namespace tl::model
