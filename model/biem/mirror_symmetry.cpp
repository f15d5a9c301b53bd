// Detecting the y = 0 mirror symmetry of a mesh, and splitting fields into even and odd parts.
#include "model/biem/mirror_symmetry.hpp"

#include <algorithm>
#include <cmath>

namespace tl::model {
namespace {

Eigen::Vector3d mirrored(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }

// Every corner of `a`, mirrored, is a corner of `b` (the order may differ: a mirror reverses it).
bool corners_mirror(const Panel& a, const Panel& b, double tolerance) {
  for (const auto& c : a.corners) {
    const Eigen::Vector3d m = mirrored(c);
    const bool found = std::any_of(b.corners.begin(), b.corners.end(), [&](const Eigen::Vector3d& d) {
      return (d - m).lpNorm<Eigen::Infinity>() <= tolerance;
    });
    if (!found) return false;
  }
  return true;
}

}  // namespace

std::optional<MirrorMap> detect_mirror_symmetry(const Mesh& mesh) {
  const int n = mesh.size(), nt = mesh.nt();
  if (nt < 1 || n != nt * mesh.nx()) return std::nullopt;
  double size = 0.0;
  for (const Panel& p : mesh.panels())
    for (const auto& c : p.corners) size = std::max(size, c.lpNorm<Eigen::Infinity>());
  // The panelizer's mirror corners are computed from the same angles, so they agree to a few
  // rounding errors; 1e-12 of the size is far below any effect on the solution at 1e-9.
  const double tolerance = 1e-12 * std::max(size, 1.0);
  MirrorMap map;
  map.partner.resize(n);
  map.even_of.assign(n, -1);
  map.odd_of.assign(n, -1);
  map.odd_sign.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    const int k = i / nt, l = i % nt;
    const int j = mesh.index(k, nt - 1 - l);
    if (!corners_mirror(mesh.panel(i), mesh.panel(j), tolerance)) return std::nullopt;
    map.partner[i] = j;
  }
  for (int i = 0; i < n; ++i) {
    const int j = map.partner[i];
    if (j < i) continue;  // i's pair was numbered at j
    map.even_of[i] = map.even_of[j] = static_cast<int>(map.even_panels.size());
    map.even_panels.push_back(i);
    if (j == i) continue;
    map.odd_of[i] = map.odd_of[j] = static_cast<int>(map.odd_panels.size());
    map.odd_sign[i] = 1.0;
    map.odd_sign[j] = -1.0;
    map.odd_panels.push_back(i);
  }
  return map;
}

MirrorSplit split_even_odd(const MirrorMap& map, const Eigen::MatrixXd& full) {
  MirrorSplit out;
  const auto ne = static_cast<Eigen::Index>(map.even_panels.size());
  const auto no = static_cast<Eigen::Index>(map.odd_panels.size());
  out.even.resize(ne, full.cols());
  out.odd.resize(no, full.cols());
  for (Eigen::Index r = 0; r < ne; ++r) {
    const int i = map.even_panels[static_cast<std::size_t>(r)];
    out.even.row(r) = 0.5 * (full.row(i) + full.row(map.partner[i]));
  }
  for (Eigen::Index r = 0; r < no; ++r) {
    const int i = map.odd_panels[static_cast<std::size_t>(r)];
    out.odd.row(r) = 0.5 * (full.row(i) - full.row(map.partner[i]));
  }
  return out;
}

Eigen::MatrixXd join_even_odd(const MirrorMap& map, const Eigen::MatrixXd& even,
                              const Eigen::MatrixXd& odd) {
  const int n = static_cast<int>(map.partner.size());
  Eigen::MatrixXd out(n, even.cols());
  for (int i = 0; i < n; ++i) {
    out.row(i) = even.row(map.even_of[i]);
    if (map.odd_of[i] >= 0) out.row(i) += map.odd_sign[i] * odd.row(map.odd_of[i]);
  }
  return out;
}

}  // namespace tl::model
