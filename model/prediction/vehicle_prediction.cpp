// Flow, reference values and sweep meshes from a vehicle description.
#include "model/prediction/vehicle_prediction.hpp"

#include <numbers>

#include "model/geometry/panelizer.hpp"

namespace tl::model {

Flow flow_for(const Vehicle& vehicle) {
  Flow flow;
  if (vehicle.velocity) flow.velocity = *vehicle.velocity;
  if (vehicle.density) flow.density = *vehicle.density;
  return flow;
}

Reference reference_for(const Profile& profile) {
  return {profile.frontal_area(), profile.length()};
}

MeshForCase sweep_meshes(const Vehicle& vehicle, const Profile& profile) {
  const MeshForCaseAndCount at = sweep_meshes_at_counts(vehicle, profile);
  const PanelCount count{vehicle.nt, vehicle.nx};
  return [at, count](const SweepCase& c) { return at(c, count); };
}

MeshForCaseAndCount sweep_meshes_at_counts(const Vehicle& vehicle, const Profile& profile) {
  // Copies: the callable may outlive the caller's references.
  return [vehicle, profile](const SweepCase& c, PanelCount count) {
    Vehicle placed = vehicle;
    placed.nt = count.around;
    placed.nx = count.along;
    placed.placement.wall_height.reset();
    placed.placement.gap_over_d = c.gap_over_d;
    placed.placement.pitch = c.pitch_deg * std::numbers::pi / 180.0;
    return panelize(placed, profile);
  };
}

}  // namespace tl::model
