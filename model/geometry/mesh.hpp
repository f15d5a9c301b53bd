// A panel mesh of a body of revolution (or elliptic sections) placed in the tunnel, ready for the
// BIEM engine.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace tl::model {

// One flat panel (Appendix F, CENTER). Corners are ordered so that
// (c[2]-c[0]) x (c[3]-c[1]) points out of the body into the fluid. At the poles a panel is a
// triangle: two of its corners coincide (the thesis collapses the pole edge).
struct Panel {
  std::array<Eigen::Vector3d, 4> corners;  // as meshed (not yet projected)
  Eigen::Vector3d centroid;                // area centroid of the projected panel
  Eigen::Vector3d normal;                  // unit, outward (into the fluid)
  Eigen::Vector3d t1;                      // unit, in the panel plane, along corner 0 -> 2
  Eigen::Vector3d t2;                      // normal x t1
  double area = 0.0;                       // of the projected (flat) panel
  bool triangle = false;                   // two corners coincide
};

// The panels of one body, in tunnel axes (SI, metres): x along the unpitched body axis from
// bow to stern, y to starboard, z up from the wall; the wall, when there is one, is the plane
// z = -wall_height. Panels are stored ring by ring: index(k, l) with k = 0..nx-1 along the body
// (k = 0 at the bow) and l = 0..nt-1 around it; rings k = 0 and k = nx-1 are triangles.
struct Mesh {
  int nt = 0;
  int nx = 0;
  std::vector<Panel> panels;
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();  // moments are taken about it
  std::optional<double> wall_height;                // h: the wall is at z = -h; none = unbounded

  int size() const { return static_cast<int>(panels.size()); }
  int index(int k, int l) const { return k * nt + ((l % nt) + nt) % nt; }
};

}  // namespace tl::model
