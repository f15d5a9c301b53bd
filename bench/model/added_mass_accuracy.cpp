// bench_added_mass_accuracy: where the sphere's added-mass error comes from, one change at a time.
//
// The sphere of examples/sphere.toml (radius 0.5, poles on x), its sway added mass A22 (motion
// across the pole axis, along the wall) against the exact one (1/2 unbounded; the image series
// of tests/model/reference/sphere_wall.hpp with the wall), solved through predict() on meshes
// that differ from the panelizer's in one thing each (docs/biem.md, "The sphere's added mass
// against Capytaine's"). --export writes a mesh's panels for another code (Capytaine) to solve.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "model/biem/added_mass.hpp"
#include "model/biem/pressure_forces.hpp"
#include "model/biem/surface_velocity.hpp"
#include "model/geometry/panel_frame.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/true_surface.hpp"
#include "model/prediction/prediction.hpp"
#include "tests/model/reference/sphere_wall.hpp"

namespace {

using namespace tl::model;
using Eigen::Vector3d;

constexpr double kRadius = 0.5;
constexpr double kDensity = 1000.0;
const Vector3d kCentre(0.5, 0.0, 0.0);

Vehicle sphere(int n, std::optional<double> gap_over_d) {
  Vehicle v;
  v.name = "sphere";
  v.shape = Spheroid{2 * kRadius, 2 * kRadius};
  v.pivot = kCentre;
  v.nt = n;
  v.nx = n;
  v.placement.gap_over_d = gap_over_d;
  return v;
}

// One way of making the mesh, each field one change from the panelizer's (the defaults).
struct Variant {
  const char* name;
  double straddle = 0.5;          // corners: 0 on the sphere, 1 where the centroids are on it
  bool flat_weights = false;      // the added mass over each flat panel's A n, not its true patch
  bool true_normal_rhs = false;   // σ from the sphere's normal at the collocation point
  bool foot_collocation = false;  // collocate where the panel's plane is nearest the centre
  double far_field_ratio = 5.0;   // predict()'s default; 0 = exact kernels everywhere
};

// The sphere's corner grid in the panelizer's layout: polar angle π k/nx from the bow (the
// cosine stations of a sphere), angle 2π l/nt around from +z towards +y; on the surface.
CornerGrid inscribed_grid(int n) {
  const double pi = std::numbers::pi;
  CornerGrid g{n, n, std::vector<Vector3d>(static_cast<std::size_t>((n + 1) * (n + 1)))};
  for (int k = 0; k <= n; ++k) {
    const double theta = pi * k / n;
    const double r = (k == 0 || k == n) ? 0.0 : kRadius * std::sin(theta);
    for (int l = 0; l <= n; ++l) {
      const double phi = 2 * pi * (l == n ? 0 : l) / n;
      g.at(k, l) = kCentre + Vector3d(-kRadius * std::cos(theta), r * std::sin(phi),
                                      r * std::cos(phi));
    }
  }
  return g;
}

Mesh variant_mesh(const Vehicle& v, const Profile& profile, const Variant& var,
                  std::optional<double> wall_height) {
  const int n = v.nt;
  const CornerGrid on = inscribed_grid(n);
  CornerGrid collocated = on;
  offset_to_collocate_on_surface(profile, collocated);
  CornerGrid grid = on;
  for (std::size_t c = 0; c < grid.corner.size(); ++c)
    grid.corner[c] = on.corner[c] + var.straddle * (collocated.corner[c] - on.corner[c]);
  std::vector<Panel> panels;
  for (int k = 0; k < n; ++k) {
    for (int l = 0; l < n; ++l) {
      Panel p = make_panel({grid.at(k, l), grid.at(k + 1, l), grid.at(k + 1, l + 1),
                            grid.at(k, l + 1)});
      if (var.foot_collocation)  // in the panel's plane, so the self term stays its principal value
        p.centroid = kCentre + p.normal * p.normal.dot(p.centroid - kCentre);
      if (var.flat_weights) {
        p.surface_area = p.area;  // Mesh then takes area × normal as the vector area
      } else {
        const SurfacePatch s = surface_patch(
            profile, {on.at(k, l), on.at(k + 1, l), on.at(k + 1, l + 1), on.at(k, l + 1)},
            v.pivot);
        p.surface_area = s.area;
        p.surface_vector = s.vector;
        p.surface_moment = s.moment - (p.centroid - v.pivot).cross(s.vector);
      }
      // Only the right-hand sides read Panel::normal; the kernels take their own from the corners.
      if (var.true_normal_rhs) p.normal = (p.centroid - kCentre).normalized();
      panels.push_back(p);
    }
  }
  return Mesh(n, n, std::move(panels), v.pivot, wall_height);
}

// The exact sway added mass over ρV: 1/2 unbounded, the image series' (over ½ρV) halved.
double exact_k(std::optional<double> gap_over_d) {
  if (!gap_over_d) return 0.5;
  return 0.5 * tl::model::reference::SphereNearWall(*gap_over_d).parallel_added_mass();
}

double solve_k(const Mesh& mesh, double far_field_ratio) {
  PredictOptions o;
  o.reference = {std::numbers::pi * kRadius * kRadius, 2 * kRadius};
  o.assembly.far_field_ratio = far_field_ratio;
  Flow flow;
  flow.density = kDensity;
  const Prediction p = predict(mesh, flow, o);
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  return p.added_mass(1, 1) / (kDensity * volume);
}

// The integration stage alone, unbounded: the exact sway potential −(a³/2) (y − c_y)/r³ at each
// collocation point (inside the sphere) or at the sphere's point above it, summed with the mesh's
// weights: Σ φ w_y over ρV's worth, against the exact 1/2.
double integrated_exact_k(const Mesh& mesh, bool on_sphere) {
  double sum = 0.0;
  for (const Panel& p : mesh.panels()) {
    Vector3d r = p.centroid - kCentre;
    if (on_sphere) r *= kRadius / r.norm();
    const double phi = -0.5 * std::pow(kRadius, 3) * r.y() / std::pow(r.norm(), 3);
    sum += -phi * p.surface_vector.y();
  }
  return sum / (4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3));
}

