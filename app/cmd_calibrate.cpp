// tunnellab calibrate: fit the balance's calibration matrix from load cases and report on it.
#include <iostream>
#include <memory>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/unit_options.hpp"
#include "calibration/calibration_file.hpp"
#include "calibration/cases_csv.hpp"
#include "calibration/report_text.hpp"
#include "calibration/schedule.hpp"
#include "common/error.hpp"

namespace {

namespace cal = tl::calibration;

struct CalibrateOptions {
  std::string cases;
  std::string schedule;
  std::string out;
  bool json = false;
  tl::app::UnitArgs units;
};

void run_calibrate(const CalibrateOptions& o) {
  cal::LoadCases cases;
  // A file that states its units is read in them; one that does not, in the lab's.
  const cal::LoadUnits lab = cal::lab_load_units(o.units.resolve());
  cal::LoadUnits units;
  std::string source;
  if (!o.cases.empty()) {
    auto table = cal::read_cases_csv(o.cases, lab);
    cases = std::move(table.cases);
    units = table.units;
    source = o.cases;
  } else {
    const auto schedule = cal::load_schedule(o.schedule, lab);
    if (auto why = cal::applied_loads_refusal(cal::planned_cases(schedule)))
      throw tl::InputError(o.schedule, 0, "calibration refused", *why);
    if (!schedule.has_readings())
      throw tl::InputError(o.schedule, 0, "readings",
                           "the schedule carries no readings for some sequence; acquire them "
                           "(the calibration wizard) or give --cases FILE.csv");
    cases = cal::recorded_cases(schedule);
    units = schedule.units;
    source = o.schedule;
  }
  // Fitting refuses (InputError) before anything is written.
  const auto file = cal::make_calibration_file(std::move(cases), units, source);
  if (!o.out.empty()) cal::save_calibration(file, o.out);
  if (o.json) {
    auto j = cal::report_to_json(file.report, file.units);
    j["source"] = file.source;
    j["date"] = file.date;
    auto& names = j["case_names"] = nlohmann::json::array();
    for (const auto& c : file.cases) names.push_back(c.name);
    if (!o.out.empty()) j["written_to"] = o.out;
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << cal::report_text(file);
    if (!o.out.empty()) std::cout << "Written: " << o.out << '\n';
  }
}

void add_calibrate_command(CLI::App& top) {
  auto opts = std::make_shared<CalibrateOptions>();
  auto* cmd = top.add_subcommand(
      "calibrate", "Fit the dynamometer's calibration matrix C (f = C·l) from load cases");
  auto* cases = cmd->add_option("--cases", opts->cases,
                                "CSV: case,l1..l6,fx,fy,fz,mx,my,mz (volts; loads in the lab's "
                                "units unless a '# units: force=N length=m' line says otherwise)")
                   ->type_name("FILE");
  auto* schedule =
      cmd->add_option("--schedule", opts->schedule, "TOML schedule whose sequences carry readings")
          ->type_name("FILE");
  cases->excludes(schedule);
  cmd->add_flag("--json", opts->json, "print the report as JSON");
  cmd->add_option("--out", opts->out, "write the calibration file (JSON, with checksum) here")
      ->type_name("FILE");
  tl::app::add_unit_options(*cmd, opts->units,
                            {tl::units::Quantity::Force, tl::units::Quantity::Moment});
  using tl::app::Exit;
  tl::app::set_help(
      *cmd,
      {"Householder least squares, C = F·L⁺ (thesis §5.2); the report gives each case's residual "
       "and the condition number. A refused calibration (fewer than 6 cases, a component never "
       "loaded, a dead load cell, an absurd number) writes nothing and says why. A cases file "
       "or schedule that states its units ('# units:' or [units]) is read in them; one that "
       "does not, in the lab's force and moment units. " +
           tl::app::units_note(true),
       {{"tunnellab calibrate --cases examples/calibration/table-5.2-cases.csv",
         "the thesis's Table 5.2 load cases: the matrix and its residuals"},
        {"tunnellab calibrate --schedule examples/calibration/table-5.2.toml --out cal.json",
         "the same from a schedule, written as a checksummed calibration file"}},
       {Exit::Ok, Exit::Failure, Exit::BadInput}});
  cmd->callback([opts] {
    if (opts->cases.empty() && opts->schedule.empty())
      throw CLI::RequiredError("--cases FILE.csv (or --schedule FILE.toml)");
    run_calibrate(*opts);
  });
}

}  // namespace

TL_REGISTER_COMMAND(40, add_calibrate_command);
