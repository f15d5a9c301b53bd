// The whole-body figures of a mesh, from its panels and from the outline it was built on.
#include "model/geometry/mesh_summary.hpp"

#include <algorithm>
#include <limits>

#include "model/geometry/placement.hpp"

namespace tl::model {

MeshSummary summarize(const Vehicle& vehicle, const Profile& profile, const Mesh& mesh) {
  MeshSummary s;
  s.panels = mesh.size();
  s.min_panel_area = std::numeric_limits<double>::infinity();
  s.max_panel_area = 0.0;
  // Volume by the divergence theorem, V = (1/3) sum (c - o).n A, taken about the pitched
  // body's mid-axis point so that the small leak of the flat (projected) panels, sum n A != 0,
  // multiplies a short lever.
  const Eigen::Vector3d mid(0.5 * (profile.x_begin() + profile.x_end()), 0.0, 0.0);
  const Eigen::Vector3d o = pitched(mid, vehicle.pivot, vehicle.placement.pitch);
  for (const Panel& p : mesh.panels()) {
    s.area += p.area;
    s.volume += (p.centroid - o).dot(p.normal) * p.area / 3.0;
    s.sum_normal_area += p.normal * p.area;
    s.min_panel_area = std::min(s.min_panel_area, p.area);
    s.max_panel_area = std::max(s.max_panel_area, p.area);
    if (p.triangle) ++s.triangles;
  }
  if (mesh.panels().empty()) s.min_panel_area = 0.0;
  s.exact_volume = profile.volume();
  s.frontal_area = profile.frontal_area();
  s.length = profile.length();
  s.max_diameter = profile.max_diameter();
  s.pitch = vehicle.placement.pitch;
  s.wall_height = mesh.wall_height();
  if (mesh.wall_height()) {
    s.min_gap = *mesh.wall_height() + lowest_point(profile, vehicle.pivot, s.pitch).z;
    s.gap_over_d = *s.min_gap / s.max_diameter;
  }
  return s;
}

}  // namespace tl::model
