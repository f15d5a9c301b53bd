// The three tunnel sessions, step by step, each point stored in its own transaction.
#include "session/session.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "session/crossflow.hpp"
#include "common/number_format.hpp"
#include "session/speed_text.hpp"
#include "session/records.hpp"
#include "calibration/dynamometer.hpp"
#include "calibration/reduction.hpp"
#include "calibration/schedule.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "common/version.hpp"
#include "daq/errors.hpp"
#include "model/io/vehicle_file.hpp"
#include "common/read_file.hpp"

namespace tl::session {

namespace {

constexpr double kDeg = M_PI / 180.0;

Load6 first_six(const Eigen::VectorXd& v, const std::string& what) {
  if (v.size() < 6)
    throw InputError(
        "", 0, "channels",
        what + " has " + std::to_string(v.size()) + " channels; the balance needs six load cells");
  return v.head<6>();
}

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

// The predicted curve of every pitch angle of a run, between its smallest and largest measured
// gap/D (the measured configurations are predicted already): computed after the points, reused
// when already stored, stopped between two predictions on request. A failed prediction is
// reported and the curve left short; it never costs the run its points.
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
      const db::PredictionKey key{sha, nt, nx, g, pitch_deg * kDeg, tl::kVersion};
      if (store.find_prediction(key)) continue;
      try {
        store.add_prediction(prediction_record(predictor.predict(g, pitch_deg * kDeg), sha));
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

}  // namespace

// One acquired point with the statistics the reduction needs.
struct Session::Acquired {
  daq::Point point;
  Load6 mean = Load6::Zero();
  Load6 sem = Load6::Zero();  // standard error of the mean, σ/√N
};

Session::Session(Bench bench, SessionHeader header, Observer observer, std::stop_token stop)
    : bench_(bench), header_(std::move(header)), observer_(std::move(observer)), stop_(stop) {
  if (bench_.mock)
    tunnel_ = std::make_unique<MockTunnelControl>(*bench_.mock, header_.rig, observer_,
                                                  header_.interactive);
  else
    tunnel_ = std::make_unique<OperatorTunnel>(header_.rig, observer_);
  daq::AcquisitionConfig acq;
  acq.scans = header_.samples;
  acq.rate_hz = header_.rate_hz;
  bench_.device.configure(acq);
}

Session::~Session() = default;

std::optional<Session::Acquired> Session::acquire(const std::string& what) {
  // A device failure discards the point in progress; the device is reopened and the point
  // taken once more before the session gives up. Cancelling is not a failure: it stops.
  for (int attempt = 1;; ++attempt) {
    if (stop_.stop_requested()) return std::nullopt;
    try {
      Acquired a;
      a.point = bench_.device.acquire(stop_, observer_.progress);
      a.mean = first_six(a.point.mean_v(), what);
      const Load6 sd = first_six(a.point.std_v(), what);
      a.sem = sd / std::sqrt(static_cast<double>(a.point.scans));
      if (a.point.out_of_range() > 0)
        observer_.say("warning: " + what + ": " + std::to_string(a.point.out_of_range()) +
                      " samples out of range (a load cell or its conditioner is saturated)");
      return a;
    } catch (const daq::AcquisitionError& e) {
      if (e.kind() == daq::ErrorKind::Cancelled) return std::nullopt;
      observer_.say(what + ": point discarded: " + e.what());
      if (attempt >= 2) throw;
      observer_.say("reopening the device and taking the point again");
      bench_.device.close();
    }
  }
}

calibration::CalibrationFile Session::resolve_calibration(
    const StoredRef& ref, db::Id* id, std::optional<db::CalibrationRecord>* to_store) {
  if (ref.kind == StoredRef::Kind::File) {
    // The checksum is verified on load: a corrupted or hand-edited file is refused here.
    calibration::CalibrationFile file = calibration::load_calibration(ref.file);
    db::CalibrationRecord rec = calibration_record(file, ref.file.filename().string());
    rec.notes = "from the calibration file " + ref.file.string();
    *id = 0;
    for (const auto& c : bench_.store.calibrations())
      if (c.matrix == rec.matrix && c.cases_json == rec.cases_json) *id = c.id;
    if (*id == 0) *to_store = std::move(rec);
    return file;
  }
  std::optional<db::CalibrationRecord> rec;
  if (ref.kind == StoredRef::Kind::Id) {
    rec = bench_.store.calibration(ref.id);
    if (!rec)
      throw InputError(header_.file, ref.line, ref.field.empty() ? "calibration" : ref.field,
                       "no calibration with id " + std::to_string(ref.id) + " in the database");
  } else {
    auto all = bench_.store.calibrations();
    if (all.empty())
      throw InputError(header_.file, ref.line, ref.field.empty() ? "calibration" : ref.field,
                       "the database holds no calibration yet: run a calibration session first");
    rec = all.back();
  }
  *id = rec->id;
  return calibration_from_record(*rec);
}

// ---------------------------------------------------------------------------------------------

Outcome Session::calibrate(const CalibrationScript& script, calibration::CalibrationFile* result) {
  const calibration::Schedule schedule = calibration::load_schedule(script.schedule);
  const calibration::LoadCases planned = calibration::planned_cases(schedule);
  const Load6 to_si = schedule.units.load_to_si();
  if (bench_.mock) bench_.mock->set_load_function({});

  Outcome out;
  std::vector<Load6> readings;
  // A calibration is fitted from all its cases or not at all: stopped half-way, it says so and
  // stores nothing (a C from half the schedule would not excite every component).
  auto stopped = [&](const std::string& where) {
    out.summary = "calibration stopped " + where + " after " + std::to_string(readings.size()) +
                  " of " + std::to_string(planned.size()) + " load cases; nothing was stored";
    return out;
  };
  observer_.say("calibration: " + std::to_string(planned.size()) + " load cases from " +
                script.schedule.string());
  tunnel_->set_flow(0.0, false);
  if (!tunnel_->hang(Load6::Zero(), "zero reading: nothing hung on the arm, tunnel still"))
    return stopped("by the operator at the zero reading");
  auto zero = acquire("zero reading");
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
      if (!tunnel_->hang(applied.cwiseProduct(to_si), "hang: " + label))
        return stopped("by the operator");
      auto a = acquire(label);
      if (!a) return stopped("during a load case");
      readings.push_back(a->mean - zero->mean);
      ++index;
      PointReport r;
      r.index = static_cast<int>(index);
      r.total = static_cast<int>(planned.size());
      r.kind = "calibration case";
      r.label = label;
      if (observer_.point_done) observer_.point_done(r);
    }
  }
  tunnel_->hang(Load6::Zero(), "take the weights off the arm");

