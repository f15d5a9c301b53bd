// Gauss-Legendre rules, spectral surface samples of a spheroid, and pressure loads over them.
#include "tests/model/reference/quadrature.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace tl::model::reference {

using Eigen::Vector3d;

GaussRule gauss_legendre(int n) {
  GaussRule g;
  g.node.resize(n);
  g.weight.resize(n);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 1 ? x : p1, pm = n == 1 ? 1.0 : p0;
      dp = n * (x * pn - pm) / (x * x - 1.0);
      const double step = pn / dp;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    g.node[i] = x;
    g.weight[i] = 2.0 / ((1.0 - x * x) * dp * dp);
  }
  return g;
}

namespace {
Eigen::Matrix3d rotation(double pitch) {
  return Eigen::AngleAxisd(pitch, Vector3d::UnitY()).toRotationMatrix();
}
}  // namespace

Vector3d surface_point(const Spheroid& body, double xi, double phi) {
  const double r = body.b * std::sin(xi);
  const Vector3d p(-body.a * std::cos(xi), r * std::sin(phi), r * std::cos(phi));
  return body.centre + rotation(body.pitch) * p;
}

Vector3d surface_normal(const Spheroid& body, double xi, double phi) {
  // The gradient of (x/a)² + (r/b)², at the body-frame point.
  const double r = std::sin(xi) / body.b;
  const Vector3d g(-std::cos(xi) / body.a, r * std::sin(phi), r * std::cos(phi));
  return rotation(body.pitch) * g.normalized();
}

SurfaceSample sample_surface(const Spheroid& body, int n_xi, int n_phi, bool half) {
  const GaussRule g = gauss_legendre(n_xi);
  SurfaceSample s;
  const double span = half ? std::numbers::pi : 2.0 * std::numbers::pi;
  const double dphi = span / n_phi;
  for (int i = 0; i < n_xi; ++i) {
    // ξ = π (1 + t)/2 maps the Gauss nodes on [-1, 1] to (0, π).
    const double xi = 0.5 * std::numbers::pi * (1.0 + g.node[i]);
    const double dxi = 0.5 * std::numbers::pi * g.weight[i];
    const double r = body.b * std::sin(xi);
    const double speed = std::hypot(body.a * std::sin(xi), body.b * std::cos(xi));  // |dP/dξ|
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * dphi;
      s.point.push_back(surface_point(body, xi, phi));
      s.normal.push_back(surface_normal(body, xi, phi));
      s.weight.push_back(r * speed * dxi * dphi * (half ? 2.0 : 1.0));
    }
  }
  return s;
}

Loads pressure_loads(const SurfaceSample& sample,
                     const std::function<Vector3d(const Vector3d&)>& velocity,
                     const Vector3d& pivot, double density, bool half) {
  Loads out;
  for (std::size_t i = 0; i < sample.point.size(); ++i) {
    const double w = 0.5 * density * velocity(sample.point[i]).squaredNorm() * sample.weight[i];
    out.force += w * sample.normal[i];
    out.moment += w * (sample.point[i] - pivot).cross(sample.normal[i]);
  }
  if (half) {  // the mirror half adds the same x and z force and y moment, and cancels the rest
    out.force.y() = 0.0;
    out.moment.x() = 0.0;
    out.moment.z() = 0.0;
  }
  return out;
}

}  // namespace tl::model::reference
