// Running a sweep on each nested mesh and estimating every row's discretization error.
#include "model/prediction/sweep_error.hpp"

#include <exception>

namespace tl::model {

std::vector<SweepRowWithError> sweep_with_error(const std::vector<SweepCase>& cases,
                                                const MeshForCaseAndCount& mesh_for,
                                                PanelCount finest, const Flow& flow,
                                                const PredictOptions& options,
                                                const SweepProgress& progress,
                                                const ErrorEstimateOptions& estimate) {
  std::string why;
  std::vector<PanelCount> meshes = nested_counts(finest, estimate, &why);
  const int total = static_cast<int>(cases.size() * meshes.size());
  std::vector<std::vector<SweepRow>> levels;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const PanelCount count = meshes[k];
    const int before = static_cast<int>(k * cases.size());
    const SweepProgress step = progress ? SweepProgress([&, before](int done, int) {
      progress(before + done, total);
    })
                                        : SweepProgress();
    const MeshForCase at_count = [&](const SweepCase& c) { return mesh_for(c, count); };
    if (k == 0) {
      levels.push_back(sweep(cases, at_count, flow, options, step));
      continue;
    }
    try {
      levels.push_back(sweep(cases, at_count, flow, options, step));
    } catch (const std::exception& e) {
      why = "the coarser mesh " + std::to_string(count.around) + "x" +
            std::to_string(count.along) + " could not be solved: " + e.what();
      meshes.resize(k);
      if (progress) progress(total, total);
      break;
    }
  }
  std::vector<SweepRowWithError> out;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::vector<Coefficients> solved;
    for (const auto& level : levels) solved.push_back(level[i].coefficients);
    out.push_back({levels.front()[i], coefficient_errors(solved, meshes, estimate, why)});
  }
  return out;
}

}  // namespace tl::model
