// Reducing a stored run again: the settings the session recorded, the raw scans, the chain.
#include "session/reprocess.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "session/point_reduction.hpp"
#include "session/records.hpp"
#include "session/run_configuration.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/corrections.hpp"
#include "calibration/reduction.hpp"
#include "common/error.hpp"
#include "common/rig_defaults.hpp"
#include "db/utc_time.hpp"

namespace tl::session {
namespace {

namespace cal = tl::calibration;
using nlohmann::json;

// The run's reduction settings, as its recorder reduced with them.
ReductionSettings settings_of(const db::RunRecord& run) {
  const std::string where = "run " + std::to_string(run.id) + " configuration_json";
  const RunConfiguration config = parse_run_configuration(run.configuration_json, where);
  if (!config.reduction)
    throw tl::InputError(where, 0, "reduction",
                         "missing: the run was recorded without its reduction settings "
                         "(dynamometer_depth_m, ...), so it cannot be reduced again");
  return *config.reduction;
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
      if (data.is_object() && data.contains("speeds") && data.contains("errors")) {
        auto fit = cal::fit_window_deflection(data["speeds"].get<std::vector<double>>(),
                                              data["errors"].get<std::vector<double>>());
        if (data.contains("offset_sigma_n")) fit.offset_sigma = data["offset_sigma_n"].get<double>();
        return fit;
      }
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
    throw tl::InputError("point " + std::to_string(p.number), 0, "raw",
                         "has " + std::to_string(v.size()) + " channels; the balance needs 6");
  return tl::Load6(v.data());
}

CellReading cells_of(const db::PointRecord& p) {
  const auto stats = db::channel_statistics(p.raw);
  return {first_six(stats.mean_v, p), first_six(stats.sem_v, p)};
}

}  // namespace

Reprocessing reprocess_run(db::Store& store, db::Id run_id, db::Id calibration_id,
                           const std::vector<db::Id>& fits, const std::string& note) {
  Reprocessing result;
  result.plan = store.reprocess_plan(run_id, calibration_id, fits);
  const auto& plan = result.plan;
  if (plan.points.empty()) return result;
  ReductionBasis basis;
  basis.settings = settings_of(plan.run);
  basis.balance = balance_of(plan.calibration, result.calibration_has_statistics);
  basis.deflection = deflection_of(plan.fits);
  for (const auto& f : plan.fits)
    if (f.kind == db::FitKind::TunnelSpeed) basis.tunnel = tunnel_speed_from_record(f);
  basis.manometer_sigma = basis.settings.manometer_sigma_m;  // heights in metres
  basis.area_m2 = plan.vehicle.frontal_area_m2;
  basis.length_m = plan.vehicle.length_m;
  std::vector<db::Id> used_fits;
  for (const auto& f : plan.fits) used_fits.push_back(f.id);

  for (const auto& rp : plan.points) {
    const auto& p = rp.point;
    if (!rp.zero)
      throw tl::InputError("run " + std::to_string(run_id), 0,
                           "point " + std::to_string(p.number),
                           "has no zero point before it to subtract");
    PointMeasurement m;
    m.now = cells_of(p);
    m.zero = cells_of(*rp.zero);
    m.h = p.manometer_h_m;
    m.h0 = p.manometer_h0_m;
    m.speed_mps = p.speed_mps;
    m.rpm = p.rpm;
    m.height_m = p.height_m;
    m.gap_over_d = p.gap_over_d;
    m.pitch_rad = p.pitch_rad;
    // The stored times of the two points; a text that is not a time leaves the drift out.
    const double since_zero = db::seconds_between(rp.zero->acquired_utc, p.acquired_utc);
    m.seconds_since_zero = std::isfinite(since_zero) ? std::max(0.0, since_zero) : 0.0;
    // The zero reading that closed this point's position, as the recorder used it: the zero is
    // then the line in time between the two (a clipped one, or a run stopped before it, not).
    if (rp.closing_zero && rp.closing_zero->quality == db::PointQuality::Ok &&
        rp.zero->quality == db::PointQuality::Ok) {
      const double span = db::seconds_between(rp.zero->acquired_utc, rp.closing_zero->acquired_utc);
      if (std::isfinite(span) && span > 0) {
        m.closing_zero = cells_of(*rp.closing_zero);
        m.closing_seconds = span;
      }
    }
    // The water's density as the run recorded it; an old run without it keeps the density the
    // point was reduced with before.
    double rho = rig_defaults::kWaterDensity;
    if (basis.settings.water_density_kgm3)
      rho = *basis.settings.water_density_kgm3;
    else if (rp.current && std::isfinite(rp.current->density_kgm3))
      rho = rp.current->density_kgm3;
    const cal::ReducedPoint out = cal::reduce_point(point_input(basis, m, rho));

    // A clipped zero reading spoils every point it is subtracted from.
    const bool clipped = p.quality == db::PointQuality::Clipped ||
                         rp.zero->quality == db::PointQuality::Clipped;
    db::ReductionRecord r = reduction_record(
        out, p.speed_mps, rho, clipped ? db::PointQuality::Clipped : db::PointQuality::Ok);
    r.point_id = p.id;
    r.calibration_id = plan.calibration.id;
    r.fit_ids = used_fits;
    r.zero_point_id = rp.zero->id;
    const std::string why =
        note.empty()
            ? "reprocessed from the raw scans with calibration " +
                  std::to_string(plan.calibration.id) +
                  (result.calibration_has_statistics ? "" : " (its uncertainty unknown: C only)")
            : note;
    r.notes = r.notes.empty() ? why : r.notes + "; " + why;  // a clipped point's note first
    result.reductions.push_back(std::move(r));
  }

  return result;
}

}  // namespace tl::session