  // Fit (or refuse) before anything is stored.
  auto file =
      calibration::make_calibration_file(calibration::cases_with_readings(schedule, readings),
                                         schedule.units, script.schedule.string());
  db::CalibrationRecord rec = calibration_record(file, script.name);
  rec.notes = header_.notes;
  out.id = bench_.store.add_calibration(rec);
  if (script.out) calibration::save_calibration(file, *script.out);
  out.complete = true;
  out.points = static_cast<int>(readings.size());
  out.summary = "calibration " + std::to_string(out.id) +
                " stored: " + std::to_string(file.report.cases) + " cases, condition number " +
                format_fixed(file.report.condition, 1);
  if (result) *result = std::move(file);
  return out;
}

// ---------------------------------------------------------------------------------------------

Outcome Session::tare(const TareScript& script, const StoredRef& calibration_ref) {
  db::Id cal_id = 0;
  std::optional<db::CalibrationRecord> new_calibration;
  const calibration::CalibrationFile cal =
      resolve_calibration(calibration_ref, &cal_id, &new_calibration);
  if (new_calibration) cal_id = bench_.store.add_calibration(*new_calibration);
  const calibration::Balance balance = cal.balance();
  if (bench_.mock) bench_.mock->set_load_function({});
  const auto frame = header_.rig.frame(0.0);

  Outcome out;
  std::vector<double> speeds, errors;
  auto stopped = [&] {
    out.summary = "tare stopped after " + std::to_string(speeds.size()) + " of " +
                  std::to_string(script.speeds.size()) + " speeds; nothing was stored";
    return out;
  };
  observer_.say("tare: window deflection at " + std::to_string(script.speeds.size()) +
                " speeds, calibration " + std::to_string(cal_id));
  tunnel_->set_model(0.0, 0.0, false);
  tunnel_->set_flow(0.0, false);
  auto h0 = tunnel_->manometer(std::nullopt);
  auto zero = acquire("zero reading");
  if (!zero || !h0) return stopped();

  for (std::size_t i = 0; i < script.speeds.size(); ++i) {
    const double U = script.speeds[i];
    if (!tunnel_->set_flow(U, true)) return stopped();
    auto h = tunnel_->manometer(std::nullopt);
    if (!h) return stopped();
    auto a = acquire("tare at " + format_speed(U, header_.rig.speed_unit));
    if (!a) return stopped();
    const Load6 dyn = balance.C * (a->mean - zero->mean);
    const double dp = calibration::shaft_pressure_change(header_.rig.manometer, *h, *h0);
    const Load6 shaft = calibration::to_dynamometer_axes(
        calibration::shaft_pressure_load(dp, header_.rig.shaft_radius), frame);
    speeds.push_back(U);
    errors.push_back(dyn(2) - shaft(2));
    PointReport r;
    r.index = static_cast<int>(i + 1);
    r.total = static_cast<int>(script.speeds.size());
    r.kind = "tare";
    r.speed_mps = U;
    r.label = "Z-force error " + format_fixed(errors.back(), 3) + " N";
    if (observer_.point_done) observer_.point_done(r);
  }
  tunnel_->set_flow(0.0, false);

  const auto fit = calibration::fit_window_deflection(speeds, errors);
  db::CorrectionFitRecord rec = deflection_record(fit);
  rec.notes = "tare with calibration " + std::to_string(cal_id) + " from " + header_.file;
  out.id = bench_.store.add_fit(rec);
  out.complete = true;
  out.points = static_cast<int>(speeds.size());
  out.summary = "window-deflection fit " + std::to_string(out.id) +
                " stored: y = " + format_fixed(fit.a, 5) + " U² " + format_term(fit.b, 5) + " U " +
                format_term(fit.c, 4) + " N (U in m/s), rms residual " +
                format_fixed(fit.residual_rms, 4) + " N";
  return out;
}

