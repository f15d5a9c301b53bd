// The figures that describe a meshed body: panel count, area, volume, frontal area, gap.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "model/geometry/mesh.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model {

// All in SI (m, m², m³).
struct MeshSummary {
  int panels = 0;
  int triangles = 0;
  double area = 0.0;          // sum of the flat panel areas
  double volume = 0.0;        // divergence theorem over the panels: (1/3) sum (c - o).n A
  double exact_volume = 0.0;  // of the outline itself (analytic, or the spline's integral)
  double frontal_area = 0.0;  // pi a_max b_max (pi R_max^2 for circular sections)
  double length = 0.0;
  double max_diameter = 0.0;          // 2 a_max: the diameter across the wall
  std::optional<double> min_gap;      // smallest surface-to-wall distance (pitched surface)
  std::optional<double> gap_over_d;   // min_gap / max_diameter
  std::optional<double> wall_height;  // h
  double pitch = 0.0;                 // radians
  double min_panel_area = 0.0;
  double max_panel_area = 0.0;
  Eigen::Vector3d sum_normal_area = Eigen::Vector3d::Zero();  // ~0 for a closed body
};

MeshSummary summarize(const Vehicle& vehicle, const Profile& profile, const Mesh& mesh);

}  // namespace tl::model
