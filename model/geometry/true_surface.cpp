// Corners moved outward so the flat panels straddle the true surface; patch areas.
#include "model/geometry/true_surface.hpp"

#include <algorithm>
#include <cmath>

#include "model/geometry/panel_frame.hpp"

namespace tl::model {
namespace {

using Eigen::Vector3d;

// > 0 outside the body, < 0 inside: (y/b)² + (z/a)² − 1 at the station, outside beyond the ends.
double outside(const Profile& profile, const Vector3d& p) {
  const double a = profile.semi_axis_z(p.x());
  if (!(a > 0.0)) return 1.0;
  const double b = a / profile.axis_ratio();
  return (p.y() / b) * (p.y() / b) + (p.z() / a) * (p.z() / a) - 1.0;
}

// The panel of grid corners (k, l)..(k + 1, l + 1), in the panelizer's corner order.
Panel grid_panel(const CornerGrid& g, int k, int l) {
  return make_panel({g.at(k, l), g.at(k + 1, l), g.at(k + 1, l + 1), g.at(k, l + 1)});
}

// The point of the section ellipse at p's station in the direction of p's (y, z).
Vector3d onto_section(const Profile& profile, const Vector3d& p) {
  const double a = profile.semi_axis_z(p.x());
  const double rho = std::hypot(p.y(), p.z());
  if (!(a > 0.0) || !(rho > 0.0)) return {p.x(), 0.0, 0.0};
  const double b = a / profile.axis_ratio();
  const double s = 1.0 / std::sqrt((p.y() / b) * (p.y() / b) + (p.z() / a) * (p.z() / a));
  return {p.x(), s * p.y(), s * p.z()};
}

SurfacePatch projected_patch(const Profile& profile, const std::array<Vector3d, 4>& c,
                             const Vector3d& about, int m) {
  auto point = [&](int i, int j) {
    const double u = static_cast<double>(i) / m, v = static_cast<double>(j) / m;
    const Vector3d bilinear =
        (1 - u) * (1 - v) * c[0] + u * (1 - v) * c[1] + u * v * c[2] + (1 - u) * v * c[3];
    return onto_section(profile, bilinear);
  };
  SurfacePatch out;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const Vector3d p00 = point(i, j), p10 = point(i + 1, j), p11 = point(i + 1, j + 1),
                     p01 = point(i, j + 1);
      const Vector3d vector = 0.5 * (p11 - p00).cross(p01 - p10);
      out.area += vector.norm();
      out.vector += vector;
      // The triangles (p00 p10 p11) and (p00 p11 p01), whose vector areas sum to the piece's.
      const Vector3d v1 = 0.5 * (p10 - p00).cross(p11 - p00);
      const Vector3d v2 = 0.5 * (p11 - p00).cross(p01 - p00);
      out.moment +=
          ((p00 + p10 + p11) / 3.0 - about).cross(v1) + ((p00 + p11 + p01) / 3.0 - about).cross(v2);
    }
  }
  return out;
}

}  // namespace

SurfacePatch surface_patch(const Profile& profile, const std::array<Vector3d, 4>& corners,
                           const Vector3d& about) {
  const SurfacePatch fine = projected_patch(profile, corners, about, 4);
  const SurfacePatch coarse = projected_patch(profile, corners, about, 2);
  return {(16.0 * fine.area - coarse.area) / 15.0, (16.0 * fine.vector - coarse.vector) / 15.0,
          (16.0 * fine.moment - coarse.moment) / 15.0};
}

double depth_below_surface(const Profile& profile, const Vector3d& p, const Vector3d& n,
                           double reach) {
  const bool inside = outside(profile, p) < 0.0;
  // Step out (inside) or back (outside) until the surface is crossed, then bisect.
  const double direction = inside ? 1.0 : -1.0;
  double near = 0.0, far = 0.0;
  bool crossed = false;
  for (int i = 1; i <= 16 && !crossed; ++i) {
    far = direction * reach * i / 16.0;
    crossed = (outside(profile, p + far * n) < 0.0) != inside;
    if (!crossed) near = far;
  }
  if (!crossed) return 0.0;
  // The root of f(s) = outside(p + s n) in [near, far] by the Illinois variant of false
  // position: it keeps the bracket, so it is as safe as bisection where f jumps (beyond the
  // body's ends f is 1), and converges superlinearly where f is smooth: about 8 evaluations to
  // 1e-15 of the reach, where 60 bisections made this the panelizer's (and a 900-panel
  // prediction's) largest cost.
  double lo = near, hi = far;
  double f_lo = outside(profile, p + lo * n), f_hi = outside(profile, p + hi * n);
  int kept = 0;  // +1: the last two steps moved lo, −1: hi (then the other end's f is halved)
  for (int it = 0; it < 200 && std::abs(hi - lo) > 1e-15 * reach; ++it) {
    double s = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
    if (!(s > std::min(lo, hi) && s < std::max(lo, hi))) s = 0.5 * (lo + hi);
    const double f_s = outside(profile, p + s * n);
    if (f_s == 0.0) return s;
    if ((f_s < 0.0) == (f_lo < 0.0)) {
      lo = s;
      f_lo = f_s;
      if (kept == 1) f_hi *= 0.5;
      kept = 1;
    } else {
      hi = s;
      f_hi = f_s;
      if (kept == -1) f_lo *= 0.5;
      kept = -1;
    }
  }
  return 0.5 * (lo + hi);
}

