// The offsets spline: UGLYDK's knot values and end segments, then a shape-preserving limiter.
#include "model/geometry/offsets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "common/error.hpp"

namespace tl::model {
namespace {

constexpr double kPi = std::numbers::pi;

// Solves a tridiagonal system (Thomas algorithm, as UGLYDK does): lower l, diagonal d, upper u.
std::vector<double> solve_tridiagonal(std::vector<double> l, std::vector<double> d,
                                      std::vector<double> u, std::vector<double> s) {
  const std::size_t n = d.size();
  for (std::size_t k = 1; k < n; ++k) {
    const double w = l[k] / d[k - 1];
    d[k] -= w * u[k - 1];
    s[k] -= w * s[k - 1];
  }
  std::vector<double> out(n);
  out[n - 1] = s[n - 1] / d[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) out[k] = (s[k] - u[k] * out[k + 1]) / d[k];
  return out;
}

// Gauss-Legendre, 8 points on [0, 1]: exact for polynomials up to degree 15, far above the
// degree-6 integrand r^2 of a cubic (or of a polynomial in sqrt(s) on a sqrt segment).
constexpr double kGaussX[8] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355,
                               0.4082826787521751, 0.5917173212478249, 0.7627662049581645,
                               0.8983332387068134, 0.9801449282487681};
constexpr double kGaussW[8] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436,
                               0.1813418916891810, 0.1813418916891810, 0.1568533229389436,
                               0.1111905172266872, 0.0506142681451881};

}  // namespace

