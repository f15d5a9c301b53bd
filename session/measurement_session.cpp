// A measurement run: the vehicle, the calibration and the fits resolved before anything is
// stored; for each configuration a prediction (computed once and kept in the store) and a zero
// reading; each point acquired, reduced and stored in its own transaction; a closing zero
// reading before the model moves on, and the position's points reduced again with the drift
// corrected; then the curves. Over 400 lines: the steps of one run share its state (the
// position, its zero readings and points), which MeasurementRun keeps in one place.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "calibration/reduction.hpp"
#include "common/error.hpp"
#include "common/read_file.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "model/io/vehicle_file.hpp"
#include "common/number_format.hpp"
#include "calibration/dynamometer.hpp"
#include "session/clipping.hpp"
#include "session/mock_loads.hpp"
#include "session/point_reduction.hpp"
#include "session/prediction_curves.hpp"
#include "session/records.hpp"
#include "session/run_configuration.hpp"
#include "session/session_context.hpp"
#include "session/zero_drift.hpp"
#include "db/utc_time.hpp"

namespace tl::session {
namespace {

// Points placed by the model's height get their gap/D now that the body is known; a height that
// puts it into the wall is refused before anything is stored.
RunScript with_gaps(const RunScript& planned, const Predictor& predictor, const std::string& file) {
  RunScript script = planned;
  for (auto& p : script.points) {
    if (!p.height_m) continue;
    const double pitch = p.pitch_deg * units::kRadiansPerDegree;
    p.gap_over_d = predictor.gap_over_d(*p.height_m, pitch);
    if (!(p.gap_over_d > 0))
      throw InputError(
          file, p.line, "run.point",
          "height " + format_fixed(*p.height_m, 4) + " m at pitch " + format_fixed(p.pitch_deg, 1) +
              " deg puts the body into the wall (its "
              "axis must be at least " +
              format_fixed(predictor.wall_height(0.0, pitch), 4) + " m above it)");
  }
  return script;
}

// The calibration and fits a run reduces with, found but not yet stored: a script refused for
// one of them leaves the database unchanged.
struct RunReferences {
  ResolvedCalibration calibration;
  std::optional<calibration::DeflectionFit> deflection;
  std::vector<db::Id> fit_ids;
  // The RPM-to-speed line the RPM points are reduced with, as a fit of the run (reused when the
  // store holds the same line): their speeds and uncertainties are traceable and reprocessable.
  std::optional<db::CorrectionFitRecord> speed_fit;
  std::optional<TunnelSpeedFit> tunnel;
};

std::optional<calibration::DeflectionFit> resolve_deflection(SessionContext& ctx,
                                                             const StoredRef& ref,
                                                             std::vector<db::Id>& fit_ids) {
  if (ref.kind == StoredRef::Kind::None) return std::nullopt;
  const std::optional<db::CorrectionFitRecord> fit =
      ref.kind == StoredRef::Kind::Id ? ctx.bench.store.fit(ref.id)
                                      : ctx.bench.store.latest_fit(db::FitKind::WindowDeflection);
  if (!fit)
    throw InputError(ctx.header.file, ref.line, "run.deflection_fit",
                     ref.kind == StoredRef::Kind::Id
                         ? "no fit with id " + std::to_string(ref.id)
                         : "the database holds no window-deflection fit: run a tare session "
                           "first, or say deflection_fit = \"none\"");
  if (fit->kind != db::FitKind::WindowDeflection)
    throw InputError(ctx.header.file, ref.line, "run.deflection_fit",
                     "fit " + std::to_string(fit->id) + " is not a window-deflection fit");
  fit_ids.push_back(fit->id);
  return deflection_from_record(*fit);
}

RunReferences resolve_references(SessionContext& ctx, const RunScript& script) {
  RunReferences refs;
  refs.calibration = ctx.resolve_calibration(script.calibration);
  refs.deflection = resolve_deflection(ctx, script.deflection_fit, refs.fit_ids);
  const RigConfig& rig = ctx.header.rig;
  const bool uses_rpm = std::any_of(script.points.begin(), script.points.end(),
                                    [](const PointPlan& p) { return p.rpm.has_value(); });
  if (uses_rpm && rig.tunnel) {
    refs.tunnel = TunnelSpeedFit{*rig.tunnel, rig.rpm_sigma};
    refs.speed_fit = tunnel_speed_record(*refs.tunnel);
    if (auto last = ctx.bench.store.latest_fit(db::FitKind::TunnelSpeed);
        last && last->data_json == refs.speed_fit->data_json)
      refs.speed_fit = last;
  }
  return refs;
}

// What the run records of itself, and reduces its points with.
RunConfiguration run_configuration(const SessionContext& ctx, const RunScript& script,
                                   const Predictor& predictor) {
  const RigConfig& rig = ctx.header.rig;
  RunConfiguration c;
  c.script = ctx.header.file;
  c.vehicle = script.vehicle.string();
  c.panels = model::PanelCount{predictor.vehicle().nt, predictor.vehicle().nx};
  c.samples = ctx.header.samples;
  c.rate_hz = ctx.header.rate_hz;
  c.speed_unit = rig.units.speed.name;
  c.water_density = rig.water_density;
  c.shaft_radius_m = rig.shaft_radius;
  c.dynamometer_depth_m = rig.dynamometer_depth;
  c.simulated = ctx.bench.mock != nullptr;
  ReductionSettings r;
  r.dynamometer_depth_m = rig.dynamometer_depth;
  r.dynamometer_rotation = rig.dynamometer_rotation;
  r.shaft_radius_m = rig.shaft_radius;
  r.manometer_fluid_density_kgm3 = rig.manometer.fluid_density;
  r.manometer_sigma_m = rig.manometer_sigma * rig.manometer.height_unit;
  r.speed_sigma_relative = rig.speed_sigma;
  r.dynamometer_offset_m = rig.dynamometer_offset;
  r.pivot_m = Eigen::Vector3d::Zero();  // wall axes' origin: moments are about the pivot
  r.water_density_kgm3 = rig.water_density;
  r.uncertainty = rig.uncertainty;
  c.reduction = r;
  return c;
}

// The vehicle, exactly as its file says, kept in the store with its hash.
db::Id store_vehicle(db::Store& store, const model::Vehicle& vehicle, const RunScript& script,
                     const Predictor& predictor) {
  db::VehicleRecord rec;
  rec.name = vehicle.name;
  rec.source_file = script.vehicle.string();
  rec.geometry_text = read_file(script.vehicle);
  rec.frontal_area_m2 = predictor.reference().frontal_area;
  rec.length_m = predictor.reference().length;
  return store.add_vehicle(rec);
}

// Once the run is over the model is no longer in this run's positions: the mock must not go on
// adding its loads (the GUI goes on taking live points with the same device).
struct UninstallMockLoads {
  daq::MockTunnel* mock;
  ~UninstallMockLoads() {
    if (mock) mock->set_load_function({});
  }
};

// The steps of a run once its references are stored; each returns why the run stops, if it does.
class MeasurementRun {
 public:
  MeasurementRun(SessionContext& ctx, const RunScript& script, const Predictor& predictor,
                 std::string sha, ReductionBasis basis, std::vector<db::Id> fit_ids,
                 db::Id calibration_id, std::shared_ptr<MockLoads> mock_loads, db::Id run_id,
                 Load6 calibrated_range)
      : ctx_(ctx),
        script_(script),
        predictor_(predictor),
        sha_(std::move(sha)),
        basis_(std::move(basis)),
        fit_ids_(std::move(fit_ids)),
        calibration_id_(calibration_id),
        mock_loads_(std::move(mock_loads)),
        run_id_(run_id),
        calibrated_range_(calibrated_range) {}

