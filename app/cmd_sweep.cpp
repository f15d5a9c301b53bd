// tunnellab sweep: the BIEM over every gap/D x pitch combination, as a table and a CSV file.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "app/mpi_exec.hpp"
#include "app/study_progress.hpp"
#include "app/study_report.hpp"
#include "common/error.hpp"
#include "model/biem/system_matrix.hpp"
#include "model/geometry/panel_count.hpp"
#include "study/study_file.hpp"
#include "study/study_run.hpp"

namespace {
struct SweepCli {
  std::string file;
  std::string gaps;
  std::string pitches = "0";
  std::string panels;
  std::string csv;
  std::string inp_units = "ft";
  std::string db;
  bool no_estimate = false;
};

// "0.1,0.2,0.5" or "0.1:0.5:0.1" (start:stop:step, stop included) or a mix of both.
std::vector<double> parse_list(const std::string& text, const std::string& field) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  auto bad = [&](const std::string& why) {
    return tl::InputError("", 0, field,
                          why + " in '" + text + "' (expected e.g. 0.1,0.2 or 0.1:1:0.1)");
  };
  while (std::getline(ss, item, ',')) {
    double a = 0, b = 0, step = 0;
    char c1 = 0, c2 = 0, extra = 0;
    const int n = std::sscanf(item.c_str(), "%lf%c%lf%c%lf%c", &a, &c1, &b, &c2, &step, &extra);
    if (n == 1) {
      out.push_back(a);
    } else if (n == 5 && c1 == ':' && c2 == ':') {
      if (!(step > 0) || b < a) throw bad("a range needs start <= stop and a positive step");
      if ((b - a) / step > 10000) throw bad("a range of more than 10000 values");
      for (int i = 0; a + i * step <= b + 1e-9 * step; ++i) out.push_back(a + i * step);
    } else {
      throw bad("cannot read '" + item + "'");
    }
  }
  if (out.empty()) throw bad("no values");
  for (double v : out)
    if (!std::isfinite(v)) throw bad("a value is not finite");
  return out;
}

// A file of its own for a sweep without --db, removed when the sweep ends (rank 0 alone uses it).
struct ScratchNotebook {
  std::string path;
  ScratchNotebook() {
    const auto dir = std::filesystem::temp_directory_path();
    path = (dir / ("tunnellab-sweep-" + std::to_string(getpid()) + ".db")).string();
  }
  ~ScratchNotebook() {
    std::error_code ec;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(path + suffix, ec);
  }
};

void run_sweep(const SweepCli& o) {
  tl::app::exec_mpi_runner_if_launched();
  tl::model::use_huge_page_heap();
  std::optional<tl::model::PanelCount> panels;
  if (!o.panels.empty()) panels = tl::model::parse_panel_count(o.panels);
  const std::vector<double> gaps = parse_list(o.gaps, "--gap-over-d");
  for (double g : gaps)
    if (!(g > 0.0))
      throw tl::InputError("", 0, "--gap-over-d",
                           "every gap/D must be positive (got " + std::to_string(g) + ")");
  const std::vector<double> pitches = parse_list(o.pitches, "--pitch");
  for (double p : pitches)
    if (!(std::abs(p) < 90.0))
      throw tl::InputError("", 0, "--pitch", "must lie strictly between -90 and 90 degrees");
  std::optional<ScratchNotebook> scratch;
  if (o.db.empty()) scratch.emplace();
  tl::app::ProgressBar bar;
  tl::study::StudyRequest request;
  request.read = [&] {
    return tl::study::one_vehicle_study(o.file, o.inp_units, panels, gaps, pitches, !o.no_estimate);
  };
  request.db = scratch ? scratch->path : o.db;
  request.progress = tl::app::study_progress(bar);
  const auto result = tl::study::run_study_request(request);
  if (!result) return;  // an MPI rank other than 0: rank 0 reports
  tl::app::report_study(result->study, *result, o.csv, scratch ? "no notebook" : o.db);
}

void add_sweep_command(CLI::App& top) {
  auto opts = std::make_shared<SweepCli>();
  CLI::App* cmd = top.add_subcommand(
      "sweep", "BIEM coefficients for every combination of gap/D and pitch (thesis Figs 4.6-4.13)");
  cmd->add_option("FILE", opts->file, "vehicle file: .toml, or .inp (the thesis's format)")
      ->type_name("")
      ->required();
  cmd->add_option(
         "--gap-over-d", opts->gaps,
         "gap/D values: a comma list and/or start:stop:step ranges, e.g. 0.1,0.2,0.5:2:0.5")
      ->type_name("LIST")
      ->required();
  cmd->add_option("--pitch", opts->pitches, "pitch angles in degrees, same syntax (default 0)")
      ->type_name("LIST");
  cmd->add_option("--panels", opts->panels, "panels NTxNX (around x along), e.g. 15x60")
      ->type_name("NTxNX");
  cmd->add_option("--csv", opts->csv,
                  "also write CSV, a study's columns (docs/studies.md): vehicle, panels, pitch_deg, "
                  "gap_over_d, Cs, Cs_error, Cm, Cm_error, Cx, Cz, ..., seconds (an empty error "
                  "cell: missing)")
      ->type_name("FILE");
  cmd->add_option("--db", opts->db,
                  "keep the predictions in this notebook (a tunnel run of the same vehicle file "
                  "then reuses them; a sweep run again computes only what is missing)")
      ->type_name("FILE");
  cmd->add_flag("--no-estimate", opts->no_estimate,
                "the one mesh only, without each row's discretization error (which costs about "
                "1.3-1.5 times the one mesh: the same sweep on four coarser meshes)");
  cmd->add_option("--inp-units", opts->inp_units, "length unit of a .inp file (default ft)")
      ->type_name("UNIT")
      ->check(CLI::IsMember({"ft", "in", "m", "cm", "mm"}));
  using tl::app::Exit;
  tl::app::set_help(
      *cmd, {"A one-vehicle study (tunnellab study): rows pitch by pitch, gaps in the order "
             "given; a progress bar on a terminal; under mpirun or srun the cases are dealt out "
             "to the ranks.",
             {{"tunnellab sweep examples/csdl-model.toml --gap-over-d 0.2:1:0.4 --pitch 0,10",
               "the tunnel model's Cs and Cm at gap/D 0.2, 0.6 and 1, pitched 0° and 10°"},
              {"tunnellab sweep examples/spheroid-6.toml --gap-over-d 0.1,0.5,1 --csv s.csv",
               "three gaps, also written as CSV"}},
             {Exit::Ok, Exit::Failure, Exit::BadInput}});
  cmd->callback([opts] { run_sweep(*opts); });
}

}  // namespace

TL_REGISTER_COMMAND(21, add_sweep_command);
