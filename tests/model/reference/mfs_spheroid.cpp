// The method of fundamental solutions for a spheroid and its wall image: sources, fit, loads.
#include "tests/model/reference/mfs_spheroid.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace tl::model::reference {
namespace {

using Eigen::Vector3d;

struct Sources {
  std::vector<Vector3d> at;  // the y > 0 member of each pair
  std::optional<double> h;
};

// ∂/∂p of 1/|p − s| summed over the source, its y mirror and their wall images; and the sum's value.
void influence(const Sources& src, int j, const Vector3d& p, double* value, Vector3d* gradient) {
  const Vector3d& s = src.at[static_cast<std::size_t>(j)];
  const Vector3d mirror(s.x(), -s.y(), s.z());
  double v = 0.0;
  Vector3d g = Vector3d::Zero();
  auto add = [&](const Vector3d& q) {
    const Vector3d d = p - q;
    const double r = d.norm();
    v += 1.0 / r;
    g -= d / (r * r * r);
  };
  add(s);
  add(mirror);
  if (src.h) {
    const double hz = -2.0 * *src.h;
    add({s.x(), s.y(), hz - s.z()});
    add({mirror.x(), mirror.y(), hz - mirror.z()});
  }
  *value = v;
  *gradient = g;
}

}  // namespace

double spheroid_wall_height(double a, double b, double pitch, double gap_over_d) {
  const double lowest = std::sqrt(a * a * std::sin(pitch) * std::sin(pitch) +
                                  b * b * std::cos(pitch) * std::cos(pitch));
  return lowest + gap_over_d * 2.0 * b;
}

MfsResult mfs_spheroid(const Spheroid& body, std::optional<double> wall_height,
                       const MfsOptions& options, std::optional<Vector3d> pivot_in) {
  if (!(body.a >= body.b) || !(body.b > 0.0)) throw std::invalid_argument("mfs: need a >= b > 0");
  const Vector3d pivot = pivot_in.value_or(body.centre);
  const double pi = std::numbers::pi;

  Sources src;
  src.h = wall_height;
  const double bs = options.source_depth * body.b;
  const double as = std::sqrt(bs * bs + body.a * body.a - body.b * body.b);
  const Spheroid inner{as, bs, body.centre, body.pitch};
  for (int k = 0; k < options.rings; ++k) {
    const double xi = pi * (k + 0.5) / options.rings;
    for (int j = 0; j < options.around; ++j)
      src.at.push_back(surface_point(inner, xi, pi * (j + 0.5) / options.around));
  }
  const int n = static_cast<int>(src.at.size());

  const SurfaceSample fit = sample_surface(body, 2 * options.rings, 2 * options.around, true);
  const int m = static_cast<int>(fit.point.size());
  Eigen::MatrixXd a(m, n);
  Eigen::MatrixXd rhs(m, 4);  // stream, surge, heave, pitch
  for (int i = 0; i < m; ++i) {
    const double w = std::sqrt(fit.weight[i]);
    const Vector3d& p = fit.point[i];
    const Vector3d& nrm = fit.normal[i];
    for (int j = 0; j < n; ++j) {
      double v;
      Vector3d g;
      influence(src, j, p, &v, &g);
      a(i, j) = w * g.dot(nrm);
    }
    rhs(i, 0) = -w * nrm.x();
    rhs(i, 1) = w * nrm.x();
    rhs(i, 2) = w * nrm.z();
    rhs(i, 3) = w * (p - pivot).cross(nrm).y();
  }
  const Eigen::MatrixXd q = a.colPivHouseholderQr().solve(rhs);

  auto field = [&](int c, const Vector3d& p, double* phi, Vector3d* grad) {
    *phi = 0.0;
    grad->setZero();
    for (int j = 0; j < n; ++j) {
      double v;
      Vector3d g;
      influence(src, j, p, &v, &g);
      *phi += q(j, c) * v;
      *grad += q(j, c) * g;
    }
  };

  // Loads and added masses on a sample offset from the fit's (other ξ nodes and ϕ midpoints),
  // which is also where the boundary residual is measured.
  const SurfaceSample s = sample_surface(body, 2 * options.rings + 1, 2 * options.around + 1, true);
  MfsResult out;
  out.sources = n;
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  double m_surge = 0.0, m_heave = 0.0, m_pitch = 0.0;
  for (std::size_t i = 0; i < s.point.size(); ++i) {
    const Vector3d& p = s.point[i];
    const Vector3d& nrm = s.normal[i];
    double phi;
    Vector3d grad;
    field(0, p, &phi, &grad);
    const Vector3d v = Vector3d::UnitX() + grad;
    out.boundary_residual = std::max(out.boundary_residual, std::abs(v.dot(nrm)));
    const double w = 0.5 * v.squaredNorm() * s.weight[i];
    force += w * nrm;
    moment += w * (p - pivot).cross(nrm);
    field(1, p, &phi, &grad);
    m_surge -= phi * nrm.x() * s.weight[i];
    field(2, p, &phi, &grad);
    m_heave -= phi * nrm.z() * s.weight[i];
    field(3, p, &phi, &grad);
    m_pitch -= phi * (p - pivot).cross(nrm).y() * s.weight[i];
  }
  const double area = pi * body.b * body.b, length = 2.0 * body.a;
  const double volume = 4.0 / 3.0 * pi * body.a * body.b * body.b;
  out.cs = -force.z() / (0.5 * area);
  out.cx = force.x() / (0.5 * area);
  out.cm = moment.y() / (0.5 * area * length);
  out.k_surge = m_surge / volume;
  out.k_heave = m_heave / volume;
  out.k_pitch = m_pitch / (volume * (body.a * body.a + body.b * body.b) / 5.0);
  struct Stream {
    Sources src;
    Eigen::VectorXd q;
  };
  const auto stream = std::make_shared<const Stream>(Stream{src, q.col(0)});
  auto evaluate = [stream](const Vector3d& p, double* phi, Vector3d* grad) {
    *phi = 0.0;
    grad->setZero();
    for (int j = 0; j < stream->q.size(); ++j) {
      double v;
      Vector3d g;
      influence(stream->src, j, p, &v, &g);
      *phi += stream->q(j) * v;
      *grad += stream->q(j) * g;
    }
  };
  out.potential = [evaluate](const Vector3d& p) {
    double phi;
    Vector3d grad;
    evaluate(p, &phi, &grad);
    return phi;
  };
  out.perturbation_velocity = [evaluate](const Vector3d& p) {
    double phi;
    Vector3d grad;
    evaluate(p, &phi, &grad);
    return grad;
  };
  return out;
}

}  // namespace tl::model::reference
