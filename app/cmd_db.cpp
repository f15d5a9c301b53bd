// tunnellab db init|check|runs|points: create, verify and list a TunnelLab database.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <string>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/unit_options.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "db/database.hpp"
#include "db/reader.hpp"
#include "db/recorder.hpp"
#include "session/zero_drift.hpp"

namespace {

namespace db = tl::db;

std::string format(const char* fmt, auto... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// A number for a table: "-" for an unknown (NaN) value.
std::string number(double value, int decimals) {
  return std::isnan(value) ? std::string("-") : tl::format_fixed(value, decimals);
}

std::string shorten(const std::string& text, std::size_t width) {
  std::string one_line = text.substr(0, text.find('\n'));
  if (one_line.size() <= width && one_line.size() == text.size()) return one_line;
  return one_line.substr(0, width > 3 ? width - 3 : width) + "...";
}

void init(const std::string& file) {
  const bool existed = std::filesystem::exists(file);
  int before = 0;
  if (existed) {
    db::OpenOptions look;
    look.mode = db::OpenMode::ReadOnly;
    before = db::Database(file, look).schema_version();
  }
  db::OpenOptions options;
  options.mode = db::OpenMode::CreateOrOpen;
  db::Database database(file, options);
  const int now = database.schema_version();
  if (!existed)
    std::cout << "created " << file << " (TunnelLab database, schema version " << now << ")\n";
  else if (before < now)
    std::cout << file << ": migrated from schema version " << before << " to " << now << '\n';
  else
    std::cout << file << ": already a TunnelLab database at schema version " << now
              << "; nothing to do\n";
}

void check(const std::string& file) {
  db::OpenOptions options;
  options.mode = db::OpenMode::ReadOnly;  // a check never changes the file
  db::Database database(file, options);
  const auto report = database.check();
  const int current = db::current_schema_version();
  std::cout << file << '\n';
  std::cout << "  schema version   " << report.schema_version
            << (report.schema_version == current
                    ? " (current)"
                    : " (older than this program's " + std::to_string(current) +
                          "; `tunnellab db init --db FILE` migrates it)")
            << '\n';
  std::cout << "  integrity        " << (report.integrity == "ok" ? "ok" : "PROBLEMS") << '\n';
  if (report.integrity != "ok") std::cout << report.integrity << '\n';
  std::cout << "  foreign keys     " << (report.foreign_key_problems.empty() ? "ok" : "PROBLEMS")
            << '\n';
  for (const auto& p : report.foreign_key_problems) std::cout << "    " << p << '\n';
  std::cout << "  checksums        " << (report.checksum_problems.empty() ? "ok" : "PROBLEMS")
            << '\n';
  for (const auto& p : report.checksum_problems) std::cout << "    " << p << '\n';
  if (!report.ok()) throw tl::StorageError(file + ": the check found problems (listed above)");
}

// A run's status as a person needs it: an open run is told apart from one whose recorder died.
std::string status_text(const db::RunRecord& run) {
  if (run.status != db::RunStatus::Open) return std::string(db::to_string(run.status));
  switch (db::recorder_state(run.recorder)) {
    case db::RecorderState::Alive:
      return "open (recording)";
    case db::RecorderState::Gone:
      return "stopped (recorder gone)";
    case db::RecorderState::ElsewhereOrUnknown:
      break;
  }
  const std::string host = db::recorder_host(run.recorder);
  return host.empty() ? "open" : "open (on " + host + ")";
}

void runs(const std::string& file) {
  db::Reader reader(file);
  const auto summaries = reader.run_summaries();
  if (summaries.empty()) {
    std::cout << file << ": no runs yet\n";
    return;
  }
  std::cout << format("%5s  %-24s  %-23s  %-16s  %-24s  %7s  %-14s  %s\n", "run", "started (UTC)",
                      "status", "vehicle", "calibration", "points", "operator", "notes");
  bool partial = false;
  for (const auto& s : summaries) {
    // A calibration or tare session has readings, not reduced points: its count is what it took.
    const bool session = s.run.kind != db::RunKind::Measurement;
    partial = partial || (!session && s.reduced_points != s.points);
    const std::string points =
        session ? format("%d %s", s.points, s.run.kind == db::RunKind::Tare ? "speeds" : "cases")
        : s.reduced_points == s.points ? std::to_string(s.points)
                                       : format("%d/%d", s.reduced_points, s.points);
    std::cout << format(
        "%5lld  %-24s  %-23s  %-16s  %-24s  %7s  %-14s  %s\n", static_cast<long long>(s.run.id),
        s.run.started_utc.c_str(), status_text(s.run).c_str(),
        shorten(s.run.kind == db::RunKind::Measurement
                    ? s.vehicle_name
                    : "(" + std::string(db::to_string(s.run.kind)) + ")",
                16)
            .c_str(),
        (s.calibration_name.empty()
             ? std::string("-")
             : format("%lld %s", static_cast<long long>(*s.run.calibration_id),
                      shorten(s.calibration_name, 20).c_str()))
            .c_str(),
        points.c_str(), shorten(s.run.operator_name, 14).c_str(), shorten(s.run.notes, 40).c_str());
  }
  if (partial)
    std::cout << "(points shown as reduced/measured: some measurement points have no reduction)\n";
}

void points(const std::string& file, long long run_id, const tl::units::LabUnits& lab) {
  db::Reader reader(file);
  const auto snapshot = reader.run_snapshot(run_id);
  if (!snapshot)
    throw tl::db::no_such(tl::db::RecordKind::Run, run_id, file,
                          reader.ids(tl::db::RecordKind::Run), "--run");
  const auto& run = snapshot->run;
  // "points" counts what `db runs` counts: the measurements; the other kinds are named.
  std::map<db::PointKind, int> by_kind;
  for (const auto& rp : snapshot->points) ++by_kind[rp.point.kind];
  std::string counts;
  if (run.kind == db::RunKind::Measurement)
    counts = std::to_string(by_kind[db::PointKind::Measurement]) + " points";
  for (const auto& [kind, n] : by_kind) {
    if (kind == db::PointKind::Measurement) continue;
    if (!counts.empty()) counts += ", ";
    const char* what = kind == db::PointKind::Zero   ? "zero reading"
                       : kind == db::PointKind::Tare ? "tare point"
                                                     : "calibration case";
    counts += format("%d %s%s", n, what, n == 1 ? "" : "s");
  }
  std::cout << "run " << run.id << "  " << status_text(run) << "  started " << run.started_utc
            << "  " << counts << "\n";
  // Speeds and heights in the lab's units, named in the header; the notebook keeps SI.
  const std::string speed_head = "U [" + lab.speed.name + "]";
  const std::string height_head = "height [" + lab.length.name + "]";
  std::cout << format("%5s  %-16s  %8s  %7s  %11s  %7s  %9s  %9s  %9s  %9s  %5s  %8s  %s\n",
                      "point", "kind", speed_head.c_str(), "rpm", height_head.c_str(), "pitch°",
                      "gap/D", "Cs", "u(Cs)", "Cm", "cal", "sequence", "acquired (UTC)");
  for (const auto& rp : snapshot->points) {
    const auto& p = rp.point;
    const auto& r = rp.reduction;
    const double nan = std::nan("");
    std::cout << format(
        "%5d  %-16s  %8s  %7s  %11s  %7s  %9s  %9s  %9s  %9s  %5s  %8d  %s\n", p.number,
        (p.closes_zero_id ? std::string("zero (closing)") : std::string(db::to_string(p.kind)))
            .c_str(),
        number(lab.speed.from_si(p.speed_mps), 4).c_str(), number(p.rpm, 0).c_str(),
        number(lab.length.from_si(p.height_m), 4).c_str(),
        number(p.pitch_rad * 180 / std::numbers::pi, 2).c_str(),
        number(p.gap_over_d, 4).c_str(), number(r ? r->cs : nan, 5).c_str(),
        number(r ? r->u_cs : nan, 5).c_str(), number(r ? r->cm : nan, 5).c_str(),
        (r && r->calibration_id ? std::to_string(*r->calibration_id) : std::string("-")).c_str(),
        p.sequence, p.acquired_utc.c_str());
  }
  // Each zero reading's drift, measured by its closing reading, through the run's calibration
  // (a calibration session has none: its weights are hung relative to its one zero reading).
  if (run.kind == db::RunKind::Calibration) return;
  std::vector<db::PointRecord> stored;
  for (const auto& rp : snapshot->points) stored.push_back(rp.point);
  const auto calibration =
      run.calibration_id ? reader.calibration(*run.calibration_id) : std::nullopt;
  for (const auto& line :
       tl::session::drift_lines(stored, calibration ? &calibration->matrix : nullptr, lab))
    std::cout << line << "\n";
}

void add_db_command(CLI::App& top) {
  auto* cmd = top.add_subcommand("db", "Create, check and list a TunnelLab database (SQLite).");
  cmd->require_subcommand(1, 1);
  static std::string file;
  static long long run_id = 0;
  auto add_file = [](CLI::App* sub) {
    sub->add_option("--db", file, "the database file (e.g. lab.tldb)")->type_name("FILE")->required();
  };
  auto* init_cmd = cmd->add_subcommand(
      "init", "Create a new database, or bring an existing one up to the current schema");
  add_file(init_cmd);
  init_cmd->callback([] { init(file); });
  auto* check_cmd = cmd->add_subcommand(
      "check", "Verify integrity, foreign keys, schema version and stored checksums (read-only)");
  add_file(check_cmd);
  check_cmd->callback([] { check(file); });
  auto* runs_cmd = cmd->add_subcommand("runs", "List the runs");
  add_file(runs_cmd);
  runs_cmd->callback([] { runs(file); });
  auto* points_cmd = cmd->add_subcommand("points", "List the points of one run");
  add_file(points_cmd);
  points_cmd->add_option("--run", run_id, "the run (see 'tunnellab db runs')")
      ->type_name("ID")
      ->required();
  static tl::app::UnitArgs point_units;
  tl::app::add_unit_options(*points_cmd, point_units,
                            {tl::units::Quantity::Speed, tl::units::Quantity::Length});
  points_cmd->callback([] { points(file, run_id, point_units.resolve()); });

  using tl::app::Exit;
  const std::vector<Exit> exits = {Exit::Ok, Exit::Failure, Exit::BadInput};
  tl::app::set_help(*cmd, {"'tunnellab help db COMMAND' gives one command's options.",
                           {{"tunnellab db runs --db lab.tldb", "every run, its status and points"},
                            {"tunnellab db check --db lab.tldb", "verify the file, read-only"}},
                           exits});
  tl::app::set_help(*init_cmd, {"An existing database is migrated forward in one transaction "
                                "per schema version; nothing stored changes.",
                                {{"tunnellab db init --db lab.tldb", "a new, empty database"}},
                                exits});
  tl::app::set_help(*check_cmd,
                    {"Opens the file read-only: safe on an archived copy or a read-only share.",
                     {{"tunnellab db check --db lab.tldb", "integrity, keys and checksums"}},
                     exits});
  tl::app::set_help(*runs_cmd, {"",
                                {{"tunnellab db runs --db lab.tldb",
                                  "each run's status (complete, aborted, open, recorder gone)"}},
                                exits});
  tl::app::set_help(*points_cmd, {"Speeds and heights are shown in the units their column "
                                  "names. " + tl::app::units_note(true),
                                  {{"tunnellab db points --db lab.tldb --run 3",
                                    "run 3's points with their reduced Cs and Cm"},
                                   {"tunnellab db points --db lab.tldb --run 3 --rig "
                                    "examples/rig.toml --speed-unit m/s",
                                    "the same in the rig file's units, speeds in m/s"}},
                                  exits});
}

}  // namespace

TL_REGISTER_COMMAND(50, add_db_command);
