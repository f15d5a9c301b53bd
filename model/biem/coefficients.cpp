// A BIEM force and moment handed to the lab's coefficient convention.
#include "model/biem/coefficients.hpp"

namespace tl::model {

Coefficients coefficients(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double speed,
                          double density, const Reference& reference) {
  Load6 load;
  load << force, moment;
  const double q = dynamic_pressure(density, speed);
  return coefficients_of(load, q, reference.frontal_area, reference.length);
}

}  // namespace tl::model
