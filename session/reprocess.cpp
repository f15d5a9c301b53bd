// Reducing a stored run again: the settings the session recorded, the raw scans, the chain.
#include "session/reprocess.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "session/records.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/corrections.hpp"
#include "calibration/reduction.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace tl::session {
namespace {

namespace cal = tl::calibration;
using nlohmann::json;

// The reduction settings a session writes into the run's configuration_json under "reduction".
struct Settings {
  double dynamometer_depth_m = 0;  // wall to dynamometer centre (required)
  double shaft_radius_m = 0.75 * tl::units::kInch;
  double manometer_fluid_density_kgm3 = tl::units::kWaterDensity;
  double speed_sigma_mps = 0;                  // run-wide: runs recorded before 2026-12-13
  std::optional<double> speed_sigma_relative;  // of a speed given directly, per point
  double manometer_sigma_m = 0;                // one reading's standard uncertainty
  Eigen::Vector3d pivot_m = Eigen::Vector3d::Zero();
  std::optional<double> water_density_kgm3;
};

Settings settings_of(const db::RunRecord& run) {
  const std::string where = "run " + std::to_string(run.id) + " configuration_json";
  json doc;
  try {
    doc = json::parse(run.configuration_json);
  } catch (const std::exception& e) {
    throw tl::InputError(where, 0, "", std::string("is not JSON: ") + e.what());
  }
  if (!doc.contains("reduction") || !doc["reduction"].is_object())
    throw tl::InputError(where, 0, "reduction",
                         "missing: the run was recorded without its reduction settings "
                         "(dynamometer_depth_m, ...), so it cannot be reduced again");
  const json& r = doc["reduction"];
  auto number = [&](const char* key, std::optional<double> fallback) -> double {
    if (!r.contains(key)) {
      if (fallback) return *fallback;
      throw tl::InputError(where, 0, std::string("reduction.") + key, "missing");
    }
    if (!r[key].is_number() || !std::isfinite(r[key].get<double>()))
      throw tl::InputError(where, 0, std::string("reduction.") + key, "expected a finite number");
    return r[key].get<double>();
  };
  Settings s;
  s.dynamometer_depth_m = number("dynamometer_depth_m", std::nullopt);
  s.shaft_radius_m = number("shaft_radius_m", s.shaft_radius_m);
  s.manometer_fluid_density_kgm3 =
      number("manometer_fluid_density_kgm3", s.manometer_fluid_density_kgm3);
  s.speed_sigma_mps = number("speed_sigma_mps", 0.0);
  if (r.contains("speed_sigma_relative"))
    s.speed_sigma_relative = number("speed_sigma_relative", {});
  s.manometer_sigma_m = number("manometer_sigma_m", 0.0);
  if (r.contains("water_density_kgm3")) s.water_density_kgm3 = number("water_density_kgm3", {});
  if (r.contains("pivot_m")) {
    const json& p = r["pivot_m"];
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() ||
        !p[2].is_number())
      throw tl::InputError(where, 0, "reduction.pivot_m", "expected [x, y, z] in metres");
    s.pivot_m = {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
  }
  return s;
}

// The balance: the full calibration document when the record carries one (C with the
// statistics the uncertainties need), else the stored matrix alone (calibration uncertainty
// then unknown and left out).
cal::Balance balance_of(const db::CalibrationRecord& record, bool& has_statistics) {
  has_statistics = false;
  try {
    const json doc = json::parse(record.report_json);
    if (doc.is_object() && doc.value("format", "") == "tunnellab-calibration") {
      const cal::Balance b = cal::from_json(doc, record.source_file).balance();
      if (!b.C.isApprox(record.matrix, 1e-12))
        throw tl::InputError("calibration " + std::to_string(record.id), 0, "report_json",
                             "its C does not match the stored matrix");
      has_statistics = true;
      return b;
    }
  } catch (const json::exception&) {
  }
  cal::Balance b;
  b.C = record.matrix;
  return b;
}

std::optional<cal::DeflectionFit> deflection_of(const std::vector<db::CorrectionFitRecord>& fits) {
  for (const auto& f : fits) {
    if (f.kind != db::FitKind::WindowDeflection) continue;
    try {
      const json data = json::parse(f.data_json);
      if (data.is_object() && data.contains("speeds") && data.contains("errors"))
        return cal::fit_window_deflection(data["speeds"].get<std::vector<double>>(),
                                          data["errors"].get<std::vector<double>>());
    } catch (const json::exception&) {
    }
    if (f.coefficients.size() != 3)
      throw tl::InputError("correction fit " + std::to_string(f.id), 0, "coefficients",
                           "a window-deflection fit needs a, b, c (y = a U^2 + b U + c)");
    return cal::deflection_from_coefficients(f.coefficients[0], f.coefficients[1],
                                             f.coefficients[2]);
  }
  return std::nullopt;
}

tl::Load6 first_six(const std::vector<double>& v, const db::PointRecord& p) {
  if (v.size() < 6)
    throw tl::InputError("point " + std::to_string(p.sequence), 0, "raw",
                         "has " + std::to_string(v.size()) + " channels; the balance needs 6");
  return tl::Load6(v.data());
}

}  // namespace

