// Building the coefficient table from the store and writing it as CSV, its sidecar, or JSON.
#include "session/export_table.hpp"

#include "common/rig_defaults.hpp"
#include "session/zero_drift.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <variant>

#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/version.hpp"
#include "db/reader.hpp"
#include "db/utc_time.hpp"
#include "session/run_configuration.hpp"

namespace tl::session {
namespace {

// Adds (id, name) unless the id is listed; `name` reads the store only for an id not yet seen,
// so a run of hundreds of points reads each calibration and fit once.
template <class Name>
void add_once(std::vector<std::pair<db::Id, std::string>>& list, db::Id id, const Name& name) {
  if (std::any_of(list.begin(), list.end(), [&](const auto& e) { return e.first == id; })) return;
  if (auto n = name()) list.emplace_back(id, std::move(*n));
}

}  // namespace

ExportTable export_table(const std::filesystem::path& notebook, std::optional<db::Id> run_id) {
  db::Reader store(notebook);  // read-only: an archived notebook or a read-only share exports
  std::vector<db::RunRecord> runs;
  if (run_id) {
    auto r = store.run(*run_id);
    if (!r)
      throw db::no_such(db::RecordKind::Run, *run_id, store.path(), store.ids(db::RecordKind::Run),
                        "--run");
    runs.push_back(*r);
  } else {
    runs = store.runs();
  }
  ExportTable table;
  table.database = store.path().string();
  for (const auto& run : runs) {
    if (run.kind != db::RunKind::Measurement) continue;  // calibration and tare sessions
    const auto vehicle = store.vehicle(run.vehicle_id);
    // A run recorded without a panel count has no predictions to look up.
    const auto panels = recorded_panel_count(run.configuration_json);
    const int nt = panels ? panels->around : 0, nx = panels ? panels->along : 0;
    ExportRunSource source;
    source.run = run.id;
    source.status = std::string(db::to_string(run.status));
    source.started_utc = run.started_utc;
    source.finished_utc = run.finished_utc;
    if (vehicle) {
      source.vehicle = vehicle->name;
      source.vehicle_sha256 = vehicle->geometry_sha256;
    }
    if (panels) source.panels = std::to_string(nt) + "x" + std::to_string(nx);
    const auto snapshot = store.run_snapshot(run.id);
    if (!snapshot) continue;
    std::vector<db::PointRecord> stored;
    for (const auto& rp : snapshot->points) stored.push_back(rp.point);
    for (const ZeroPair& pair : zero_pairs(stored)) {
      ExportZeroDrift z;
      z.zero_reading = pair.opening.number;
      if (auto d = stored_drift(pair, nullptr, rig_defaults::kZeroDriftWarning)) {
        z.closing_zero_reading = pair.closing->number;
        z.seconds = d->seconds;
        z.drift_v = d->volts;
        z.signal_v = d->signal_volts;
      }
      source.zero_drift.push_back(z);
    }
    bool any = false;
    for (const auto& rp : snapshot->points) {
      if (rp.point.kind != db::PointKind::Measurement || !rp.reduction) continue;
      any = true;
      const auto& p = rp.point;
      const auto& red = *rp.reduction;
      ExportRow row;
      row.run = run.id;
      row.point = p.number;
      row.point_id = p.id;
      row.vehicle = source.vehicle;
      row.pitch_deg = p.pitch_rad * 180.0 / M_PI;
      row.gap_over_d = p.gap_over_d;
      row.speed_mps = red.speed_mps;
      row.cs = red.cs;
      row.u_cs = red.u_cs;
      row.cm = red.cm;
      row.u_cm = red.u_cm;
      row.cx = red.cx;
      row.u_cx = red.u_cx;
      row.cy = red.cy;
      row.u_cy = red.u_cy;
      row.cz = red.cz;
      row.u_cz = red.u_cz;
      row.calibration = red.calibration_id;
      row.fits = red.fit_ids;
      row.run_status = source.status;
      row.quality = std::string(db::to_string(db::reduction_quality(rp, snapshot->points)));
      row.panels = source.panels;
      row.budget = red.budget;
      if (vehicle && nt > 0) {
        db::PredictionKey key{vehicle->geometry_sha256, nt, nx, p.gap_over_d, p.pitch_rad, ""};
        if (auto pred = store.find_prediction(key)) {
          row.cs_pred = pred->cs;
          row.cm_pred = pred->cm;
          if (std::isfinite(pred->cs_error)) row.cs_pred_error = pred->cs_error;
          if (std::isfinite(pred->cm_error)) row.cm_pred_error = pred->cm_error;
        }
      }
      if (const auto id = red.calibration_id)
        add_once(source.calibrations, *id, [&]() -> std::optional<std::string> {
          if (auto c = store.calibration(*id)) return c->name;
          return std::nullopt;
        });
      for (db::Id f : red.fit_ids)
        add_once(source.fits, f, [&]() -> std::optional<std::string> {
          if (auto fit = store.fit(f)) return std::string(db::to_string(fit->kind));
          return std::nullopt;
        });
      table.rows.push_back(std::move(row));
    }
    if (any) table.runs.push_back(std::move(source));
  }
  return table;
}

std::vector<ExportRow> export_rows(const std::filesystem::path& notebook,
                                   std::optional<db::Id> run) {
  return export_table(notebook, run).rows;
}

namespace {

using Cell = std::variant<std::monostate, double, long long, std::string>;

// One column of the table: its name, unit and meaning (for the sidecar) and its cell. The CSV,
// the sidecar and the JSON are all written from this one list.
struct Column {
  std::string name;
  std::string unit;
  std::string meaning;
  std::function<Cell(const ExportRow&)> cell;
};

Cell maybe(const std::optional<double>& v) { return v ? Cell(*v) : Cell(); }
// An unknown value (a clipped point's uncertainty is NaN) is an empty cell, never "nan".
Cell known(double v) { return std::isfinite(v) ? Cell(v) : Cell(); }

std::vector<Column> columns(const units::LabUnits& lab) {
  const units::Unit& unit = lab.speed;
  std::string speed = "speed_" + unit.name;
  for (char& c : speed)
    if (c == '/') c = '_';
  const std::string u_note = "standard uncertainty (k = 1) of ";
  auto coefficient = [&](const char* name, const char* meaning, double ExportRow::*value,
                         double ExportRow::*u) {
    return std::vector<Column>{
        {name, "1", meaning, [value](const ExportRow& r) { return Cell(r.*value); }},
        {std::string("u_") + name, "1",
         u_note + name + "; the plots draw ±2u; empty for a clipped point",
         [u](const ExportRow& r) { return known(r.*u); }}};
  };
  std::vector<Column> out = {
      {"run", "", "the run's id in the database", [](const ExportRow& r) { return Cell(r.run); }},
      {"point", "", "the point's number among the run's measurements (as db points shows it)",
       [](const ExportRow& r) { return Cell(static_cast<long long>(r.point)); }},
      {"vehicle", "", "the vehicle's name", [](const ExportRow& r) { return Cell(r.vehicle); }},
      {"pitch_deg", "degree", "pitch angle, > 0 turns the bow away from the wall",
       [](const ExportRow& r) { return Cell(r.pitch_deg); }},
      {"gap_over_d", "1", "smallest gap to the wall / maximum diameter",
       [](const ExportRow& r) { return Cell(r.gap_over_d); }},
      {speed, unit.name, "tunnel speed U used for the coefficients",
       [unit](const ExportRow& r) { return Cell(unit.from_si(r.speed_mps)); }},
  };
  for (auto&& c : {coefficient("Cs", "suction force towards the wall / (q S), q = rho U^2/2",
                               &ExportRow::cs, &ExportRow::u_cs),
                   coefficient("Cm", "pitch moment My / (q S L) about the pivot, > 0 bow away",
                               &ExportRow::cm, &ExportRow::u_cm),
                   coefficient("Cx", "axial force Fx / (q S)", &ExportRow::cx, &ExportRow::u_cx),
                   coefficient("Cy", "side force Fy / (q S)", &ExportRow::cy, &ExportRow::u_cy),
                   coefficient("Cz", "normal force Fz / (q S)", &ExportRow::cz, &ExportRow::u_cz)})
    out.insert(out.end(), c.begin(), c.end());
  const std::vector<Column> rest = {
      {"Cs_pred", "1", "potential-flow (BIEM) prediction of Cs at this gap/D and pitch",
       [](const ExportRow& r) { return maybe(r.cs_pred); }},
      {"Cs_pred_error", "1", "the prediction's discretization error estimate, in Cs",
       [](const ExportRow& r) { return maybe(r.cs_pred_error); }},
      {"Cm_pred", "1", "potential-flow (BIEM) prediction of Cm",
       [](const ExportRow& r) { return maybe(r.cm_pred); }},
      {"Cm_pred_error", "1", "the prediction's discretization error estimate, in Cm",
       [](const ExportRow& r) { return maybe(r.cm_pred_error); }},
      {"panels", "", "the prediction's mesh, panels around x along",
       [](const ExportRow& r) { return Cell(r.panels); }},
      {"calibration", "", "the calibration's id in the database",
       [](const ExportRow& r) {
         return r.calibration ? Cell(static_cast<long long>(*r.calibration)) : Cell();
       }},
      {"run_status", "", "complete, aborted or open (an open run may still grow)",
       [](const ExportRow& r) { return Cell(r.run_status); }},
      {"quality", "",
       "ok, or clipped: samples at an end of the converter's scale (a load cell out of range); "
       "a clipped point has no uncertainty and is not valid data",
       [](const ExportRow& r) { return Cell(r.quality); }},
  };
  out.insert(out.end(), rest.begin(), rest.end());
  return out;
}

std::string csv_text(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return format_round_trip(*d);
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  if (const auto* s = std::get_if<std::string>(&c)) {
    if (s->find_first_of(",\"\n") == std::string::npos) return *s;
    std::string quoted = "\"";
    for (char ch : *s) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return quoted + '"';
  }
  return "";
}

nlohmann::json json_value(const Cell& c) {
  if (const auto* d = std::get_if<double>(&c)) return *d;
  if (const auto* i = std::get_if<long long>(&c)) return *i;
  if (const auto* s = std::get_if<std::string>(&c)) return *s;
  return nullptr;
}

nlohmann::json sidecar(const ExportTable& table, const units::LabUnits& lab) {
  nlohmann::json j;
  nlohmann::json cols = nlohmann::json::array();
  for (const auto& c : columns(lab))
    cols.push_back({{"name", c.name}, {"unit", c.unit}, {"meaning", c.meaning}});
  j["columns"] = cols;
  // The units chosen for this export (the rig file's or the command's); the notebook is SI.
  j["units"] = {{"speed", lab.speed.name},
                {"force", lab.force.name},
                {"moment", lab.moment.name},
                {"length", lab.length.name}};
  nlohmann::json runs = nlohmann::json::array();
  auto pairs = [](const std::vector<std::pair<db::Id, std::string>>& list, const char* what) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& [id, name] : list) a.push_back({{"id", id}, {what, name}});
    return a;
  };
  auto six = [](const Load6& v) { return std::vector<double>(v.data(), v.data() + 6); };
  for (const auto& r : table.runs) {
    nlohmann::json zeros = nlohmann::json::array();
    for (const auto& z : r.zero_drift) {
      nlohmann::json e = {{"zero_reading", z.zero_reading}};
      if (z.closing_zero_reading) {
        e["closing_zero_reading"] = *z.closing_zero_reading;
        e["seconds"] = z.seconds;
        e["drift_v"] = six(z.drift_v);
        e["largest_signal_v"] = six(z.signal_v);
      } else {
        e["closing_zero_reading"] = nullptr;  // stopped before it: the drift is not measured
      }
      zeros.push_back(e);
    }
    runs.push_back({{"run", r.run},
                    {"status", r.status},
                    {"started_utc", r.started_utc},
                    {"finished_utc", r.finished_utc},
                    {"vehicle", r.vehicle},
                    {"vehicle_sha256", r.vehicle_sha256},
                    {"prediction_panels", r.panels},
                    {"calibrations", pairs(r.calibrations, "name")},
                    {"correction_fits", pairs(r.fits, "kind")},
                    {"zero_drift", zeros}});
  }
  j["provenance"] = {{"database", table.database},
                     {"program", std::string("tunnellab ") + kVersion},
                     {"exported_utc", db::utc_now_iso8601()},
                     {"runs", runs}};
  return j;
}

}  // namespace