  // Every point in order, each position closed by a zero reading before the model moves on;
  // then, the run complete, the predicted curves. A run that stops offers the closing zero
  // reading of the position it stopped in (an interactive tunnel asks, and the operator may
  // decline), except after a stop request (Ctrl-C, a closed terminal), which is obeyed at once.
  Outcome run() {
    try {
      for (std::size_t i = 0; i < script_.points.size(); ++i) {
        const PointPlan& plan = script_.points[i];
        if (ctx_.stop.stop_requested())
          return finish(false, "stopped before point " + std::to_string(i + 1));
        if (!at_configuration(plan)) {
          if (!close_position()) return finish(false, "stopped by the operator");
          if (auto why = move_to_configuration(plan)) return stop_in_position(*why);
        }
        if (auto why = take_point(i, plan)) return stop_in_position(*why);
      }
      ctx_.tunnel->set_flow(0.0, false);
      close_position();
      // Before the run is marked complete, so that a window following it sees the whole curve
      // when the status changes.
      add_prediction_curves(script_, predictor_, sha_, ctx_.bench.store, ctx_.observer, ctx_.stop);
    } catch (const std::exception& e) {
      finish(false, e.what());
      throw;
    }
    return finish(true, "");
  }

 private:
  bool at_configuration(const PointPlan& plan) const {
    return configuration_ && configuration_->first == plan.gap_over_d &&
           configuration_->second == plan.pitch_deg * units::kRadiansPerDegree;
  }

