// The vehicle description: shape, section, panel counts, placement in the tunnel, flow (SI).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace tl::model {

// How the offsets' spline ends at the bow or the stern (the thesis's NCL / NCR, Appendix H).
struct EndCondition {
  enum class Kind {
    natural,       // NCL/NCR = 0 in UGLYDK: zero second derivative at the end
    extrapolated,  // NCL/NCR = 1: second derivative extrapolated linearly from the next two
    slope,         // NCL/NCR = 2: a given slope angle (ESL / ESR)
    vertical,      // NCL/NCR = 4: a blunt end, r ~ sqrt(distance from the end)
  };
  Kind kind = Kind::natural;
  // For Kind::slope: the angle of the outline to the axis in degrees, positive when the radius
  // grows going from the end into the body (so a closing tail cone of 20 degrees is +20).
  double degrees = 0.0;

  static EndCondition natural() { return {Kind::natural, 0.0}; }
  static EndCondition extrapolated() { return {Kind::extrapolated, 0.0}; }
  static EndCondition slope(double deg) { return {Kind::slope, deg}; }
  static EndCondition vertical() { return {Kind::vertical, 0.0}; }
};

// A prolate spheroid (a sphere when length == diameter), bow at x = 0.
struct Spheroid {
  double length = 0.0;    // m
  double diameter = 0.0;  // m
};

// A cylinder with hemispherical ends, overall length `length`, bow at x = 0.
struct CappedCylinder {
  double length = 0.0;    // m, >= diameter
  double diameter = 0.0;  // m
};

// Offsets: radius r at stations x (strictly increasing, x[0] the bow), both ends closed (r = 0).
struct Offsets {
  std::vector<double> x;  // m
  std::vector<double> r;  // m (the vertical semi-axis a for elliptic sections)
  EndCondition bow;
  EndCondition stern;
};

using Shape = std::variant<Spheroid, CappedCylinder, Offsets>;

enum class Section { circular, elliptic };

// Where the body sits in the tunnel. The wall is the plane z = -h below the unpitched axis.
struct Placement {
  std::optional<double> wall_height;  // h, m; none (and no gap_over_d) = unbounded fluid
  std::optional<double> gap_over_d;   // alternative to wall_height: h follows from the gap
  double pitch = 0.0;                 // radians, > 0 turns the bow away from the wall (+z)
};

// Everything the later stages need to know about one vehicle, in SI units.
struct Vehicle {
  std::string name;
  std::string source;             // the file it was read from ("" when built in code)
  std::string length_unit = "m";  // the file's unit, for showing lengths back to the user
  double unit_to_m = 1.0;         // metres per length_unit

  Shape shape;
  Section section = Section::circular;
  double axis_ratio = 1.0;  // a/b for elliptic sections, a vertical (along z), b along y

  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  // m; pitch turns about it, moments about it
  int pivot_line = 0;  // where the file gave it (0: not from a file), for error messages
  int nt = 0;                                       // panels around
  int nx = 0;                                       // panels along
  Placement placement;

  // Onset velocity as the thesis's VX VY VZ (m/s): the thesis treats it as the body's velocity,
  // the equivalent stream being -V (Appendix E: "BODY VELY. BEING EQUIV. STREAM WHEN NEGATIVE").
  // With a wall it must be parallel to it (VZ = 0): the images hold only for such a stream. A
  // VY (a stream across the body, still parallel to the wall) is allowed.
  std::optional<Eigen::Vector3d> velocity;
  int velocity_line = 0;          // where the file gave it (0: not from a file), for error messages
  std::optional<double> density;  // kg/m³

  // U = |V| when a velocity is known.
  std::optional<double> speed() const {
    if (!velocity) return std::nullopt;
    return velocity->norm();
  }
};

// Panel-count limits: enough for any BIEM run, small enough that a typo cannot exhaust memory.
inline constexpr int kMaxPanelsAround = 2000;
inline constexpr int kMaxPanelsAlong = 5000;
inline constexpr long kMaxPanels = 1'000'000;

// Checks a vehicle built in code or read from a file; throws tl::InputError naming the field
// (and `vehicle.source` as the file) when something cannot be meshed.
void validate(const Vehicle& vehicle);

}  // namespace tl::model
