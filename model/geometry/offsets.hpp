// The offsets spline r(x): the thesis's UGLYDK/EVALDK cubic spline, kept free of overshoot.
#pragma once

#include <string>
#include <vector>

#include "model/geometry/vehicle.hpp"

namespace tl::model {

// A piecewise curve through the offsets (x_i, r_i).
//
// The knot slopes come from the C2 cubic spline of UGLYDK (Appendix H) with its end conditions;
// a segment next to a vertical end is UGLYDK's r = r_end + b s + c sqrt(s), s the distance from
// the end, so r grows like sqrt(s) at a blunt bow or stern. The slopes are then limited
// (Fritsch-Carlson) wherever the spline would leave the range of its two neighbouring offsets:
// r(x) is monotone between monotone data, never overshoots a flat run, and is never negative
// when the offsets are not. Where no limiting is needed the curve is the thesis's spline.
class OffsetSpline {
 public:
  // Throws tl::InputError (field "x"/"r") for fewer than 3 points, non-increasing x, a negative
  // or non-finite radius, or too few points for the end conditions (extrapolated ends need 4);
  // `source` is the file named in those errors.
  OffsetSpline(std::vector<double> x, std::vector<double> r, EndCondition bow, EndCondition stern,
               const std::string& source = "");

  double operator()(double x) const;  // r(x); clamped to the end values outside [x0, xN]
  double derivative(double x) const;  // dr/dx (infinite at a vertical end)

  double x_begin() const { return x_.front(); }
  double x_end() const { return x_.back(); }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& r() const { return r_; }
  // Slope of the curve at each knot (after limiting); a vertical end has +-infinity.
  const std::vector<double>& knot_slopes() const { return m_; }
  // True when the shape-preserving limiter changed at least one of the spline's knot slopes.
  bool limited() const { return limited_; }

  // Integral of r(x)^2 dx over the whole curve (exact to rounding: Gauss-Legendre per segment,
  // in sqrt(s) on the sqrt segments). pi times it is the volume of the body of revolution.
  double integral_r2() const;
  double max_r() const;  // largest r(x) (a knot value: the curve stays within its data range)

 private:
  int segment(double x) const;
  std::vector<double> x_, r_, m_;
  bool sqrt_bow_ = false, sqrt_stern_ = false;
  bool limited_ = false;
};

}  // namespace tl::model