OffsetSpline::OffsetSpline(std::vector<double> x, std::vector<double> r, EndCondition bow,
                           EndCondition stern, const std::string& source)
    : x_(std::move(x)), r_(std::move(r)) {
  auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(source, 0, field, what);
  };
  const std::size_t n = x_.size();
  if (r_.size() != n) {
    fail("r", "has " + std::to_string(r_.size()) + " values but x has " + std::to_string(n));
  }
  if (n < 3) fail("x", "needs at least 3 offsets, got " + std::to_string(n));
  const bool extrap = bow.kind == EndCondition::Kind::extrapolated ||
                      stern.kind == EndCondition::Kind::extrapolated;
  if (extrap && n < 4) {
    fail("x", "an extrapolated end condition needs at least 4 offsets, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::string at = "[";  // appended: GCC 12 mis-warns (-Wrestrict) on "literal" + string&&
    at += std::to_string(i + 1);
    at += ']';
    if (!std::isfinite(x_[i])) fail("x" + at, "is not a finite number");
    if (!std::isfinite(r_[i])) fail("r" + at, "is not a finite number");
    if (r_[i] < 0.0) fail("r" + at, "is negative (" + std::to_string(r_[i]) + "); radii are >= 0");
    if (i > 0 && !(x_[i] > x_[i - 1])) {
      fail("x" + at,
           "must be greater than x[" + std::to_string(i) + "] (stations increase from the bow)");
    }
  }
  for (const auto* end : {&bow, &stern}) {
    if (end->kind == EndCondition::Kind::slope &&
        !(std::isfinite(end->degrees) && std::abs(end->degrees) < 90.0)) {
      fail(end == &bow ? "bow_slope" : "stern_slope",
           "must be an angle strictly between -90 and 90 degrees (use \"vertical\" for 90)");
    }
  }

  // UGLYDK: unknowns are the second derivatives S_i at the knots. Interior equations
  //   h_{i-1} S_{i-1} + 2 (h_{i-1} + h_i) S_i + h_i S_{i+1} = 6 (d_i - d_{i-1}),
  // with the end unknowns eliminated (natural, extrapolated, vertical) or kept (slope).
  std::vector<double> h(n - 1), d(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    d[i] = (r_[i + 1] - r_[i]) / h[i];
  }
  const bool keep_bow = bow.kind == EndCondition::Kind::slope;
  const bool keep_stern = stern.kind == EndCondition::Kind::slope;
  // Unknown index j maps to knot first + j.
  const std::size_t first = keep_bow ? 0 : 1;
  const std::size_t last = keep_stern ? n - 1 : n - 2;
  const std::size_t m = last - first + 1;
  std::vector<double> lo(m, 0.0), di(m, 0.0), up(m, 0.0), rhs(m, 0.0);
  for (std::size_t knot = first; knot <= last; ++knot) {
    const std::size_t j = knot - first;
    if (knot == 0) {  // clamped bow: r'(x0) = tan(angle)
      di[j] = 2.0 * h[0];
      up[j] = h[0];
      rhs[j] = 6.0 * (d[0] - std::tan(bow.degrees * kPi / 180.0));
      continue;
    }
    if (knot == n - 1) {  // clamped stern: r'(xN) = -tan(angle) (positive angle closes the body)
      lo[j] = h[n - 2];
      di[j] = 2.0 * h[n - 2];
      rhs[j] = 6.0 * (-std::tan(stern.degrees * kPi / 180.0) - d[n - 2]);
      continue;
    }
    const std::size_t i = knot;
    lo[j] = h[i - 1];
    di[j] = 2.0 * (h[i - 1] + h[i]);
    up[j] = h[i];
    rhs[j] = 6.0 * (d[i] - d[i - 1]);
    if (i == 1) {
      switch (bow.kind) {
        case EndCondition::Kind::natural:
          break;                                  // S_0 = 0
        case EndCondition::Kind::extrapolated: {  // S_0 = (1 + g) S_1 - g S_2, g = h0/h1
          const double g = h[0] / h[1];
          di[j] += h[0] * (1.0 + g);
          up[j] -= h[0] * g;
          break;
        }
        case EndCondition::Kind::vertical:
          di[j] += 10.0 * h[0];
          break;  // sqrt first segment
        case EndCondition::Kind::slope:
          break;
      }
    }
    if (i == n - 2) {
      switch (stern.kind) {
        case EndCondition::Kind::natural:
          break;
        case EndCondition::Kind::extrapolated: {
          const double g = h[n - 2] / h[n - 3];
          di[j] += h[n - 2] * (1.0 + g);
          lo[j] -= h[n - 2] * g;
          break;
        }
        case EndCondition::Kind::vertical:
          di[j] += 10.0 * h[n - 2];
          break;
        case EndCondition::Kind::slope:
          break;
      }
    }
  }
  // With 3 offsets and both ends eliminated the single equation carries both corrections; the
  // extrapolated case is excluded above, so the couplings that would fall outside are zero.
  lo[0] = 0.0;
  up[m - 1] = 0.0;
  const std::vector<double> sol = solve_tridiagonal(lo, di, up, rhs);
  std::vector<double> S(n, 0.0);
  for (std::size_t j = 0; j < m; ++j) S[first + j] = sol[j];
  if (bow.kind == EndCondition::Kind::extrapolated) {
    const double g = h[0] / h[1];
    S[0] = (1.0 + g) * S[1] - g * S[2];
  }
  if (stern.kind == EndCondition::Kind::extrapolated) {
    const double g = h[n - 2] / h[n - 3];
    S[n - 1] = (1.0 + g) * S[n - 2] - g * S[n - 3];
  }
  sqrt_bow_ = bow.kind == EndCondition::Kind::vertical;
  sqrt_stern_ = stern.kind == EndCondition::Kind::vertical;

  // Knot slopes of that spline. A sqrt segment r = r0 + b s + c sqrt(s) (UGLYDK: c = -4 S h^1.5,
  // b = d + 4 S h) has slope d + 2 S h at its inner knot.
  m_.assign(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) m_[i] = d[i] - h[i] * (2.0 * S[i] + S[i + 1]) / 6.0;
  m_[n - 1] = d[n - 2] + h[n - 2] * (S[n - 2] + 2.0 * S[n - 1]) / 6.0;
  if (sqrt_bow_) {
    m_[1] = d[0] + 2.0 * S[1] * h[0];
    m_[0] = std::numeric_limits<double>::infinity();
  }
  if (sqrt_stern_) {
    m_[n - 2] = d[n - 2] - 2.0 * S[n - 2] * h[n - 2];
    m_[n - 1] = -std::numeric_limits<double>::infinity();
  }

  // Shape preservation (Fritsch-Carlson with Hyman's extremum rule): at a knot where the data
  // turn or are flat the slope is 0; elsewhere it keeps the data's sign and |m| <= 3 min|d|,
  // which keeps every cubic segment monotone and inside the range of its end values. A sqrt
  // segment stays monotone with its sqrt behaviour when its inner slope lies in [0, d] (times
  // the data's sign).
  auto limit = [&](std::size_t i, double value) {
    if (value != m_[i]) limited_ = true;
    m_[i] = value;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(m_[i])) continue;  // vertical end
    const bool has_left = i > 0, has_right = i + 1 < n;
    const double dl = has_left ? d[i - 1] : d[0];
    const double dr = has_right ? d[i] : d[n - 2];
    if (dl * dr <= 0.0 && has_left && has_right) {
      limit(i, 0.0);
      continue;
    }
    const double sign =
        (has_right ? dr : dl) > 0.0 ? 1.0 : ((has_right ? dr : dl) < 0.0 ? -1.0 : 0.0);
    if (sign == 0.0) {
      limit(i, 0.0);
      continue;
    }
    double mag = sign * m_[i];
    if (mag < 0.0) mag = 0.0;
    double cap = 3.0 * std::min(has_left ? std::abs(dl) : std::abs(dr),
                                has_right ? std::abs(dr) : std::abs(dl));
    if (i == 1 && sqrt_bow_) cap = std::min(cap, std::abs(d[0]));
    if (i == n - 2 && sqrt_stern_) cap = std::min(cap, std::abs(d[n - 2]));
    if (mag > cap) mag = cap;
    limit(i, sign * mag);
  }
}

