// The BIEM inputs that follow from a vehicle description: the stream, S and L, a sweep's meshes.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "model/geometry/panel_count.hpp"
#include "model/geometry/panelizer.hpp"
#include "model/prediction/prediction.hpp"
#include "model/geometry/profile.hpp"
#include "model/prediction/sweep.hpp"
#include "model/prediction/sweep_error.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model {

// The stream from the vehicle's VX VY VZ and RHO, or U = 1 m/s along +x (bow → stern) and
// ρ = 1000 kg/m³ when the file gives none. The stream is taken along the given vector: the
// steady potential-flow loads are even in U (φ is linear in U, the pressure quadratic), so the
// thesis's ambiguity between body velocity and stream changes φ's sign only, never a load.
Flow flow_for(const Vehicle& vehicle);

// S = π a_max b_max and L = the body length.
Reference reference_for(const Profile& profile);

// A vehicle's meshes at any panel count and placement: panelize() of the vehicle so placed, to
// the last bit, with the body-frame mesh of each panel count made once and kept (its
// straddling offsets and patch areas are most of panelize()'s time; placing it is a rotation).
// Copies share what is kept, under a lock.
class VehicleMeshes {
 public:
  VehicleMeshes(const Vehicle& vehicle, const Profile& profile);
  Mesh operator()(PanelCount count, const Placement& placement) const;

 private:
  struct Kept {
    std::mutex lock;
    std::map<std::pair<int, int>, BodyFrameMesh> body_frames;
  };
  Vehicle vehicle_;
  Profile profile_;
  std::shared_ptr<Kept> kept_ = std::make_shared<Kept>();
};

// The meshes of a sweep: the vehicle re-placed at each case's gap/D and pitch (VehicleMeshes),
// with the one spline fitted already (the profile), nothing re-read.
MeshForCase sweep_meshes(const Vehicle& vehicle, const Profile& profile);

// Same, at any panel count (the nested meshes of sweep_with_error).
MeshForCaseAndCount sweep_meshes_at_counts(const Vehicle& vehicle, const Profile& profile);

}  // namespace tl::model
