// The predicted curve a run adds between its measured gaps, so that plots draw a curve.
#pragma once

#include <stop_token>
#include <string>

#include "db/store.hpp"
#include "session/observer.hpp"
#include "session/predictor.hpp"
#include "session/script.hpp"

namespace tl::session {

// The predicted curve of every pitch angle of a run, between its smallest and largest measured
// gap/D (the measured configurations are predicted already): computed after the points, reused
// when already stored, stopped between two predictions on request. A failed prediction is
// reported and the curve left short; it never costs the run its points.
void add_prediction_curves(const RunScript& script, const Predictor& predictor,
                           const std::string& vehicle_sha256, db::Store& store,
                           const Observer& observer, const std::stop_token& stop);

}  // namespace tl::session
