// The BIEM inputs that follow from a vehicle description: the stream, S and L, a sweep's meshes.
#pragma once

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

// The meshes of a sweep: the vehicle re-placed at each case's gap/D and pitch and re-panelled
// with the one spline fitted already (the profile), nothing re-read.
MeshForCase sweep_meshes(const Vehicle& vehicle, const Profile& profile);

// Same, at any panel count (the nested meshes of sweep_with_error).
MeshForCaseAndCount sweep_meshes_at_counts(const Vehicle& vehicle, const Profile& profile);

}  // namespace tl::model