// The exact sway potential (unit velocity along y) at p: the series' stream potential turned
// (its stream is along its x, its wall normal z, radius 1); φ_motion = −φ_stream for U = 1.
struct ExactSway {
  std::optional<reference::SphereNearWall> series;
  explicit ExactSway(std::optional<double> gap) {
    if (gap) series.emplace(*gap);
  }
  double operator()(const Vector3d& p) const {
    const Vector3d r = p - kCentre;
    if (!series) return -0.5 * std::pow(kRadius, 3) * r.y() / std::pow(r.norm(), 3);
    const Vector3d q = Vector3d(r.y(), -r.x(), r.z()) / kRadius;
    return -kRadius * series->potential(q);
  }
};

// Each panel's true patch is the sphere between its polar angles π k/n, π (k+1)/n and its angles
// around 2π l/n, 2π (l+1)/n; f(r, n) integrated over it by 8 x 8 Gauss-Legendre points.
template <class F>
void for_patch_points(int n, int k, int l, F&& f) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  const double pi = std::numbers::pi, dt = pi / n, dp = 2 * pi / n;
  for (int i = 0; i < 8; ++i) {
    const double theta = dt * (k + 0.5 + 0.5 * x[i]);
    for (int j = 0; j < 8; ++j) {
      const double phi = dp * (l + 0.5 + 0.5 * x[j]);
      const Vector3d nn(-std::cos(theta), std::sin(theta) * std::sin(phi),
                        std::sin(theta) * std::cos(phi));
      const double ds = kRadius * kRadius * std::sin(theta) * 0.25 * dt * dp * w[i] * w[j];
      f(kCentre + kRadius * nn, nn, ds);
    }
  }
}

