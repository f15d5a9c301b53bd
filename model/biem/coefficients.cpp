// Reduction of a force and a moment to the lab's coefficients.
#include "model/biem/coefficients.hpp"

namespace tl::model {

Coefficients coefficients(const Eigen::Vector3d& force, const Eigen::Vector3d& moment, double speed,
                          double density, const Reference& reference) {
  const double qs = 0.5 * density * speed * speed * reference.frontal_area;
  Coefficients c;
  c.cx = force.x() / qs;
  c.cy = force.y() / qs;
  c.cz = force.z() / qs;
  c.cs = -force.z() / qs;  // the wall is below (z = −h): towards it is −z
  c.cm = moment.y() / (qs * reference.length);
  return c;
}

}  // namespace tl::model
