// Running a grid of placements through predict().
#include "model/prediction/sweep.hpp"

#include <chrono>
#include <memory>

namespace tl::model {

std::vector<SweepCase> sweep_grid(const std::vector<double>& pitches_deg,
                                  const std::vector<double>& gaps_over_d) {
  std::vector<SweepCase> out;
  out.reserve(pitches_deg.size() * gaps_over_d.size());
  for (double pitch : pitches_deg)
    for (double gap : gaps_over_d) out.push_back({pitch, gap});
  return out;
}

std::vector<SweepRow> sweep(const std::vector<SweepCase>& cases, const MeshForCase& mesh_for,
                            const Flow& flow, const PredictOptions& options,
                            const SweepProgress& progress) {
  std::vector<SweepRow> rows;
  rows.reserve(cases.size());
  // One rigid body: its own blocks are computed once and each case adds only its images'.
  PredictOptions each = options;
  if (!each.body_block) each.body_block = std::make_shared<BodyBlockCache>();
  int done = 0;
  for (const SweepCase& c : cases) {
    const auto t0 = std::chrono::steady_clock::now();
    const Mesh mesh = mesh_for(c);
    const Prediction p = predict(mesh, flow, each);
    SweepRow row;
    row.at = c;
    row.coefficients = p.coefficients;
    row.panels = p.panels;
    row.body_block_reused = p.body_block_reused;
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rows.push_back(row);
    if (progress) progress(++done, static_cast<int>(cases.size()));
  }
  return rows;
}

}  // namespace tl::model
