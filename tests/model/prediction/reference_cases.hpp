// Reference cases with exact answers for judging the discretization-error estimate's honesty.
#pragma once

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "common/number_format.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/discretization_error.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "tests/model/reference/lamb.hpp"
#include "tests/model/reference/mfs_spheroid.hpp"
#include "tests/model/reference/sphere_wall.hpp"

namespace tl::model::testing {

// One quantity of one vehicle at one finest mesh, with its exact value.
struct ReferenceCase {
  std::string name;
  Vehicle vehicle;  // nt, nx: the finest mesh
  double exact = 0.0;
  // The quantity from one mesh's coefficients and added mass.
  std::function<double(const Coefficients&, const Matrix6&)> quantity;
  double value(const PredictionWithError& p) const {
    return quantity(p.finest.coefficients, p.finest.added_mass);
  }
  std::function<std::optional<double>(const PredictionWithError&)> error;
  std::function<std::optional<double>(const PredictionWithError&)> order;
};

// A spheroid of length `ld` and diameter 1 m (a sphere when ld = 1), pivot at its centre,
// panelled by the product's panelizer (the estimate must stay honest when it changes).
inline Vehicle reference_spheroid(double ld, int nt, int nx, double pitch_deg = 0.0,
                                  std::optional<double> gap_over_d = std::nullopt) {
  Vehicle v;
  v.name = "spheroid L/D " + std::to_string(ld);
  v.shape = Spheroid{ld, 1.0};
  v.pivot = Eigen::Vector3d(0.5 * ld, 0.0, 0.0);
  v.nt = nt;
  v.nx = nx;
  v.placement.pitch = pitch_deg * std::numbers::pi / 180.0;
  v.placement.gap_over_d = gap_over_d;
  return v;
}

inline double spheroid_volume(double ld) { return std::numbers::pi / 6.0 * ld; }  // D = 1 m

// The added mass of translation along axis i (0 surge, 1 sway, 2 heave) over ρV, with Lamb's
// (or the sphere's ½) exact value.
inline ReferenceCase added_mass_case(double ld, int nt, int nx, int axis) {
  const double rho = 1000.0, volume = spheroid_volume(ld);
  double exact = 0.5;
  if (ld > 1.0) {
    const reference::Lamb lamb = reference::lamb_coefficients(0.5 * ld, 0.5);
    exact = axis == 0 ? lamb.k1 : lamb.k2;
  }
  const char* names[] = {"k1 (surge)", "k2 (sway)", "k2 (heave)"};
  return {"L/D " + std::to_string(static_cast<int>(ld)) + " " + names[axis] + " " +
              std::to_string(nt) + "x" + std::to_string(nx),
          reference_spheroid(ld, nt, nx), exact,
          [=](const Coefficients&, const Matrix6& m) { return m(axis, axis) / (rho * volume); },
          [=](const PredictionWithError& p) -> std::optional<double> {
            const double e = p.added_mass_error(axis, axis);
            if (std::isnan(e)) return std::nullopt;
            return e / (rho * volume);
          },
          [](const PredictionWithError&) -> std::optional<double> { return std::nullopt; }};
}

// The Munk moment of a spheroid pitched in an unbounded stream (reference::munk_moment),
// Cm = My / (qSL) > 0 (the bow is turned further away).
inline ReferenceCase munk_case(double ld, int nt, int nx, double pitch_deg) {
  const double theta = pitch_deg * std::numbers::pi / 180.0;
  const double s = std::numbers::pi * 0.25;  // frontal area of D = 1 m
  const double q = 0.5 * 1000.0;               // ½ρU², U = 1 m/s
  const double exact = reference::munk_moment(0.5 * ld, 0.5, theta, 1.0, 1000.0) / (q * s * ld);
  return {"L/D " + std::to_string(static_cast<int>(ld)) + " Munk Cm at " +
              std::to_string(static_cast<int>(pitch_deg)) + " deg " + std::to_string(nt) + "x" +
              std::to_string(nx),
          reference_spheroid(ld, nt, nx, pitch_deg), exact,
          [](const Coefficients& k, const Matrix6&) { return k.cm; },
          [](const PredictionWithError& p) { return p.cm.error; },
          [](const PredictionWithError& p) { return p.cm.order; }};
}

// Cs of the sphere near the wall by the multipole image series (to ~15 digits).
inline ReferenceCase sphere_wall_case(double gap_over_d, int nt, int nx) {
  return {"sphere Cs at gap/D " + format_significant(gap_over_d, 3) + " " + std::to_string(nt) +
              "x" + std::to_string(nx),
          reference_spheroid(1.0, nt, nx, 0.0, gap_over_d),
          reference::SphereNearWall(gap_over_d).cs(),
          [](const Coefficients& k, const Matrix6&) { return k.cs; },
          [](const PredictionWithError& p) { return p.cs.error; },
          [](const PredictionWithError& p) { return p.cs.order; }};
}

// Cs or Cm of a spheroid near the wall (pitched or not) by the method of fundamental solutions
// (converged to the digits its own tests show; far below these meshes' errors).
inline ReferenceCase spheroid_wall_case(double ld, double gap_over_d, double pitch_deg, bool cm,
                                        int nt, int nx) {
  const double a = 0.5 * ld, b = 0.5, theta = pitch_deg * std::numbers::pi / 180.0;
  const reference::MfsResult mfs = reference::mfs_spheroid(
      {a, b, Eigen::Vector3d::Zero(), theta}, reference::spheroid_wall_height(a, b, theta, gap_over_d));
  std::string name = "L/D " + std::to_string(static_cast<int>(ld)) + (cm ? " Cm" : " Cs") +
                     " gap/D " + format_significant(gap_over_d, 3) + " pitch " +
                     format_significant(pitch_deg, 2) + " " + std::to_string(nt) + "x" +
                     std::to_string(nx);
  if (cm)
    return {name, reference_spheroid(ld, nt, nx, pitch_deg, gap_over_d), mfs.cm,
            [](const Coefficients& k, const Matrix6&) { return k.cm; },
            [](const PredictionWithError& p) { return p.cm.error; },
            [](const PredictionWithError& p) { return p.cm.order; }};
  return {name, reference_spheroid(ld, nt, nx, pitch_deg, gap_over_d), mfs.cs,
          [](const Coefficients& k, const Matrix6&) { return k.cs; },
          [](const PredictionWithError& p) { return p.cs.error; },
          [](const PredictionWithError& p) { return p.cs.order; }};
}

// The estimate of one case, judged: inside (true error ≤ e) and width (e / true error).
struct Judged {
  std::string name;
  double value = 0.0, exact = 0.0;
  std::optional<double> error;
  std::string method, why;
  std::optional<double> order;
  bool inside() const { return error && std::abs(value - exact) <= *error; }
  double width() const { return error ? *error / std::abs(value - exact) : 0.0; }
};

inline Judged judge(const ReferenceCase& c, const ErrorEstimateOptions& estimate = {}) {
  const Profile profile(c.vehicle);
  PredictOptions options;
  options.reference = reference_for(profile);
  const Vehicle v = c.vehicle;
  const MeshForCount mesh_for = [&](PanelCount n) {
    Vehicle w = v;
    w.nt = n.around;
    w.nx = n.along;
    return panelize(w, profile);
  };
  const PredictionWithError p =
      predict_with_error(mesh_for, {v.nt, v.nx}, flow_for(v), options, estimate);
  Judged j{c.name, c.value(p), c.exact, c.error(p), p.method, p.cm.why, c.order(p)};
  std::printf("%-36s value %.6f exact %.6f true error %9.2e estimate %9s (%4.2fx) order %4s  %s\n",
              j.name.c_str(), j.value, j.exact, j.value - j.exact,
              j.error ? format_significant(*j.error, 3).c_str() : "missing", j.width(),
              j.order ? format_fixed(*j.order, 2).c_str() : "-", j.method.c_str());
  // Every mesh's value, to judge another rule on the same solutions.
  std::printf("  levels exact %.12g", c.exact);
  for (std::size_t k = 0; k < p.meshes.size(); ++k)
    std::printf(" %dx%d %.12g", p.meshes[k].around, p.meshes[k].along,
                c.quantity(p.coefficients_on[k], p.added_mass_on[k]));
  std::printf("\n");
  return j;
}

}  // namespace tl::model::testing