Reprocessing reprocess_run(db::Store& store, db::Id run_id, db::Id calibration_id,
                           const std::vector<db::Id>& fits, const std::string& note) {
  Reprocessing result;
  result.plan = store.reprocess_plan(run_id, calibration_id, fits);
  const auto& plan = result.plan;
  if (plan.points.empty()) return result;
  const Settings settings = settings_of(plan.run);
  const cal::Balance balance = balance_of(plan.calibration, result.calibration_has_statistics);
  const auto deflection = deflection_of(plan.fits);
  std::optional<TunnelSpeedFit> tunnel;
  for (const auto& f : plan.fits)
    if (f.kind == db::FitKind::TunnelSpeed) tunnel = tunnel_speed_from_record(f);
  std::vector<db::Id> used_fits;
  for (const auto& f : plan.fits) used_fits.push_back(f.id);

  for (const auto& rp : plan.points) {
    const auto& p = rp.point;
    if (!rp.zero)
      throw tl::InputError("run " + std::to_string(run_id), 0,
                           "point " + std::to_string(p.sequence),
                           "has no zero point before it to subtract");
    const auto now = db::channel_statistics(p.raw);
    const auto zero = db::channel_statistics(rp.zero->raw);
    cal::PointInput in;
    in.volts = first_six(now.mean_v, p);
    in.volts_sem = first_six(now.sem_v, p);
    in.zero_volts = first_six(zero.mean_v, *rp.zero);
    in.zero_sem = first_six(zero.sem_v, *rp.zero);
    in.balance = balance;
    in.manometer.fluid_density = settings.manometer_fluid_density_kgm3;
    in.manometer.height_unit = 1.0;  // the database stores h and h0 in metres
    in.h = p.manometer_h_m;
    in.h0 = p.manometer_h0_m;
    in.sigma_h = in.sigma_h0 = settings.manometer_sigma_m;
    in.shaft_radius = settings.shaft_radius_m;
    // The speed's uncertainty as the recorder had it: through the tunnel's RPM line for an RPM
    // point, relative to the speed for one given directly.
    double speed_sigma = settings.speed_sigma_mps;
    if (p.rpm > 0 && tunnel)
      speed_sigma = tunnel->line.speed_sigma(p.rpm, tunnel->rpm_sigma);
    else if (settings.speed_sigma_relative)
      speed_sigma = *settings.speed_sigma_relative * p.speed_mps;
    in.speed = {p.speed_mps, speed_sigma};
    in.deflection = deflection;
    in.frame = cal::DynamometerFrame::behind_wall(p.height_m, settings.dynamometer_depth_m);
    in.pivot = settings.pivot_m;
    if (settings.water_density_kgm3)
      in.rho = *settings.water_density_kgm3;
    else if (rp.current && std::isfinite(rp.current->density_kgm3))
      in.rho = rp.current->density_kgm3;  // the density the point was reduced with before
    in.area = plan.vehicle.frontal_area_m2;
    in.length = plan.vehicle.length_m;
    in.gap_over_d = p.gap_over_d;
    in.pitch = p.pitch_rad;
    const cal::ReducedPoint out = cal::reduce_point(in);

    db::ReductionRecord r = reduction_record(out, p.speed_mps, in.rho);
    r.point_id = p.id;
    r.calibration_id = plan.calibration.id;
    r.fit_ids = used_fits;
    r.zero_point_id = rp.zero->id;
    r.notes =
        note.empty()
            ? "reprocessed from the raw scans with calibration " +
                  std::to_string(plan.calibration.id) +
                  (result.calibration_has_statistics ? "" : " (its uncertainty unknown: C only)")
            : note;
    result.reductions.push_back(std::move(r));
  }

  return result;
}

}  // namespace tl::session