void write_csv(const ExportTable& table, const units::LabUnits& lab, std::ostream& out) {
  const auto cols = columns(lab);
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i].name;
  out << '\n';
  for (const auto& r : table.rows) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      out << (i ? "," : "") << csv_text(cols[i].cell(r));
    out << '\n';
  }
}

void write_csv_sidecar(const ExportTable& table, const units::LabUnits& lab, std::ostream& out) {
  out << sidecar(table, lab).dump(2) << '\n';
}

void write_json(const ExportTable& table, const units::LabUnits& lab, std::ostream& out) {
  nlohmann::json j = sidecar(table, lab);
  const auto cols = columns(lab);
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : table.rows) {
    nlohmann::json row;
    for (const auto& c : cols) row[c.name] = json_value(c.cell(r));
    list.push_back(std::move(row));
  }
  j["rows"] = list;
  out << j.dump(2) << '\n';
}

void write_budget_csv(const ExportTable& table, std::ostream& out) {
  out << "run,point,source,u,unit,distribution,u_Cs,u_Cx,u_Cy,u_Cz,u_Cm,share_Cs,share_Cm,"
         "what\n";
  auto share = [](double part, double total) {
    return total > 0 ? part * part / (total * total) : 0.0;
  };
  for (const auto& r : table.rows)
    for (const auto& b : r.budget) {
      out << r.run << ',' << r.point << ',' << csv_text(b.source) << ',' << csv_text(b.u) << ','
          << csv_text(b.unit) << ',' << csv_text(b.distribution);
      for (double v : {b.u_cs, b.u_cx, b.u_cy, b.u_cz, b.u_cm, share(b.u_cs, r.u_cs),
                       share(b.u_cm, r.u_cm)})
        out << ',' << csv_text(v);
      out << ',' << csv_text(b.description) << '\n';
    }
}

}  // namespace tl::session
