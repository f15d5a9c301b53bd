// The outline of the body from its shape: analytic spheroid and capped cylinder, or the spline.
#include "model/geometry/profile.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl::model {
namespace {
constexpr double kPi = std::numbers::pi;
}

Profile::Profile(const Vehicle& vehicle) : shape_(vehicle.shape) {
  validate(vehicle);
  ratio_ = vehicle.section == Section::elliptic ? vehicle.axis_ratio : 1.0;
  if (const auto* s = std::get_if<Spheroid>(&shape_)) {
    x0_ = 0.0;
    x1_ = s->length;
    amax_ = s->diameter / 2;
  } else if (const auto* c = std::get_if<CappedCylinder>(&shape_)) {
    x0_ = 0.0;
    x1_ = c->length;
    amax_ = c->diameter / 2;
  } else {
    const auto& o = std::get<Offsets>(shape_);
    spline_ = std::make_shared<const OffsetSpline>(o.x, o.r, o.bow, o.stern, vehicle.source);
    x0_ = spline_->x_begin();
    x1_ = spline_->x_end();
    amax_ = spline_->max_r();
  }
}

double Profile::semi_axis_z(double x) const {
  if (x <= x0_ || x >= x1_) return 0.0;
  if (const auto* s = std::get_if<Spheroid>(&shape_)) {
    const double half = s->length / 2;
    const double u = (x - half) / half;
    return s->diameter / 2 * std::sqrt(std::max(0.0, 1.0 - u * u));
  }
  if (const auto* c = std::get_if<CappedCylinder>(&shape_)) {
    const double R = c->diameter / 2;
    double d = 0.0;  // distance into a hemispherical cap from its centre
    if (x < R) d = R - x;
    if (x > c->length - R) d = x - (c->length - R);
    return std::sqrt(std::max(0.0, R * R - d * d));
  }
  return (*spline_)(x);
}

double Profile::frontal_area() const { return kPi * amax_ * (amax_ / ratio_); }

double Profile::volume() const {
  // The section area is pi a b = pi a^2 / ratio.
  if (const auto* s = std::get_if<Spheroid>(&shape_)) {
    const double R = s->diameter / 2;
    return 4.0 / 3.0 * kPi * R * R * (s->length / 2) / ratio_;
  }
  if (const auto* c = std::get_if<CappedCylinder>(&shape_)) {
    const double R = c->diameter / 2;
    return (4.0 / 3.0 * kPi * R * R * R + kPi * R * R * (c->length - 2 * R)) / ratio_;
  }
  return kPi * spline_->integral_r2() / ratio_;
}

}  // namespace tl::model
