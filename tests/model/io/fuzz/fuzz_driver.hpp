// What both fuzz targets do with a vehicle that parsed: mesh it (when small) and check it.
#pragma once

#include <cmath>
#include <cstdlib>

#include "common/error.hpp"
#include "model/geometry/mesh_summary.hpp"
#include "model/geometry/panelizer.hpp"

namespace tl::model::fuzz {

// A reader may only refuse with InputError; anything that parses must mesh or be refused
// with InputError too, and a mesh must be finite with unit normals and positive areas.
inline void mesh_and_check(const Vehicle& v) {
  if (static_cast<long>(v.nt) * v.nx > 4000) return;  // keep each run fast
  const Profile profile(v);
  const Mesh m = panelize(v, profile);
  const MeshSummary s = summarize(v, profile, m);
  if (!std::isfinite(s.area) || !std::isfinite(s.volume)) std::abort();
  for (const Panel& p : m.panels()) {
    if (!(p.area > 0.0) || std::abs(p.normal.norm() - 1.0) > 1e-9 || !p.centroid.allFinite()) {
      std::abort();
    }
  }
}

}  // namespace tl::model::fuzz
