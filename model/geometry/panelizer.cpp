// VEHICLE (Appendix E): stations, section angles, corners, pitch and wall, one ring at a time.
#include "model/geometry/panelizer.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "model/geometry/panel_frame.hpp"
#include "model/geometry/placement.hpp"
#include "model/geometry/true_surface.hpp"

namespace tl::model {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTurn = 2.0 * kPi;

// The section ellipse with a = 1 (vertical) and b = 1/ratio, at parametric angle phi.
struct Ellipse {
  double a = 1.0, b = 1.0;
  Eigen::Vector2d at(double phi) const { return {b * std::sin(phi), a * std::cos(phi)}; }
  double chord(double from, double to) const { return (at(to) - at(from)).norm(); }
};

// The first angle after `from` at which the chord from `from` reaches `chord`, or infinity when
// none does within a turn. The chord is not monotonic in the step on an elongated ellipse (from
// the end of the minor axis it grows, shrinks across the far side, grows again), so the step is
// scanned forward in increments far smaller than any step that reaches `chord` (an arc is at
// least its chord, and the ellipse's speed |dP/dphi| is at most max(a, b)), then bisected.
double first_reach(const Ellipse& e, double from, double chord) {
  const double increment = std::min(chord / (8.0 * std::max(e.a, e.b)), kTurn / 512.0);
  double lo = 0.0;
  for (double hi = increment;; hi += increment) {
    const double t = std::min(hi, kTurn);
    if (e.chord(from, from + t) >= chord) {
      double below = lo, above = t;
      for (int it = 0; it < 100 && above - below > 1e-16 * (1.0 + from); ++it) {
        const double mid = 0.5 * (below + above);
        (e.chord(from, from + mid) < chord ? below : above) = mid;
      }
      return from + above;
    }
    if (t >= kTurn) return std::numeric_limits<double>::infinity();
    lo = t;
  }
}

// The angle reached after nt such steps from phi = 0 (infinity once it passes a full turn, so
// a chord that goes round more than once counts as too long), and the angles on the way.
double march(const Ellipse& e, double chord, int nt, std::vector<double>* out) {
  double phi = 0.0;
  if (out) out->assign(1, 0.0);
  for (int i = 0; i < nt && phi <= kTurn; ++i) {
    phi = first_reach(e, phi, chord);
    if (out) out->push_back(phi);
  }
  return phi > kTurn * (1.0 + 1e-12) ? std::numeric_limits<double>::infinity() : phi;
}

}  // namespace

std::vector<double> cosine_stations(double x0, double x1, int nx) {
  std::vector<double> x(nx + 1);
  const double L = x1 - x0;
  for (int k = 0; k <= nx; ++k) {
    const double xi = kPi - k * kPi / nx;
    x[k] = x0 + 0.5 * L * (1.0 + std::cos(xi));
  }
  x.front() = x0;  // exact ends, free of cos(pi) rounding
  x.back() = x1;
  return x;
}

namespace {

// The common chord whose nt first-reach steps from the top close the section exactly once (the
// thesis's ELLIPSE iterates the angles to the same end), or no angles when there is none. Each
// first-reach step lengthens with the chord, so bisection brackets the closing chord; where
// the end angle jumps past the full turn instead (the chord at a local maximum of the
// distance, so the step leaps to the far side) there is no such cut, which the checks below
// catch rather than assume away.
std::vector<double> equal_chords(const Ellipse& e, int nt) {
  double lo = 0.0, hi = 2.0 * std::max(e.a, e.b);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (march(e, mid, nt, nullptr) < kTurn ? lo : hi) = mid;
  }
  const double over = march(e, hi, nt, nullptr) - kTurn, under = kTurn - march(e, lo, nt, nullptr);
  const double chord = over < under ? hi : lo;
  std::vector<double> phi;
  const double end = march(e, chord, nt, &phi);
  // 1e-9 rad and 1e-10 of the chord are far above the bisection's rounding (1e-15 of the chord)
  // and far below any real failure to close (a jump past the turn is a whole step).
  if (static_cast<int>(phi.size()) != nt + 1 || !(std::abs(end - kTurn) <= 1e-9)) return {};
  phi.back() = kTurn;  // close the ring exactly (the last angle is within rounding of it)
  for (int l = 0; l < nt; ++l) {
    if (!(phi[l + 1] > phi[l]) || !(std::abs(e.chord(phi[l], phi[l + 1]) - chord) <= 1e-10 * chord))
      return {};
  }
  // The body is symmetric port to starboard and so must its panels be; the bisection may land
  // on a lopsided closing chord (a flat section, some odd counts), which is refused too.
  for (int l = 0; l <= nt; ++l) {
    if (!(std::abs(phi[l] + phi[nt - l] - kTurn) <= 1e-9)) return {};
  }
  return phi;
}

}  // namespace

std::vector<double> section_angles(double axis_ratio, int nt, std::string* why) {
  auto refuse = [&](const std::string& reason) {
    if (why) *why = reason;
    return std::vector<double>{};
  };
  if (nt < 3) return refuse("a section needs at least 3 panels around, got " + std::to_string(nt));
  if (!(axis_ratio > 0.0) || !std::isfinite(axis_ratio)) {
    return refuse("the axis ratio must be a positive finite number, got " +
                  short_number(axis_ratio));
  }
  if (axis_ratio == 1.0) {
    std::vector<double> phi(nt + 1);
    for (int l = 0; l <= nt; ++l) phi[l] = kTurn * l / nt;
    return phi;
  }
  const Ellipse e{1.0, 1.0 / axis_ratio};
  std::vector<double> phi = equal_chords(e, nt);
  if (!phi.empty()) return phi;
  const std::string reason = "an elliptic section of axis ratio " + short_number(axis_ratio) +
                             " (a/b) cannot be cut into " + std::to_string(nt) +
                             " equal chords from the top that follow it round once";
  // Only a refusal pays for the search. The nearest count that works was at most 3 above for
  // every ratio and count measured (docs/geometry.md); 64 leaves room for the unmeasured.
  for (int more = nt + 1; more <= std::min(nt + 64, kMaxPanelsAround); ++more) {
    if (!equal_chords(e, more).empty()) {
      return refuse(reason + ": use " + std::to_string(more) +
                    " panels around (the nearest count above that can)");
    }
  }
  return refuse(reason + ": use more panels around");
}