// The same points with the patch's index coordinates ξ, η in [−½, ½].
template <class F>
void for_patch_points_index(int n, int k, int l, F&& f) {
  const double pi = std::numbers::pi, dt = pi / n, dp = 2 * pi / n;
  for_patch_points(n, k, l, [&](const Vector3d& r, const Vector3d& nn, double ds) {
    const double theta = std::acos(std::clamp(-nn.x(), -1.0, 1.0));
    double phi = std::atan2(nn.y(), nn.z());
    if (phi < 0) phi += 2 * pi;
    double eta = phi / dp - (l + 0.5);
    if (eta < -0.5 - 1e-9) eta += n;  // the seam
    if (eta > 0.5 + 1e-9) eta -= n;
    f(theta / dt - (k + 0.5), eta, nn, ds);
    (void)r;
  });
}

// The parts of the panelizer's sway added mass (over ρV, relative to the exact): the exact
// potential integrated exactly (the check of the patches and the series), by the midpoint rule
// over the true patches at the sphere's point above each collocation point, and with the slope
// term ∇φ·∬ (r − x) n_y dS added; the BIEM's own potential as predict() integrates it, moved
// to the surface by δ ∂φ/∂n (δ the collocation point's depth, ∂φ/∂n = n_y known), and with the
// slope term of its surface gradient added.
void print_parts(int n, std::optional<double> gap, const Variant& var) {
  const Vehicle v = sphere(n, gap);
  const Profile profile(v);
  const std::optional<double> h =
      gap ? std::optional<double>(kRadius + 2 * kRadius * *gap) : std::nullopt;
  const Mesh mesh = std::string(var.name) == "panelizer" ? panelize(v, profile)
                                                         : variant_mesh(v, profile, var, h);
  const ExactSway exact(gap);
  const double k_exact = exact_k(gap);
  const double volume = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  PredictOptions o;
  o.reference = {std::numbers::pi * kRadius * kRadius, 2 * kRadius};
  o.added_mass = true;
  Flow flow;
  flow.velocity = Vector3d::UnitY();
  flow.density = kDensity;
  const Prediction p = predict(mesh, flow, o);
  const Eigen::VectorXd phi = -p.phi;  // the sway potential: the stream's along y, negated
  const SurfaceGradient grad = surface_gradient(mesh, phi);
  double exact_integral = 0, mid = 0, mid_slope = 0, biem = 0, biem_depth = 0, biem_slope = 0;
  double biem_quad = 0, exact_quad = 0, pole_err = 0, next_err = 0, rest_err = 0;
  Eigen::VectorXd surf(mesh.size()), ex(mesh.size());
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& pa = mesh.panel(i);
    surf(i) = phi(i) + (kRadius - (pa.centroid - kCentre).norm()) * pa.normal.y();
    ex(i) = exact(kCentre + kRadius * (pa.centroid - kCentre).normalized());
  }
  // The quadratic through the 3 x 3 neighbours at their own index coordinates (the sample's
  // polar angle and angle around, not the patch's centre), least squares.
  auto index_coordinates = [&](int j, int k, int l) {
    const Vector3d r = (mesh.panel(j).centroid - kCentre).normalized();
    const double pi = std::numbers::pi;
    const double theta = std::acos(std::clamp(-r.x(), -1.0, 1.0));
    double ph = std::atan2(r.y(), r.z());
    double eta = ph / (2 * pi / n) - (l + 0.5);
    while (eta < -n / 2.0) eta += n;
    while (eta > n / 2.0) eta -= n;
    return Eigen::Vector2d(theta / (pi / n) - (k + 0.5), eta);
  };
  auto fitted = [&](const Eigen::VectorXd& f, int k, int l) {
    const int k0 = std::clamp(k - 1, 0, n - 3);
    Eigen::MatrixXd a(9, 6);
    Eigen::VectorXd b(9);
    int row = 0;
    for (int kk = k0; kk < k0 + 3; ++kk)
      for (int ll = l - 1; ll <= l + 1; ++ll, ++row) {
        const int j = mesh.index(kk, ll);
        const Eigen::Vector2d q = index_coordinates(j, k, l);
        a.row(row) << 1, q.x(), q.y(), q.x() * q.x(), q.y() * q.y(), q.x() * q.y();
        b(row) = f(j);
      }
    const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
    double sum = 0;
    for_patch_points_index(n, k, l, [&](double xi, double eta, const Vector3d& nn, double ds) {
      const double v = c(0) + c(1) * xi + c(2) * eta + c(3) * xi * xi + c(4) * eta * eta +
                       c(5) * xi * eta;
      sum += v * nn.y() * ds;
    });
    return sum;
  };
  // ∬ φ n_y dS with φ the quadratic in the patch's index coordinates (ξ along, η around, the
  // patch [−½, ½]²) through the centred differences of the panel values (none along on the
  // pole rings).
  [[maybe_unused]] auto quadratic = [&](const Eigen::VectorXd& f, int k, int l) {
    const int i = mesh.index(k, l);
    const double fe = f(mesh.index(k, l + 1)) - f(mesh.index(k, l - 1));
    const double fee = f(mesh.index(k, l + 1)) - 2 * f(i) + f(mesh.index(k, l - 1));
    double fx = 0, fxx = 0, fxe = 0;
    if (k > 0 && k < n - 1) {
      fx = f(mesh.index(k + 1, l)) - f(mesh.index(k - 1, l));
      fxx = f(mesh.index(k + 1, l)) - 2 * f(i) + f(mesh.index(k - 1, l));
      fxe = f(mesh.index(k + 1, l + 1)) - f(mesh.index(k + 1, l - 1)) -
            f(mesh.index(k - 1, l + 1)) + f(mesh.index(k - 1, l - 1));
    }
    double sum = 0;
    for_patch_points_index(n, k, l, [&](double xi, double eta, const Vector3d& nn, double ds) {
      const double v = f(i) + 0.5 * fx * xi + 0.5 * fe * eta + 0.5 * fxx * xi * xi +
                       0.5 * fee * eta * eta + 0.25 * fxe * xi * eta;
      sum += v * nn.y() * ds;
    });
    return sum;
  };
  for (int k = 0; k < n; ++k) {
    for (int l = 0; l < n; ++l) {
      const int i = mesh.index(k, l);
      const Panel& pa = mesh.panel(i);
      const Vector3d x = kCentre + kRadius * (pa.centroid - kCentre).normalized();
      const double depth = kRadius - (pa.centroid - kCentre).norm();
      Vector3d first = Vector3d::Zero();  // ∬ (r − x) n_y dS
      double vector_y = 0;
      for_patch_points(n, k, l, [&](const Vector3d& r, const Vector3d& nn, double ds) {
        exact_integral += exact(r) * nn.y() * ds;
        first += (r - x) * nn.y() * ds;
        vector_y += nn.y() * ds;
      });
      const Eigen::Vector3d exact_gradient(
          (exact(x + 1e-6 * Vector3d::UnitX()) - exact(x - 1e-6 * Vector3d::UnitX())) / 2e-6,
          (exact(x + 1e-6 * Vector3d::UnitY()) - exact(x - 1e-6 * Vector3d::UnitY())) / 2e-6,
          (exact(x + 1e-6 * Vector3d::UnitZ()) - exact(x - 1e-6 * Vector3d::UnitZ())) / 2e-6);
      mid += exact(x) * pa.surface_vector.y();
      mid_slope += exact(x) * pa.surface_vector.y() + exact_gradient.dot(first);
      biem += phi(i) * pa.surface_vector.y();
      const double on_surface = phi(i) + depth * pa.normal.y();
      biem_depth += on_surface * pa.surface_vector.y();
      biem_slope += on_surface * pa.surface_vector.y() + grad.gradient[i].dot(first);
      (void)vector_y;
      biem_quad += fitted(surf, k, l);
      exact_quad += fitted(ex, k, l);
      {
        double ring_exact = 0;
        for_patch_points(n, k, l, [&](const Vector3d& r, const Vector3d& nn, double ds) {
          ring_exact += exact(r) * nn.y() * ds;
        });
        const double e = fitted(ex, k, l) - ring_exact;
        if (k == 0 || k == n - 1) pole_err += e; else if (k == 1 || k == n - 2) next_err += e; else rest_err += e;
      }
    }
  }
  auto pct = [&](double integral) { return 100 * (-integral / volume / k_exact - 1); };
  {
    const Eigen::MatrixXd w = potential_weights(mesh);
    double at_feet = 0, biem_feet = 0, max_depth_diff = 0;
    for (int i = 0; i < mesh.size(); ++i) {
      const Panel& pa = mesh.panel(i);
      const Vector3d f = pa.centroid + pa.surface_depth * pa.normal;
      max_depth_diff = std::max(max_depth_diff, std::abs((f - kCentre).norm() - kRadius));
      at_feet += exact(f) * w(i, 1);
      biem_feet += (phi(i) + pa.surface_depth * pa.normal.y()) * w(i, 1);
    }
    double worst = 0, worst_rel = 0, worst_vec = 0, worst_area = 0;
    int worst_k = -1, worst_l = -1;
    for (int k = 0; k < n; ++k)
      for (int l = 0; l < n; ++l) {
        const Panel& pa = mesh.panel(mesh.index(k, l));
        const Vector3d f = pa.centroid + pa.surface_depth * pa.normal;
        SurfaceMoments g = zero_surface_moments();
        Vector3d gv = Vector3d::Zero();
        double ga = 0;
        for_patch_points(n, k, l, [&](const Vector3d&, const Vector3d& nn, double ds) { gv += nn * ds; ga += ds; });
        if ((gv - pa.surface_vector).norm() / ga > worst_vec) { worst_k = k; worst_l = l; }
        worst_vec = std::max(worst_vec, (gv - pa.surface_vector).norm() / ga);
        worst_area = std::max(worst_area, std::abs(ga - pa.surface_area) / ga);
        for_patch_points(n, k, l, [&](const Vector3d& r, const Vector3d& nn, double ds) {
          const double u = (r - f).dot(pa.t1), vv = (r - f).dot(pa.t2);
          const double q[5] = {u, vv, u * u, vv * vv, u * vv};
          for (int e = 0; e < 5; ++e) g[static_cast<std::size_t>(e)] += q[e] * nn * ds;
        });
        for (int e = 0; e < 5; ++e) {
          const double d = (g[static_cast<std::size_t>(e)] - pa.surface_vector_moments[static_cast<std::size_t>(e)]).norm();
          worst = std::max(worst, d);
          worst_rel = std::max(worst_rel, d / (pa.surface_area * std::pow(std::sqrt(pa.surface_area), e < 2 ? 1 : 2)));
        }
      }
    std::printf("moments against Gauss: worst %.2e, over A h^p %.2e; surface_vector %.2e (at %d,%d), area %.2e of the area\n", worst, worst_rel, worst_vec, worst_k, worst_l, worst_area);
    std::printf("potential_weights: exact phi at the feet %+.4f %%, BIEM %+.4f %% (feet off the sphere by %.1e)\n",
                pct(at_feet), pct(biem_feet), max_depth_diff);
  }
  std::printf("quadratic's error: pole rings %+.4f %%, next rings %+.4f %%, the rest %+.4f %%\n",
              -100 * pole_err / volume / k_exact, -100 * next_err / volume / k_exact,
              -100 * rest_err / volume / k_exact);
  std::printf("%dx%d %s: exact phi, exact integral %+.5f %%; midpoint %+.4f %%, + slope %+.4f %%"
              " | BIEM phi %+.4f %% (predict %+.4f %%), at the surface %+.4f %%, + slope %+.4f %%"
              " | quadratic in the indices: exact phi %+.4f %%, BIEM at the surface %+.4f %%\n",
              n, n, gap ? "wall" : "unbounded", pct(exact_integral), pct(mid), pct(mid_slope),
              pct(biem), 100 * (p.added_mass(1, 1) / (kDensity * volume) / k_exact - 1),
              pct(biem_depth), pct(biem_slope), pct(exact_quad), pct(biem_quad));
}