double offset_to_collocate_on_surface(const Profile& profile, CornerGrid& g) {
  const int nt = g.nt, nx = g.nx;
  std::vector<double> depth(static_cast<std::size_t>(nt) * nx);
  std::vector<Vector3d> normal(depth.size());
  double residual = 0.0;
  // Each pass moves a corner by the mean of its panels' depths; the centroid then moves by
  // the mean of its corners' moves, so what is left is the depths' variation from panel to
  // panel. Four passes leave the 24 x 24 sphere's mean centroid depth at 7e-8 R, against a
  // sagitta of 7.8e-3 R (test_panelizer.cpp bounds the worst panel at 5 % of it).
  for (int pass = 0; pass <= 4; ++pass) {
    double radius = 0.0;
    residual = 0.0;
    for (int k = 0; k < nx; ++k) {
      for (int l = 0; l < nt; ++l) {
        const Panel p = grid_panel(g, k, l);
        double r = 0.0;
        for (const Vector3d& c : p.corners) r = std::max(r, (c - p.centroid).norm());
        radius = std::max(radius, r);
        const std::size_t i = static_cast<std::size_t>(k * nt + l);
        depth[i] = depth_below_surface(profile, p.centroid, p.normal, r);
        normal[i] = p.normal;
        residual = std::max(residual, std::abs(depth[i]));
      }
    }
    residual /= radius;
    if (pass == 4) break;
    // Moves for the half l = 0..nt/2 (and the poles); the other half is their mirror image.
    std::vector<Vector3d> moved(g.corner.size());
    for (int k = 0; k <= nx; ++k) {
      for (int l = 0; l <= nt / 2; ++l) {
        double sum = 0.0;
        int count = 0;
        Vector3d n = Vector3d::Zero();
        auto add = [&](int kk, int ll) {
          if (kk < 0 || kk >= nx) return;
          const std::size_t i = static_cast<std::size_t>(kk * nt + ((ll % nt) + nt) % nt);
          sum += depth[i];
          n += normal[i];
          ++count;
        };
        if (k == 0 || k == nx) {  // a pole: one corner shared by the whole ring of triangles
          for (int ll = 0; ll < nt; ++ll) add(k == 0 ? 0 : nx - 1, ll);
          n = Vector3d(n.x(), 0.0, 0.0);  // along the axis (the sum's other parts cancel)
        } else {
          add(k - 1, l - 1), add(k - 1, l), add(k, l - 1), add(k, l);
        }
        moved[static_cast<std::size_t>(k * (nt + 1) + l)] =
            g.at(k, l) + (sum / count) * n.normalized();
      }
    }
    for (int k = 0; k <= nx; ++k) {
      for (int l = 0; l <= nt / 2; ++l) {
        Vector3d c = moved[static_cast<std::size_t>(k * (nt + 1) + l)];
        if (l == 0 || 2 * l == nt || k == 0 || k == nx) c.y() = 0.0;  // on the mirror plane
        if (k == 0 || k == nx) c.z() = 0.0;                           // the pole stays on the axis
        g.at(k, l) = c;
        g.at(k, nt - l) = Vector3d(c.x(), -c.y(), c.z());
      }
      g.at(k, nt) = g.at(k, 0);  // the seam shares its corners exactly
    }
  }
  return residual;
}

void straddle_surface(const CornerGrid& on_surface, CornerGrid& collocated) {
  for (std::size_t c = 0; c < collocated.corner.size(); ++c)
    collocated.corner[c] = 0.5 * (on_surface.corner[c] + collocated.corner[c]);
}

}  // namespace tl::model
