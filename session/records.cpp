// Module values to store records and back.
#include "session/records.hpp"

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "db/utc_time.hpp"

namespace tl::session {

db::RawScans raw_scans(const daq::Point& p) {
  db::RawScans raw;
  const std::size_t nc = p.n_channels();
  raw.channels = static_cast<int>(nc);
  raw.scans = static_cast<int>(p.scans);
  raw.counts.assign(p.raw.begin(), p.raw.end());
  for (std::size_t k = 0; k < nc; ++k) {
    // Least-squares line volts = offset + gain·count over the scans of this channel.
    double n = 0, sc = 0, sv = 0, scc = 0, scv = 0;
    for (std::size_t s = 0; s < p.scans; ++s) {
      const double c = p.raw_at(s, k), v = p.volts_at(s, k);
      n += 1;
      sc += c;
      sv += v;
      scc += c * c;
      scv += c * v;
    }
    const double det = n * scc - sc * sc;
    double gain, offset;
    if (det > 0) {
      gain = (n * scv - sc * sv) / det;
      offset = (sv - gain * sc) / n;
    } else {  // one count only (a quiet channel): the range's nominal line
      const auto& r = p.ranges[k];
      gain = (r.max - r.min) / p.maxdata[k];
      offset = p.scans ? p.volts_at(0, k) - gain * p.raw_at(0, k) : r.min;
    }
    raw.volts_per_count.push_back(gain);
    raw.volts_offset.push_back(offset);
  }
  return raw;
}

db::PointRecord point_record(const daq::Point& p, db::PointKind kind) {
  db::PointRecord r;
  r.kind = kind;
  for (const auto& s : p.stats) {
    r.mean_v.push_back(s.mean_v);
    r.std_v.push_back(s.std_v);
    r.clipped.push_back(static_cast<int>(s.out_of_range));
  }
  r.quality = p.out_of_range() > 0 ? db::PointQuality::Clipped : db::PointQuality::Ok;
  r.raw = raw_scans(p);
  // The first scan's time, not the commit's: the zero drift is interpolated in it.
  if (p.started != std::chrono::system_clock::time_point{}) r.acquired_utc = db::utc_iso8601(p.started);
  for (const auto& note : p.notes) r.notes += (r.notes.empty() ? "" : "; ") + note;
  if (p.out_of_range() > 0)
    r.notes += (r.notes.empty() ? "" : "; ") + std::to_string(p.out_of_range()) +
               " samples out of range (converter saturated)";
  return r;
}

db::CalibrationRecord calibration_record(const calibration::CalibrationFile& file,
                                         const std::string& name) {
  db::CalibrationRecord r;
  r.name = name;
  r.source_file = file.source;
  r.matrix = file.balance().C;
  r.units = "N/V (rows Fx Fy Fz), N·m/V (rows Mx My Mz); report in " + file.units.force + ", " +
            file.units.length;
  r.report_json = calibration::to_json_text(file);
  nlohmann::json cases = nlohmann::json::array();
  for (const auto& c : file.cases)
    cases.push_back({{"name", c.name},
                     {"readings_v", std::vector<double>(c.readings.begin(), c.readings.end())},
                     {"applied", std::vector<double>(c.applied.begin(), c.applied.end())}});
  r.cases_json = cases.dump();
  r.calibrated_utc = file.date;
  return r;
}

calibration::CalibrationFile calibration_from_record(const db::CalibrationRecord& record) {
  return calibration::parse_calibration(
      record.report_json, "calibration " + std::to_string(record.id) + " in the database");
}

nlohmann::json deflection_to_json(const calibration::DeflectionFit& f) {
  nlohmann::json cov = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    cov.push_back({f.covariance(i, 0), f.covariance(i, 1), f.covariance(i, 2)});
  nlohmann::json j = {
      {"model", "y = a U^2 + b U + c; speeds U in m/s, errors y (Z-force) in N on dynamometer z"},
      {"a", f.a},
      {"b", f.b},
      {"c", f.c},
      {"speeds", f.speeds},
      {"errors", f.errors},
      {"residual_rms_n", f.residual_rms},
      {"dof", f.dof},
      {"covariance", cov}};
  if (f.offset_sigma) j["offset_sigma_n"] = *f.offset_sigma;
  return j;
}

calibration::DeflectionFit deflection_from_json(const nlohmann::json& j,
                                                const std::string& source) {
  try {
    calibration::DeflectionFit f;
    f.a = j.at("a").get<double>();
    f.b = j.at("b").get<double>();
    f.c = j.at("c").get<double>();
    f.speeds = j.at("speeds").get<std::vector<double>>();
    f.errors = j.at("errors").get<std::vector<double>>();
    f.residual_rms = j.at("residual_rms_n").get<double>();
    f.dof = j.at("dof").get<int>();
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) f.covariance(i, k) = j.at("covariance").at(i).at(k).get<double>();
    if (j.contains("offset_sigma_n")) f.offset_sigma = j.at("offset_sigma_n").get<double>();
    return f;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source, 0, "data_json",
                     std::string("not a window-deflection fit: ") + e.what());
  }
}

