// Validation of a vehicle description before it is meshed.
#include "model/geometry/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "model/geometry/offsets.hpp"
#include "model/geometry/panelizer.hpp"

namespace tl::model {
namespace {

constexpr double kPi = std::numbers::pi;

// The body's extent along its axis and its largest radius (vertical semi-axis), from its shape.
struct Extent {
  double x0 = 0.0, x1 = 0.0, radius = 0.0;
};

Extent extent_of(const Shape& shape) {
  if (const auto* s = std::get_if<Spheroid>(&shape)) return {0.0, s->length, s->diameter / 2};
  if (const auto* c = std::get_if<CappedCylinder>(&shape)) return {0.0, c->length, c->diameter / 2};
  const auto& o = std::get<Offsets>(shape);
  Extent e;
  if (o.x.empty()) return e;
  e.x0 = o.x.front();
  e.x1 = o.x.back();
  for (double r : o.r) e.radius = std::max(e.radius, r);
  return e;
}

// The pivot is where the dynamometer holds the model: in its plane of symmetry (pitch turns
// about y, and the loads' Mx and Mz vanish only about such a point) and inside the hull. A pivot
// elsewhere is a typing slip — most often a decimal comma, "12,4 0,0 0,0" read as (12, 4, 0).
void check_pivot(const Vehicle& v) {
  const Extent e = extent_of(v.shape);
  const double length = e.x1 - e.x0;
  if (!(length > 0.0)) return;  // the shape's own checks name that
  const double u = v.unit_to_m > 0.0 ? v.unit_to_m : 1.0;
  auto shown = [&](const Eigen::Vector3d& p) {
    return "(" + short_number(p.x() / u) + ", " + short_number(p.y() / u) + ", " +
           short_number(p.z() / u) + ") " + v.length_unit;
  };
  auto refuse = [&](const std::string& what) {
    throw InputError(v.source, v.pivot_line, "pivot", "the pivot " + shown(v.pivot) + " " + what);
  };
  // 1e-9 of the length is rounding in a unit conversion, far below any real offset.
  if (std::abs(v.pivot.y()) > 1e-9 * length)
    refuse("is off the body's plane of symmetry: its y must be 0 (a decimal comma? write 12.4, "
           "not 12,4)");
  if (v.pivot.x() < e.x0 || v.pivot.x() > e.x1 || std::abs(v.pivot.z()) > e.radius)
    refuse("lies outside the hull, which runs from x = " + short_number(e.x0 / u) + " to " +
           short_number(e.x1 / u) + " " + v.length_unit + " with radius at most " +
           short_number(e.radius / u) + " " + v.length_unit +
           "; the dynamometer holds the model at a point inside it");
}

}  // namespace

void validate(const Vehicle& v) {
  const std::string& file = v.source;
  auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(file, 0, field, what);
  };
  auto positive = [&](const std::string& field, double value) {
    if (!std::isfinite(value) || value <= 0.0) {
      fail(field, "must be a positive finite number, got " + short_number(value));
    }
  };
  if (v.nt < 3) fail("NT (panels around)", "must be at least 3, got " + std::to_string(v.nt));
  if (v.nx < 2) fail("NX (panels along)", "must be at least 2, got " + std::to_string(v.nx));
  if (v.nt > kMaxPanelsAround) {
    fail("NT (panels around)",
         "must be at most " + std::to_string(kMaxPanelsAround) + ", got " + std::to_string(v.nt));
  }
  if (v.nx > kMaxPanelsAlong) {
    fail("NX (panels along)",
         "must be at most " + std::to_string(kMaxPanelsAlong) + ", got " + std::to_string(v.nx));
  }
  if (static_cast<long>(v.nt) * v.nx > kMaxPanels) {
    fail("panels", std::to_string(static_cast<long>(v.nt) * v.nx) + " panels is more than the " +
                       std::to_string(kMaxPanels) + " TunnelLab meshes");
  }
  if (v.section == Section::elliptic) {
    positive("axis_ratio", v.axis_ratio);
    // Beyond 10:1 the section is a plate, not a vehicle, and the equal-chord angles lose sense.
    if (v.axis_ratio < 0.1 || v.axis_ratio > 10.0) {
      fail("axis_ratio", "must lie between 0.1 and 10, got " + short_number(v.axis_ratio));
    }
  }
  if (v.section == Section::elliptic) {
    std::string why;
    if (section_angles(v.axis_ratio, v.nt, &why).empty()) fail("NT (panels around)", why);
  }
  if (v.section == Section::circular && v.axis_ratio != 1.0) {
    fail("axis_ratio", "must be 1 for a circular section");
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v.pivot[i])) fail("pivot", "must be three finite numbers");
  }
  check_pivot(v);
  const Placement& p = v.placement;
  if (!std::isfinite(p.pitch) || std::abs(p.pitch) >= kPi / 2) {
    fail("pitch", "must be finite and strictly between -90 and 90 degrees, got " +
                      short_number(p.pitch * 180.0 / kPi) + " degrees");
  }
  if (p.wall_height && p.gap_over_d) {
    fail("height", "give either the wall height or gap/D, not both");
  }
  if (p.wall_height && !std::isfinite(*p.wall_height)) fail("height", "must be finite");
  if (p.gap_over_d) positive("gap_over_d", *p.gap_over_d);
  if (v.velocity) {
    const Eigen::Vector3d& vel = *v.velocity;
    const double speed = vel.norm();
    if (!vel.allFinite() || !std::isfinite(speed) || !(speed > 0.0)) {
      throw InputError(file, v.velocity_line, "velocity",
                       "the onset speed |V| must be a positive finite number, got (" +
                           short_number(vel.x()) + ", " + short_number(vel.y()) + ", " +
                           short_number(vel.z()) + ") m/s");
    }
    // The image of the stream is the stream itself only when it runs parallel to the wall; a
    // component towards the wall would flow through it.
    if ((p.wall_height || p.gap_over_d) && vel.z() != 0.0) {
      throw InputError(file, v.velocity_line, "VZ",
                       "the onset flow must be parallel to the wall (VZ = 0) when there is a wall, "
                       "got VZ = " +
                           short_number(vel.z()) + " m/s");
    }
  }
  if (v.density) positive("density", *v.density);

  // Panels of a body thinner than a millionth of its length (or of less than a micrometre, or
  // longer than 10 km) have diagonals too close to parallel for a trustworthy normal: such a
  // file is a unit mistake, refused here rather than failing inside the panelizer.
  auto check_proportions = [&](double length, double diameter) {
    if (length < 1e-6 || length > 1e4) {
      fail("length", "the body is " + short_number(length) +
                         " m long; expected 1 micrometre to 10 km "
                         "(are the units right?)");
    }
    if (diameter < 1e-6 * length || diameter > 1e6 * length) {
      fail("diameter", "the diameter " + short_number(diameter) +
                           " m is out of proportion to the length " + short_number(length) +
                           " m (ratio beyond 1e-6..1e6)");
    }
  };
  if (const auto* s = std::get_if<Spheroid>(&v.shape)) {
    positive("length", s->length);
    positive("diameter", s->diameter);
    check_proportions(s->length, s->diameter);
  } else if (const auto* c = std::get_if<CappedCylinder>(&v.shape)) {
    positive("length", c->length);
    positive("diameter", c->diameter);
    check_proportions(c->length, c->diameter);
    if (c->length < c->diameter) {
      fail("length", "of a capped cylinder must be at least its diameter (" +
                         short_number(c->length) + " < " + short_number(c->diameter) + ")");
    }
  } else {
    const auto& o = std::get<Offsets>(v.shape);
    const OffsetSpline spline(o.x, o.r, o.bow, o.stern, file);  // checks x, r, end conditions
    if (spline.max_r() <= 0.0) fail("r", "all radii are zero: there is no body");
    check_proportions(o.x.back() - o.x.front(), 2.0 * spline.max_r());
    if (o.r.front() != 0.0) fail("r[1]", "must be 0: the body must close at the bow");
    if (o.r.back() != 0.0) {
      fail("r[" + std::to_string(o.r.size()) + "]", "must be 0: the body must close at the stern");
    }
  }
}

}  // namespace tl::model
