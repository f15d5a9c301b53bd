// A tare session: the shaft flush with the wall and no model; at each speed the Z-force error
// left after the shaft-pressure correction, fitted against U (the window-deflection fit).
#include "calibration/corrections.hpp"
#include "calibration/dynamometer.hpp"
#include "common/number_format.hpp"
#include "session/speed_text.hpp"
#include "session/records.hpp"
#include "session/session_context.hpp"

namespace tl::session {

Outcome run_tare(SessionContext& ctx, const TareScript& script, const StoredRef& calibration_ref) {
  ResolvedCalibration cal = ctx.resolve_calibration(calibration_ref);
  if (cal.to_store) cal.id = ctx.bench.store.add_calibration(*cal.to_store);
  const db::Id cal_id = cal.id;
  const calibration::Balance balance = cal.file.balance();
  if (ctx.bench.mock) ctx.bench.mock->set_load_function({});
  const auto frame = ctx.header.rig.frame(0.0);

  Outcome out;
  std::vector<double> speeds, errors;
  auto stopped = [&] {
    out.summary = "tare stopped after " + std::to_string(speeds.size()) + " of " +
                  std::to_string(script.speeds.size()) + " speeds; nothing was stored";
    return out;
  };
  ctx.observer.say("tare: window deflection at " + std::to_string(script.speeds.size()) +
                " speeds, calibration " + std::to_string(cal_id));
  ctx.tunnel->set_model(0.0, 0.0, false);
  ctx.tunnel->set_flow(0.0, false);
  auto h0 = ctx.tunnel->manometer(std::nullopt);
  auto zero = ctx.acquire("zero reading");
  if (!zero || !h0) return stopped();

  for (std::size_t i = 0; i < script.speeds.size(); ++i) {
    const double U = script.speeds[i];
    if (!ctx.tunnel->set_flow(U, true)) return stopped();
    auto h = ctx.tunnel->manometer(std::nullopt);
    if (!h) return stopped();
    auto a = ctx.acquire("tare at " + format_speed(U, ctx.header.rig.speed_unit));
    if (!a) return stopped();
    const Load6 dyn = balance.C * (a->mean - zero->mean);
    const double dp = calibration::shaft_pressure_change(ctx.header.rig.manometer, *h, *h0);
    const Load6 shaft = calibration::to_dynamometer_axes(
        calibration::shaft_pressure_load(dp, ctx.header.rig.shaft_radius), frame);
    speeds.push_back(U);
    errors.push_back(dyn(2) - shaft(2));
    PointReport r;
    r.index = static_cast<int>(i + 1);
    r.total = static_cast<int>(script.speeds.size());
    r.kind = "tare";
    r.speed_mps = U;
    r.label = "Z-force error " + format_fixed(errors.back(), 3) + " N";
    if (ctx.observer.point_done) ctx.observer.point_done(r);
  }
  ctx.tunnel->set_flow(0.0, false);

  const auto fit = calibration::fit_window_deflection(speeds, errors);
  db::CorrectionFitRecord rec = deflection_record(fit);
  rec.notes = "tare with calibration " + std::to_string(cal_id) + " from " + ctx.header.file;
  out.id = ctx.bench.store.add_fit(rec);
  out.complete = true;
  out.points = static_cast<int>(speeds.size());
  out.summary = "window-deflection fit " + std::to_string(out.id) +
                " stored: y = " + format_fixed(fit.a, 5) + " U² " + format_term(fit.b, 5) + " U " +
                format_term(fit.c, 4) + " N (U in m/s), rms residual " +
                format_fixed(fit.residual_rms, 4) + " N";
  return out;
}

}  // namespace tl::session
