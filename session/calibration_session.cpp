// A calibration session: the zero reading, then each load case of the schedule hung, read and
// stored, then C fitted from all of them and stored; a stopped session is continued later.
#include <cmath>
#include <sstream>

#include "calibration/matrix_fit.hpp"
#include "calibration/schedule.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/read_file.hpp"
#include "session/records.hpp"
#include "session/session_run.hpp"
#include "session/session_context.hpp"

namespace tl::session {
namespace {

// "+X" for a pull along an axis, "1.50 in along -Z" for an arm; a vector otherwise.
std::string axis_words(const Eigen::Vector3d& v, const std::string& unit, bool direction) {
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d rest = v - v(i) * Eigen::Vector3d::Unit(i);
    if (rest.norm() <= 1e-12 * std::max(1.0, v.norm()) && v(i) != 0.0) {
      const std::string axis = std::string(v(i) > 0 ? "+" : "-") + "XYZ"[i];
      return direction ? axis : format_fixed(std::abs(v(i)), 2) + " " + unit + " along " + axis;
    }
  }
  std::ostringstream s;
  s << "(" << format_fixed(v.x(), 2) << ", " << format_fixed(v.y(), 2) << ", "
    << format_fixed(v.z(), 2) << ")" << (direction ? "" : " " + unit);
  return s.str();
}

}  // namespace

