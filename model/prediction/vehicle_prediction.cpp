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

VehicleMeshes::VehicleMeshes(const Vehicle& vehicle, const Profile& profile)
    : vehicle_(vehicle), profile_(profile) {}

Mesh VehicleMeshes::operator()(PanelCount count, const Placement& placement) const {
  Vehicle placed = vehicle_;
  placed.nt = count.around;
  placed.nx = count.along;
  placed.placement = placement;
  const std::pair<int, int> key{count.around, count.along};
  const BodyFrameMesh* body = nullptr;
  {
    const std::lock_guard<std::mutex> hold(kept_->lock);
    auto found = kept_->body_frames.find(key);
    if (found == kept_->body_frames.end())
      found = kept_->body_frames.emplace(key, body_frame_mesh(placed, profile_)).first;
    body = &found->second;  // std::map: stays where it is while others are added
  }
  return place_mesh(*body, placed, profile_);
}

MeshForCaseAndCount sweep_meshes_at_counts(const Vehicle& vehicle, const Profile& profile) {
  Placement base = vehicle.placement;
  base.wall_height.reset();
  return [meshes = VehicleMeshes(vehicle, profile), base](const SweepCase& c, PanelCount count) {
    Placement at = base;
    at.gap_over_d = c.gap_over_d;
    at.pitch = c.pitch_deg * std::numbers::pi / 180.0;
    return meshes(count, at);
  };
}

}  // namespace tl::model
