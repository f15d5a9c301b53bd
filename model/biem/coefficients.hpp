// Force and moment coefficients in the lab's conventions (DESIGN.md: Cs, Cx, Cy, Cz, Cm).
#pragma once

#include <Eigen/Core>

namespace tl::model {

// Reference values: frontal area S (π a_max b_max) and body length L.
struct Reference {
  double frontal_area = 0.0;  // m²
  double length = 0.0;        // m
};

struct Coefficients {
  double cs = 0.0;  // force towards the wall (−Fz) / (½ρU²S); > 0 = suction
  double cx = 0.0;  // Fx / (½ρU²S)
  double cy = 0.0;  // Fy / (½ρU²S)
  double cz = 0.0;  // Fz / (½ρU²S)
  double cm = 0.0;  // My / (½ρU²SL) about the pivot; > 0 turns the bow away from the wall
};

// With x bow → stern, y starboard, z up from the wall, a positive My (right-handed about +y)
// lifts the bow (x < pivot) away from the wall: the lab's Cm sign is My's sign.
Coefficients coefficients(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double speed,
                          double density, const Reference& reference);

}  // namespace tl::model
