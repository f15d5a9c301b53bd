// An accuracy instead of a panel count: "0.5%" read, and the mesh that reaches it chosen.
#pragma once

#include <string>
#include <vector>

#include "model/prediction/discretization_error.hpp"

namespace tl::model {

// Where an accuracy was written, for the messages that refuse it.
struct AccuracySource {
  std::string file;
  int line = 0;
  std::string field = "--accuracy";
};

// "0.5%" → 0.005: a percentage, more than 0 and less than 100, with its % sign (a bare "0.5"
// could mean 0.5 or 50 %, so it is refused). tl::InputError names the field otherwise.
double parse_accuracy(const std::string& text, const AccuracySource& where = {});

// "0.5 %" for messages.
std::string accuracy_text(double accuracy);

// What the accuracy is judged on: the relative error of Cs and of Cm, each against its own
// value; one that vanishes by symmetry (|value| ≤ 1e-6: Cs without a wall, Cm of a fore-aft
// symmetric body about its centre) is left out, and when both are, the surge added mass is used.
// Empty when everything is met; else what is not ("Cs ± 0.0021 is 1.4 % (missing: …)").
std::string unmet_accuracy(const PredictionWithError& p, double accuracy);

struct AccuracyChoice {
  PredictionWithError result;       // at the chosen mesh
  std::vector<PanelCount> tried;    // every finest mesh solved, in order; the last is chosen
};

// Refines from `start` (the vehicle's own panel count, raised to the least that gives three
// meshes) keeping its ratio along/around, predicting from each estimate the count that meets
// `accuracy`, until it is met. Refused (tl::InputError at `where`) before solving when the count
// needed would not fit in memory (dense_solve_bytes against options.memory_limit or
// available_memory()) or exceeds the panel limits, naming the count and the memory; a
// NumericalError when six meshes tried in turn do not meet it.
AccuracyChoice predict_to_accuracy(const MeshForCount& mesh_for, PanelCount start,
                                   double accuracy, const Flow& flow,
                                   const PredictOptions& options,
                                   const AccuracySource& where = {},
                                   const ErrorEstimateOptions& estimate = {});

}  // namespace tl::model
