// Tangential gradient of φ by least-squares quadratics in each panel's tangent plane.
#include "model/biem/surface_velocity.hpp"

#include <Eigen/QR>
#include <algorithm>

namespace tl::model {

using Eigen::Vector3d;

std::vector<int> gradient_stencil(const Mesh& mesh, int k, int l) {
  std::vector<int> out;
  auto add = [&](int kk, int ll) {
    const int idx = mesh.index(kk, ll);
    if (std::find(out.begin(), out.end(), idx) == out.end()) out.push_back(idx);
  };
  const bool pole = (k == 0 || k == mesh.nx() - 1);
  if (!pole) {
    for (int kk = k - 1; kk <= k + 1; ++kk)
      for (int ll = l - 1; ll <= l + 1; ++ll) add(kk, ll);
    return out;
  }
  // At a pole the ring's triangles surround the pole: take neighbours on both sides of it so
  // the fit straddles the pole instead of extrapolating across it.
  for (int ll = l - 2; ll <= l + 2; ++ll) add(k, ll);
  const int across = l + mesh.nt() / 2;
  for (int ll = across - 1; ll <= across + 1; ++ll) add(k, ll);
  const int next = (k == 0) ? 1 : mesh.nx() - 2;
  if (next >= 0 && next < mesh.nx())
    for (int ll = l - 1; ll <= l + 1; ++ll) add(next, ll);
  return out;
}

namespace {

// Centred differences in the grid index of anything indexed by panel: of order 4 (five points)
// where `wide`, else of order 2. The index is the mesh's own smooth parametrization of the
// surface (uniform in angle around, the profile's spacing along), so the same difference of the
// centroids and of φ gives the surface's tangent and φ's derivative consistently.
template <class Value>
Value index_derivative(const Mesh& mesh, int k, int l, int dk, int dl, bool wide,
                       const auto& value_at) {
  auto at = [&](int s) { return value_at(mesh.index(k + s * dk, l + s * dl)); };
  if (wide) return Value((8.0 * (at(1) - at(-1)) - (at(2) - at(-2))) / 12.0);
  return Value(0.5 * (at(1) - at(-1)));
}

}  // namespace

SurfaceGradient surface_gradient(const Mesh& mesh, const Eigen::VectorXd& phi) {
  const int n = mesh.size();
  SurfaceGradient out;
  out.gradient.assign(n, Vector3d::Zero());
  out.normal.assign(n, Vector3d::Zero());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    const int k = i / mesh.nt(), l = i % mesh.nt();
    // Only between quadrilaterals: a pole triangle's centroid is a third of the way from the
    // pole, not midway like a quadrilateral's, so the index is not smooth across it.
    if (k > 1 && k < mesh.nx() - 2 && mesh.nt() >= 6) {
      auto centroid = [&](int j) -> Vector3d { return mesh.panel(j).centroid; };
      auto potential = [&](int j) { return phi(j); };
      const bool wide_along = k > 2 && k < mesh.nx() - 3;
      const Vector3d rk = index_derivative<Vector3d>(mesh, k, l, 1, 0, wide_along, centroid);
      const Vector3d rl = index_derivative<Vector3d>(mesh, k, l, 0, 1, true, centroid);
      const double pk = index_derivative<double>(mesh, k, l, 1, 0, wide_along, potential);
      const double pl = index_derivative<double>(mesh, k, l, 0, 1, true, potential);
      Eigen::Matrix2d gram;
      gram << rk.dot(rk), rk.dot(rl), rl.dot(rk), rl.dot(rl);
      const Eigen::Vector2d w = gram.ldlt().solve(Eigen::Vector2d(pk, pl));
      out.gradient[i] = w(0) * rk + w(1) * rl;
      Vector3d nrm = rk.cross(rl).normalized();
      if (nrm.dot(mesh.panel(i).normal) < 0) nrm = -nrm;
      out.normal[i] = nrm;
      continue;
    }
    const Panel& me = mesh.panel(i);
    const Vector3d nrm = me.normal;
    Vector3d t1 = me.t1 - me.t1.dot(nrm) * nrm;
    if (t1.norm() < 1e-12) t1 = nrm.unitOrthogonal();
    t1.normalize();
    const Vector3d t2 = nrm.cross(t1);
    const double h = std::sqrt(me.area);  // scales the coordinates to O(1) for conditioning
    const std::vector<int> st = gradient_stencil(mesh, k, l);
    const int m = static_cast<int>(st.size());
    Eigen::MatrixXd a(m, 6);
    Eigen::MatrixXd b(m, 2);  // φ and the height above the panel's plane
    for (int r = 0; r < m; ++r) {
      const Vector3d d = mesh.panel(st[r]).centroid - me.centroid;
      const double x = d.dot(t1) / h, y = d.dot(t2) / h;
      a.row(r) << 1.0, x, y, x * x, x * y, y * y;
      b(r, 0) = phi(st[r]);
      b(r, 1) = d.dot(nrm) / h;
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
    Eigen::MatrixXd c;
    if (qr.rank() == 6) {
      c = qr.solve(b);
    } else {
      // Too few distinct neighbours (a very coarse mesh): a linear fit, first order.
      Eigen::ColPivHouseholderQR<Eigen::MatrixXd> lin(a.leftCols(3));
      c = Eigen::MatrixXd::Zero(6, 2);
      c.topRows(3) = lin.solve(b);
    }
    // Slopes per unit length: φ's in (ξ, η) and the surface's (dimensionless).
    const double phi_x = c(1, 0) / h, phi_y = c(2, 0) / h;
    const Vector3d tx = t1 + c(1, 1) * nrm;
    const Vector3d ty = t2 + c(2, 1) * nrm;
    Eigen::Matrix2d gram;
    gram << tx.dot(tx), tx.dot(ty), ty.dot(tx), ty.dot(ty);
    const Eigen::Vector2d w = gram.ldlt().solve(Eigen::Vector2d(phi_x, phi_y));
    out.gradient[i] = w(0) * tx + w(1) * ty;
    out.normal[i] = tx.cross(ty).normalized();
  }
  return out;
}

std::vector<Vector3d> surface_velocity(const Mesh& mesh, const Eigen::VectorXd& phi,
                                       const Vector3d& onset) {
  const SurfaceGradient s = surface_gradient(mesh, phi);
  std::vector<Vector3d> v(mesh.size());
  for (int i = 0; i < mesh.size(); ++i) {
    const Vector3d& n = s.normal[i];
    v[i] = onset - onset.dot(n) * n + s.gradient[i];
  }
  return v;
}

}  // namespace tl::model
