// The body's outline a(x) (vertical semi-axis) and section, whatever shape the file described.
#pragma once

#include <memory>

#include "model/geometry/offsets.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model {

// The surface of the unpitched body: at station x the section is the ellipse
// (y/b)^2 + (z/a)^2 = 1 with a = semi_axis_z(x), b = a / axis_ratio (a circle when the ratio is 1).
class Profile {
 public:
  explicit Profile(const Vehicle& vehicle);  // validates the shape (tl::InputError)

  double x_begin() const { return x0_; }  // the bow
  double x_end() const { return x1_; }    // the stern
  double length() const { return x1_ - x0_; }

  double semi_axis_z(double x) const;                                     // a(x), m
  double semi_axis_y(double x) const { return semi_axis_z(x) / ratio_; }  // b(x), m
  double axis_ratio() const { return ratio_; }

  double max_semi_axis_z() const { return amax_; }
  double max_diameter() const { return 2.0 * amax_; }  // vertical, the one facing the wall
  double frontal_area() const;                         // pi a_max b_max
  double volume() const;                               // exact (analytic shapes) or spline's

  // The spline behind an offsets shape (nullptr for analytic shapes).
  const OffsetSpline* spline() const { return spline_.get(); }

 private:
  Shape shape_;
  std::shared_ptr<const OffsetSpline> spline_;
  double x0_ = 0.0, x1_ = 0.0, ratio_ = 1.0, amax_ = 0.0;
};

}  // namespace tl::model