// ---------------------------------------------------------------------------------------------

MockLoads::MockLoads(const Predictor& predictor, const SessionHeader& header)
    : profile_(predictor.profile()),
      pivot_(predictor.vehicle().pivot),
      rig_(header.rig),
      mock_(header.mock) {}

void MockLoads::add(double wall_height, double pitch, const Load6& per_q) {
  std::lock_guard lock(mutex_);
  table_.emplace_back(wall_height, pitch, per_q);
}

Load6 MockLoads::model_load(const daq::TunnelState& s) const {
  if (!s.running) return Load6::Zero();
  std::lock_guard lock(mutex_);
  for (const auto& [h, pitch, per_q] : table_) {
    if (std::abs(h - s.height_m) > 1e-9 || std::abs(pitch - s.pitch_rad) > 1e-12) continue;
    const double q = 0.5 * rig_.water_density * s.speed_mps * s.speed_mps;
    const Load6 viscous = crossflow_load_per_q(profile_, pivot_, pitch, mock_.crossflow_drag,
                                               mock_.separation_station);
    return q * (per_q + viscous);
  }
  throw std::logic_error("mock tunnel: no prediction registered for the model's position");
}

daq::LoadFunction MockLoads::function() {
  return [self = shared_from_this()](const daq::TunnelState& s) {
    return calibration::to_dynamometer_axes(self->model_load(s), self->rig_.frame(s.height_m));
  };
}

