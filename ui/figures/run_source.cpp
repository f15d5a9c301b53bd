// Turns a run's stored points, reductions and predictions into the figures' plain input.
#include "ui/figures/run_source.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string_view>

#include "common/error.hpp"
#include "db/queries.hpp"
#include "model/geometry/panel_count.hpp"

namespace tl::ui {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

std::optional<PanelCount> find_panels(const nlohmann::json& j) {
  if (j.is_object()) {
    const auto nt = j.find("panels_nt"), nx = j.find("panels_nx");
    if (nt != j.end() && nx != j.end() && nt->is_number_integer() && nx->is_number_integer())
      return PanelCount{nt->get<int>(), nx->get<int>()};
    // Runs recorded before tl::session wrote panels_nt/panels_nx: "panels": {"around", "along"}.
    if (const auto p = j.find("panels"); p != j.end() && p->is_object()) {
      const auto around = p->find("around"), along = p->find("along");
      if (around != p->end() && along != p->end() && around->is_number_integer() &&
          along->is_number_integer())
        return PanelCount{around->get<int>(), along->get<int>()};
    }
    for (const auto& [key, value] : j.items())
      if (auto p = find_panels(value)) return p;
  } else if (j.is_array()) {
    for (const auto& value : j)
      if (auto p = find_panels(value)) return p;
  }
  return std::nullopt;
}

}  // namespace

PanelCount parse_panel_count(const std::string& text, const std::string& field) {
  const auto p = model::parse_panel_count(text, "", 0, field);
  return PanelCount{p.around, p.along};
}

std::optional<PanelCount> recorded_panel_count(const std::string& configuration_json) {
  if (configuration_json.empty()) return std::nullopt;
  const auto j = nlohmann::json::parse(configuration_json, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return find_panels(j);
}

RunFigureInput run_input(const db::RunRecord& run,
                         const std::vector<db::PointWithReduction>& points) {
  RunFigureInput in;
  in.run_id = run.id;
  in.date = run.started_utc.substr(0, 10);
  in.simulated = run.device.rfind("mock", 0) == 0;
  for (const auto& rp : points) {
    if (rp.point.kind != db::PointKind::Measurement || !rp.reduction) continue;
    const auto& r = *rp.reduction;
    in.points.push_back({rp.point.sequence, rp.point.pitch_rad * kDegPerRad, rp.point.gap_over_d,
                         r.speed_mps, r.cs, r.u_cs, r.cm, r.u_cm});
  }
  return in;
}

RunSource read_run(db::Reader& reader, db::Id run_id, std::optional<PanelCount> panels) {
  const auto snapshot = reader.run_snapshot(run_id);
  if (!snapshot)
    throw InputError("", 0, "--run",
                     "there is no run " + std::to_string(run_id) + " in this database");
  RunSource src;
  src.input = run_input(snapshot->run, snapshot->points);
  std::size_t unreduced = 0;
  for (const auto& rp : snapshot->points)
    if (rp.point.kind == db::PointKind::Measurement && !rp.reduction) ++unreduced;
  if (unreduced > 0)
    src.messages.push_back(std::to_string(unreduced) +
                           " measurement point(s) have no reduction and are not plotted");
  add_predictions(reader, reader.vehicle(snapshot->run.vehicle_id), snapshot->run, panels, src);
  return src;
}

void add_predictions(db::Reader& reader, const std::optional<db::VehicleRecord>& vehicle,
                     const db::RunRecord& run, std::optional<PanelCount> panels,
                     RunSource& source) {
  auto& in = source.input;
  in.predictions.clear();
  if (vehicle) in.vehicle = vehicle->name;
  if (!panels) panels = recorded_panel_count(run.configuration_json);
  if (!vehicle || !panels) {
    if (!in.points.empty())
      source.messages.push_back("no panel count given (--panels NTxNX) or recorded in run " +
                                std::to_string(run.id) + ": no predictions plotted");
    return;
  }
  in.prediction_label = "potential flow (BIEM, " + std::to_string(panels->nt) + "\u00d7" +
                        std::to_string(panels->nx) + " panels)";

  // The measured gap/D range of each pitch angle: the curve is drawn where there are data.
  struct Range {
    double pitch_deg, lo, hi;
  };
  std::vector<Range> ranges;
  for (const auto& p : in.points) {
    auto it = std::find_if(ranges.begin(), ranges.end(), [&](const Range& r) {
      return std::abs(r.pitch_deg - p.pitch_deg) <= kPitchToleranceDeg;
    });
    if (it == ranges.end())
      ranges.push_back({p.pitch_deg, p.gap_over_d, p.gap_over_d});
    else
      *it = {it->pitch_deg, std::min(it->lo, p.gap_over_d), std::max(it->hi, p.gap_over_d)};
  }
  if (ranges.empty()) return;
  constexpr double kGapTolerance = db::queries::kPredictionKeyTolerance;
  for (const auto& p : reader.predictions(vehicle->geometry_sha256, panels->nt, panels->nx)) {
    const double pitch_deg = p.pitch_rad * kDegPerRad;
    for (const auto& r : ranges)
      if (std::abs(r.pitch_deg - pitch_deg) <= kPitchToleranceDeg &&
          p.gap_over_d >= r.lo - kGapTolerance && p.gap_over_d <= r.hi + kGapTolerance) {
        in.predictions.push_back({pitch_deg, p.gap_over_d, p.cs, p.cm});
        break;
      }
  }
}

}  // namespace tl::ui
