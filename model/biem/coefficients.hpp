// The BIEM's force and moment in the lab's coefficients (the convention: common/coefficients.hpp).
#pragma once

#include <Eigen/Core>

#include "common/coefficients.hpp"

namespace tl::model {

// Reference values: frontal area S (π a_max b_max) and body length L.
struct Reference {
  double frontal_area = 0.0;  // m²
  double length = 0.0;        // m
};

// The predictions report in the lab's coefficients.
using tl::Coefficients;

// The coefficients of a force and a moment about the pivot (tunnel axes = wall axes) in a
// stream of the given speed and density.
Coefficients coefficients(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double speed,
                          double density, const Reference& reference);

}  // namespace tl::model