Outcome run_calibration(SessionContext& ctx, const CalibrationScript& script,
                        calibration::CalibrationFile* result) {
  // A schedule that does not state its units is in the lab's (the rig file's).
  const calibration::Schedule schedule = calibration::load_schedule(
      script.schedule, calibration::lab_load_units(ctx.header.rig.file_units));
  const calibration::LoadCases planned = calibration::planned_cases(schedule);
  // A schedule no calibration can come from (a component never loaded, a weight beyond any
  // balance) is refused before the first weight is hung, not after the last.
  if (auto why = calibration::applied_loads_refusal(planned))
    throw InputError(script.schedule.string(), 0, "calibration refused", *why);
  const Load6 to_si = schedule.units.load_to_si();
  if (ctx.bench.mock) ctx.bench.mock->set_load_function({});
  db::Store& store = ctx.bench.store;

  // Each reading is stored as it is taken (a point of the session's run, raw scans kept), so a
  // session stopped by kill -9, Ctrl-C or a full disk is continued by `record` on the same
  // script: the cases already taken are not asked again.
  SessionPlan plan;
  plan.kind = db::RunKind::Calibration;
  plan.script = std::filesystem::absolute(ctx.header.file).lexically_normal().string();
  plan.plan_sha256 = plan_hash({read_file(ctx.header.file), read_file(script.schedule),
                                std::to_string(ctx.header.samples)});
  plan.planned = static_cast<int>(planned.size());
  std::optional<db::PointRecord> zero;
  std::vector<Load6> readings;
  db::Id run_id = 0;
  int sequence = 0;
  if (auto resumed = resume_session(store, plan)) {
    run_id = resumed->run_id;
    TakenReadings taken =
        taken_readings(*resumed, db::PointKind::CalibrationCase, planned.size());
    sequence = taken.last_sequence;
    zero = std::move(taken.zero);
    for (const auto& p : taken.readings) readings.push_back(stored_cells(p) - stored_cells(*zero));
    ctx.observer.say("continuing calibration session " + std::to_string(run_id) + ": " +
                     std::to_string(readings.size()) + " of " + std::to_string(planned.size()) +
                     " cases already taken" + (zero ? "" : " (the zero reading still to take)"));
  } else {
    run_id = begin_session(store, plan, ctx.header.operator_name, ctx.header.notes,
                           ctx.header.device);
  }
  auto store_reading = [&](const Acquired& a, db::PointKind kind, const std::string& label) {
    db::PointRecord rec = point_record(a.point, kind);
    rec.run_id = run_id;
    rec.sequence = ++sequence;
    rec.notes = rec.notes.empty() ? label : label + "; " + rec.notes;
    store.add_point(rec);
    return rec;
  };

  Outcome out;
  // A calibration is fitted from all its cases or not at all: stopped half-way, the cases taken
  // stay in the session's run for the next `record` to continue from.
  auto stopped = [&](const std::string& where) {
    const std::string why = "stopped " + where + " after " + std::to_string(readings.size()) +
                            " of " + std::to_string(planned.size()) + " load cases";
    store.finish_run(run_id, db::RunStatus::Aborted, why);
    out.summary = "calibration " + why + "; the cases taken are stored in session run " +
                  std::to_string(run_id) + ": run record again with this script to continue";
    return out;
  };
  ctx.observer.say("calibration: " + std::to_string(planned.size()) + " load cases from " +
                script.schedule.string());
  ctx.tunnel->set_flow(0.0, false);
  if (!zero) {
    if (!ctx.tunnel->hang(Load6::Zero(), "zero reading: nothing hung on the arm, tunnel still"))
      return stopped("by the operator at the zero reading");
    auto a = ctx.acquire("zero reading");
    if (!a) return stopped("during the zero reading");
    const db::PointRecord rec = store_reading(*a, db::PointKind::Zero, "zero reading");
    if (rec.quality == db::PointQuality::Clipped)
      return stopped("at the zero reading, which clipped (load cells out of range with nothing "
                     "hung: check the conditioners' offsets)");
    zero = rec;
  }

  std::size_t index = 0;
  for (const auto& seq : schedule.sequences) {
    for (double w : seq.weights) {
      if (index++ < readings.size()) continue;  // taken before the session stopped
      const Load6 applied = calibration::applied_load(seq, w);
      const std::string label =
          "sequence " + seq.name + ": " + format_fixed(w, 2) + " " + schedule.units.force +
          ", pull " + axis_words(seq.direction, "", true) + ", " +
          (seq.arm.isZero()
               ? std::string("at the centre")
               : axis_words(seq.arm, schedule.units.length, false) + " from the centre");
      if (!ctx.tunnel->hang(applied.cwiseProduct(to_si), "hang: " + label))
        return stopped("by the operator");
      auto a = ctx.acquire(label);
      if (!a) return stopped("during a load case");
      const db::PointRecord rec = store_reading(*a, db::PointKind::CalibrationCase, label);
      // A clipped case would put a wrong reading into C: the session stops there, and the next
      // `record` asks for this case again (the weight or a conditioner's gain to check first).
      if (rec.quality == db::PointQuality::Clipped)
        return stopped("at " + label + ", which clipped (a load cell out of range)");
      readings.push_back(stored_cells(rec) - stored_cells(*zero));
      PointReport r;
      r.index = static_cast<int>(index);
      r.total = static_cast<int>(planned.size());
      r.kind = "calibration case";
      r.label = label;
      if (ctx.observer.point_done) ctx.observer.point_done(r);
    }
  }
  ctx.tunnel->hang(Load6::Zero(), "take the weights off the arm");

  // Fit (or refuse) before the calibration is stored; a refused one leaves its cases stored.
  calibration::CalibrationFile file;
  try {
    file = calibration::make_calibration_file(calibration::cases_with_readings(schedule, readings),
                                              schedule.units, script.schedule.string());
  } catch (const std::exception& e) {
    store.finish_run(run_id, db::RunStatus::Aborted, std::string("the fit was refused: ") + e.what());
    throw;
  }
  db::CalibrationRecord rec = calibration_record(file, script.name);
  rec.notes = ctx.header.notes;
  rec.session_run_id = run_id;
  out.id = store.add_calibration(rec);
  store.finish_run(run_id, db::RunStatus::Complete,
                   "calibration " + std::to_string(out.id) + " fitted from its cases");
  if (script.out) calibration::save_calibration(file, *script.out);
  out.complete = true;
  out.points = static_cast<int>(readings.size());
  out.summary = "calibration " + std::to_string(out.id) +
                " stored: " + std::to_string(file.report.cases) + " cases, condition number " +
                format_fixed(file.report.condition, 1);
  if (result) *result = std::move(file);
  return out;
}

}  // namespace tl::session