int OffsetSpline::segment(double x) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  int i = static_cast<int>(it - x_.begin()) - 1;
  return std::clamp(i, 0, static_cast<int>(x_.size()) - 2);
}

double OffsetSpline::operator()(double x) const {
  if (x <= x_.front()) return r_.front();
  if (x >= x_.back()) return r_.back();
  const int i = segment(x);
  const int n = static_cast<int>(x_.size());
  const double h = x_[i + 1] - x_[i];
  const double dr = r_[i + 1] - r_[i];
  if (i == 0 && sqrt_bow_) {
    // r = r0 + b s + c sqrt(s) through (h, r1) with slope m1 at s = h.
    const double s = x - x_[0];
    const double c = 2.0 * (dr - m_[1] * h) / std::sqrt(h);
    const double b = 2.0 * m_[1] - dr / h;
    return r_[0] + b * s + c * std::sqrt(s);
  }
  if (i == n - 2 && sqrt_stern_) {
    const double s = x_[n - 1] - x;  // distance from the stern
    const double c = 2.0 * (-dr + m_[n - 2] * h) / std::sqrt(h);
    const double b = -2.0 * m_[n - 2] + dr / h;
    return r_[n - 1] + b * s + c * std::sqrt(s);
  }
  // Cubic Hermite with the knot slopes.
  const double t = (x - x_[i]) / h;
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * r_[i] + (t3 - 2 * t2 + t) * h * m_[i] +
         (-2 * t3 + 3 * t2) * r_[i + 1] + (t3 - t2) * h * m_[i + 1];
}

double OffsetSpline::derivative(double x) const {
  const int n = static_cast<int>(x_.size());
  const int i = segment(x);
  const double h = x_[i + 1] - x_[i];
  const double dr = r_[i + 1] - r_[i];
  if (i == 0 && sqrt_bow_) {
    const double s = std::max(x - x_[0], 0.0);
    const double c = 2.0 * (dr - m_[1] * h) / std::sqrt(h);
    const double b = 2.0 * m_[1] - dr / h;
    return s > 0.0 ? b + 0.5 * c / std::sqrt(s) : std::numeric_limits<double>::infinity();
  }
  if (i == n - 2 && sqrt_stern_) {
    const double s = std::max(x_[n - 1] - x, 0.0);
    const double c = 2.0 * (-dr + m_[n - 2] * h) / std::sqrt(h);
    const double b = -2.0 * m_[n - 2] + dr / h;
    return s > 0.0 ? -(b + 0.5 * c / std::sqrt(s)) : -std::numeric_limits<double>::infinity();
  }
  const double t = std::clamp((x - x_[i]) / h, 0.0, 1.0);
  const double t2 = t * t;
  return (6 * t2 - 6 * t) * r_[i] / h + (3 * t2 - 4 * t + 1) * m_[i] +
         (-6 * t2 + 6 * t) * r_[i + 1] / h + (3 * t2 - 2 * t) * m_[i + 1];
}

double OffsetSpline::integral_r2() const {
  const int n = static_cast<int>(x_.size());
  double sum = 0.0;
  for (int i = 0; i + 1 < n; ++i) {
    const double h = x_[i + 1] - x_[i];
    const bool sq_bow = i == 0 && sqrt_bow_;
    const bool sq_stern = i == n - 2 && sqrt_stern_;
    for (int q = 0; q < 8; ++q) {
      if (sq_bow || sq_stern) {
        // s = h u^2, ds = 2 h u du: r^2 is a polynomial in u, integrated exactly.
        const double u = kGaussX[q];
        const double s = h * u * u;
        const double x = sq_bow ? x_[0] + s : x_[n - 1] - s;
        const double r = (*this)(x);
        sum += kGaussW[q] * r * r * 2.0 * h * u;
      } else {
        const double r = (*this)(x_[i] + h * kGaussX[q]);
        sum += kGaussW[q] * r * r * h;
      }
    }
  }
  return sum;
}

double OffsetSpline::max_r() const { return *std::max_element(r_.begin(), r_.end()); }

}  // namespace tl::model