void surge_parts(int n) {
  const Vehicle v = sphere(n, std::nullopt);
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  auto exact = [](const Vector3d& p) {
    const Vector3d r = p - kCentre;
    return -0.5 * std::pow(kRadius, 3) * r.x() / std::pow(r.norm(), 3);
  };
  PredictOptions o;
  o.reference = {std::numbers::pi * kRadius * kRadius, 2 * kRadius};
  Flow flow;
  const Prediction p = predict(mesh, flow, o);
  const Eigen::VectorXd phi = -p.phi;
  const Eigen::MatrixXd mid = surface_weights(mesh), w = potential_weights(mesh);
  double ex_c_mid = 0, ex_f_mid = 0, ex_f_new = 0, b_mid = 0, b_f_mid = 0, b_new = 0;
  double pole_new = 0, pole_exact = 0;
  for (int i = 0; i < mesh.size(); ++i) {
    const Panel& pa = mesh.panel(i);
    const Vector3d f = pa.centroid + pa.surface_depth * pa.normal;
    ex_c_mid += exact(pa.centroid) * mid(i, 0);
    ex_f_mid += exact(f) * mid(i, 0);
    ex_f_new += exact(f) * w(i, 0);
    b_mid += phi(i) * mid(i, 0);
    b_f_mid += (phi(i) + pa.surface_depth * pa.normal.x()) * mid(i, 0);
    b_new += (phi(i) + pa.surface_depth * pa.normal.x()) * w(i, 0);
    if (i < n || i >= mesh.size() - n) pole_new += exact(f) * w(i, 0);
  }
  (void)pole_exact;
  // The solve's own error by ring: Σ (φ − φ_exact(centroid)) w over the ring, as a share of k.
  {
    std::printf("  solve's error by ring (%% of k):");
    double total = 0;
    for (int k = 0; k < n; ++k) {
      double e = 0;
      for (int l = 0; l < n; ++l) {
        const int i = mesh.index(k, l);
        e += (phi(i) - exact(mesh.panel(i).centroid)) * mid(i, 0);
      }
      const double share = -100 * e / (4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3)) / 0.5;
      total += share;
      if (k < 4 || k >= n - 4 || k == n / 2) std::printf(" %d:%+.3f", k, share);
    }
    std::printf(" total %+.3f\n", total);
  }
  const double vol = 4.0 / 3.0 * std::numbers::pi * std::pow(kRadius, 3);
  auto pct = [&](double s) { return 100 * (-s / vol / 0.5 - 1); };
  std::printf("%dx%d surge: predict %+.4f %% | exact phi: at centroids, midpoint %+.4f %%; at feet, "
              "midpoint %+.4f %%, potential_weights %+.4f %% | BIEM: midpoint %+.4f %%, at feet "
              "midpoint %+.4f %%, potential_weights %+.4f %%\n",
              n, n, 100 * (p.added_mass(0, 0) / (kDensity * vol) / 0.5 - 1), pct(ex_c_mid),
              pct(ex_f_mid), pct(ex_f_new), pct(b_mid), pct(b_f_mid), pct(b_new));
}

