// tunnellab export: the coefficient table of one run or all runs, as CSV or JSON.
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/unit_options.hpp"
#include "session/export_table.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "db/database.hpp"

namespace {

struct ExportOptions {
  std::string db;
  long long run = 0;
  std::string csv, json, budget;
  tl::app::UnitArgs units;
};

// Whole or not at all, never over a device or a link (common/atomic_file.hpp).
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream text;
  write(text);
  tl::write_file_atomically(path, text.str());
}

// A tired user types `--csv lab.db`: an export never replaces the notebook, nor any other
// SQLite database, and never writes over the file it reads.
void refuse_to_overwrite_a_database(const std::string& out, const std::string& db,
                                    const char* option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(out, ec)) return;
  if (fs::equivalent(out, db, ec))
    throw tl::InputError("", 0, option,
                         out + " is the database being exported; give the table another name");
  if (tl::db::has_sqlite_header(out))
    throw tl::InputError("", 0, option,
                         out +
                             " is an SQLite database; an export will not replace it (give "
                             "the table another name, or remove that file first)");
}

// run1.csv -> run1.meta.json
std::string sidecar_name(const std::string& csv) {
  return std::filesystem::path(csv).replace_extension(".meta.json").string();
}

void run_export(const ExportOptions& o) {
  using namespace tl;
  if (!o.csv.empty()) refuse_to_overwrite_a_database(o.csv, o.db, "--csv");
  if (!o.csv.empty()) refuse_to_overwrite_a_database(sidecar_name(o.csv), o.db, "--csv");
  if (!o.json.empty()) refuse_to_overwrite_a_database(o.json, o.db, "--json");
  if (!o.budget.empty()) refuse_to_overwrite_a_database(o.budget, o.db, "--budget");
  if (!o.budget.empty() && (o.budget == o.csv || o.budget == o.json))
    throw InputError("", 0, "--budget", "is the same file as another output; give it its own name");
  if (!o.csv.empty() && o.csv == o.json)
    throw InputError("", 0, "--json", "is the same file as --csv; give each its own name");
  const units::LabUnits unit = o.units.resolve();
  const auto table =
      session::export_table(o.db, o.run > 0 ? std::optional<db::Id>(o.run) : std::nullopt);
  if (table.rows.empty())
    throw InputError(o.db, 0, o.run > 0 ? "--run" : "", "no measured points to export");
  std::vector<std::string> written;
  if (!o.csv.empty()) {
    write_atomically(o.csv, [&](std::ostream& s) { session::write_csv(table, unit, s); });
    // What the CSV's cells cannot say (units, u's coverage factor, provenance) goes beside it.
    const std::string meta = sidecar_name(o.csv);
    write_atomically(meta, [&](std::ostream& s) { session::write_csv_sidecar(table, unit, s); });
    written = {o.csv, meta};
  }
  if (!o.json.empty()) {
    write_atomically(o.json, [&](std::ostream& s) { session::write_json(table, unit, s); });
    written.push_back(o.json);
  }
  if (!o.budget.empty()) {
    write_atomically(o.budget, [&](std::ostream& s) { session::write_budget_csv(table, s); });
    written.push_back(o.budget);
  }
  if (written.empty()) {
    session::write_csv(table, unit, std::cout);
    return;
  }
  std::string list;
  for (const auto& w : written) list += (list.empty() ? "" : ", ") + w;
  std::cerr << "exported " << table.rows.size() << " points to " << list << "\n";
}

void add_export_command(CLI::App& top) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = top.add_subcommand(
      "export", "Export the coefficient table (measured beside predicted) as CSV or JSON");
  cmd->add_option("--db", o->db, "the database (opened read-only)")->type_name("FILE")->required();
  cmd->add_option("--run", o->run, "one run (default: every run)")->type_name("ID");
  cmd->add_option("--csv", o->csv,
                  "write CSV here, and its units and provenance beside it as NAME.meta.json "
                  "(default: CSV on standard output)")
      ->type_name("FILE");
  cmd->add_option("--json", o->json, "write JSON here: the rows, their units and provenance")
      ->type_name("FILE");
  cmd->add_option("--budget", o->budget,
                  "write each point's uncertainty budget here (CSV: one row per point and "
                  "source; u is a standard uncertainty, k = 1)")
      ->type_name("FILE");
  tl::app::add_unit_options(*cmd, o->units, {tl::units::Quantity::Speed});
  using tl::app::Exit;
  tl::app::set_help(
      *cmd, {"One row per measured point: its position, speed, the coefficients with u (the "
             "standard uncertainty, k = 1; the plots draw ±2u) and the prediction beside them "
             "with its discretization error and mesh. The speed column's name carries its unit "
             "(speed_ft_s), and NAME.meta.json states the units. " +
                 tl::app::units_note(true),
             {{"tunnellab export --db lab.tldb --run 3 --csv run3.csv",
               "run 3's table as CSV: the gap sweep (the calibration is run 1, the tare run 2)"},
              {"tunnellab export --db lab.tldb --run 3 --budget budget3.csv",
               "each point's uncertainty budget: every source's share of u(Cs) and u(Cm)"},
              {"tunnellab export --db lab.tldb --rig examples/rig.toml --speed-unit m/s",
               "every run in the rig file's units but speeds in m/s, on standard output"}},
             {Exit::Ok, Exit::Failure, Exit::BadInput}});
  cmd->callback([o] { run_export(*o); });
}

}  // namespace

TL_REGISTER_COMMAND(62, add_export_command);
