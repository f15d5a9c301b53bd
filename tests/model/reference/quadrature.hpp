// Spectral quadrature over an ellipsoid of revolution, and the loads of a potential flow on it.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace tl::model::reference {

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n from the Chebyshev guesses;
// nodes to 1e-15).
struct GaussRule {
  std::vector<double> node, weight;
};
GaussRule gauss_legendre(int n);

// A prolate (a >= b) or oblate ellipsoid of revolution with semi-axis a along its own axis and b
// around it, its centre at `centre`, its axis pitched by `pitch` radians about +y (bow, the
// x = -a end, up for pitch > 0: the panelizer's convention). The surface is parametrized by
// ξ ∈ (0, π) from the bow (x = -a cos ξ, radius b sin ξ) and ϕ around (y = r sin ϕ, z = r cos ϕ);
// Gauss-Legendre in ξ and the midpoint rule in ϕ integrate a smooth function over the surface
// spectrally (the integrand is smooth and periodic in ϕ, and smooth in ξ up to the poles, where
// dS = r |dP/dξ| dξ dϕ vanishes like sin ξ).
struct Spheroid {
  double a = 1.0, b = 1.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double pitch = 0.0;
};

// Points on the surface with their outward (into the fluid) unit normals and area weights.
// With `half`, only y >= 0 (ϕ in (0, π)) and each weight doubled: enough for an integrand even in y.
struct SurfaceSample {
  std::vector<Eigen::Vector3d> point, normal;
  std::vector<double> weight;
};
SurfaceSample sample_surface(const Spheroid& body, int n_xi, int n_phi, bool half = false);

// Surface points of the body at parametric angles (ξ, ϕ), with their outward normals.
Eigen::Vector3d surface_point(const Spheroid& body, double xi, double phi);
Eigen::Vector3d surface_normal(const Spheroid& body, double xi, double phi);

// The loads of a steady stream U (along `onset`, |onset| = U) on the body, from the total
// surface velocity V(x): p − p∞ = ½ρ(U² − |V|²), F = −∬ p n dS = ½ρ ∬ |V|² n dS and
// M = ½ρ ∬ |V|² (x − pivot) × n dS (the constant part integrates to zero on a closed surface).
// `sample` must be a full surface or, for a flow even in y, a half one (then F_y = M_x = M_z = 0).
struct Loads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};
Loads pressure_loads(const SurfaceSample& sample,
                     const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& velocity,
                     const Eigen::Vector3d& pivot, double density, bool half);

}  // namespace tl::model::reference
