// Beginning, finding and taking up again the stored run of a calibration or tare session.
#include "session/session_run.hpp"

#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/sha256.hpp"

namespace tl::session {
namespace {

nlohmann::json plan_json(const SessionPlan& plan) {
  return {{"session", std::string(db::to_string(plan.kind))},
          {"script", plan.script},
          {"plan_sha256", plan.plan_sha256},
          {"planned", plan.planned}};
}

bool same_plan(const db::RunRecord& run, const SessionPlan& plan) {
  if (run.kind != plan.kind || run.calibration_id != plan.calibration_id) return false;
  try {
    const auto j = nlohmann::json::parse(run.configuration_json);
    return j.value("script", "") == plan.script && j.value("plan_sha256", "") == plan.plan_sha256;
  } catch (const nlohmann::json::exception&) {
    return false;  // a damaged configuration is never continued
  }
}

}  // namespace

std::string plan_hash(const std::vector<std::string>& parts) {
  std::string all;
  for (const auto& p : parts) {
    // Each part with its length first, so that ("ab", "c") and ("a", "bc") differ.
    all.append(std::to_string(p.size()));
    all.push_back(':');
    all.append(p);
  }
  return sha256_hex(all);
}

std::optional<ResumedSession> resume_session(db::Store& store, const SessionPlan& plan) {
  const auto runs = store.runs();
  // The newest stopped session of the plan; an older one was given up for it.
  for (auto it = runs.rbegin(); it != runs.rend(); ++it) {
    if (!same_plan(*it, plan)) continue;
    if (it->status == db::RunStatus::Complete) return std::nullopt;  // finished: a new one
    if (!store.resume_run(it->id)) return std::nullopt;  // still recorded by a live process
    return ResumedSession{it->id, store.points(it->id, false)};
  }
  return std::nullopt;
}

db::Id begin_session(db::Store& store, const SessionPlan& plan, const std::string& operator_name,
                     const std::string& notes, const std::string& device) {
  db::RunRecord run;
  run.kind = plan.kind;
  run.calibration_id = plan.calibration_id;
  run.operator_name = operator_name;
  run.notes = notes;
  run.configuration_json = plan_json(plan).dump();
  run.device = device;
  return store.begin_run(run);
}

TakenReadings taken_readings(const ResumedSession& session, db::PointKind kind,
                             std::size_t planned) {
  TakenReadings out;
  for (const auto& p : session.points) {
    out.last_sequence = p.sequence;
    if (p.quality == db::PointQuality::Clipped) continue;
    if (p.kind == db::PointKind::Zero && !p.closes_zero_id) out.zero = p;  // not a closing one
    if (p.kind == kind && out.zero && out.readings.size() < planned) out.readings.push_back(p);
  }
  return out;
}

Load6 stored_cells(const db::PointRecord& point) {
  if (point.mean_v.size() < 6)
    throw StorageError("point " + std::to_string(point.sequence) + " of run " +
                       std::to_string(point.run_id) + " has " +
                       std::to_string(point.mean_v.size()) +
                       " channels; the balance needs six load cells");
  return Load6(point.mean_v.data());
}

}  // namespace tl::session