Outcome Session::measure(const RunScript& planned) {
  // The vehicle, exactly as its file says, kept in the store with its hash.
  model::Vehicle vehicle = model::load_vehicle(planned.vehicle.string());
  Predictor predictor(vehicle, planned.panels_nt, planned.panels_nx);
  // Points placed by the model's height get their gap/D now that the body is known; a height
  // that puts it into the wall is refused before anything is stored.
  RunScript script = planned;
  for (auto& p : script.points) {
    if (!p.height_m) continue;
    p.gap_over_d = predictor.gap_over_d(*p.height_m, p.pitch_deg * kDeg);
    if (!(p.gap_over_d > 0))
      throw InputError(
          header_.file, p.line, "run.point",
          "height " + format_fixed(*p.height_m, 4) + " m at pitch " + format_fixed(p.pitch_deg, 1) +
              " deg puts the body into the wall (its "
              "axis must be at least " +
              format_fixed(predictor.wall_height(0.0, p.pitch_deg * kDeg), 4) + " m above it)");
  }

  db::Id cal_id = 0;
  std::optional<db::CalibrationRecord> new_calibration;
  const calibration::Balance balance =
      resolve_calibration(script.calibration, &cal_id, &new_calibration).balance();

  std::optional<calibration::DeflectionFit> deflection;
  std::vector<db::Id> fit_ids;
  if (script.deflection_fit.kind != StoredRef::Kind::None) {
    std::optional<db::CorrectionFitRecord> fit =
        script.deflection_fit.kind == StoredRef::Kind::Id
            ? bench_.store.fit(script.deflection_fit.id)
            : bench_.store.latest_fit(db::FitKind::WindowDeflection);
    if (!fit)
      throw InputError(header_.file, script.deflection_fit.line, "run.deflection_fit",
                       script.deflection_fit.kind == StoredRef::Kind::Id
                           ? "no fit with id " + std::to_string(script.deflection_fit.id)
                           : "the database holds no window-deflection fit: run a tare session "
                             "first, or say deflection_fit = \"none\"");
    if (fit->kind != db::FitKind::WindowDeflection)
      throw InputError(header_.file, script.deflection_fit.line, "run.deflection_fit",
                       "fit " + std::to_string(fit->id) + " is not a window-deflection fit");
    deflection = deflection_from_record(*fit);
    fit_ids.push_back(fit->id);
  }

  // The RPM-to-speed line the RPM points are reduced with, as a fit of the run (reused when the
  // store holds the same line): their speeds and uncertainties are traceable and reprocessable.
  const bool uses_rpm = std::any_of(script.points.begin(), script.points.end(),
                                    [](const PointPlan& p) { return p.rpm.has_value(); });
  std::optional<db::CorrectionFitRecord> speed_fit;
  if (uses_rpm && header_.rig.tunnel) {
    speed_fit = tunnel_speed_record({*header_.rig.tunnel, header_.rig.rpm_sigma});
    if (auto last = bench_.store.latest_fit(db::FitKind::TunnelSpeed);
        last && last->data_json == speed_fit->data_json)
      speed_fit = last;
  }

  // Stored only now: a script refused for its calibration or fit leaves the database unchanged.
  db::VehicleRecord vrec;
  vrec.name = vehicle.name;
  vrec.source_file = script.vehicle.string();
  vrec.geometry_text = read_file(script.vehicle);
  vrec.frontal_area_m2 = predictor.reference().frontal_area;
  vrec.length_m = predictor.reference().length;
  const db::Id vehicle_id = bench_.store.add_vehicle(vrec);
  const std::string sha = bench_.store.vehicle(vehicle_id)->geometry_sha256;
  if (new_calibration) cal_id = bench_.store.add_calibration(*new_calibration);
  if (speed_fit)
    fit_ids.push_back(speed_fit->id ? speed_fit->id : bench_.store.add_fit(*speed_fit));

  auto mock_loads = std::make_shared<MockLoads>(predictor, header_);
  if (bench_.mock) bench_.mock->set_load_function(mock_loads->function());
  // Once the run is over the model is no longer in this run's positions: the mock must not
  // go on adding its loads (the GUI goes on taking live points with the same device).
  struct UninstallLoads {
    daq::MockTunnel* mock;
    ~UninstallLoads() {
      if (mock) mock->set_load_function({});
    }
  } uninstall{bench_.mock};

  nlohmann::json config = {
      {"script", header_.file},
      {"vehicle", script.vehicle.string()},
      // The panel count of the predictions, which export and plot look up them by.
      {"panels_nt", predictor.vehicle().nt},
      {"panels_nx", predictor.vehicle().nx},
      {"samples", header_.samples},
      {"rate_hz", header_.rate_hz},
      {"speed_unit", header_.rig.speed_unit.name},
      {"water_density", header_.rig.water_density},
      {"shaft_radius_m", header_.rig.shaft_radius},
      {"dynamometer_depth_m", header_.rig.dynamometer_depth},
      {"simulated", bench_.mock != nullptr},
      // What `tunnellab reprocess` needs beyond the columns of the points (docs/database.md).
      {"reduction",
       {{"dynamometer_depth_m", header_.rig.dynamometer_depth},
        {"shaft_radius_m", header_.rig.shaft_radius},
        {"manometer_fluid_density_kgm3", header_.rig.manometer.fluid_density},
        {"manometer_sigma_m", header_.rig.manometer_sigma * header_.rig.manometer.height_unit},
        {"speed_sigma_relative", header_.rig.speed_sigma},
        {"pivot_m", {0.0, 0.0, 0.0}},
        {"water_density_kgm3", header_.rig.water_density}}}};
  db::RunRecord run;
  run.vehicle_id = vehicle_id;
  run.calibration_id = cal_id;
  run.fit_ids = fit_ids;
  run.operator_name = header_.operator_name;
  run.notes = header_.notes;
  run.configuration_json = config.dump();
  run.device = header_.device;
  Outcome out;
  out.id = bench_.store.begin_run(run);
  observer_.say("run " + std::to_string(out.id) + ": " + vehicle.name + ", " +
                std::to_string(script.points.size()) + " points, calibration " +
                std::to_string(cal_id) +
                (deflection ? ", window-deflection fit " + std::to_string(fit_ids[0])
                            : ", no window-deflection correction"));

  int sequence = 0;
  auto store_point = [&](db::PointRecord rec, std::optional<db::ReductionRecord> red) {
    rec.run_id = out.id;
    rec.sequence = ++sequence;
    return bench_.store.add_point(std::move(rec), std::move(red));
  };
  auto finish = [&](bool complete, const std::string& why) {
    bench_.store.finish_run(out.id, complete ? db::RunStatus::Complete : db::RunStatus::Aborted,
                            why);
    out.complete = complete;
    out.summary = "run " + std::to_string(out.id) + (complete ? " complete: " : " stopped: ") +
                  std::to_string(out.points) + " of " + std::to_string(script.points.size()) +
                  " points stored" + (why.empty() ? "" : " (" + why + ")");
    return out;
  };

  try {
    std::optional<std::pair<double, double>> configuration;
    std::optional<Acquired> zero;
    db::Id zero_id = 0;  // the stored zero reading every reduction until the next one subtracts
    double h0 = 0.0, wall_height = 0.0;
    PredictedLoads prediction;
    for (std::size_t i = 0; i < script.points.size(); ++i) {
      const PointPlan& plan = script.points[i];
      const double pitch = plan.pitch_deg * kDeg;
      if (stop_.stop_requested())
        return finish(false, "stopped before point " + std::to_string(i + 1));

      if (!configuration || configuration->first != plan.gap_over_d ||
          configuration->second != pitch) {
        // A new position of the model: its prediction (once per configuration, kept in the
        // store), then a zero reading with the tunnel still.
        configuration = {plan.gap_over_d, pitch};
        db::PredictionKey key{
            sha,         predictor.vehicle().nt, predictor.vehicle().nx, plan.gap_over_d, pitch,
            tl::kVersion};
        if (auto stored = bench_.store.find_prediction(key)) {
          prediction.gap_over_d = plan.gap_over_d;
          prediction.pitch = pitch;
          prediction.coefficients = {stored->cs, stored->cx, stored->cy, stored->cz, stored->cm};
          prediction.per_q = predictor.per_q_from(prediction.coefficients);
          prediction.wall_height = predictor.wall_height(plan.gap_over_d, pitch);
        } else {
          observer_.say("predicting gap/D " + format_fixed(plan.gap_over_d, 3) + ", pitch " +
                        format_fixed(plan.pitch_deg, 1) + " deg (" +
                        std::to_string(predictor.vehicle().nt * predictor.vehicle().nx) +
                        " panels)");
          prediction = predictor.predict(plan.gap_over_d, pitch);
          bench_.store.add_prediction(prediction_record(prediction, sha));
        }
        wall_height = prediction.wall_height;
        mock_loads->add(wall_height, pitch, prediction.per_q);

        if (!tunnel_->set_flow(0.0, false) || !tunnel_->set_model(wall_height, pitch, true))
          return finish(false, "stopped by the operator");
        auto h0_reading = tunnel_->manometer(script.manometer_h0);
        if (!h0_reading) return finish(false, "no manometer reading at rest");
        h0 = *h0_reading;
        zero = acquire("zero reading");
        if (!zero) return finish(false, "stopped during a zero reading");
        db::PointRecord zrec = point_record(zero->point, db::PointKind::Zero);
        zrec.height_m = wall_height;
        zrec.pitch_rad = pitch;
        zrec.gap_over_d = plan.gap_over_d;
        zrec.manometer_h_m = h0 * header_.rig.manometer.height_unit;
        zrec.manometer_h0_m = zrec.manometer_h_m;
        zero_id = store_point(std::move(zrec), std::nullopt);
      }

      calibration::Uncertain speed;
      double rpm = 0.0;
      if (plan.rpm) {
        rpm = *plan.rpm;
        speed = {header_.rig.tunnel->speed(rpm),
                 header_.rig.tunnel->speed_sigma(rpm, header_.rig.rpm_sigma)};
      } else {
        speed = {*plan.speed, *plan.speed * header_.rig.speed_sigma};
      }
      if (!tunnel_->set_flow(speed.value, true)) return finish(false, "stopped by the operator");
      auto h = tunnel_->manometer(plan.manometer_h);
      if (!h) return finish(false, "no manometer reading");
      auto a = acquire("point " + std::to_string(i + 1));
      if (!a) return finish(false, "stopped; the point in progress was discarded");

      calibration::PointInput in;
      in.volts = a->mean;
      in.volts_sem = a->sem;
      in.zero_volts = zero->mean;
      in.zero_sem = zero->sem;
      in.balance = balance;
      in.manometer = header_.rig.manometer;
      in.h = *h;
      in.h0 = h0;
      in.sigma_h = in.sigma_h0 = header_.rig.manometer_sigma;
      in.shaft_radius = header_.rig.shaft_radius;
      in.speed = speed;
      in.deflection = deflection;
      in.frame = header_.rig.frame(wall_height);
      in.rho = header_.rig.water_density;
      in.area = predictor.reference().frontal_area;
      in.length = predictor.reference().length;
      in.gap_over_d = plan.gap_over_d;
      in.pitch = pitch;
      const calibration::ReducedPoint reduced = calibration::reduce_point(in);

      db::PointRecord rec = point_record(a->point, db::PointKind::Measurement);
      rec.speed_mps = speed.value;
      rec.rpm = rpm;
      rec.manometer_h_m = *h * header_.rig.manometer.height_unit;
      rec.manometer_h0_m = h0 * header_.rig.manometer.height_unit;
      rec.height_m = wall_height;
      rec.pitch_rad = pitch;
      rec.gap_over_d = plan.gap_over_d;
      db::ReductionRecord red = reduction_record(reduced, speed.value, in.rho);
      red.calibration_id = cal_id;
      red.fit_ids = fit_ids;
      red.zero_point_id = zero_id;
      store_point(std::move(rec), red);
      ++out.points;

      PointReport r;
      r.index = static_cast<int>(i + 1);
      r.total = static_cast<int>(script.points.size());
      r.sequence = sequence;
      r.kind = "measurement";
      r.gap_over_d = plan.gap_over_d;
      r.pitch_deg = plan.pitch_deg;
      r.speed_mps = speed.value;
      r.cs = reduced.cs.value;
      r.u_cs = reduced.cs.sigma;
      r.cm = reduced.cm.value;
      r.u_cm = reduced.cm.sigma;
      r.cs_pred = prediction.coefficients.cs;
      r.cm_pred = prediction.coefficients.cm;
      if (observer_.point_done) observer_.point_done(r);
    }
    tunnel_->set_flow(0.0, false);
    // Before the run is marked complete, so that a window following it sees the whole curve
    // when the status changes.
    add_prediction_curves(script, predictor, sha, bench_.store, observer_, stop_);
  } catch (const std::exception& e) {
    finish(false, e.what());
    throw;
  }
  return finish(true, "");
}

}  // namespace tl::session
