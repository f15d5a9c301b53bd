// A spheroid near a plane wall (or unbounded), pitched or not, by the method of fundamental
// solutions: independent of the panel code, converged by adding sources.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>

#include "tests/model/reference/quadrature.hpp"

namespace tl::model::reference {

// Method. The perturbation potential is a sum of point sources inside the body, each with its
// image in the wall z = −h (which makes ∂φ/∂z = 0 there exactly) and, since every case here is
// symmetric about y = 0, its mirror in y = 0 with the same strength:
//   φ(p) = Σ_j q_j Σ_{s ∈ {s_j, s̄_j}} [1/|p − s| + 1/|p − s*|],  s* = (s_x, s_y, −2h − s_z).
// The sources sit on the confocal spheroid of semi-axes (a_s, b_s), b_s = source_depth · b,
// a_s² − b_s² = a² − b² (a scaled sphere for a = b): it surrounds the focal segment, where the
// unbounded solution's continuation into the body is singular, and follows the body into its
// ends. `rings` rings uniform in the parametric angle ξ (so clustered towards the ends, like the
// surface), `around` sources on each half ring. The strengths make ∂φ/∂n = g on the true surface
// in the least-squares sense over the Gauss × midpoint surface sample with twice as many points
// each way, each row weighted by sqrt(dS) (so it is the L2 norm of the error on the surface that is
// minimized), by column-pivoted QR. The same factorization gives the stream (g = −U·n) and the
// unit motions (g = n_x, n_z, ((x − pivot) × n)_y). Loads and added masses are integrated over
// the same spectral sample from the analytic φ and ∇φ.
//
// Accuracy. Nothing is assumed: boundary_residual() is the largest |∂φ/∂n − g|/U at the
// midpoints between collocation points, and the tests show Cs, Cm and the added masses settle
// to the digits they use as the sources are doubled, and agree with Lamb (unbounded) and the
// sphere's image series (sphere near the wall).
struct MfsOptions {
  int rings = 64;
  int around = 8;             // per half ring (y > 0)
  double source_depth = 0.6;  // b_s / b
};

struct MfsResult {
  // Stream U = 1 along +x, ρ = 1; S = π b², L = 2a (the panel code's references for a spheroid).
  double cs = 0.0;  // −F_z/(½ρU²S), towards the wall > 0
  double cm = 0.0;  // M_y/(½ρU²SL) about the pivot
  double cx = 0.0;  // F_x/(½ρU²S): 0 (d'Alembert), a check
  // Added masses in tunnel axes over ρV (V = 4/3 π a b²): surge m_xx, heave m_zz; pitch m_55
  // about the pivot over ρV (a² + b²)/5. Unbounded and unpitched these are Lamb's k1, k2, k'.
  double k_surge = 0.0, k_heave = 0.0, k_pitch = 0.0;
  double boundary_residual = 0.0;
  int sources = 0;  // unknowns (source pairs)
  // The stream's perturbation potential φ and its gradient ∇φ anywhere in the fluid or on the
  // surface (the total velocity is U + ∇φ): for feeding each stage of the panel code the exact
  // answer. They hold the sources and strengths, so they outlive the call.
  std::function<double(const Eigen::Vector3d&)> potential;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> perturbation_velocity;
};

// wall_height: the wall is at z = −h (h from the body's centre, which is body.centre's z + h
// above it); none = unbounded. pivot: where moments are taken (default the centre).
MfsResult mfs_spheroid(const Spheroid& body, std::optional<double> wall_height,
                       const MfsOptions& options = {},
                       std::optional<Eigen::Vector3d> pivot = std::nullopt);

// The wall height (from the wall to z = 0) that leaves the smallest gap between the pitched
// spheroid's surface and the wall equal to gap_over_d · 2b, for a body centred at the origin:
// the lowest point of a pitched spheroid is at z = −sqrt(a² sin²θ + b² cos²θ).
double spheroid_wall_height(double a, double b, double pitch, double gap_over_d);

}  // namespace tl::model::reference
