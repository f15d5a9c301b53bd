// The panelizer (Appendix E, VEHICLE): a vehicle description in, the BIEM's panel mesh out.
#pragma once

#include <string>
#include <vector>

#include "model/geometry/mesh.hpp"
#include "model/geometry/profile.hpp"
#include "model/geometry/true_surface.hpp"
#include "model/geometry/vehicle.hpp"

namespace tl::model {

// Stations along the body: x_k = x0 + L/2 (1 + cos xi_k), xi_k = pi - k pi/nx, k = 0..nx
// (cosine spacing: panels cluster at both ends).
std::vector<double> cosine_stations(double x0, double x1, int nx);

// Parametric angles phi_0..phi_nt (phi_0 = 0 at the top, +z; phi_nt = 2 pi; phi grows towards
// +y) of the section points (b sin phi, a cos phi) on an ellipse of a/b = axis_ratio that cut
// it into nt chords of equal length, so every panel of a ring has the same width. For a
// circle these are nt equal angles. Each step takes the first angle at which the chord
// reaches the common length. Throws tl::InputError (field "panels around") when no such cut
// exists: too few panels around an elongated section (an odd count cannot cut a tall
// ellipse's narrow bottom into a chord as long as the others).
std::vector<double> section_angles(double axis_ratio, int nt);

// Same, but returns no angles and puts the reason in *why instead of throwing.
std::vector<double> section_angles(double axis_ratio, int nt, std::string* why);

// Panels the vehicle: nx rings of nt panels (triangles at both poles), pitched about the pivot,
// with the wall at z = -h (h from the placement: wall_height or gap_over_d). Throws
// tl::InputError when the vehicle is invalid or the body would touch or cross the wall.
Mesh panelize(const Vehicle& vehicle);

// Same, with the outline already built (saves re-fitting the spline in sweeps).
// panelize = place_mesh(body_frame_mesh(·), ·), to the last bit.
Mesh panelize(const Vehicle& vehicle, const Profile& profile);

// The corner grid on the true surface in the body frame, (nx + 1) x (nt + 1): cosine_stations
// along, section_angles around (the inscribed grid body_frame_mesh starts from). The vehicle is
// not validated here.
CornerGrid surface_corner_grid(const Vehicle& vehicle, const Profile& profile);

// Everything about a vehicle's mesh that does not depend on where it is placed: the corners in
// the body frame (ring by ring, (nx + 1) x (nt + 1), moved to straddle the true surface) and
// each panel's true patch (area, vector area, moment about the pivot, in the body frame). Most
// of panelize()'s time (the straddling offsets and the patches), so a sweep makes it once per
// panel count (VehicleMeshes).
struct BodyFrameMesh {
  int nt = 0, nx = 0;
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> corners;
  std::vector<SurfacePatch> patches;  // panel k * nt + l
};
BodyFrameMesh body_frame_mesh(const Vehicle& vehicle, const Profile& profile);

// The body-frame mesh pitched about vehicle.pivot by vehicle.placement.pitch, with the wall
// the placement gives (as panelize); vehicle.nt and nx must be the ones it was made for.
Mesh place_mesh(const BodyFrameMesh& body, const Vehicle& vehicle, const Profile& profile);

}  // namespace tl::model