  // The prediction of a configuration: from the store when it holds it, else solved and stored.
  PredictedLoads prediction_at(double gap_over_d, double pitch, double pitch_deg) {
    const db::PredictionKey key{sha_,       predictor_.vehicle().nt, predictor_.vehicle().nx,
                                gap_over_d, pitch,                   tl::kVersion};
    if (auto stored = ctx_.bench.store.find_prediction(key)) {
      PredictedLoads p;
      p.gap_over_d = gap_over_d;
      p.pitch = pitch;
      p.coefficients = {stored->cs, stored->cx, stored->cy, stored->cz, stored->cm};
      p.error = {stored->cs_error, stored->cx_error, std::numeric_limits<double>::quiet_NaN(),
                 stored->cz_error, stored->cm_error};
      p.error_method = stored->error_method;
      p.per_q = predictor_.per_q_from(p.coefficients);
      p.wall_height = predictor_.wall_height(gap_over_d, pitch);
      return p;
    }
    ctx_.observer.say("predicting gap/D " + format_fixed(gap_over_d, 3) + ", pitch " +
                      format_fixed(pitch_deg, 1) + " deg (" +
                      std::to_string(predictor_.vehicle().nt * predictor_.vehicle().nx) +
                      " panels)");
    PredictedLoads p = predictor_.predict(gap_over_d, pitch);
    ctx_.bench.store.add_prediction(prediction_record(p, sha_));
    return p;
  }

  // A new position of the model: its prediction, then a zero reading with the tunnel still.
  std::optional<std::string> move_to_configuration(const PointPlan& plan) {
    const double pitch = plan.pitch_deg * units::kRadiansPerDegree;
    configuration_ = {plan.gap_over_d, pitch};
    prediction_ = prediction_at(plan.gap_over_d, pitch, plan.pitch_deg);
    mock_loads_->add(prediction_.wall_height, pitch, prediction_.per_q);

    if (!ctx_.tunnel->set_flow(0.0, false) ||
        !ctx_.tunnel->set_model(prediction_.wall_height, pitch, true))
      return "stopped by the operator";
    const auto h0 = ctx_.tunnel->manometer(script_.manometer_h0);
    if (!h0) return "no manometer reading at rest";
    h0_ = *h0;
    zero_ = ctx_.acquire("zero reading");
    if (!zero_) return "stopped during a zero reading";
    db::PointRecord rec = point_record(zero_->point, db::PointKind::Zero);
    rec.height_m = prediction_.wall_height;
    rec.pitch_rad = pitch;
    rec.gap_over_d = plan.gap_over_d;
    rec.manometer_h_m = h0_ * ctx_.header.rig.manometer.height_unit;
    rec.manometer_h0_m = rec.manometer_h_m;
    zero_clipped_ = rec.quality == db::PointQuality::Clipped;
    zero_utc_ = rec.acquired_utc;
    zero_id_ = store_point(std::move(rec), std::nullopt);
    taken_.clear();
    return std::nullopt;
  }

