// A calibration session: the zero reading, then each load case of the schedule hung and read,
// then C fitted and stored — all its cases or none.
#include <cmath>
#include <sstream>

#include "calibration/matrix_fit.hpp"
#include "calibration/schedule.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "session/records.hpp"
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
  const calibration::Schedule schedule = calibration::load_schedule(script.schedule);
  const calibration::LoadCases planned = calibration::planned_cases(schedule);
  // A schedule no calibration can come from (a component never loaded, a weight beyond any
  // balance) is refused before the first weight is hung, not after the last.
  if (auto why = calibration::applied_loads_refusal(planned))
    throw InputError(script.schedule.string(), 0, "calibration refused", *why);
  const Load6 to_si = schedule.units.load_to_si();
  if (ctx.bench.mock) ctx.bench.mock->set_load_function({});

  Outcome out;
  std::vector<Load6> readings;
  // A calibration is fitted from all its cases or not at all: stopped half-way, it says so and
  // stores nothing (a C from half the schedule would not excite every component).
  auto stopped = [&](const std::string& where) {
    out.summary = "calibration stopped " + where + " after " + std::to_string(readings.size()) +
                  " of " + std::to_string(planned.size()) + " load cases; nothing was stored";
    return out;
  };
  ctx.observer.say("calibration: " + std::to_string(planned.size()) + " load cases from " +
                script.schedule.string());
  ctx.tunnel->set_flow(0.0, false);
  if (!ctx.tunnel->hang(Load6::Zero(), "zero reading: nothing hung on the arm, tunnel still"))
    return stopped("by the operator at the zero reading");
  auto zero = ctx.acquire("zero reading");
  if (!zero) return stopped("during the zero reading");

  std::size_t index = 0;
  for (const auto& seq : schedule.sequences) {
    for (double w : seq.weights) {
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
      readings.push_back(a->mean - zero->mean);
      ++index;
      PointReport r;
      r.index = static_cast<int>(index);
      r.total = static_cast<int>(planned.size());
      r.kind = "calibration case";
      r.label = label;
      if (ctx.observer.point_done) ctx.observer.point_done(r);
    }
  }
  ctx.tunnel->hang(Load6::Zero(), "take the weights off the arm");

  // Fit (or refuse) before anything is stored.
  auto file =
      calibration::make_calibration_file(calibration::cases_with_readings(schedule, readings),
                                         schedule.units, script.schedule.string());
  db::CalibrationRecord rec = calibration_record(file, script.name);
  rec.notes = ctx.header.notes;
  out.id = ctx.bench.store.add_calibration(rec);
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