std::vector<double> section_angles(double axis_ratio, int nt) {
  std::string why;
  std::vector<double> phi = section_angles(axis_ratio, nt, &why);
  if (phi.empty()) throw InputError("", 0, "panels around", why);
  return phi;
}

Mesh panelize(const Vehicle& vehicle) { return panelize(vehicle, Profile(vehicle)); }

Mesh panelize(const Vehicle& vehicle, const Profile& profile) {
  return place_mesh(body_frame_mesh(vehicle, profile), vehicle, profile);
}

CornerGrid surface_corner_grid(const Vehicle& vehicle, const Profile& profile) {
  const int nt = vehicle.nt, nx = vehicle.nx;
  const std::vector<double> xs = cosine_stations(profile.x_begin(), profile.x_end(), nx);
  const std::vector<double> phi = section_angles(profile.axis_ratio(), nt);
  // Ring k (station xs[k]), angle l; the end stations are poles.
  CornerGrid grid{nt, nx, std::vector<Eigen::Vector3d>((nx + 1) * (nt + 1))};
  for (int k = 0; k <= nx; ++k) {
    const double a = (k == 0 || k == nx) ? 0.0 : profile.semi_axis_z(xs[k]);
    const double b = a / profile.axis_ratio();
    for (int l = 0; l <= nt; ++l) {
      const int ll = l == nt ? 0 : l;  // the seam shares its corners exactly
      grid.at(k, l) = Eigen::Vector3d(xs[k], b * std::sin(phi[ll]), a * std::cos(phi[ll]));
    }
  }
  return grid;
}

BodyFrameMesh body_frame_mesh(const Vehicle& vehicle, const Profile& profile) {
  validate(vehicle);
  const int nt = vehicle.nt, nx = vehicle.nx;
  // The corners start on the true surface and are then moved out so that the panels straddle
  // it (true_surface.hpp: the cure for the panels' sagitta, docs/biem.md).
  CornerGrid body = surface_corner_grid(vehicle, profile);
  const CornerGrid on_surface = body;
  offset_to_collocate_on_surface(profile, body);
  straddle_surface(on_surface, body);
  BodyFrameMesh out;
  out.nt = nt;
  out.nx = nx;
  out.pivot = vehicle.pivot;
  out.patches.resize(static_cast<std::size_t>(nt) * nx);
#pragma omp parallel for schedule(static) if (nx * nt >= 256)
  for (int k = 0; k < nx; ++k)
    for (int l = 0; l < nt; ++l)
      out.patches[static_cast<std::size_t>(k * nt + l)] =
          surface_patch(profile,
                        {on_surface.at(k, l), on_surface.at(k + 1, l), on_surface.at(k + 1, l + 1),
                         on_surface.at(k, l + 1)},
                        out.pivot);
  out.corners = std::move(body.corner);
  return out;
}

Mesh place_mesh(const BodyFrameMesh& body, const Vehicle& vehicle, const Profile& profile) {
  if (body.nt != vehicle.nt || body.nx != vehicle.nx || body.pivot != vehicle.pivot)
    throw InputError("", 0, "panels",
                     "the body-frame mesh was made for another panel count or pivot");
  const int nt = body.nt, nx = body.nx;
  const std::optional<double> wall_height = resolve_wall_height(vehicle, profile);
  const Eigen::Matrix3d rot = pitch_rotation(vehicle.placement.pitch);
  const Eigen::Vector3d& pivot = vehicle.pivot;
  // Pitched about the pivot: the same body-frame mesh at every gap and pitch.
  std::vector<Eigen::Vector3d> grid((nx + 1) * (nt + 1));
  for (std::size_t c = 0; c < grid.size(); ++c) grid[c] = pivot + rot * (body.corners[c] - pivot);
  auto at = [&](int k, int l) -> const Eigen::Vector3d& { return grid[k * (nt + 1) + l]; };
  // Corner order (k,l) (k+1,l) (k+1,l+1) (k,l+1): with phi growing from +z towards +y,
  // (c2 - c0) x (c3 - c1) ~ 2 dx dphi (e_x x e_phi) = outward. At the bow corners 0 and 3
  // coincide, at the stern corners 1 and 2: the pole panels are triangles.
  std::vector<Panel> panels;
  panels.reserve(static_cast<std::size_t>(nt) * nx);
  for (int k = 0; k < nx; ++k) {
    for (int l = 0; l < nt; ++l) {
      Panel p = make_panel({at(k, l), at(k + 1, l), at(k + 1, l + 1), at(k, l + 1)});
      // The true patch in the body frame about the pivot, turned with the body; its moment
      // then taken about the panel's centroid.
      const SurfacePatch& patch = body.patches[static_cast<std::size_t>(k) * nt + l];
      p.surface_area = patch.area;
      p.surface_vector = rot * patch.vector;
      p.surface_moment = rot * patch.moment - (p.centroid - pivot).cross(p.surface_vector);
      panels.push_back(p);
    }
  }
  return Mesh(nt, nx, std::move(panels), pivot, wall_height);
}

}  // namespace tl::model
