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
#include "tests/model/spheroid_mesh.hpp"

namespace tl::model::testing {

// One quantity of one vehicle at one finest mesh, with its exact value.
struct ReferenceCase {
  std::string name;
  Vehicle vehicle;  // nt, nx: the finest mesh
  double exact = 0.0;
  std::function<double(const PredictionWithError&)> value;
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
    const Lamb lamb = lamb_coefficients(0.5 * ld, 0.5);
    exact = axis == 0 ? lamb.k1 : lamb.k2;
  }
  const char* names[] = {"k1 (surge)", "k2 (sway)", "k2 (heave)"};
  return {"L/D " + std::to_string(static_cast<int>(ld)) + " " + names[axis] + " " +
              std::to_string(nt) + "x" + std::to_string(nx),
          reference_spheroid(ld, nt, nx), exact,
          [=](const PredictionWithError& p) { return p.finest.added_mass(axis, axis) / (rho * volume); },
          [=](const PredictionWithError& p) -> std::optional<double> {
            const double e = p.added_mass_error(axis, axis);
            if (std::isnan(e)) return std::nullopt;
            return e / (rho * volume);
          },
          [](const PredictionWithError&) -> std::optional<double> { return std::nullopt; }};
}

// The Munk moment of a spheroid pitched in an unbounded stream: My = ½ρU²V (k2 − k1) sin 2θ
// (Lamb §373; Newman §4.13), Cm = My / (qSL) > 0 (the bow is turned further away).
inline ReferenceCase munk_case(double ld, int nt, int nx, double pitch_deg) {
  const Lamb lamb = lamb_coefficients(0.5 * ld, 0.5);
  const double theta = pitch_deg * std::numbers::pi / 180.0;
  const double s = std::numbers::pi * 0.25;  // frontal area of D = 1 m
  const double exact = spheroid_volume(ld) * (lamb.k2 - lamb.k1) * std::sin(2.0 * theta) / (s * ld);
  return {"L/D " + std::to_string(static_cast<int>(ld)) + " Munk Cm at " +
              std::to_string(static_cast<int>(pitch_deg)) + " deg " + std::to_string(nt) + "x" +
              std::to_string(nx),
          reference_spheroid(ld, nt, nx, pitch_deg), exact,
          [](const PredictionWithError& p) { return p.finest.coefficients.cm; },
          [](const PredictionWithError& p) { return p.cm.error; },
          [](const PredictionWithError& p) { return p.cm.order; }};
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
  return j;
}

}  // namespace tl::model::testing
