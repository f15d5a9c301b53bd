// The mock tunnel's viscous cross-flow load on a pitched body (what potential flow leaves out).
#pragma once

#include <Eigen/Core>

#include "common/load.hpp"
#include "model/geometry/profile.hpp"

namespace tl::session {

// Allen & Perkins' cross-flow model, in its simplest form: aft of the separation station the
// flow across the axis, U sin θ, separates and each length dx carries the drag of a cylinder in
// cross-flow, ½ρ(U sin θ)² C_dc 2b(x) dx, along the cross-flow direction. For θ > 0 (bow away
// from the wall) the wake is on the far side and the force points away from the wall; acting
// on the aft body, its moment turns the bow back towards the flow, against the Munk moment
// (thesis §5.12). Returned per q = ½ρU², on wall axes, about the pivot (force m², moment m³).
Load6 crossflow_load_per_q(const model::Profile& profile, const Eigen::Vector3d& pivot,
                           double pitch, double drag_coefficient, double separation_station);

}  // namespace tl::session
