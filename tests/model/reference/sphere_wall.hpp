// The exact potential flow about a sphere near a plane wall, by a multipole series and its image.
#pragma once

#include <Eigen/Core>

namespace tl::model::reference {

// A sphere of radius a, centre at height h above the wall z = −h (the sphere's centre at the
// origin), in a stream U along +x parallel to the wall, and moving parallel or normal to it.
//
// Method. The perturbation potential is a sum of irregular solid harmonics about the centre,
// each paired with its mirror image in the wall, which satisfies ∂φ/∂z = 0 on the wall term by
// term:  φ(p) = Σ_{n=1..N} A_n [H_n(p) + H_n(p*)],  p* = (x, y, −2h − z).  With the polar axis
// along z (through the centre and its image) a stream or motion along x excites only the
// azimuthal order m = 1, H_n = a^{n+1} x P_n'(z/r)/r^{n+2} (= r^{−n−1} P_n^1(cos θ) cos ϕ up to
// a constant); motion along z only m = 0, H_n = a^{n+1} P_n(z/r)/r^{n+1}. The A_n make
// ∂φ/∂n = −U n_x (stream) or n_z (heave) on the sphere in the least-squares sense over 2N + 16
// Gauss–Legendre points of one meridian, weighted by the Gauss weights: with the image terms
// expanded about the centre this is the Galerkin projection onto the P_n^m, i.e. the classical
// image-series solution truncated at order N. The truncation error falls geometrically, like
// λ^{2N} with λ = (h − sqrt(h² − a²))/a (e^{−μ0} of the bispherical coordinates), so N is chosen from the gap
// (`default_order`); the tests show the digits it gives.
//
// Loads: F = ½ρ ∬ |V|² n dS by a spectral (Gauss × midpoint) quadrature of the sphere;
// added mass m = −ρ ∬ φ_k n_k dS over the same points, reported over ½ρV (1 unbounded).
// Cs = −F_z/(½ρU² π a²), positive towards the wall.
class SphereNearWall {
 public:
  // gap_over_d = (h − a)/(2a) > 0. order 0 picks default_order(gap_over_d).
  explicit SphereNearWall(double gap_over_d, int order = 0);

  static int default_order(double gap_over_d);

  double cs() const { return cs_; }
  // Added mass parallel to the wall (surge; sway is the same by the symmetry about z) and
  // normal to it (heave), over ½ρV.
  double parallel_added_mass() const { return parallel_; }
  double normal_added_mass() const { return normal_; }
  // Largest |∂φ/∂n − given| / U over a check grid off the collocation points (stream problem).
  double boundary_residual() const { return residual_; }
  int order() const { return order_; }

  // The total velocity of the stream problem (U = 1, a = 1, centre at the origin, wall z = −h).
  Eigen::Vector3d velocity(const Eigen::Vector3d& p) const;
  double potential(const Eigen::Vector3d& p) const;  // its perturbation potential φ
  double height() const { return h_; }  // h/a

 private:
  double h_ = 0.0;
  int order_ = 0;
  Eigen::VectorXd stream_, heave_;  // A_n of the m = 1 stream and m = 0 heave problems
  double cs_ = 0.0, parallel_ = 0.0, normal_ = 0.0, residual_ = 0.0;
};

}  // namespace tl::model::reference
