// tunnellab record: run a session script (calibration, tare or measurement) and store it.
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/command.hpp"
#include "app/progress_bar.hpp"
#include "calibration/report_text.hpp"
#include "session/format.hpp"
#include "session/rig.hpp"
#include "session/script.hpp"
#include "session/session.hpp"
#include "app/stop_on_signal.hpp"
#include "daq/device_factory.hpp"
#include "db/store.hpp"

namespace {

struct RecordOptions {
  std::string script;
  std::string db;
  std::string device;
  long long seed = -1;
  bool quiet = false;
};

void print_point(const tl::session::PointReport& r, const tl::session::SpeedUnit& unit) {
  using tl::session::format_fixed;
  using tl::session::format_pm;
  std::string line = "[" + std::to_string(r.index) + "/" + std::to_string(r.total) + "] ";
  if (r.kind == "measurement") {
    line += "gap/D " + format_fixed(r.gap_over_d, 3) + "  pitch " + format_fixed(r.pitch_deg, 1) +
            " deg  U " + tl::session::format_speed(r.speed_mps, unit) + "  Cs " +
            format_pm(r.cs, r.u_cs) + "  Cm " + format_pm(r.cm, r.u_cm);
    if (r.cs_pred)
      line += "  (predicted Cs " + format_fixed(*r.cs_pred, 4) + ", Cm " +
              format_fixed(*r.cm_pred, 4) + ")";
  } else if (r.kind == "tare") {
    line += "U " + tl::session::format_speed(r.speed_mps, unit) + "  " + r.label;
  } else {
    line += r.label;
  }
  std::cout << line << std::endl;
}

// True when the store holds no calibration, fit or run: a new database a refused session made.
bool holds_no_session(tl::db::Store& store) {
  using tl::db::FitKind;
  if (!store.runs().empty() || !store.calibrations().empty()) return false;
  for (FitKind k : {FitKind::WindowDeflection, FitKind::TunnelSpeed, FitKind::Zero})
    if (store.latest_fit(k)) return false;
  return true;
}

void remove_database_files(const std::string& db) {
  std::error_code ec;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::filesystem::remove(db + suffix, ec);
}

void record_into(tl::db::Store& store, const RecordOptions& o, tl::session::SessionScript& script,
                 tl::daq::Device& device, tl::daq::MockTunnel* mock);

void run_record(const RecordOptions& o) {
  using namespace tl;
  session::SessionScript script = session::load_session_script(o.script);
  session::SessionHeader& h = script.header;
  if (!o.device.empty()) h.device = o.device;
  if (o.seed >= 0) h.mock.config.seed = static_cast<std::uint64_t>(o.seed);

  daq::DeviceOptions dev_opts;
  dev_opts.mock = session::consistent_mock_config(h.mock, h.rig);
  std::unique_ptr<daq::Device> device = daq::make_device(h.device, dev_opts);
  auto* mock = dynamic_cast<daq::MockTunnel*>(device.get());
  if (mock)
    std::cout << "device: mock tunnel (simulated data, seed " << h.mock.config.seed << ")\n";
  else
    std::cout << "device: " << h.device << "\n";

  // A session refused or stopped before it stored anything leaves no new database behind: a
  // typo at 2 a.m. must not litter the folder with empty notebooks.
  const bool created = !std::filesystem::exists(o.db);
  db::OpenOptions db_opts;
  db_opts.mode = db::OpenMode::CreateOrOpen;
  auto store = std::make_unique<db::Store>(o.db, db_opts);
  try {
    record_into(*store, o, script, *device, mock);
  } catch (...) {
    bool empty = false;
    try {
      empty = created && holds_no_session(*store);
    } catch (...) {
      // The store itself failed: keep the file, and report the first error, not this one.
    }
    if (empty) {
      store.reset();
      remove_database_files(o.db);
    }
    throw;
  }
}

void record_into(tl::db::Store& store, const RecordOptions& o, tl::session::SessionScript& script,
                 tl::daq::Device& device, tl::daq::MockTunnel* mock) {
  using namespace tl;
  session::SessionHeader& h = script.header;

  app::ProgressBar bar;
  session::Observer obs;
  std::size_t point_index = 0;
  obs.message = [&](const std::string& s) {
    bar.clear();
    if (!o.quiet) std::cout << s << std::endl;
  };
  obs.progress = [&](const daq::Progress& p) {
    bar.show(p.scans_done, p.scans_total,
             "point " + std::to_string(point_index + 1) + ": " + std::to_string(p.scans_done) +
                 "/" + std::to_string(p.scans_total) + " scans");
  };
  obs.point_done = [&](const session::PointReport& r) {
    bar.clear();
    point_index = static_cast<std::size_t>(r.index);
    print_point(r, h.rig.speed_unit);
  };
  obs.prompt = [&](const std::string& what) {
    bar.clear();
    std::cout << ">> " << what << "; press Enter when done (q to stop): " << std::flush;
    std::string line;
    if (!std::getline(std::cin, line)) return false;
    return line != "q" && line != "Q";
  };
  obs.ask_number = [&](const std::string& what) -> std::optional<double> {
    for (;;) {
      bar.clear();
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
  };

  app::StopOnSignal stop_signals;  // not "signals": a Qt keyword macro
  session::Session s({store, device, mock}, h, obs, stop_signals.token());
  session::Outcome out;
  if (auto* c = std::get_if<session::CalibrationScript>(&script.body)) {
    calibration::CalibrationFile file;
    out = s.calibrate(*c, &file);
    if (out.complete) std::cout << calibration::summary_text(file);
  } else if (auto* t = std::get_if<session::TareScript>(&script.body)) {
    out = s.tare(*t);
  } else {
    out = s.measure(std::get<session::RunScript>(script.body));
  }
  bar.clear();
  std::cout << out.summary << std::endl;
  if (!out.complete) throw CLI::RuntimeError(3);
}

void add_record_command(CLI::App& top) {
  auto o = std::make_shared<RecordOptions>();
  auto* cmd = top.add_subcommand(
      "record", "Run a session script: a calibration, a tare run or a measurement run");
  cmd->add_option("script", o->script, "the session script (TOML); see examples/sessions/")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--db", o->db, "the database to store into (created when missing)")->required();
  cmd->add_option("--device", o->device,
                  "mock or /dev/comediN (overrides the script's [session] device)");
  cmd->add_option("--seed", o->seed, "the mock tunnel's random seed (overrides [rig.mock] seed)");
  cmd->add_flag("--quiet", o->quiet, "only the per-point lines and the summary");
  cmd->footer(
      "Ctrl-C stops after discarding the point in progress; every stored point stays.\n"
      "Exit status 3: the session stopped before its last point.");
  cmd->callback([o] { run_record(*o); });
}

}  // namespace

TL_REGISTER_COMMAND(60, add_record_command);
