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
#include "common/number_format.hpp"
#include "app/vehicle_options.hpp"
#include "common/error.hpp"
#include "model/io/mesh_export.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/prediction/prediction.hpp"
#include "model/io/vehicle_file.hpp"
#include "model/prediction/vehicle_prediction.hpp"

namespace {

struct PredictCli {
  tl::app::VehicleOptions vehicle;
  std::string vtk;
  bool json = false;
};

using tl::format_significant;

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void run_predict(const PredictCli& o) {
  using namespace tl::model;
  const Vehicle v = o.vehicle.load();
  const double u = v.unit_to_m;

  const Profile profile(v);
  const Mesh mesh = panelize(v, profile);
  const MeshSummary s = summarize(v, profile, mesh);
  const Flow flow = flow_for(v);
  PredictOptions options;
  options.reference = reference_for(profile);
  const Prediction p = predict(mesh, flow, options);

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
    j["Cs"] = c.cs;
    j["Cm"] = c.cm;
    j["Cx"] = c.cx;
    j["Cy"] = c.cy;
    j["Cz"] = c.cz;
    j["force"] = vec(p.force);
    j["moment"] = vec(p.moment);
    nlohmann::json am = nlohmann::json::array();
    for (int r = 0; r < 6; ++r) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < 6; ++k) row.push_back(p.added_mass(r, k));
      am.push_back(row);
    }
    j["added_mass"] = am;
    j["residual"] = p.residual;
    j["rcond"] = p.rcond;
    j["timing_s"] = {
        {"assemble", p.timing.assemble}, {"solve", p.timing.solve}, {"post", p.timing.post}};
    if (!o.vtk.empty()) j["vtk"] = o.vtk;
    std::cout << j.dump(2) << '\n';
    return;
  }

  std::cout << v.name << "  [" << o.vehicle.file << "]  BIEM prediction\n";
  std::cout << "  panels        " << p.panels << " (" << mesh.nt() << " around x " << mesh.nx()
            << " along)\n";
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
  std::printf("  %-4s %12s      %-4s %12s\n", "Cs", format_significant(c.cs, 5).c_str(), "Cm",
              format_significant(c.cm, 5).c_str());
  std::printf("  %-4s %12s      %-4s %12s      %-4s %12s\n", "Cx",
              format_significant(c.cx, 5).c_str(), "Cy", format_significant(c.cy, 5).c_str(), "Cz",
              format_significant(c.cz, 5).c_str());
  std::cout << "  (Cs > 0: sucked towards the wall; Cm < 0: bow forced towards the wall)\n\n";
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
  std::printf("\n  residual %.2e   rcond %.3g   time: assemble %.3f s, solve %.3f s, post %.3f s\n",
              p.residual, p.rcond, p.timing.assemble, p.timing.solve, p.timing.post);
  if (!o.vtk.empty())
    std::cout << "  wrote " << o.vtk << " (VTK: phi, speed, Cp per panel, in " << v.length_unit
              << ")\n";
}

void add_predict_command(CLI::App& top) {
  auto opts = std::make_shared<PredictCli>();
  CLI::App* cmd = top.add_subcommand(
      "predict", "Predict the forces, moments and added mass on a vehicle near the wall (BIEM)");
  opts->vehicle.add_to(cmd, true);
  cmd->add_option("--vtk", opts->vtk, "write the surface with phi, |V| and Cp per panel (VTK)");
  cmd->add_flag(
      "--json", opts->json,
      "print JSON (SI): panels, gap_over_d, pitch_deg, Cs, Cm, Cx, Cy, Cz, force, moment, "
      "added_mass, residual, timing_s");
  cmd->footer(
      "Potential flow, constant source and dipole panels, wall by images (thesis ch. 2-3). "
      "U = 1 m/s and rho = 1000 kg/m^3 unless the file gives them. Cs = force towards the wall "
      "/ (rho U^2 S / 2); Cm = My / (rho U^2 S L / 2) about the pivot, > 0 bow away from the "
      "wall.");
  cmd->callback([opts] { run_predict(*opts); });
}

}  // namespace

TL_REGISTER_COMMAND(20, add_predict_command);
