// A panel mesh of a body of revolution (or elliptic sections) placed in the tunnel, ready for the
// BIEM engine: immutable once built, its per-panel derived data computed once.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "model/geometry/flat_panel.hpp"
#include "model/geometry/panel_frame.hpp"

namespace tl::model {

// The panels of one body, in tunnel axes (SI, metres): x along the unpitched body axis from
// bow to stern, y to starboard, z up from the wall; the wall, when there is one, is the plane
// z = -wall_height. Panels are stored ring by ring: index(k, l) with k = 0..nx-1 along the body
// (k = 0 at the bow) and l = 0..nt-1 around it; rings k = 0 and k = nx-1 are triangles.
//
// Built by panelize() (or, for tests and other meshers, from panels made elsewhere) and never
// changed afterwards, so that what is derived from the panels — the kernels' flat panels — is
// computed once here and shared by every consumer. A consumer that needs more per-panel data
// adds it here, not in its own loop.
class Mesh {
 public:
  Mesh() = default;  // no panels: what predict() refuses

  // The panels as given, ring by ring (nt around, nx along), not checked here: predict()
  // refuses a mesh whose layout or geometry is unusable, with a message for the user. A panel
  // whose surface_area is not positive gets its flat area, and one without a surface_vector
  // gets surface_area × normal.
  Mesh(int nt, int nx, std::vector<Panel> panels, const Eigen::Vector3d& pivot,
       std::optional<double> wall_height);

  int nt() const { return nt_; }
  int nx() const { return nx_; }
  int size() const { return static_cast<int>(panels_.size()); }
  int index(int k, int l) const { return k * nt_ + ((l % nt_) + nt_) % nt_; }

  const std::vector<Panel>& panels() const { return panels_; }
  const Panel& panel(int i) const { return panels_[static_cast<std::size_t>(i)]; }
  // flat_panels()[i] is flat_panel(panel(i)).
  const std::vector<FlatPanel>& flat_panels() const { return flat_panels_; }

  const Eigen::Vector3d& pivot() const { return pivot_; }  // moments are taken about it
  // h: the wall is at z = -h; none = unbounded.
  const std::optional<double>& wall_height() const { return wall_height_; }

 private:
  int nt_ = 0;
  int nx_ = 0;
  std::vector<Panel> panels_;
  std::vector<FlatPanel> flat_panels_;
  Eigen::Vector3d pivot_ = Eigen::Vector3d::Zero();
  std::optional<double> wall_height_;
};

}  // namespace tl::model