  Outcome stop_in_position(const std::string& why) {
    close_position();
    return finish(false, why);
  }

  // The closing zero reading of the position the model is in: the tunnel stopped again, the model
  // where it was, as for the opening one. The drift between the two is said (and warned of), and
  // the points taken there are reduced again with the zero the line in time between the two
  // readings (their new current reductions; the first ones stay). False when the operator stopped
  // at a request; a position without its closing reading is counted, and said at the end.
  bool close_position() {
    if (!zero_) return true;  // no position, or its zero reading was not taken
    const bool stopped = ctx_.stop.stop_requested();
    std::optional<Acquired> closing;
    std::optional<double> h0;
    if (!stopped && ctx_.tunnel->set_flow(0.0, false) &&
        (h0 = ctx_.tunnel->manometer(script_.manometer_h0)))
      closing = ctx_.acquire("closing zero reading");
    const std::size_t taken = taken_.size();
    const std::optional<Acquired> opening = std::move(zero_);
    zero_.reset();
    if (!closing) {
      unclosed_points_ += static_cast<int>(taken);
      return h0.has_value() && !ctx_.stop.stop_requested();
    }
    db::PointRecord rec = point_record(closing->point, db::PointKind::Zero);
    rec.height_m = prediction_.wall_height;
    rec.pitch_rad = configuration_->second;
    rec.gap_over_d = configuration_->first;
    rec.manometer_h_m = rec.manometer_h0_m = *h0 * ctx_.header.rig.manometer.height_unit;
    rec.closes_zero_id = zero_id_;
    const bool clipped = rec.quality == db::PointQuality::Clipped;
    const std::string closing_utc = rec.acquired_utc;
    store_point(std::move(rec), std::nullopt);

    const double span = db::seconds_between(zero_utc_, closing_utc);
    std::vector<Load6> readings;
    for (const auto& t : taken_) readings.push_back(t.m.now.mean);
    const ZeroDrift drift =
        zero_drift({opening->mean, opening->sem}, {closing->mean, closing->sem}, span, readings,
                   &basis_.balance.C, ctx_.header.rig.zero_drift_warning);
    ctx_.observer.say("gap/D " + format_fixed(configuration_->first, 3) + ", pitch " +
                      format_fixed(configuration_->second / units::kRadiansPerDegree, 1) +
                      " deg: " + drift_text(drift, ctx_.header.rig.units));
    if (drift.any_warned()) {
      ctx_.observer.say(drift_warning(drift));
      ++warned_positions_;
    }
    ++closed_positions_;
    if (clipped || zero_clipped_ || !(span > 0) || taken_.empty()) return true;
    std::vector<db::ReductionRecord> again;
    for (auto& t : taken_) {
      t.m.closing_zero = CellReading{closing->mean, closing->sem};
      t.m.closing_seconds = span;
      const calibration::ReducedPoint reduced =
          calibration::reduce_point(point_input(basis_, t.m, t.rho));
      db::ReductionRecord red = reduction_record(
          reduced, t.m.speed_mps, t.rho, t.clipped ? db::PointQuality::Clipped : db::PointQuality::Ok);
      red.point_id = t.point_id;
      red.calibration_id = calibration_id_;
      red.fit_ids = fit_ids_;
      red.zero_point_id = zero_id_;
      const std::string why = "zero drift corrected: the zero is the line in time between its "
                              "opening and closing zero readings";
      red.notes = red.notes.empty() ? why : red.notes + "; " + why;
      again.push_back(std::move(red));
    }
    ctx_.bench.store.add_reductions(again, true);
    return true;
  }

