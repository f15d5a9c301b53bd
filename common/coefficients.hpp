// The lab's coefficient convention, its one owner: a load on wall axes about the pivot <-> Cs, Cx,
// Cy, Cz, Cm (the sign of Cs and the q·S, q·S·L scalings).
#pragma once

#include <Eigen/Core>
#include <array>

#include "common/load.hpp"

namespace tl {

// Wall axes: x along the unpitched body axis from bow to stern, y to starboard, z up from the
// wall, which lies below the body (z = −h). Forces are divided by q·S, moments by q·S·L, with
// q = ½ρU², S the frontal area and L the body length; moments are about the pivot.
struct Coefficients {
  double cs = 0.0;  // force towards the wall (−Fz) / (qS); > 0 = suction
  double cx = 0.0;  // Fx / (qS)
  double cy = 0.0;  // Fy / (qS)
  double cz = 0.0;  // Fz / (qS)
  double cm = 0.0;  // My / (qSL); > 0 turns the bow away from the wall
};

// One coefficient: the load component it reads (Fx Fy Fz Mx My Mz = 0..5), with which sign, and
// whether it is a moment (divided by L as well).
struct CoefficientDefinition {
  double Coefficients::*field;
  int component;
  double sign;
  bool moment;
};

// The convention itself, in the order Cs, Cx, Cy, Cz, Cm (the rows of coefficient_matrix). Cs is
// −Fz because the wall is below: towards it is −z. Cm is My's sign because a positive My
// (right-handed about +y) lifts the bow (x < pivot) away from the wall.
// q = ½ρU², the dynamic pressure every coefficient is divided by (Pa for kg/m³ and m/s).
inline constexpr double dynamic_pressure(double density, double speed) {
  return 0.5 * density * speed * speed;
}

inline constexpr std::array<CoefficientDefinition, 5> kCoefficientDefinitions = {{
    {&Coefficients::cs, 2, -1.0, false},
    {&Coefficients::cx, 0, 1.0, false},
    {&Coefficients::cy, 1, 1.0, false},
    {&Coefficients::cz, 2, 1.0, false},
    {&Coefficients::cm, 4, 1.0, true},
}};

// The coefficients of a load (N, N·m) at the dynamic pressure q (Pa), with S (m²) and L (m).
inline Coefficients coefficients_of(const Load6& load, double q, double area, double length) {
  const double qs = q * area;
  Coefficients c;
  for (const CoefficientDefinition& d : kCoefficientDefinitions)
    c.*d.field = d.sign * load(d.component) / (d.moment ? qs * length : qs);
  return c;
}

// The 5 x 6 matrix B with (Cs, Cx, Cy, Cz, Cm) = B · load / q: the same convention as a linear
// map, for propagating a load's covariance to the coefficients.
inline Eigen::Matrix<double, 5, 6> coefficient_matrix(double area, double length) {
  Eigen::Matrix<double, 5, 6> b = Eigen::Matrix<double, 5, 6>::Zero();
  for (int i = 0; i < 5; ++i) {
    const CoefficientDefinition& d = kCoefficientDefinitions[static_cast<std::size_t>(i)];
    b(i, d.component) = d.sign / (d.moment ? area * length : area);
  }
  return b;
}

// The load per q (force m², moment m³) that has these coefficients: Fx, Fy, Fz from Cx, Cy, Cz
// (Cs is −Cz and adds nothing), My from Cm; Mx and Mz, which no coefficient describes, are 0.
inline Load6 load_per_q(const Coefficients& c, double area, double length) {
  Load6 l = Load6::Zero();
  for (const CoefficientDefinition& d : kCoefficientDefinitions) {
    if (d.field == &Coefficients::cs) continue;
    l(d.component) = d.sign * (c.*d.field) * area * (d.moment ? length : 1.0);
  }
  return l;
}

}  // namespace tl
