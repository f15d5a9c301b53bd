// A tare session: the shaft flush with the wall and no model; at each speed the Z-force error
// left after the shaft-pressure correction, stored as it is taken, fitted against U (the
// window-deflection fit); a stopped session is continued later.
#include <cmath>

#include "calibration/corrections.hpp"
#include "common/error.hpp"
#include "calibration/dynamometer.hpp"
#include "common/number_format.hpp"
#include "common/read_file.hpp"
#include "db/reprocess.hpp"
#include "session/records.hpp"
#include "session/session_context.hpp"
#include "session/session_run.hpp"
#include "session/zero_drift.hpp"
#include "db/utc_time.hpp"

namespace tl::session {
namespace {

// The tare sees the shaft-pressure force alone beside a window deflection the thesis finds
// small beside it (Figure 5.6): the correction must leave an error smaller than the force it
// removes. A reversed z axis in the rig file (or a shaft end that faces the other way) makes
// the balance read the force with the opposite sign, and the "error" twice the force: refused
// before the fit is stored, at the fastest speed where the force stands clear of the reading's
// scatter (ten standard errors of the Z reading).
void check_shaft_sense(const SessionHeader& header, const std::vector<double>& speeds,
                       const std::vector<double>& errors, const std::vector<double>& shaft,
                       const Load6& zero_sem, const calibration::Balance& balance) {
  const double u_z = std::sqrt(2.0) * balance.C.row(2).transpose().cwiseProduct(zero_sem).norm();
  std::size_t fastest = speeds.size();
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (std::abs(shaft[i]) > 10.0 * u_z && (fastest == speeds.size() || speeds[i] > speeds[fastest]))
      fastest = i;
  if (fastest == speeds.size()) return;  // too slow to tell
  const double read = errors[fastest] + shaft[fastest];
  if (std::abs(errors[fastest]) > std::abs(shaft[fastest]))
    throw InputError(header.file, 0, "rig.dynamometer_axes",
                     "at " + format_in(speeds[fastest], header.rig.units.speed) +
                         " the balance reads " + format_in(read, header.rig.units.force, 3) +
                         " on its z axis where the rig file's shaft-pressure force is " +
                         format_in(shaft[fastest], header.rig.units.force, 3) +
                         ": the dynamometer's z sense (or the shaft radius) in the rig file "
                         "does not describe this rig; no window-deflection fit was stored");
}

}  // namespace

Outcome run_tare(SessionContext& ctx, const TareScript& script, const StoredRef& calibration_ref) {
  ResolvedCalibration cal = ctx.resolve_calibration(calibration_ref);
  db::Store& store = ctx.bench.store;
  if (cal.to_store) cal.id = store.add_calibration(*cal.to_store);
  const db::Id cal_id = cal.id;
  const calibration::Balance balance = cal.file.balance();
  if (ctx.bench.mock) ctx.bench.mock->set_load_function({});
  const RigConfig& rig = ctx.header.rig;
  const auto frame = rig.frame(0.0);
  const double unit_m = rig.manometer.height_unit;  // the notebook keeps heights in metres

  // Each speed's reading is stored as it is taken (raw scans, speed, manometer readings: the
  // fit can be traced and redone from the store), so a stopped tare is continued by `record`
  // on the same script with the same calibration.
  SessionPlan plan;
  plan.kind = db::RunKind::Tare;
  plan.script = std::filesystem::absolute(ctx.header.file).lexically_normal().string();
  plan.plan_sha256 = plan_hash({read_file(ctx.header.file), std::to_string(ctx.header.samples)});
  plan.planned = static_cast<int>(script.speeds.size());
  plan.calibration_id = cal_id;

  std::vector<double> speeds, errors, shaft_forces;
  std::vector<db::PointRecord> readings;  // the speeds' readings (means and times), in order
  std::optional<db::PointRecord> zero;
  int sequence = 0;
  // The shaft-pressure force on the balance's z axis at a tare point, and the Z-force error:
  // the balance's Z less that force.
  auto z_shaft = [&](const db::PointRecord& p) {
    const double dp = calibration::shaft_pressure_change(rig.manometer, p.manometer_h_m / unit_m,
                                                         p.manometer_h0_m / unit_m);
    return calibration::to_dynamometer_axes(
        calibration::shaft_pressure_load(dp, rig.shaft_radius), frame)(2);
  };
  // With the zero in force at the point: the opening reading, or the line between it and the
  // closing one.
  auto z_error = [&](const db::PointRecord& p, const Load6& zero_volts) {
    const Load6 dyn = balance.C * (stored_cells(p) - zero_volts);
    return dyn(2) - z_shaft(p);
  };
  db::Id run_id = 0;
  if (auto resumed = resume_session(store, plan)) {
    run_id = resumed->run_id;
    TakenReadings taken = taken_readings(*resumed, db::PointKind::Tare, script.speeds.size());
    sequence = taken.last_sequence;
    zero = std::move(taken.zero);
    for (const auto& p : taken.readings) {
      speeds.push_back(p.speed_mps);
      errors.push_back(z_error(p, stored_cells(*zero)));
      shaft_forces.push_back(z_shaft(p));
    }
    readings = taken.readings;
    ctx.observer.say("continuing tare session " + std::to_string(run_id) + ": " +
                     std::to_string(speeds.size()) + " of " +
                     std::to_string(script.speeds.size()) + " speeds already taken");
  } else {
    run_id = begin_session(store, plan, ctx.header.operator_name, ctx.header.notes,
                           ctx.header.device);
  }

  Outcome out;
  bool clipped_last = false;
  auto stopped = [&] {
    const std::string why = "stopped after " + std::to_string(speeds.size()) + " of " +
                            std::to_string(script.speeds.size()) + " speeds" +
                            (clipped_last ? " (the last reading clipped: a load "
                                                            "cell out of range)"
                                                          : "");
    store.finish_run(run_id, db::RunStatus::Aborted, why);
    out.summary = "tare " + why + "; the speeds taken are stored in session run " +
                  std::to_string(run_id) + ": run record again with this script to continue";
    return out;
  };
  ctx.observer.say("tare: window deflection at " + std::to_string(script.speeds.size()) +
                " speeds, calibration " + std::to_string(cal_id));
  // The operator may stop at either request (a real tunnel, or an interactive mock).
  if (!ctx.tunnel->set_model(0.0, 0.0, false) || !ctx.tunnel->set_flow(0.0, false))
    return stopped();
  double h0 = zero ? zero->manometer_h0_m / unit_m : 0.0;
  if (!zero) {
    auto h = ctx.tunnel->manometer(std::nullopt);
    if (!h) return stopped();
    auto a = ctx.acquire("zero reading");
    if (!a) return stopped();
    h0 = *h;
    db::PointRecord rec = point_record(a->point, db::PointKind::Zero);
    rec.run_id = run_id;
    rec.sequence = ++sequence;
    rec.manometer_h_m = rec.manometer_h0_m = h0 * unit_m;
    rec.id = store.add_point(rec);
    clipped_last = rec.quality == db::PointQuality::Clipped;
    if (clipped_last) return stopped();  // a biased zero: not used
    zero = rec;
  }

  for (std::size_t i = speeds.size(); i < script.speeds.size(); ++i) {
    const double U = script.speeds[i];
    if (!ctx.tunnel->set_flow(U, true)) return stopped();
    auto h = ctx.tunnel->manometer(std::nullopt);
    if (!h) return stopped();
    auto a = ctx.acquire("tare at " + format_in(U, rig.units.speed));
    if (!a) return stopped();
    db::PointRecord rec = point_record(a->point, db::PointKind::Tare);
    rec.run_id = run_id;
    rec.sequence = ++sequence;
    rec.speed_mps = U;
    rec.manometer_h_m = *h * unit_m;
    rec.manometer_h0_m = h0 * unit_m;
    store.add_point(rec);
    // A clipped reading is no tare: the session stops there and asks for it again next time.
    clipped_last = rec.quality == db::PointQuality::Clipped;
    if (clipped_last) return stopped();
    speeds.push_back(U);
    errors.push_back(z_error(rec, stored_cells(*zero)));
    shaft_forces.push_back(z_shaft(rec));
    readings.push_back(rec);
    PointReport r;
    r.index = static_cast<int>(i + 1);
    r.total = static_cast<int>(script.speeds.size());
    r.kind = "tare";
    r.speed_mps = U;
    r.label = "Z-force error " + format_in(errors.back(), rig.units.force, 3);
    if (ctx.observer.point_done) ctx.observer.point_done(r);
  }
  // The closing zero reading, the tunnel stopped again as for the opening one: the fit waits for
  // it (a tare stopped here is continued by the next `record`, which takes it).
  if (!ctx.tunnel->set_flow(0.0, false)) return stopped();
  const auto h_closing = ctx.tunnel->manometer(std::nullopt);
  if (!h_closing) return stopped();
  const auto closing_point = ctx.acquire("closing zero reading");
  if (!closing_point) return stopped();
  db::PointRecord closing = point_record(closing_point->point, db::PointKind::Zero);
  closing.run_id = run_id;
  closing.sequence = ++sequence;
  closing.manometer_h_m = closing.manometer_h0_m = *h_closing * unit_m;
  closing.closes_zero_id = zero->id;
  closing.id = store.add_point(closing);

  // The zero's standard errors, σ/√n_eff from its raw scans as reprocessing computes them (a
  // continued session read its points without their scans: the zero is read again).
  const db::PointRecord zero_scans = zero->raw.counts.empty() ? *store.point(zero->id, true) : *zero;
  const Load6 zero_sem(db::channel_statistics(zero_scans.raw).sem_v.data());
  const Load6 closing_sem(db::channel_statistics(closing.raw).sem_v.data());

  // The drift the closing reading measures, and each speed's Z-force error again with the zero
  // the line in time between the two readings (GUM 3.2.4: a measured drift is corrected). A
  // clipped closing reading is biased: it is stored, said, and not used.
  const double span = db::seconds_between(zero->acquired_utc, closing.acquired_utc);
  std::vector<Load6> cells;
  for (const auto& p : readings) cells.push_back(stored_cells(p));
  const ZeroDrift drift = zero_drift({stored_cells(*zero), zero_sem},
                                     {stored_cells(closing), closing_sem},
                                     std::isfinite(span) ? span : 0.0, cells, &balance.C,
                                     rig.zero_drift_warning);
  ctx.observer.say("tare: " + drift_text(drift, rig.units));
  if (drift.any_warned()) ctx.observer.say(drift_warning(drift));
  const bool corrected = closing.quality == db::PointQuality::Ok && span > 0;
  if (!corrected)
    ctx.observer.say("the closing zero reading " +
                     std::string(closing.quality == db::PointQuality::Ok
                                     ? "was not taken after the opening one"
                                     : "clipped (a load cell out of range)") +
                     ": the drift is not corrected");
  const std::vector<double> uncorrected_errors = errors;
  if (corrected)
    for (std::size_t i = 0; i < readings.size(); ++i) {
      const double t = db::seconds_between(zero->acquired_utc, readings[i].acquired_utc);
      const calibration::ZeroLine line = calibration::zero_between(
          {stored_cells(*zero), zero_sem}, {stored_cells(closing), closing_sem},
          std::isfinite(t) ? t : 0.0, span, rig.uncertainty.zero_drift_v_per_s);
      errors[i] = z_error(readings[i], line.volts);
    }
  try {
    check_shaft_sense(ctx.header, speeds, errors, shaft_forces, zero_sem, balance);
  } catch (const std::exception& e) {
    store.finish_run(run_id, db::RunStatus::Aborted, std::string("refused: ") + e.what());
    throw;
  }

  calibration::DeflectionFit fit;
  try {
    fit = calibration::fit_window_deflection(speeds, errors);
  } catch (const std::exception& e) {
    store.finish_run(run_id, db::RunStatus::Aborted, std::string("the fit was refused: ") + e.what());
    throw;
  }
  // The zero reading and h0 are common to every tare point: the fit states their uncertainty.
  const double dp_dh = rig.manometer.fluid_density * rig.manometer.gravity * unit_m;
  const Load6 shaft_per_pa = calibration::to_dynamometer_axes(
      calibration::shaft_pressure_load(1.0, rig.shaft_radius), frame);
  fit.offset_sigma = std::hypot(balance.C.row(2).transpose().cwiseProduct(zero_sem).norm(),
                                dp_dh * rig.manometer_sigma * shaft_per_pa(2));
  db::CorrectionFitRecord rec = deflection_record(fit);
  rec.notes = "tare with calibration " + std::to_string(cal_id) + " from " + ctx.header.file;
  rec.session_run_id = run_id;
  out.id = store.add_fit(rec);
  store.finish_run(run_id, db::RunStatus::Complete,
                   "window-deflection fit " + std::to_string(out.id) + " from its speeds");
  out.complete = true;
  out.points = static_cast<int>(speeds.size());
  // Stored in SI; said in the lab's units: y in force units, U in speed units.
  auto fit_text = [&rig](const calibration::DeflectionFit& f) {
    const units::Unit& su = rig.units.speed;
    const units::Unit& fu = rig.units.force;
    return "y = " + format_fixed(fu.from_si(f.a) * su.to_si * su.to_si, 5) + " U² " +
           format_term(fu.from_si(f.b) * su.to_si, 5) + " U " + format_term(fu.from_si(f.c), 4) +
           " " + fu.name + " (U in " + su.name + "), rms residual " +
           format_in(f.residual_rms, fu, 4);
  };
  out.summary = "window-deflection fit " + std::to_string(out.id) + " stored: " + fit_text(fit);
  if (corrected && drift.any_warned()) {
    // What the drift would have made of the fit: the case a good rms residual hides.
    out.summary += "; the zero drift is corrected (without it: " +
                   fit_text(calibration::fit_window_deflection(speeds, uncorrected_errors)) + ")";
  } else if (corrected) {
    out.summary += "; the zero drift the closing zero reading measured is corrected (below the "
                   "warning)";
  }
  return out;
}

}  // namespace tl::session