  // One point at speed: acquired, reduced with the run's own settings, stored, reported.
  std::optional<std::string> take_point(std::size_t i, const PointPlan& plan) {
    const RigConfig& rig = ctx_.header.rig;
    const double speed = plan.rpm ? rig.tunnel->speed(*plan.rpm) : *plan.speed;
    if (!ctx_.tunnel->set_flow(speed, true)) return "stopped by the operator";
    const auto h = ctx_.tunnel->manometer(plan.manometer_h);
    if (!h) return "no manometer reading";
    const auto a = ctx_.acquire("point " + std::to_string(i + 1));
    if (!a) return "stopped; the point in progress was discarded";

    PointMeasurement m;
    m.now = {a->mean, a->sem};
    m.zero = {zero_->mean, zero_->sem};
    m.h = *h;
    m.h0 = h0_;
    m.speed_mps = speed;
    m.rpm = plan.rpm.value_or(0.0);
    m.height_m = prediction_.wall_height;
    m.gap_over_d = plan.gap_over_d;
    m.pitch_rad = configuration_->second;  // the configuration this point is taken in
    db::PointRecord rec = point_record(a->point, db::PointKind::Measurement);
    // From the stored times, as reprocessing reads them.
    const double since_zero = db::seconds_between(zero_utc_, rec.acquired_utc);
    m.seconds_since_zero = std::isfinite(since_zero) ? std::max(0.0, since_zero) : 0.0;
    const calibration::PointInput in = point_input(basis_, m, rig.water_density);
    const calibration::ReducedPoint reduced = calibration::reduce_point(in);

    const bool clipped = rec.quality == db::PointQuality::Clipped || zero_clipped_;
    rec.speed_mps = speed;
    rec.rpm = m.rpm;
    rec.manometer_h_m = m.h * rig.manometer.height_unit;
    rec.manometer_h0_m = m.h0 * rig.manometer.height_unit;
    rec.height_m = m.height_m;
    rec.pitch_rad = m.pitch_rad;
    rec.gap_over_d = m.gap_over_d;
    db::ReductionRecord red = reduction_record(
        reduced, speed, in.rho, clipped ? db::PointQuality::Clipped : db::PointQuality::Ok);
    red.calibration_id = calibration_id_;
    red.fit_ids = fit_ids_;
    red.zero_point_id = zero_id_;
    taken_.push_back({store_point(std::move(rec), red), m, in.rho, clipped});
    ++points_;
    report(i, plan, speed, red, clipped);
    clips_.add(a->point);
    if (clips_.most_clip()) return clipping_stop_reason(clips_, clip_context(speed, in.rho));
    return std::nullopt;
  }

  // Why the cells clip: the balance's calibrated range against the load predicted at `speed`
  // (moved to the dynamometer's centre and axes, as the balance sees it), and the model's size.
  ClipContext clip_context(double speed, double rho) const {
    ClipContext c;
    c.calibrated = calibrated_range_;
    const double q = 0.5 * rho * speed * speed;
    c.predicted = calibration::to_dynamometer_axes(
        prediction_.per_q * q, ctx_.header.rig.frame(prediction_.wall_height));
    c.vehicle = predictor_.vehicle().name + ", " + script_.vehicle.filename().string();
    c.length_m = predictor_.reference().length;
    c.diameter_m = std::sqrt(4.0 * predictor_.reference().frontal_area / M_PI);
    c.units = ctx_.header.rig.units;
    return c;
  }

  void report(std::size_t i, const PointPlan& plan, double speed, const db::ReductionRecord& reduced,
              bool clipped) const {
    if (!ctx_.observer.point_done) return;
    PointReport r;
    r.index = static_cast<int>(i + 1);
    r.total = static_cast<int>(script_.points.size());
    r.sequence = sequence_;
    r.kind = "measurement";
    r.gap_over_d = plan.gap_over_d;
    r.pitch_deg = plan.pitch_deg;
    r.speed_mps = speed;
    r.cs = reduced.cs;
    r.u_cs = reduced.u_cs;
    r.cm = reduced.cm;
    r.u_cm = reduced.u_cm;
    r.clipped = clipped;
    r.cs_pred = prediction_.coefficients.cs;
    r.cm_pred = prediction_.coefficients.cm;
    ctx_.observer.point_done(r);
  }

  db::Id store_point(db::PointRecord rec, std::optional<db::ReductionRecord> red) {
    rec.run_id = run_id_;
    rec.sequence = ++sequence_;
    return ctx_.bench.store.add_point(std::move(rec), std::move(red));
  }

