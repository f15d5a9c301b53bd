// A sweep over gap/D and pitch: one prediction per combination, meshes built by the caller.
#pragma once

#include <functional>
#include <vector>

#include "model/prediction/prediction.hpp"

namespace tl::model {

struct SweepCase {
  double pitch_deg = 0.0;
  double gap_over_d = 0.0;
};

struct SweepRow {
  SweepCase at;
  Coefficients coefficients;
  int panels = 0;
  double seconds = 0.0;  // wall-clock time of this case, meshing included
  bool body_block_reused = false;  // the body's own blocks were the sweep's kept ones
};

// Builds the placed mesh for one case (the caller keeps the vehicle and its spline, so nothing
// is re-read or re-splined across the sweep).
using MeshForCase = std::function<Mesh(const SweepCase&)>;
// Called after each case with (done, total).
using SweepProgress = std::function<void(int, int)>;

// Every combination of `pitches_deg` x `gaps_over_d`, pitch-major, in the order given.
std::vector<SweepCase> sweep_grid(const std::vector<double>& pitches_deg,
                                  const std::vector<double>& gaps_over_d);

// Runs the cases; added mass is not computed in a sweep unless options ask for it. The body's
// own blocks are kept from case to case (options.body_block, made here when null) and reused
// for every mesh checked to be a rigid motion of the one they were made for.
std::vector<SweepRow> sweep(const std::vector<SweepCase>& cases, const MeshForCase& mesh_for,
                            const Flow& flow, const PredictOptions& options,
                            const SweepProgress& progress = {});

}  // namespace tl::model