void write_panels(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path);
  out.precision(17);
  for (const Panel& p : mesh.panels()) {
    for (const Vector3d& c : p.corners) out << c.x() << ' ' << c.y() << ' ' << c.z() << ' ';
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

std::vector<int> parse_list(const std::string& s) {
  std::vector<int> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(std::stoi(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<int> counts{24, 45, 70};
  bool unbounded = true, wall = true, reference_only = false, parts = false;
  std::string export_path;
  double export_straddle = 0.5;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--panels" && i + 1 < argc) {
      counts = parse_list(argv[++i]);
    } else if (a == "--unbounded") {
      wall = false;
    } else if (a == "--wall") {
      unbounded = false;
    } else if (a == "--parts") {
      parts = true;
    } else if (a == "--reference") {
      reference_only = true;
    } else if (a == "--export" && i + 2 < argc) {
      export_straddle = std::stod(argv[++i]);
      export_path = argv[++i];
    } else {
      std::fprintf(stderr,
                   "usage: bench_added_mass_accuracy [--panels N,N,..] [--unbounded | --wall]\n"
                   "       [--reference] [--export STRADDLE FILE]\n");
      return 2;
    }
  }
  const double gap = 0.5;
  if (reference_only) {
    std::printf("%.12f %.12f\n", exact_k(std::nullopt), exact_k(gap));
    return 0;
  }
  if (std::getenv("SURGE")) {
    for (int n : counts) surge_parts(n);
    return 0;
  }
  if (parts) {
    for (int n : counts) {
      for (const Variant& var : {Variant{"panelizer"}, Variant{"true normal", 0.5, false, true}}) {
        std::printf("%s\n", var.name);
        if (unbounded) print_parts(n, std::nullopt, var);
        if (wall) print_parts(n, gap, var);
      }
    }
    return 0;
  }
  const std::vector<Variant> variants{
      {"panelizer (straddling, true patches)"},
      {"  exact kernels (no far field)", 0.5, false, false, false, 0.0},
      {"  flat panels' A n as weights", 0.5, true},
      {"  sphere's normal in the rhs", 0.5, false, true},
      {"  collocated at the plane's foot", 0.5, false, false, true},
      {"inscribed, true patches", 0.0},
      {"inscribed, flat weights (Capytaine's)", 0.0, true},
      {"  the same, exact kernels", 0.0, true, false, false, 0.0},
      {"centroids on the sphere, true patches", 1.0},
      {"centroids on the sphere, flat weights", 1.0, true},
  };
  std::printf("sway added mass of the sphere, k - k_exact in %% of k_exact (k_exact %.10f "
              "unbounded, %.10f at gap/D %.1f)\n",
              exact_k(std::nullopt), exact_k(gap), gap);
  for (int n : counts) {
    for (int w = 0; w < 2; ++w) {
      if ((w == 0 && !unbounded) || (w == 1 && !wall)) continue;
      const std::optional<double> g = w ? std::optional<double>(gap) : std::nullopt;
      const Vehicle v = sphere(n, g);
      const Profile profile(v);
      const std::optional<double> h =
          g ? std::optional<double>(kRadius + 2 * kRadius * *g) : std::nullopt;
      if (!export_path.empty()) {
        Variant e{"export", export_straddle, true};
        write_panels(variant_mesh(v, profile, e, h), export_path);
        std::printf("wrote %s (%dx%d, straddle %.2f)\n", export_path.c_str(), n, n,
                    export_straddle);
        return 0;
      }
      // The panelizer's own mesh, for the check that the default variant is it.
      const double k_panelizer = solve_k(panelize(v, profile), 5.0);
      std::printf("%dx%d %s\n", n, n, g ? "wall, gap/D 0.5" : "unbounded");
      std::printf("  %-42s %+.4f %%\n", "panelize() itself",
                  100 * (k_panelizer / exact_k(g) - 1));
      for (const Variant& var : variants) {
        const double k = solve_k(variant_mesh(v, profile, var, h), var.far_field_ratio);
        std::printf("  %-42s %+.4f %%", var.name, 100 * (k / exact_k(g) - 1));
        if (!g) {
          const Mesh m = variant_mesh(v, profile, var, h);
          std::printf("   exact phi integrated: at the collocation points %+.4f %%, on the sphere %+.4f %%",
                      100 * (integrated_exact_k(m, false) / 0.5 - 1),
                      100 * (integrated_exact_k(m, true) / 0.5 - 1));
        }
        std::printf("\n");
        std::fflush(stdout);
      }
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_added_mass_accuracy: %s\n", e.what());
  return 1;
}