  Outcome finish(bool complete, const std::string& why) {
    if (zero_) {  // stopped in a position that was never closed
      unclosed_points_ += static_cast<int>(taken_.size());
      zero_.reset();
    }
    ctx_.bench.store.finish_run(run_id_,
                                complete ? db::RunStatus::Complete : db::RunStatus::Aborted, why);
    Outcome out;
    out.id = run_id_;
    out.points = points_;
    out.complete = complete;
    out.summary = "run " + std::to_string(run_id_) + (complete ? " complete: " : " stopped: ") +
                  std::to_string(points_) + " of " + std::to_string(script_.points.size()) +
                  " points stored" + (why.empty() ? "" : " (" + why + ")") + drift_summary();
    return out;
  }

  // What the closing zero readings found, for the run's last line.
  std::string drift_summary() const {
    std::string text;
    if (closed_positions_ > 0)
      text = "; zero drift measured at " + std::to_string(closed_positions_) + " position" +
             (closed_positions_ == 1 ? "" : "s") + " and corrected" +
             (warned_positions_ ? ", " + std::to_string(warned_positions_) + " warned of" : "");
    if (unclosed_points_ > 0)
      text += "; " + std::to_string(unclosed_points_) + " point" +
              (unclosed_points_ == 1 ? "" : "s") +
              " without a closing zero reading (the run stopped before it): their drift is not "
              "measured, only bounded by the rig's zero_drift_v_per_s";
    return text;
  }

  SessionContext& ctx_;
  const RunScript& script_;
  const Predictor& predictor_;
  const std::string sha_;
  const ReductionBasis basis_;
  const std::vector<db::Id> fit_ids_;
  const db::Id calibration_id_;
  std::shared_ptr<MockLoads> mock_loads_;
  const db::Id run_id_;
  const Load6 calibrated_range_;  // what the run's calibration was made with (clipping's why)

