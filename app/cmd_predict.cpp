// tunnellab predict: panel a vehicle, solve the BIEM, print coefficients, loads and added mass.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/help_text.hpp"
#include "common/number_format.hpp"
#include "app/vehicle_options.hpp"
#include "common/error.hpp"
#include "model/biem/system_matrix.hpp"
#include "model/io/mesh_export.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/prediction/accuracy.hpp"
#include "model/prediction/discretization_error.hpp"
#include "model/prediction/prediction.hpp"
#include "model/prediction/vehicle_prediction.hpp"
#include "model/io/vehicle_file.hpp"

namespace {

struct PredictCli {
  tl::app::VehicleOptions vehicle;
  std::string vtk;
  std::string accuracy;  // "0.5%": pick the mesh
  bool no_estimate = false;
  bool json = false;
};

using tl::format_significant;

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string count_text(const tl::model::PanelCount& c) {
  return std::to_string(c.around) + "x" + std::to_string(c.along);
}

// The prediction at the vehicle's mesh, or at the mesh that meets --accuracy, with its errors
// (none asked: the finest alone, every error missing with that reason).
struct Solved {
  tl::model::PredictionWithError p;
  std::vector<tl::model::PanelCount> tried;  // --accuracy: every mesh tried, the last chosen
  tl::model::Mesh mesh;                       // the reported (finest) one
};

Solved solve(const PredictCli& o, const tl::model::Vehicle& v, const tl::model::Profile& profile,
             const tl::model::Flow& flow, const tl::model::PredictOptions& options) {
  using namespace tl::model;
  const MeshForCount mesh_for = [meshes = VehicleMeshes(v, profile), at = v.placement](
                                    PanelCount c) { return meshes(c, at); };
  Solved out;
  if (!o.accuracy.empty()) {
    const double accuracy = parse_accuracy(o.accuracy);
    AccuracyChoice choice = predict_to_accuracy(mesh_for, {v.nt, v.nx}, accuracy, flow, options);
    out.p = std::move(choice.result);
    out.tried = std::move(choice.tried);
  } else if (o.no_estimate) {
    out.p.finest = predict(mesh_for({v.nt, v.nx}), flow, options);
    out.p.meshes = {{v.nt, v.nx}};
    for (ErrorEstimate* e : {&out.p.cs, &out.p.cm, &out.p.cx, &out.p.cz})
      e->why = "not estimated (--no-estimate)";
    out.p.method = "not estimated (--no-estimate)";
  } else {
    out.p = predict_with_error(mesh_for, {v.nt, v.nx}, flow, options);
  }
  out.mesh = mesh_for(out.p.meshes.front());
  return out;
}

nlohmann::json estimate_json(const tl::model::ErrorEstimate& e) {
  nlohmann::json j{{"error", optional_number(e.error)}, {"order", optional_number(e.order)}};
  if (!e.why.empty()) j["why"] = e.why;
  return j;
}

// "0.14850 ± 0.00061"; the value alone when no error was asked for (--no-estimate), and marked
// when its estimate failed (the reason is printed below).
std::string with_error(double v, const tl::model::ErrorEstimate& e, bool estimated) {
  if (e.error) return tl::format_pm(v, *e.error);
  return format_significant(v, 5) + (estimated ? " (error missing)" : "");
}

void run_predict(const PredictCli& o) {
  using namespace tl::model;
  use_huge_page_heap();
  const Vehicle v = o.vehicle.load();
  const double u = v.unit_to_m;

  const Profile profile(v);
  const Flow flow = flow_for(v);
  PredictOptions options;
  options.reference = reference_for(profile);
  const Solved solved = solve(o, v, profile, flow, options);
  const PredictionWithError& pe = solved.p;
  const Prediction& p = pe.finest;
  const Mesh& mesh = solved.mesh;
  Vehicle chosen = v;
  chosen.nt = mesh.nt();
  chosen.nx = mesh.nx();
  const MeshSummary s = summarize(chosen, profile, mesh);

  if (!o.vtk.empty()) {
    std::vector<CellScalars> cells = {{"phi", {p.phi.data(), p.phi.data() + p.phi.size()}},
                                      {"speed", {p.speed.data(), p.speed.data() + p.speed.size()}},
                                      {"Cp", {p.cp.data(), p.cp.data() + p.cp.size()}}};
    write_vtk(mesh, o.vtk, v.name + " BIEM (" + v.length_unit + ")", 1.0 / u, cells);
  }

  const double pitch_deg = v.placement.pitch * 180.0 / std::numbers::pi;
  const auto& c = p.coefficients;
  if (o.json) {
    nlohmann::json j;
    j["name"] = v.name;
    j["file"] = o.vehicle.file;
    j["units"] = "SI: m, s, kg, N, N*m; coefficients on S and L";
    j["panels"] = p.panels;
    j["panels_around"] = mesh.nt();
    j["panels_along"] = mesh.nx();
    j["gap_over_d"] = s.gap_over_d ? nlohmann::json(*s.gap_over_d) : nlohmann::json(nullptr);
    j["wall_height"] = s.wall_height ? nlohmann::json(*s.wall_height) : nlohmann::json(nullptr);
    j["pitch_deg"] = pitch_deg;
    j["speed"] = flow.velocity.norm();
    j["density"] = flow.density;
    j["frontal_area"] = options.reference.frontal_area;
    j["length"] = options.reference.length;
    j["pivot"] = vec(mesh.pivot());
    // Each coefficient's discretization error beside it, in its own units (null: missing, the
    // reason in "discretization_error").
    j["Cs"] = c.cs;
    j["Cs_error"] = optional_number(pe.cs.error);
    j["Cm"] = c.cm;
    j["Cm_error"] = optional_number(pe.cm.error);
    j["Cx"] = c.cx;
    j["Cx_error"] = optional_number(pe.cx.error);
    j["Cy"] = c.cy;
    j["Cz"] = c.cz;
    j["Cz_error"] = optional_number(pe.cz.error);
    nlohmann::json meshes = nlohmann::json::array();
    for (const PanelCount& m : pe.meshes) meshes.push_back(count_text(m));
    j["discretization_error"] = {{"method", pe.method},  {"meshes", meshes},
                                 {"Cs", estimate_json(pe.cs)}, {"Cm", estimate_json(pe.cm)},
                                 {"Cx", estimate_json(pe.cx)}, {"Cz", estimate_json(pe.cz)}};
    if (!o.accuracy.empty()) {
      nlohmann::json tried = nlohmann::json::array();
      for (const PanelCount& m : solved.tried) tried.push_back(count_text(m));
      j["accuracy"] = {{"asked", parse_accuracy(o.accuracy)}, {"tried", tried},
                       {"chosen", count_text(pe.meshes.front())}};
    }
    j["force"] = vec(p.force);
    j["moment"] = vec(p.moment);
    nlohmann::json am = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < 6; ++k) row.push_back(p.added_mass(r, k));
      am.push_back(row);
    }
    j["added_mass"] = am;
    nlohmann::json am_error = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < 6; ++k) {
        const double e = pe.added_mass_error(r, k);
        row.push_back(std::isnan(e) ? nlohmann::json(nullptr) : nlohmann::json(e));
      }
      am_error.push_back(row);
    }
    j["added_mass_error"] = am_error;
    j["residual"] = p.residual;
    // null: not estimated (GMRES, which refuses a system it cannot solve by its iterations).
    j["rcond"] = p.rcond > 0.0 ? nlohmann::json(p.rcond) : nlohmann::json(nullptr);
    j["timing_s"] = {
        {"assemble", p.timing.assemble}, {"solve", p.timing.solve}, {"post", p.timing.post}};
    if (!o.vtk.empty()) j["vtk"] = o.vtk;
    std::cout << j.dump(2) << '\n';
    return;
  }

  std::cout << v.name << "  [" << o.vehicle.file << "]  BIEM prediction\n";
  std::cout << "  panels        " << p.panels << " (" << mesh.nt() << " around x " << mesh.nx()
            << " along)";
  if (!o.accuracy.empty()) {
    std::cout << ", chosen for " << accuracy_text(parse_accuracy(o.accuracy)) << " (tried";
    for (const PanelCount& m : solved.tried) std::cout << ' ' << count_text(m);
    std::cout << ')';
  }
  std::cout << '\n';
  if (s.wall_height) {
    std::cout << "  wall          h = " << format_significant(*s.wall_height)
              << " m below the axis, gap/D = " << format_significant(*s.gap_over_d, 4) << "\n";
  } else {
    std::cout << "  wall          none (unbounded fluid)\n";
  }
  std::cout << "  pitch         " << format_significant(pitch_deg)
            << " deg (> 0 bow away from the wall)\n";
  std::cout << "  stream        U = " << format_significant(flow.velocity.norm())
            << " m/s, rho = " << format_significant(flow.density) << " kg/m^3\n";
  std::cout << "  reference     S = " << format_significant(options.reference.frontal_area)
            << " m^2, L = " << format_significant(options.reference.length) << " m\n\n";
  const bool estimated = !o.no_estimate;
  std::printf("  %-4s %-24s %-4s %-24s\n", "Cs", with_error(c.cs, pe.cs, estimated).c_str(), "Cm",
              with_error(c.cm, pe.cm, estimated).c_str());
  std::printf("  %-4s %-24s %-4s %-24s\n", "Cx", with_error(c.cx, pe.cx, estimated).c_str(), "Cz",
              with_error(c.cz, pe.cz, estimated).c_str());
  std::printf("  %-4s %-24s\n", "Cy", format_significant(c.cy, 5).c_str());
  std::cout << "  (Cs > 0: sucked towards the wall; Cm < 0: bow forced towards the wall)\n";
  if (!estimated) {
    std::cout << "  discretization error not estimated (--no-estimate; without it each coefficient "
                 "has its ±)\n";
  } else {
    std::cout << "  ± is the discretization error: " << pe.method << '\n';
    for (const auto& [name, e] : {std::pair{"Cs", &pe.cs}, std::pair{"Cm", &pe.cm},
                                  std::pair{"Cx", &pe.cx}, std::pair{"Cz", &pe.cz}})
      if (!e->error && pe.meshes.size() > 1) std::cout << "    " << name << ": " << e->why << '\n';
    if (pe.meshes.size() <= 1 && !pe.cs.why.empty()) std::cout << "    " << pe.cs.why << '\n';
  }
  std::cout << '\n';
  std::printf("  force   [N]    %12s %12s %12s\n", format_significant(p.force.x(), 5).c_str(),
              format_significant(p.force.y(), 5).c_str(),
              format_significant(p.force.z(), 5).c_str());
  std::printf("  moment  [N m]  %12s %12s %12s   (about the pivot)\n",
              format_significant(p.moment.x(), 5).c_str(),
              format_significant(p.moment.y(), 5).c_str(),
              format_significant(p.moment.z(), 5).c_str());
  std::cout << "\n  added mass (surge, sway, heave, roll, pitch, yaw about the pivot; kg, kg m, kg "
               "m^2)\n";
  for (int r = 0; r < 6; ++r) {
    std::cout << "   ";
    for (int k = 0; k < 6; ++k)
      std::printf(" %11s", format_significant(p.added_mass(r, k), 5).c_str());
    std::cout << '\n';
  }
  const std::string rcond =
      p.rcond > 0.0 ? format_significant(p.rcond, 3) : std::string("not estimated (GMRES)");
  std::printf("\n  residual %.2e   rcond %s   time: assemble %.3f s, solve %.3f s, post %.3f s\n",
              p.residual, rcond.c_str(), p.timing.assemble, p.timing.solve, p.timing.post);
  if (!o.vtk.empty())
    std::cout << "  wrote " << o.vtk << " (VTK: phi, speed, Cp per panel, in " << v.length_unit
              << ")\n";
}

