// The surface velocity: onset flow plus the tangential gradient of the panel potentials (§3.4).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "model/geometry/mesh.hpp"

namespace tl::model {

// The panels whose potentials enter the fit at panel (k, l): the 3 x 3 block of rings k-1..k+1
// and meridians l-1..l+1 (wrapping around the seam); at a pole ring, the pole ring's panels
// l-2..l+2 and those across the pole, and the next ring's l-1..l+1.
std::vector<int> gradient_stencil(const Mesh& mesh, int k, int l);

// The surface gradient of φ at every panel centroid, and the surface normal there.
// Away from the pole rings: centred differences in the mesh's indices (k along, l around) of
// both φ and the centroids, of fourth order (five points) where the rings allow, second order on
// the rings next to a pole; with τ_k, τ_l the centroids' differences and φ_k, φ_l φ's,
// ∇_s φ is the vector in their span with ∇_s φ·τ_k = φ_k, ∇_s φ·τ_l = φ_l, and the normal is
// τ_k × τ_l. Only the panel's own row and column enter, so the slope around is not averaged with
// the neighbouring rings' (a 3 × 3 least-squares quadratic has no ξ²η term and so mixes in
// h_ξ² ∂³φ/∂ξ²∂η / 3, and the along slope h_η² ∂³φ/∂ξ∂η² / 3: that cost the L/D 6 spheroid near
// the wall −2.3 % of Cs at 40 × 80 with the exact φ; this is +0.03 %, the integration's own).
// At the pole rings (triangles around the pole) and on meshes of fewer than 6 around:
// least-squares quadratics over the panel's stencil, in the panel's plane coordinates (ξ, η):
// φ ≈ c + a ξ + b η + A ξ² + B ξη + C η² and, with the same matrix, the height ζ of the
// stencil's centroids above that plane. The height fit gives the surface's tangents
// τ_ξ = t1 + ζ_ξ n, τ_η = t2 + ζ_η n at the centroid, and ∇_s φ is the tangent vector with
// ∇_s φ·τ_ξ = a, ∇_s φ·τ_η = b. Using the fitted surface instead of the panel's plane matters at
// the pole triangles, whose plane is tilted O(h) from the surface: with the plane, the normal
// velocity leaks into the fitted slope and the speed there is only first order.
struct SurfaceGradient {
  std::vector<Eigen::Vector3d> gradient;  // ∇_s φ, tangent to the fitted surface
  std::vector<Eigen::Vector3d> normal;    // unit normal of the fitted surface (into the fluid)
};
SurfaceGradient surface_gradient(const Mesh& mesh, const Eigen::VectorXd& phi);

// The total surface velocity V = U − (U·n) n + ∇_s φ at every centroid, n the fitted surface
// normal (the boundary condition makes the normal part of U + ∇φ zero).
std::vector<Eigen::Vector3d> surface_velocity(const Mesh& mesh, const Eigen::VectorXd& phi,
                                              const Eigen::Vector3d& onset);

}  // namespace tl::model
