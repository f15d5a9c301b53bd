// Predicting a run's curve: log-spaced gaps per pitch, each reused when the store holds it.
#include "session/prediction_curves.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/number_format.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "session/records.hpp"

namespace tl::session {

void add_prediction_curves(const RunScript& script, const Predictor& predictor,
                           const std::string& sha, db::Store& store, const Observer& observer,
                           const std::stop_token& stop) {
  std::map<double, std::pair<double, double>> range;  // pitch (deg) -> smallest, largest gap/D
  for (const auto& p : script.points) {
    auto [it, fresh] = range.try_emplace(p.pitch_deg, p.gap_over_d, p.gap_over_d);
    if (!fresh)
      it->second = {std::min(it->second.first, p.gap_over_d),
                    std::max(it->second.second, p.gap_over_d)};
  }
  const int nt = predictor.vehicle().nt, nx = predictor.vehicle().nx;
  for (const auto& [pitch_deg, gaps] : range) {
    const auto curve = prediction_curve_gaps(gaps.first, gaps.second, script.prediction_curve);
    if (curve.empty()) continue;
    int computed = 0;
    for (double g : curve) {
      if (stop.stop_requested()) return;
      const db::PredictionKey key{sha, nt, nx, g, pitch_deg * units::kRadiansPerDegree, tl::kVersion};
      if (store.find_prediction(key)) continue;
      try {
        store.add_prediction(prediction_record(predictor.predict(g, pitch_deg * units::kRadiansPerDegree), sha));
        ++computed;
      } catch (const std::exception& e) {
        observer.say("prediction curve at pitch " + format_fixed(pitch_deg, 1) +
                     " deg stops at gap/D " + format_fixed(g, 3) + ": " + e.what());
        break;
      }
    }
    if (computed > 0)
      observer.say("prediction curve at pitch " + format_fixed(pitch_deg, 1) +
                   " deg: " + std::to_string(computed) + " more configurations between gap/D " +
                   format_fixed(gaps.first, 3) + " and " + format_fixed(gaps.second, 3));
  }
}

}  // namespace tl::session