db::CorrectionFitRecord deflection_record(const calibration::DeflectionFit& f) {
  db::CorrectionFitRecord r;
  r.kind = db::FitKind::WindowDeflection;
  r.model = "poly2: y = a U^2 + b U + c (U m/s, y N on dynamometer z)";
  r.coefficients = {f.a, f.b, f.c};
  r.data_json = deflection_to_json(f).dump();
  r.residual = f.residual_rms;
  return r;
}

calibration::DeflectionFit deflection_from_record(const db::CorrectionFitRecord& record) {
  return deflection_from_json(nlohmann::json::parse(record.data_json),
                              "fit " + std::to_string(record.id) + " in the database");
}

db::CorrectionFitRecord tunnel_speed_record(const TunnelSpeedFit& f) {
  db::CorrectionFitRecord r;
  r.kind = db::FitKind::TunnelSpeed;
  r.model = "line: U = k rpm + u0 (U m/s, rpm rev/min)";
  r.coefficients = {f.line.k, f.line.u0};
  r.data_json = nlohmann::json{
      {"k", f.line.k},
      {"u0", f.line.u0},
      {"sigma_k", f.line.sigma_k},
      {"sigma_u0", f.line.sigma_u0},
      {"rpm_sigma",
       f.rpm_sigma}}.dump();
  return r;
}

TunnelSpeedFit tunnel_speed_from_record(const db::CorrectionFitRecord& record) {
  try {
    const auto j = nlohmann::json::parse(record.data_json);
    TunnelSpeedFit f;
    f.line.k = j.at("k").get<double>();
    f.line.u0 = j.at("u0").get<double>();
    f.line.sigma_k = j.at("sigma_k").get<double>();
    f.line.sigma_u0 = j.at("sigma_u0").get<double>();
    f.rpm_sigma = j.at("rpm_sigma").get<double>();
    return f;
  } catch (const nlohmann::json::exception& e) {
    throw InputError("fit " + std::to_string(record.id) + " in the database", 0, "data_json",
                     std::string("not a tunnel-speed line: ") + e.what());
  }
}

db::ReductionRecord reduction_record(const calibration::ReducedPoint& p, double speed,
                                     double density, db::PointQuality quality) {
  db::ReductionRecord r;
  r.loads = p.load;
  r.u_loads = p.load_sigma;
  r.speed_mps = speed;
  r.density_kgm3 = density;
  r.cs = p.cs.value;
  r.u_cs = p.cs.sigma;
  r.cx = p.cx.value;
  r.u_cx = p.cx.sigma;
  r.cy = p.cy.value;
  r.u_cy = p.cy.sigma;
  r.cz = p.cz.value;
  r.u_cz = p.cz.sigma;
  r.cm = p.cm.value;
  r.u_cm = p.cm.sigma;
  if (quality == db::PointQuality::Clipped) {
    // The scatter of a clipped channel is cut off at the converter's end, so σ/√N would be a
    // tiny error bar on a biased mean: the uncertainty is unknown (NULL), never made small.
    const double unknown = std::numeric_limits<double>::quiet_NaN();
    r.u_loads.setConstant(unknown);
    r.u_cs = r.u_cx = r.u_cy = r.u_cz = r.u_cm = unknown;
    r.notes = "clipped: samples out of the load cells' range; no uncertainty, not valid data";
    // and no budget either: its contributions would be a breakdown of a number that is not known.
  } else {
    for (const auto& line : p.budget.lines) {
      const auto& c = line.contribution;
      r.budget.push_back({line.source, line.what, line.u, line.unit, line.distribution, c(0), c(1),
                          c(2), c(3), c(4)});
    }
  }
  return r;
}

db::PredictionRecord prediction_record(const PredictedLoads& p, const std::string& sha) {
  db::PredictionRecord r;
  r.vehicle_sha256 = sha;
  r.panels_nt = p.panels_nt;
  r.panels_nx = p.panels_nx;
  r.gap_over_d = p.gap_over_d;
  r.pitch_rad = p.pitch;
  r.cs = p.coefficients.cs;
  r.cm = p.coefficients.cm;
  r.cx = p.coefficients.cx;
  r.cy = p.coefficients.cy;
  r.cz = p.coefficients.cz;
  r.cs_error = p.error.cs;
  r.cm_error = p.error.cm;
  r.cx_error = p.error.cx;
  r.cz_error = p.error.cz;
  r.error_method = p.error_method;
  nlohmann::json am = nlohmann::json::array();
  for (int i = 0; i < 6; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int k = 0; k < 6; ++k) row.push_back(p.added_mass(i, k));
    am.push_back(row);
  }
  r.added_mass_json = am.dump();
  r.solve_seconds = p.assemble_s + p.solve_s + p.post_s;
  r.timing_json = nlohmann::json{
      {"assemble", p.assemble_s},
      {"solve", p.solve_s},
      {"post", p.post_s},
      {"residual", p.residual},
      {"wall_height_m",
       p.wall_height}}.dump();
  return r;
}

}  // namespace tl::session
