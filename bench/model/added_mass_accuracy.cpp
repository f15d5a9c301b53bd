// bench_added_mass_accuracy: where the sphere's added-mass error comes from, one change at a time.
//
// The sphere of examples/sphere.toml (radius 0.5, poles on x): its sway (A22, across the poles,
// along the wall) and surge (A11, along the poles) added mass against the exact ones (1/2 over
// ρV unbounded; the image series of tests/model/reference/sphere_wall.hpp with the wall at gap/D
// 0.5) and Cs against the series, solved through predict() on meshes that differ from the
// panelizer's in one thing each; then the panelizer's error split into its parts; --csdl the
// same variants' Cs for the CSDL 666 and the L/D 6 spheroid near the wall, and its k1, k2.
// docs/biem.md, "The sphere's added mass against Capytaine's", keeps the tables. --export writes a
// mesh for bench/model/capytaine_on_mesh.py.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/biem/pressure_forces.hpp"
#include "model/geometry/panel_frame.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/true_surface.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/reference/lamb.hpp"
#include "tests/model/reference/sphere_wall.hpp"
#include "tests/model/reference/spheroid_values.hpp"
#include "tests/model/geometry_test_util.hpp"

namespace {

using namespace tl::model;
using Eigen::Vector3d;

constexpr double kRadius = 0.5;
constexpr double kGap = 0.5;         // gap/D of the wall case, as capytaine_sphere.py's
constexpr double kCsdlGap = 0.2;     // the CSDL's converged Cs there, docs/biem.md
constexpr double kCsdlCs = 0.14916;  // ± 0.00002
const Vector3d kCentre(0.5, 0.0, 0.0);

Vehicle sphere(int n, std::optional<double> gap_over_d) {
  Vehicle v = testing::spheroid(2 * kRadius, 2 * kRadius, n, n);  // pivot at the centre, kCentre
  v.name = "sphere";
  v.placement.gap_over_d = gap_over_d;
  return v;
}

// One way of making the mesh; each differs from the panelizer's (the defaults) in one thing.
struct Variant {
  const char* name;
  double straddle = 0.5;          // corners: 0 on the surface, 1 where the centroids are on it
  bool flat_weights = false;      // loads and added mass over each flat panel's own A n
  bool true_normal_rhs = false;   // σ from the true surface's normal, not the flat panel's
  bool foot_collocation = false;  // collocate where the plane is nearest the sphere's centre
  double far_field_ratio = 5.0;   // predict()'s default; 0 = exact kernels everywhere
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v{
      {"panelizer (corners straddling, true patches)"},
      {"  exact kernels (no far field)", 0.5, false, false, false, 0.0},
      {"  flat panels' own A n as weights", 0.5, true},
      {"  the true normal in the right-hand side", 0.5, false, true},
      {"  collocated at the plane's foot (sphere)", 0.5, false, false, true},
      {"inscribed (corners on it), true patches", 0.0},
      {"inscribed, flat weights (Capytaine's)", 0.0, true},
      {"  the same, exact kernels", 0.0, true, false, false, 0.0},
      {"centroids on the surface, true patches", 1.0},
  };
  return v;
}

// The true surface's outward normal nearest p (body frame, unpitched): at the foot of the
// perpendicular from p, found by moving along the normal and back onto the section a few times
// (for a sphere, the radial direction). The normal is the gradient of (y/b(x))² + (z/a(x))² at
// that point of the surface, a(x) differenced over a thousandth of the distance to the nearer end.
Vector3d true_normal(const Profile& profile, const Vector3d& p) {
  auto f = [&](const Vector3d& q) {
    const double a = profile.semi_axis_z(q.x()), b = a / profile.axis_ratio();
    return (q.y() / b) * (q.y() / b) + (q.z() / a) * (q.z() / a);
  };
  auto onto_section = [&](const Vector3d& q) {
    return Vector3d(q.x(), q.y() / std::sqrt(f(q)), q.z() / std::sqrt(f(q)));
  };
  auto gradient = [&](const Vector3d& q) {
    const double d = 1e-3 * std::min(q.x() - profile.x_begin(), profile.x_end() - q.x());
    const double e = 1e-7 * profile.max_diameter();
    return Vector3d((f(q + d * Vector3d::UnitX()) - f(q - d * Vector3d::UnitX())) / (2 * d),
                    (f(q + e * Vector3d::UnitY()) - f(q - e * Vector3d::UnitY())) / (2 * e),
                    (f(q + e * Vector3d::UnitZ()) - f(q - e * Vector3d::UnitZ())) / (2 * e))
        .normalized();
  };
  Vector3d s = onto_section(p);
  for (int it = 0; it < 5; ++it) {
    const Vector3d n = gradient(s);
    s = onto_section(p + (s - p).dot(n) * n);
  }
  return gradient(s);
}

// The variant's mesh of an unpitched vehicle (the sphere or the CSDL).
Mesh variant_mesh(const Vehicle& v, const Profile& profile, const Variant& var) {
  const CornerGrid on = surface_corner_grid(v, profile);
  CornerGrid collocated = on;
  offset_to_collocate_on_surface(profile, collocated);
  CornerGrid grid = on;
  for (std::size_t c = 0; c < grid.corner.size(); ++c)
    grid.corner[c] = on.corner[c] + var.straddle * (collocated.corner[c] - on.corner[c]);
  std::vector<Panel> panels;
  for (int k = 0; k < v.nx; ++k) {
    for (int l = 0; l < v.nt; ++l) {
      Panel p =
          make_panel({grid.at(k, l), grid.at(k + 1, l), grid.at(k + 1, l + 1), grid.at(k, l + 1)});
      if (var.foot_collocation)  // in the panel's plane, so the self term stays its principal value
        p.centroid = kCentre + p.normal * p.normal.dot(p.centroid - kCentre);
      if (var.flat_weights) {
        p.surface_area = p.area;  // Mesh then takes area × normal as the vector area
      } else {
        const SurfacePatch s = surface_patch(
            profile, {on.at(k, l), on.at(k + 1, l), on.at(k + 1, l + 1), on.at(k, l + 1)}, v.pivot);
        p.surface_area = s.area;
        p.surface_vector = s.vector;
        p.surface_moment = s.moment - (p.centroid - v.pivot).cross(s.vector);
      }
      // Only the right-hand sides read Panel::normal; the kernels take theirs from the corners.
      if (var.true_normal_rhs) p.normal = true_normal(profile, p.centroid);
      panels.push_back(p);
    }
  }
  Mesh placed = panelize(v, profile);  // for the wall height the placement gives
  return Mesh(v.nt, v.nx, std::move(panels), v.pivot, placed.wall_height());
}

struct Solved {
  double sway = 0, surge = 0, cs = 0;  // added mass over ρV; Cs
};

Solved solve(const Vehicle& v, const Profile& profile, const Mesh& mesh, double far_field_ratio) {
  PredictOptions o;
  o.reference = reference_for(profile);
  o.assembly.far_field_ratio = far_field_ratio;
  const Flow flow = flow_for(v);
  const Prediction p = predict(mesh, flow, o);
  const double rho_v = flow.density * profile.volume();
  return {p.added_mass(1, 1) / rho_v, p.added_mass(0, 0) / rho_v, p.coefficients.cs};
}

// The exact added mass along the wall over ρV (1/2 unbounded; the series' over ½ρV, halved).
double exact_k(std::optional<double> gap) {
  return gap ? 0.5 * reference::SphereNearWall(*gap).parallel_added_mass() : 0.5;
}

double pct(double value, double exact) { return 100 * (value / exact - 1); }

// The exact potential of unit motion along `axis` (0 surge, 1 sway) at p: the doublet
// unbounded; with the wall the series' stream potential turned onto that axis (its stream
// along its x, its wall normal its z, radius 1), negated (φ_motion = −φ_stream for U = 1).
double exact_potential(const std::optional<reference::SphereNearWall>& series, int axis,
                       const Vector3d& p) {
  const Vector3d r = p - kCentre;
  if (!series) return -0.5 * std::pow(kRadius, 3) * r(axis) / std::pow(r.norm(), 3);
  const Vector3d q = axis == 0 ? r / kRadius : Vector3d(r.y(), -r.x(), r.z()) / kRadius;
  return -kRadius * series->potential(q);
}

// The panelizer's added mass along `axis` split in three, each in % of the exact: the
// quadrature (the exact potential at the sphere's point above each centroid by the midpoint rule
// over the true patches), the collocation depth (the exact potential at the centroids, half a
// sagitta inside the sphere, instead) and the solve (the BIEM's potential against the exact one
// at the centroids). They add up to predict()'s error.
void print_parts(int n, std::optional<double> gap) {
  const Vehicle v = sphere(n, gap);
  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  std::optional<reference::SphereNearWall> series;
  if (gap) series.emplace(*gap);
  const Eigen::MatrixXd w = surface_weights(mesh);
  const double rho_v = Flow().density * profile.volume();
  for (int axis : {1, 0}) {
    PredictOptions o;
    o.reference = reference_for(profile);
    Flow flow;
    flow.velocity = axis == 0 ? Vector3d::UnitX() : Vector3d::UnitY();  // parallel to the wall
    const Prediction p = predict(mesh, flow, o);
    double on_sphere = 0, at_centroids = 0, solved = 0;
    for (int i = 0; i < mesh.size(); ++i) {
      const Vector3d c = mesh.panel(i).centroid;
      const Vector3d s = kCentre + kRadius * (c - kCentre).normalized();
      on_sphere += exact_potential(series, axis, s) * w(i, axis);
      at_centroids += exact_potential(series, axis, c) * w(i, axis);
      solved += -p.phi(i) * w(i, axis);  // the motion's potential is the stream's, negated
    }
    const double k = exact_k(gap), f = -Flow().density / rho_v;
    std::printf(
        "  %-6s quadrature %+.4f %%, collocation depth %+.4f %%, solve %+.4f %%: total %+.4f %%"
        " (predict %+.4f %%)\n",
        axis ? "sway" : "surge", pct(f * on_sphere, k), 100 * f * (at_centroids - on_sphere) / k,
        100 * f * (solved - at_centroids) / k, pct(f * solved, k),
        pct(p.added_mass(axis, axis) / rho_v, k));
  }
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

// The variants' Cs (and the unbounded k1, k2 against Lamb) for the CSDL 666 at gap/D 0.2 against
// its converged Cs, and for the L/D 6 spheroid at gap/D 0.1 against the MFS table.
void print_bodies() {
  auto rows = [](const Vehicle& v, double exact_cs) {
    const Profile profile(v);
    const double cs = solve(v, profile, panelize(v, profile), 5.0).cs;
    std::printf("  %-46s Cs %.5f (%+.2f %%)\n", "panelize() itself", cs, pct(cs, exact_cs));
    for (const Variant& var : variants()) {
      if (var.foot_collocation || var.far_field_ratio == 0.0) continue;  // sphere-only or ~1e-5
      const double c = solve(v, profile, variant_mesh(v, profile, var), var.far_field_ratio).cs;
      std::printf("  %-46s Cs %.5f (%+.2f %%)\n", var.name, c, pct(c, exact_cs));
    }
  };
  std::printf("CSDL 666 at gap/D %.1f, Cs against the converged %.5f (docs/biem.md)\n", kCsdlGap,
              kCsdlCs);
  for (auto [nt, nx] : {std::pair{15, 60}, std::pair{24, 48}}) {
    Vehicle v = load_vehicle(std::string(TL_SOURCE_DIR) + "/examples/csdl666.inp");
    v.nt = nt;
    v.nx = nx;
    v.placement = {};
    v.placement.gap_over_d = kCsdlGap;
    std::printf("%dx%d\n", nt, nx);
    rows(v, kCsdlCs);
  }
  const reference::SpheroidNearWall& ref = reference::kSpheroidNearWall[1];
  std::printf("L/D %.0f spheroid at gap/D %.1f, Cs against the MFS %.7f\n", ref.l_over_d,
              ref.gap_over_d, ref.cs);
  const reference::Lamb lamb = reference::lamb_coefficients(ref.l_over_d / 2, 0.5);
  for (auto [nt, nx] : {std::pair{16, 60}, std::pair{40, 80}}) {
    Vehicle v;
    v.shape = Spheroid{ref.l_over_d, 1.0};
    v.pivot = Vector3d(ref.l_over_d / 2, 0.0, 0.0);
    v.nt = nt;
    v.nx = nx;
    v.placement.gap_over_d = ref.gap_over_d;
    std::printf("%dx%d\n", nt, nx);
    rows(v, ref.cs);
    v.placement = {};
    const Profile profile(v);
    for (const Variant& var : variants()) {
      if (var.foot_collocation || var.far_field_ratio == 0.0) continue;
      const Solved s = solve(v, profile, variant_mesh(v, profile, var), 5.0);
      // Unbounded: surge is k1 (along the axis), sway k2 (across it).
      std::printf("  %-46s unbounded k1 %+.3f %%, k2 %+.3f %%\n", var.name, pct(s.surge, lamb.k1),
                  pct(s.sway, lamb.k2));
    }
  }
}

}  // namespace

int main(int argc, char** argv) try {
  std::vector<int> counts{24, 45, 70};
  bool unbounded = true, wall = true, reference_only = false, csdl = false;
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
    } else if (a == "--reference") {
      reference_only = true;
    } else if (a == "--csdl") {
      csdl = true;
    } else if (a == "--export" && i + 2 < argc) {
      export_straddle = std::stod(argv[++i]);
      export_path = argv[++i];
    } else {
      std::fprintf(
          stderr,
          "usage: bench_added_mass_accuracy [--panels N,N,..] [--unbounded | --wall]\n"
          "         [--csdl] [--reference] [--export STRADDLE FILE]\n"
          "  --csdl: the variants' Cs for the CSDL 666 and the L/D 6 spheroid\n"
          "  --reference: the exact sway added mass over rho V, unbounded and at gap/D 0.5\n"
          "  --export: the first count's mesh (corners 0 on the sphere .. 1 centroids on it,\n"
          "            0.5 the panelizer's; flat weights), for capytaine_on_mesh.py\n");
      return 2;
    }
  }
  if (reference_only) {
    std::printf("%.12f %.12f\n", exact_k(std::nullopt), exact_k(kGap));
    return 0;
  }
  if (csdl) {
    print_bodies();
    return 0;
  }
  if (!export_path.empty()) {
    const int n = counts.front();
    const Vehicle v = sphere(n, wall && !unbounded ? std::optional<double>(kGap) : std::nullopt);
    const Profile profile(v);
    const Variant e{"export", export_straddle, true};
    const Mesh mesh = variant_mesh(v, profile, e);
    write_panels(mesh, export_path);
    std::string where = "unbounded";
    if (mesh.wall_height())
      where = std::string("wall at z = -").append(std::to_string(*mesh.wall_height()));
    std::printf("wrote %s (%dx%d, straddle %.2f, %s; exact k %.12f)\n", export_path.c_str(), n, n,
                export_straddle, where.c_str(),
                exact_k(mesh.wall_height() ? std::optional<double>(kGap) : std::nullopt));
    return 0;
  }
  std::printf(
      "sphere: k - k_exact in %% of k_exact for the sway (A22) and surge (A11) added mass "
      "(k_exact %.10f unbounded, %.10f at gap/D %.1f), Cs against the series (%.9f)\n",
      exact_k(std::nullopt), exact_k(kGap), kGap, reference::SphereNearWall(kGap).cs());
  for (int n : counts) {
    for (int w = 0; w < 2; ++w) {
      if ((w == 0 && !unbounded) || (w == 1 && !wall)) continue;
      const std::optional<double> g = w ? std::optional<double>(kGap) : std::nullopt;
      const Vehicle v = sphere(n, g);
      const Profile profile(v);
      const double k = exact_k(g), cs = g ? reference::SphereNearWall(*g).cs() : 0.0;
      std::printf("%dx%d %s\n", n, n, g ? "wall, gap/D 0.5" : "unbounded");
      auto row = [&](const char* name, const Solved& s) {
        std::printf("  %-46s sway %+.4f %%  surge %+.4f %%", name, pct(s.sway, k), pct(s.surge, k));
        if (g) std::printf("  Cs %+.3f %%", pct(s.cs, cs));
        std::printf("\n");
        std::fflush(stdout);
      };
      row("panelize() itself", solve(v, profile, panelize(v, profile), 5.0));
      for (const Variant& var : variants())
        row(var.name, solve(v, profile, variant_mesh(v, profile, var), var.far_field_ratio));
      std::printf(" the panelizer's error in parts:\n");
      print_parts(n, g);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_added_mass_accuracy: %s\n", e.what());
  return 1;
}
