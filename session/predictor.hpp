// The BIEM prediction of one vehicle at a gap/D and pitch, computed once per configuration.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <optional>
#include <utility>
#include <vector>

#include "common/load.hpp"
#include "model/biem/coefficients.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "model/prediction/accuracy.hpp"
#include "model/prediction/discretization_error.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::session {

// A prediction reduced to what a tunnel session uses. Coefficients are independent of U and ρ;
// per_q is the load divided by q = ½ρU² (force m², moment m³, wall axes, about the pivot).
struct PredictedLoads {
  double gap_over_d = 0.0;
  double pitch = 0.0;        // rad
  double wall_height = 0.0;  // m: the h that gives this gap at this pitch
  model::Coefficients coefficients;
  // The discretization error of each coefficient, in its units (model/prediction/
  // discretization_error.hpp); NaN = missing (Cy is never estimated: zero by symmetry).
  model::Coefficients error = missing_errors();
  std::string error_method;  // the meshes compared, or why the errors are missing
  Load6 per_q = Load6::Zero();
  Matrix6 added_mass = Matrix6::Zero();  // kg, kg·m, kg·m², at the file's (or unit) density
  double residual = 0.0;
  double assemble_s = 0.0, solve_s = 0.0, post_s = 0.0;
  int panels_nt = 0, panels_nx = 0;

  static model::Coefficients missing_errors() {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, nan, nan};
  }
};

// Holds the vehicle and its outline (fitted once), and predicts configurations on demand.
class Predictor {
 public:
  // nt, nx override the vehicle file's panel counts when positive.
  Predictor(model::Vehicle vehicle, int nt = 0, int nx = 0);

  const model::Vehicle& vehicle() const { return vehicle_; }
  const model::Profile& profile() const { return profile_; }
  model::Reference reference() const;

  // The wall height that puts the smallest gap of the pitched body at gap_over_d·D, and back.
  double wall_height(double gap_over_d, double pitch) const;
  double gap_over_d(double wall_height, double pitch) const;

  // Solves the configuration with its discretization error (no caching of results here: the
  // session caches in the store). `kept`: the body's own blocks of each nested mesh, reused
  // from one configuration of this vehicle to the next (a study passes one per vehicle);
  // `estimate`: the nested meshes (levels = 1: the one mesh, its errors missing).
  PredictedLoads predict(double gap_over_d, double pitch, model::NestedBodyBlocks* kept = nullptr,
                         const model::ErrorEstimateOptions& estimate = {}) const;

  // The panel count that meets `accuracy` at this configuration (model::predict_to_accuracy,
  // from the vehicle's own count up); refused as it refuses, at `where`.
  model::AccuracyChoice mesh_for_accuracy(double accuracy, double gap_over_d, double pitch,
                                          const model::AccuracySource& where) const;

  // The load per q rebuilt from coefficients (a prediction read back from the store): the
  // bodies TunnelLab panels are symmetric about y = 0, so Mx = Mz = 0 there.
  Load6 per_q_from(const model::Coefficients& c) const;

  // Throws what predict(gap_over_d, pitch) would refuse in its input, without solving.
  void check(double gap_over_d, double pitch) const;

 private:
  // The placed meshes of one configuration at any panel count (the nested meshes' maker).
  model::MeshForCount meshes_at(double gap_over_d, double pitch) const;

  model::Vehicle vehicle_;
  model::Profile profile_;
  model::VehicleMeshes meshes_;  // every configuration's meshes, body frames made once per count
};

// The gap/D values of a prediction curve between two measured gaps lo < hi: n values strictly
// between them, evenly spaced in log(gap/D), so that they crowd where the wall's effect changes
// fastest (near it). Empty when n = 0 or lo >= hi.
std::vector<double> prediction_curve_gaps(double lo, double hi, int n);

}  // namespace tl::session
