// tunnellab record: run a session script (calibration, tare or measurement) and store it.
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/progress_bar.hpp"
#include "app/unit_options.hpp"
#include "calibration/report_text.hpp"
#include "common/number_format.hpp"
#include "session/rig.hpp"
#include "session/script.hpp"
#include "session/run_session.hpp"
#include "app/stop_on_signal.hpp"

namespace {

struct RecordOptions {
  std::string script;
  std::string db;
  std::string device;
  long long seed = -1;
  bool quiet = false;
  tl::app::UnitArgs units;
};

void print_point(const tl::session::PointReport& r, const tl::units::Unit& unit) {
  using tl::format_fixed;
  using tl::format_pm;
  std::string line = "[" + std::to_string(r.index) + "/" + std::to_string(r.total) + "] ";
  if (r.kind == "measurement") {
    line += "gap/D " + format_fixed(r.gap_over_d, 3) + "  pitch " + format_fixed(r.pitch_deg, 1) +
            " deg  U " + tl::format_in(r.speed_mps, unit);
    if (r.clipped)
      line += "  Cs " + format_fixed(r.cs, 4) + "  Cm " + format_fixed(r.cm, 4) +
              "  CLIPPED (load cell out of range: not valid data, no uncertainty)";
    else
      line += "  Cs " + format_pm(r.cs, r.u_cs, 4) + "  Cm " + format_pm(r.cm, r.u_cm, 4);
    if (r.cs_pred)
      line += "  (predicted Cs " + format_fixed(*r.cs_pred, 4) + ", Cm " +
              format_fixed(*r.cm_pred, 4) + ")";
  } else if (r.kind == "tare") {
    line += "U " + tl::format_in(r.speed_mps, unit) + "  " + r.label;
  } else {
    line += r.label;
  }
  std::cout << line << std::endl;
}

// The operator at the terminal: news, the progress bar, the point lines (speeds in the script's
// unit, known once it has been read) and the prompts.
class Terminal {
 public:
  explicit Terminal(bool quiet) : quiet_(quiet) {}

  void started(const tl::session::SessionStart& s) {
    std::cout << "device: " << s.device << "\n";
    speed_unit_ = s.header.rig.units.speed;
  }

  tl::session::Observer observer() {
    using namespace tl;
    session::Observer obs;
    obs.message = [this](const std::string& s) {
      bar_.clear();
      if (!quiet_) std::cout << s << std::endl;
    };
    obs.progress = [this](const daq::Progress& p) {
      bar_.show(p.scans_done, p.scans_total,
                "point " + std::to_string(point_index_ + 1) + ": " +
                    std::to_string(p.scans_done) + "/" + std::to_string(p.scans_total) + " scans");
    };
    obs.point_done = [this](const session::PointReport& r) {
      bar_.clear();
      point_index_ = static_cast<std::size_t>(r.index);
      print_point(r, speed_unit_);
    };
    obs.prompt = [this](const std::string& what) {
      bar_.clear();
      std::cout << ">> " << what << "; press Enter when done (q to stop): " << std::flush;
      std::string line;
      if (!std::getline(std::cin, line)) return false;
      return line != "q" && line != "Q";
    };
    obs.ask_number = [this](const std::string& what) { return ask_number(what); };
    return obs;
  }

  void clear() { bar_.clear(); }

 private:
  std::optional<double> ask_number(const std::string& what) {
    for (;;) {
      bar_.clear();
      std::cout << ">> " << what << " (q to stop): " << std::flush;
      std::string line;
      if (!std::getline(std::cin, line) || line == "q" || line == "Q") return std::nullopt;
      try {
        std::size_t used = 0;
        const double v = std::stod(line, &used);
        if (used == line.size() && std::isfinite(v)) return v;
      } catch (const std::exception&) {
      }
      std::cout << "   '" << line << "' is not a number; try again\n";
    }
  }

  bool quiet_;
  tl::app::ProgressBar bar_;
  tl::units::Unit speed_unit_ = tl::units::LabUnits{}.speed;
  std::size_t point_index_ = 0;
};

void run_record(const RecordOptions& o) {
  using namespace tl;
  session::SessionRequest request;
  request.script = o.script;
  request.database = o.db;
  request.device = o.device;
  if (o.seed >= 0) request.seed = static_cast<std::uint64_t>(o.seed);
  request.units = o.units.units;

  Terminal terminal(o.quiet);
  app::StopOnSignal stop_signals;  // not "signals": a Qt keyword macro
  const session::SessionResult result =
      session::run_session(request, terminal.observer(), stop_signals.token(),
                           [&](const session::SessionStart& s) { terminal.started(s); });
  if (result.calibration) std::cout << calibration::summary_text(*result.calibration);
  terminal.clear();
  std::cout << result.outcome.summary << std::endl;
  if (!result.outcome.complete) throw CLI::RuntimeError(3);
}

void add_record_command(CLI::App& top) {
  auto o = std::make_shared<RecordOptions>();
  auto* cmd = top.add_subcommand(
      "record", "Run a session script: a calibration, a tare run or a measurement run");
  cmd->add_option("SCRIPT", o->script, "the session script (TOML); see examples/sessions/")
      ->type_name("")
      ->required();
  cmd->add_option("--db", o->db, "the database to store into (created when missing)")
      ->type_name("FILE")
      ->required();
  cmd->add_option("--device", o->device,
                  "mock or /dev/comediN (overrides the script's [session] device)")
      ->type_name("DEVICE");
  cmd->add_option("--seed", o->seed, "the mock tunnel's random seed (overrides [rig.mock] seed)")
      ->type_name("N");
  cmd->add_flag("--quiet", o->quiet, "only the per-point lines and the summary");
  using tl::units::Quantity;
  tl::app::add_unit_options(
      *cmd, o->units, {Quantity::Speed, Quantity::Force, Quantity::Moment, Quantity::Length},
      false);
  using tl::app::Exit;
  tl::app::set_help(
      *cmd,
      {"A script's [session] kind is calibration (the zero reading and the load cases), tare "
       "(the window deflection against speed) or run (a gap and pitch sweep, reduced with the "
       "latest calibration and tare). Every point is committed as it is taken; Ctrl-C stops "
       "after discarding the point in progress. docs/sessions.md describes the scripts. " +
           tl::app::units_note(false),
       {{"tunnellab record examples/sessions/calibration.toml --db lab.tldb",
         "calibrate the dynamometer (27 load cases, Table 5.2) on the mock tunnel"},
        {"tunnellab record examples/sessions/tare.toml --db lab.tldb --speed-unit m/s",
         "the window-deflection tare, tunnel speed 0 to 30 ft/s, its messages in m/s"},
        {"tunnellab record examples/sessions/gap-sweep.toml --db lab.tldb",
         "the CSDL model at seven gaps and three pitches, beside its prediction"}},
       {Exit::Ok, Exit::Failure, Exit::BadInput, Exit::SessionStopped}});
  cmd->callback([o] { run_record(*o); });
}

}  // namespace

TL_REGISTER_COMMAND(60, add_record_command);