  std::optional<std::pair<double, double>> configuration_;  // gap/D, pitch (rad)
  PredictedLoads prediction_;
  std::optional<Acquired> zero_;  // the position's opening zero reading, until it is closed
  db::Id zero_id_ = 0;  // the stored zero reading every reduction until the next one subtracts
  std::string zero_utc_;  // its stored time
  // The points taken since the opening zero reading, to reduce again once it is closed.
  struct Taken {
    db::Id point_id;
    PointMeasurement m;
    double rho;
    bool clipped;
  };
  std::vector<Taken> taken_;
  int closed_positions_ = 0, warned_positions_ = 0;
  int unclosed_points_ = 0;  // points whose position got no closing zero reading
  double h0_ = 0.0;  // the manometer at rest, in its own unit
  int sequence_ = 0;
  int points_ = 0;
  bool zero_clipped_ = false;  // a clipped zero reading spoils every point reduced with it
  ClipWatch clips_;
};

}  // namespace

// The run's predictor: at the script's (or the file's) panel count, or, when the script asks for
// an accuracy, at the count that meets it at the configuration nearest the wall (where the error
// is largest), for every configuration alike so that the run's predictions share one mesh.
Predictor run_predictor(const SessionContext& ctx, const model::Vehicle& vehicle,
                        const RunScript& script, const Predictor& planned) {
  if (!script.accuracy || script.points.empty()) return planned;
  const PointPlan& nearest = *std::min_element(
      script.points.begin(), script.points.end(), [](const PointPlan& a, const PointPlan& b) {
        return a.gap_over_d != b.gap_over_d ? a.gap_over_d < b.gap_over_d
                                            : std::abs(a.pitch_deg) > std::abs(b.pitch_deg);
      });
  const model::AccuracyChoice choice =
      planned.mesh_for_accuracy(*script.accuracy, nearest.gap_over_d,
                                nearest.pitch_deg * units::kRadiansPerDegree,
                                script.accuracy_source);
  const model::PanelCount chosen = choice.result.meshes.front();
  std::string tried;
  for (const model::PanelCount& c : choice.tried) {
    tried.append(tried.empty() ? "" : ", ");
    tried.append(std::to_string(c.around) + "x" + std::to_string(c.along));
  }
  ctx.observer.say("accuracy " + model::accuracy_text(*script.accuracy) + ": " +
                   std::to_string(chosen.around) + "x" + std::to_string(chosen.along) +
                   " panels, chosen at gap/D " + format_fixed(nearest.gap_over_d, 3) +
                   ", pitch " + format_fixed(nearest.pitch_deg, 1) + " deg (tried " + tried +
                   "; Cs " + format_pm(choice.result.finest.coefficients.cs,
                                       choice.result.cs.error.value_or(0.0)) + ")");
  return Predictor(vehicle, chosen.around, chosen.along);
}

Outcome run_measurement(SessionContext& ctx, const RunScript& planned) {
  const model::Vehicle vehicle = model::load_vehicle(planned.vehicle.string());
  const Predictor as_planned(vehicle, planned.panels_nt, planned.panels_nx);
  const RunScript script = with_gaps(planned, as_planned, ctx.header.file);
  const Predictor predictor = run_predictor(ctx, vehicle, script, as_planned);
  RunReferences refs = resolve_references(ctx, script);
  // Every configuration the panel code would refuse is named before the first point is taken.
  for (const auto& p : script.points) {
    try {
      predictor.check(p.gap_over_d, p.pitch_deg * units::kRadiansPerDegree);
    } catch (const InputError& e) {
      throw InputError(ctx.header.file, p.line, "run.point",
                       "gap/D " + short_number(p.gap_over_d) + " at pitch " +
                           format_fixed(p.pitch_deg, 1) + " deg: " + e.what());
    }
  }

  // Stored only now: a script refused for its calibration or fit leaves the database unchanged.
  db::Store& store = ctx.bench.store;
  const db::Id vehicle_id = store_vehicle(store, vehicle, script, predictor);
  const std::string sha = store.vehicle(vehicle_id)->geometry_sha256;
  if (refs.calibration.to_store) refs.calibration.id = store.add_calibration(*refs.calibration.to_store);
  if (refs.speed_fit)
    refs.fit_ids.push_back(refs.speed_fit->id ? refs.speed_fit->id : store.add_fit(*refs.speed_fit));

  auto mock_loads = std::make_shared<MockLoads>(predictor, ctx.header);
  if (ctx.bench.mock) ctx.bench.mock->set_load_function(mock_loads->function());
  const UninstallMockLoads uninstall{ctx.bench.mock};

  const RunConfiguration config = run_configuration(ctx, script, predictor);
  db::RunRecord run;
  run.vehicle_id = vehicle_id;
  run.calibration_id = refs.calibration.id;
  run.fit_ids = refs.fit_ids;
  run.operator_name = ctx.header.operator_name;
  run.notes = ctx.header.notes;
  run.configuration_json = to_json_text(config);
  run.device = ctx.header.device;
  const db::Id run_id = store.begin_run(run);
  ctx.observer.say("run " + std::to_string(run_id) + ": " + vehicle.name + ", " +
                   std::to_string(script.points.size()) + " points, calibration " +
                   std::to_string(refs.calibration.id) +
                   (refs.deflection ? ", window-deflection fit " + std::to_string(refs.fit_ids[0])
                                    : ", no window-deflection correction"));

  ReductionBasis basis;
  basis.settings = *config.reduction;
  basis.balance = refs.calibration.file.balance();
  basis.deflection = refs.deflection;
  basis.tunnel = refs.tunnel;
  basis.manometer_unit_m = ctx.header.rig.manometer.height_unit;
  basis.manometer_sigma = ctx.header.rig.manometer_sigma;
  basis.area_m2 = predictor.reference().frontal_area;
  basis.length_m = predictor.reference().length;
  MeasurementRun measurement(ctx, script, predictor, sha, std::move(basis), refs.fit_ids,
                             refs.calibration.id, mock_loads, run_id,
                             refs.calibration.file.calibrated_range());
  return measurement.run();
}

}  // namespace tl::session
