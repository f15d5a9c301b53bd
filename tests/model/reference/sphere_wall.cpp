// The sphere-and-image multipole series: harmonics, the least-squares fit, loads and added mass.
#include "tests/model/reference/sphere_wall.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tests/model/reference/quadrature.hpp"

namespace tl::model::reference {
namespace {

using Eigen::Vector3d;

// P_n, P_n' and P_n'' at μ for n = 0..N (three-term and derivative recurrences; the derivative
// ones are sums of bounded terms and stable up to the poles).
struct Legendre {
  std::vector<double> p, dp, ddp;
};
Legendre legendre(int order, double mu) {
  Legendre l;
  l.p.assign(order + 1, 0.0);
  l.dp.assign(order + 1, 0.0);
  l.ddp.assign(order + 1, 0.0);
  l.p[0] = 1.0;
  if (order >= 1) {
    l.p[1] = mu;
    l.dp[1] = 1.0;
  }
  for (int n = 2; n <= order; ++n) {
    l.p[n] = ((2.0 * n - 1.0) * mu * l.p[n - 1] - (n - 1.0) * l.p[n - 2]) / n;
    l.dp[n] = l.dp[n - 2] + (2.0 * n - 1.0) * l.p[n - 1];
    l.ddp[n] = l.ddp[n - 2] + (2.0 * n - 1.0) * l.dp[n - 1];
  }
  return l;
}

// Value and gradient of H_n at p (a = 1) for n = 1..N, of azimuthal order m (1 or 0).
void harmonics(int m, int order, const Vector3d& p, std::vector<double>* value,
               std::vector<Vector3d>* gradient) {
  const double r = p.norm();
  const double mu = p.z() / r;
  const Legendre l = legendre(order, mu);
  const Vector3d dmu = Vector3d(-p.z() * p.x(), -p.z() * p.y(), r * r - p.z() * p.z()) / (r * r * r);
  value->assign(order + 1, 0.0);
  gradient->assign(order + 1, Vector3d::Zero());
  double rpow = 1.0 / r;  // r^{-(n+1)}
  for (int n = 1; n <= order; ++n) {
    rpow /= r;
    if (m == 1) {
      // H = x P'(μ) r^{−(n+2)}
      const double s = rpow / r;
      (*value)[n] = p.x() * l.dp[n] * s;
      (*gradient)[n] = s * l.dp[n] * Vector3d::UnitX() - (n + 2.0) * p.x() * l.dp[n] * s / (r * r) * p +
                       p.x() * s * l.ddp[n] * dmu;
    } else {
      // H = P(μ) r^{−(n+1)}
      (*value)[n] = l.p[n] * rpow;
      (*gradient)[n] = -(n + 1.0) * l.p[n] * rpow / (r * r) * p + rpow * l.dp[n] * dmu;
    }
  }
}

Vector3d mirror(const Vector3d& p, double h) { return {p.x(), p.y(), -2.0 * h - p.z()}; }

// φ and ∇φ of Σ A_n [H_n(p) + H_n(p*)].
std::pair<double, Vector3d> series(int m, const Eigen::VectorXd& coef, const Vector3d& p, double h) {
  const int order = static_cast<int>(coef.size());
  std::vector<double> v, vi;
  std::vector<Vector3d> g, gi;
  harmonics(m, order, p, &v, &g);
  harmonics(m, order, mirror(p, h), &vi, &gi);
  double phi = 0.0;
  Vector3d grad = Vector3d::Zero();
  for (int n = 1; n <= order; ++n) {
    phi += coef(n - 1) * (v[n] + vi[n]);
    grad += coef(n - 1) * (g[n] + Vector3d(gi[n].x(), gi[n].y(), -gi[n].z()));
  }
  return {phi, grad};
}

// The A_n making ∂φ/∂n = target(n) on the unit sphere, fitted on the meridian y = 0, x > 0.
template <class Target>
Eigen::VectorXd fit(int m, int order, double h, Target target) {
  const GaussRule g = gauss_legendre(2 * order + 16);
  const int rows = static_cast<int>(g.node.size());
  Eigen::MatrixXd a(rows, order);
  Eigen::VectorXd b(rows);
  for (int i = 0; i < rows; ++i) {
    const double mu = g.node[i];
    const Vector3d p(std::sqrt(1.0 - mu * mu), 0.0, mu);  // the outward normal too
    std::vector<double> v, vi;
    std::vector<Vector3d> gr, gi;
    harmonics(m, order, p, &v, &gr);
    harmonics(m, order, mirror(p, h), &vi, &gi);
    const double w = std::sqrt(g.weight[i]);
    for (int n = 1; n <= order; ++n)
      a(i, n - 1) = w * (gr[n] + Vector3d(gi[n].x(), gi[n].y(), -gi[n].z())).dot(p);
    b(i) = w * target(p);
  }
  return a.colPivHouseholderQr().solve(b);
}

}  // namespace

int SphereNearWall::default_order(double gap_over_d) {
  // The image series converges like λ^{2n}, λ = h/a − sqrt((h/a)² − 1) (the inverse of the
  // bispherical e^μ0; measured: Cs to 15 digits at λ^{2n} ≈ 1e-15, the boundary residual
  // down to its rounding floor, 1e-12, at 1e-24): 24 digits' worth, capped where rounding rules.
  const double h = 1.0 + 2.0 * gap_over_d;
  const double lambda = h - std::sqrt(h * h - 1.0);
  const int n = static_cast<int>(std::ceil(24.0 * std::log(10.0) / (-2.0 * std::log(lambda))));
  return std::clamp(n, 12, 400);
}

SphereNearWall::SphereNearWall(double gap_over_d, int order) {
  if (!(gap_over_d > 0.0)) throw std::invalid_argument("SphereNearWall: gap/D must be > 0");
  h_ = 1.0 + 2.0 * gap_over_d;
  order_ = order > 0 ? order : default_order(gap_over_d);
  stream_ = fit(1, order_, h_, [](const Vector3d& n) { return -n.x(); });
  heave_ = fit(0, order_, h_, [](const Vector3d& n) { return n.z(); });

  // A full sphere in the quadrature's own parametrization (axis along x): the wall-side point
  // (0, 0, −1) is inside its grid, where the flow varies fastest.
  const int n_xi = 32 + order_, n_phi = 32 + order_;
  const Spheroid sphere{1.0, 1.0, Vector3d::Zero(), 0.0};
  const SurfaceSample s = sample_surface(sphere, n_xi, n_phi, true);
  const Loads loads = pressure_loads(
      s, [&](const Vector3d& p) { return velocity(p); }, Vector3d::Zero(), 1.0, true);
  cs_ = -loads.force.z() / (0.5 * std::numbers::pi);
  double surge = 0.0, heave = 0.0;
  for (std::size_t i = 0; i < s.point.size(); ++i) {
    surge += series(1, stream_, s.point[i], h_).first * s.normal[i].x() * s.weight[i];
    heave -= series(0, heave_, s.point[i], h_).first * s.normal[i].z() * s.weight[i];
    const Vector3d v = velocity(s.point[i]);
    residual_ = std::max(residual_, std::abs(v.dot(s.normal[i])));
  }
  // The stream's φ is minus the surge motion's; m/(½ρV) = −∬ φ_k n_k dS / (½ · 4π/3).
  const double half_volume = 2.0 * std::numbers::pi / 3.0;
  parallel_ = surge / half_volume;
  normal_ = heave / half_volume;
}

double SphereNearWall::potential(const Vector3d& p) const {
  return series(1, stream_, p, h_).first;
}

Vector3d SphereNearWall::velocity(const Vector3d& p) const {
  return Vector3d::UnitX() + series(1, stream_, p, h_).second;
}

}  // namespace tl::model::reference