void add_predict_command(CLI::App& top) {
  auto opts = std::make_shared<PredictCli>();
  CLI::App* cmd = top.add_subcommand(
      "predict", "Predict the forces, moments and added mass on a vehicle near the wall (BIEM)");
  opts->vehicle.add_to(cmd, true);
  cmd->add_option("--vtk", opts->vtk, "write the surface with phi, |V| and Cp per panel (VTK)")
      ->type_name("FILE");
  auto* accuracy = cmd->add_option(
      "--accuracy", opts->accuracy,
      "the discretization error wanted on Cs and Cm, e.g. 0.5%: the mesh is chosen (from the "
      "vehicle's panel count up) and said")
      ->type_name("PERCENT");
  cmd->add_flag("--no-estimate", opts->no_estimate,
                "solve the one mesh only, without its discretization error (the estimate costs about "
                "1.3-1.5 times the one mesh)")
      ->excludes(accuracy);
  cmd->add_flag(
      "--json", opts->json,
      "print JSON (SI): panels, gap_over_d, pitch_deg, Cs, Cm, Cx, Cy, Cz and each one's _error, "
      "force, moment, added_mass, added_mass_error, discretization_error, residual, timing_s");
  using tl::app::Exit;
  tl::app::set_help(
      *cmd,
      {"Potential flow, constant source and dipole panels, wall by images (thesis ch. 2-3). Each "
       "coefficient's error is estimated from four coarser meshes, two coarser around and two "
       "along (Richardson per direction, the observed order checked; docs/biem.md). U = 1 m/s and rho = 1000 kg/m^3 unless the file gives "
       "them. Cs = force towards the wall / (rho U^2 S / 2); Cm = My / (rho U^2 S L / 2) about "
       "the pivot, > 0 bow away from the wall.",
       {{"tunnellab predict examples/sphere.toml --gap-over-d 0.5",
         "a sphere half a diameter from the wall: Cs, Cm and the added mass, each with its error"},
        {"tunnellab predict examples/csdl-model.toml --gap-over-d 0.2 --pitch 10 --json",
         "the tunnel model pitched 10°, as JSON"},
        {"tunnellab predict examples/spheroid-6.toml --no-wall --accuracy 0.5%",
         "unbounded, on the mesh that reaches 0.5 % on Cs and Cm"}},
       {Exit::Ok, Exit::Failure, Exit::BadInput}});
  cmd->callback([opts] { run_predict(*opts); });
}

}  // namespace

TL_REGISTER_COMMAND(20, add_predict_command);
