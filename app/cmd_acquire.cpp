// tunnellab acquire: one point from the mock tunnel or a Comedi board, as a table or as JSON.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/stop_on_signal.hpp"
#include "app/unit_options.hpp"
#include "common/error.hpp"
#include "common/load.hpp"
#include "common/number_format.hpp"
#include "daq/device_factory.hpp"

namespace {

struct AcquireArgs {
  std::string device = "mock";
  std::size_t samples = 500;
  double rate_hz = 100.0;
  std::string channels = "0-5";
  unsigned range = 0;
  std::string aref = "ground";
  bool json = false;
  bool raw = false;
  std::uint64_t seed = 1;
  double speed = 0.0;  // in the command's speed unit
  tl::app::UnitArgs units;
  bool realtime = false;
  std::vector<double> load;
  std::string calibration;
};

tl::daq::Aref parse_aref(const std::string& s) {
  if (s == "ground") return tl::daq::Aref::Ground;
  if (s == "common") return tl::daq::Aref::Common;
  if (s == "diff" || s == "differential") return tl::daq::Aref::Differential;
  if (s == "other") return tl::daq::Aref::Other;
  throw tl::InputError("", 0, "--aref", "expected ground, common, diff or other, got '" + s + "'");
}

void print_json(const tl::daq::Point& p, const tl::daq::DeviceInfo& info, bool raw) {
  nlohmann::json j;
  j["device"] = p.device;
  j["driver"] = info.driver;
  j["board"] = info.board;
  j["channels"] = p.channels;
  j["samples"] = p.scans;
  j["rate_hz"] = p.rate_hz;
  j["hardware_timed"] = p.hardware_timed;
  j["converter"] = p.converter;
  j["elapsed_s"] = p.elapsed_s;
  nlohmann::json ranges = nlohmann::json::array();
  for (const auto& r : p.ranges)
    ranges.push_back({{"min", r.min}, {"max", r.max}, {"unit", r.unit}});
  j["ranges"] = ranges;
  j["maxdata"] = p.maxdata;
  for (const auto& st : p.stats) {
    j["mean_v"].push_back(st.mean_v);
    j["std_v"].push_back(st.std_v);
    j["min_v"].push_back(st.min_v);
    j["max_v"].push_back(st.max_v);
    j["out_of_range"].push_back(st.out_of_range);
  }
  j["notes"] = p.notes;
  if (raw) {
    nlohmann::json scans = nlohmann::json::array();
    for (std::size_t s = 0; s < p.scans; ++s) {
      nlohmann::json scan = nlohmann::json::array();
      for (std::size_t k = 0; k < p.n_channels(); ++k) scan.push_back(p.raw_at(s, k));
      scans.push_back(std::move(scan));
    }
    j["raw"] = std::move(scans);
  }
  std::cout << j.dump(2) << '\n';
}

// What the mock was told, in the command's units: a person sees which units were read.
std::string mock_state_text(const AcquireArgs& a, const tl::units::LabUnits& lab) {
  std::string text = "mock tunnel: U " + tl::format_in(lab.speed.in_si(a.speed), lab.speed);
  if (!a.load.empty()) {
    text.append("; true load");
    for (std::size_t i = 0; i < 6; ++i) {
      const tl::units::Unit& u = lab.load_component(static_cast<int>(i));
      text.append(" ").append(tl::kLoadNames[i]).append(" ");
      text.append(tl::format_in(u.in_si(a.load[i]), u));
    }
  }
  return text;
}

void print_table(const tl::daq::Point& p, const tl::daq::DeviceInfo& info,
                 const std::string& mock_state) {
  std::printf("%s (%s, %s): %zu scans at %g Hz, %s, volts by %s\n", p.device.c_str(),
              info.driver.c_str(), info.board.c_str(), p.scans, p.rate_hz,
              p.hardware_timed ? "board-timed" : "software-timed", p.converter.c_str());
  if (!mock_state.empty()) std::printf("%s\n", mock_state.c_str());
  std::printf("%7s %12s %12s %12s %12s %13s\n", "channel", "mean V", "std V", "min V", "max V",
              "out of range");
  for (const auto& st : p.stats)
    std::printf("%7u %12.6f %12.6f %12.6f %12.6f %13zu\n", st.channel, st.mean_v, st.std_v,
                st.min_v, st.max_v, st.out_of_range);
  if (p.out_of_range() > 0)
    std::printf("warning: %zu samples at the end of the scale (saturated): choose a wider range\n",
                p.out_of_range());
  for (const auto& n : p.notes) std::printf("note: %s\n", n.c_str());
  std::size_t samples = 0;
  for (const auto& st : p.stats) samples += st.count;
  std::printf("%zu samples of %zu expected in %.3g s of wall time\n", samples,
              p.scans * p.stats.size(), p.elapsed_s);
}

// One point; Ctrl-C cancels it (the device is left idle) instead of killing the process
// mid-command, and the command exits 130, as a shell does.
tl::daq::Point acquire_point(tl::daq::Device& dev, const std::string& name, bool show_progress) {
  const tl::app::StopOnSignal stop("");  // the cancelled point says so itself
  tl::daq::ProgressCallback progress;
  if (show_progress)
    progress = [](const tl::daq::Progress& pr) {
      std::fprintf(stderr, "\r%zu/%zu scans", pr.scans_done, pr.scans_total);
      std::fflush(stderr);
    };
  try {
    tl::daq::Point p = dev.acquire(stop.token(), progress);
    if (show_progress) std::fprintf(stderr, "\r%*s\r", 40, "");
    return p;
  } catch (const tl::daq::AcquisitionError& e) {
    if (show_progress) std::fprintf(stderr, "\n");
    if (e.kind() != tl::daq::ErrorKind::Cancelled) throw;
    std::fprintf(stderr, "tunnellab: %s: point cancelled, nothing was recorded\n", name.c_str());
    throw CLI::RuntimeError(130);
  } catch (...) {
    if (show_progress) std::fprintf(stderr, "\n");
    throw;
  }
}

// CLI11 reads "nan" and "inf" as numbers; a mock point built on them would be all saturated
// samples presented as a measurement.
void check_mock_inputs(const AcquireArgs& a, const tl::units::LabUnits& lab) {
  if (!std::isfinite(a.speed) || a.speed < 0.0)
    throw tl::InputError("", 0, "--speed",
                         "expected a finite tunnel speed of 0 " + lab.speed.name +
                             " (off) or more, got " + tl::short_number(a.speed));
  for (std::size_t i = 0; i < a.load.size(); ++i)
    if (!std::isfinite(a.load[i]))
      throw tl::InputError("", 0, "--load",
                           "expected six finite numbers; " + std::string(tl::kLoadNames[i]) + " is " +
                               tl::short_number(a.load[i]));
}

void run_acquire(const AcquireArgs& a) {
  // --speed and --load in the command's units (an option, the rig file's, the defaults); SI on.
  const tl::units::LabUnits lab = a.units.resolve();
  check_mock_inputs(a, lab);
  tl::daq::DeviceOptions opts;
  opts.mock.seed = a.seed;
  opts.mock.realtime = a.realtime;
  if (!a.load.empty()) {
    tl::Load6 f;
    for (int i = 0; i < 6; ++i)
      f[i] = lab.load_component(i).in_si(a.load[static_cast<std::size_t>(i)]);
    opts.load = [f](const tl::daq::TunnelState&) { return f; };
  }
  opts.comedi_calibration = a.calibration;
  auto dev = tl::daq::make_device(a.device, opts);
  std::string mock_state;
  if (auto* mock = dynamic_cast<tl::daq::MockTunnel*>(dev.get())) {
    mock_state = mock_state_text(a, lab);
    tl::daq::TunnelState s;
    s.running = a.speed != 0.0;
    s.speed_mps = lab.speed.in_si(a.speed);
    mock->set_state(s);
  }
  tl::daq::AcquisitionConfig cfg;
  cfg.channels = tl::daq::parse_channels(a.channels);
  cfg.range = a.range;
  cfg.aref = parse_aref(a.aref);
  cfg.rate_hz = a.rate_hz;
  cfg.scans = a.samples;
  if (cfg.scans > tl::daq::kMaxSamplesPerPoint / cfg.channels.size())
    throw tl::InputError("", 0, "--samples",
                         "at most " +
                             std::to_string(tl::daq::kMaxSamplesPerPoint / cfg.channels.size()) +
                             " scans of " + std::to_string(cfg.channels.size()) +
                             " channels fit in one point, got " + std::to_string(cfg.scans));
  dev->configure(cfg);
  const tl::daq::DeviceInfo info = dev->info();

  const bool show = isatty(STDERR_FILENO) && !a.json;
  const tl::daq::Point p = acquire_point(*dev, a.device, show);
  if (a.json)
    print_json(p, info, a.raw);
  else
    print_table(p, info, mock_state);
}

void add_acquire_command(CLI::App& top) {
  auto args = std::make_shared<AcquireArgs>();
  CLI::App* cmd = top.add_subcommand(
      "acquire", "Acquire one point (N scans of the load-cell channels, averaged) from a device");
  cmd->add_option("--device", args->device, "mock, or a Comedi device file such as /dev/comedi0")
      ->type_name("DEVICE")
      ->capture_default_str();
  cmd->add_option("--samples", args->samples,
                  "scans in the point; at most " + std::to_string(tl::daq::kMaxSamplesPerPoint) +
                      " samples over all channels (" +
                      std::to_string(tl::daq::kMaxSamplesPerPoint / 6) + " scans of 6)")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, tl::daq::kMaxSamplesPerPoint).description(""));
  cmd->add_option("--rate", args->rate_hz, "scans per second; the board may allow less")
      ->type_name("HZ")
      ->capture_default_str()
      ->check(tl::app::positive_number());
  cmd->add_option("--channels", args->channels, "channel list, e.g. 0-5 or 0-5,7")
      ->type_name("LIST")
      ->capture_default_str();
  cmd->add_option("--range", args->range, "input range index (see 'tunnellab devices')")
      ->type_name("INDEX")
      ->capture_default_str();
  cmd->add_option("--aref", args->aref, "analog reference: ground, common, diff, other")
      ->type_name("REF")
      ->capture_default_str();
  cmd->add_flag("--json", args->json, "print the point as JSON");
  cmd->add_flag("--raw", args->raw, "with --json: include every raw scan (counts)");
  cmd->add_option("--seed", args->seed, "mock: random seed (same seed, same point)")
      ->type_name("N")
      ->capture_default_str();
  cmd->add_option("--speed", args->speed,
                  "mock: tunnel speed in the speed unit (ft/s unless --speed-unit or the rig "
                  "file says otherwise; 0: tunnel off)")
      ->type_name("SPEED")
      ->capture_default_str();
  cmd->add_flag("--realtime", args->realtime, "mock: take as long as a real board would");
  cmd->add_option("--load", args->load,
                  "mock: the true load Fx,Fy,Fz,Mx,My,Mz at the balance, forces in the force "
                  "unit and moments in the moment unit (lbf and lbf·in unless told otherwise)")
      ->type_name("FX,FY,FZ,MX,MY,MZ")
      ->expected(6)
      ->delimiter(',');
  using tl::units::Quantity;
  tl::app::add_unit_options(*cmd, args->units,
                            {Quantity::Speed, Quantity::Force, Quantity::Moment});
  cmd->add_option("--calibration", args->calibration,
                  "Comedi: calibration file of a soft-calibrated board (default: comedi's own)")
      ->type_name("FILE");
  using tl::app::Exit;
  tl::app::set_help(
      *cmd, {"Prints each channel's mean, scatter and extremes in volts, and warns of samples at "
             "the end of the scale. The mock tunnel needs no hardware. " +
                 tl::app::units_note(true),
             {{"tunnellab acquire", "one point of 500 scans from the mock tunnel, tunnel off"},
              {"tunnellab acquire --speed 20 --json", "the mock at 20 ft/s (6.096 m/s), as JSON"},
              {"tunnellab acquire --speed 6.1 --load 0,0,-40,0,2,0 --rig examples/rig.toml "
               "--speed-unit m/s --force-unit N",
               "the mock at 6.1 m/s with 40 N towards the wall and 2 N·m of pitch moment"},
              {"tunnellab acquire --device /dev/comedi0 --range 0 --samples 500 --rate 100",
               "one point from a Comedi board, on its first input range"}},
             {Exit::Ok, Exit::Failure, Exit::BadInput, Exit::Interrupted}});
  cmd->callback([args] { run_acquire(*args); });
}

}  // namespace

TL_REGISTER_COMMAND(30, add_acquire_command);
