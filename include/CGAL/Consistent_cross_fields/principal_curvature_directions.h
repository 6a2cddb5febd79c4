// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_PRINCIPAL_CURVATURE_DIRECTIONS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_PRINCIPAL_CURVATURE_DIRECTIONS_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>

#include <Eigen/Dense>

#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// Principal curvatures of one face: \f$ k_1 \ge k_2 \f$ and the direction of \f$ k_1 \f$
/// (a unit complex number in the face frame), on the mesh scaled to unit area.
struct Face_curvature
{
  double k1 = 0.; ///< the larger principal curvature
  double k2 = 0.; ///< the smaller principal curvature
  Complex direction = Complex(1., 0.); ///< the direction of `k1`, a unit complex number in the face frame
};

/// \ingroup PkgConsistentCrossFieldsRef
/// Per-face principal curvatures and directions (Rusinkiewicz 2004).
///
/// The second fundamental form of every face is the least-squares fit of the variation of
/// the (angle-weighted) vertex normals along its three edges; the 3D tensors of the faces
/// that share a vertex with f are averaged with area weights and projected on f's plane,
/// which smooths the per-face estimate as Rusinkiewicz's vertex averaging does.
///
/// \param m the mesh (`Cross_field_shape::mesh()`, unit total area)
/// \param frames its face frames, in which the directions are expressed
inline std::vector<Face_curvature>
principal_curvatures(const Triangle_mesh_arrays& m, const Face_frames& frames)
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  // angle-weighted vertex normals
  std::vector<Eigen::Vector3d> vn(nv, Eigen::Vector3d::Zero());
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const Eigen::Vector3d a = m.corner(f, (i + 1) % 3) - m.corner(f, i);
      const Eigen::Vector3d b = m.corner(f, (i + 2) % 3) - m.corner(f, i);
      const double na = a.norm(), nb = b.norm();
      if(na > 0. && nb > 0.) {
        const double c = std::max(-1., std::min(1., a.dot(b) / (na * nb)));
        vn[m.faces[f][i]] += std::acos(c) * frames.normal(f);
      }
    }
  for(Eigen::Vector3d& n : vn) {
    if(n.norm() > 0.) n.normalize();
  }

  // per-face 3D shape operator
  std::vector<Eigen::Matrix3d> tensor(nf);
  for(int f = 0; f < nf; ++f) {
    const Eigen::Vector3d& u = frames.first_axis(f);
    const Eigen::Vector3d& v = frames.second_axis(f);
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for(int i = 0; i < 3; ++i) {
      const int a = m.faces[f][(i + 1) % 3], b = m.faces[f][(i + 2) % 3];
      const Eigen::Vector3d e = m.points[b] - m.points[a];
      const Eigen::Vector3d dn = vn[b] - vn[a];
      const double eu = e.dot(u), ev = e.dot(v), du = dn.dot(u), dv = dn.dot(v);
      // II [eu ev]^T = [du dv]^T with II = [[x0 x1][x1 x2]]
      Eigen::Vector3d r1(eu, ev, 0.), r2(0., eu, ev);
      N += r1 * r1.transpose() + r2 * r2.transpose();
      r += r1 * du + r2 * dv;
    }
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    if(std::abs(N.determinant()) > 1e-30) x = N.ldlt().solve(r);
    tensor[f] = x(0) * u * u.transpose() + x(1) * (u * v.transpose() + v * u.transpose()) +
                x(2) * v * v.transpose();
  }

  // average over the faces sharing a vertex, with area weights
  std::vector<Eigen::Matrix3d> vertex_tensor(nv, Eigen::Matrix3d::Zero());
  std::vector<double> vertex_area(nv, 0.);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      vertex_tensor[m.faces[f][i]] += frames.area(f) * tensor[f];
      vertex_area[m.faces[f][i]] += frames.area(f);
    }
  std::vector<Face_curvature> out(nf);
  for(int f = 0; f < nf; ++f) {
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    double w = 0.;
    for(int i = 0; i < 3; ++i) {
      T += vertex_tensor[m.faces[f][i]];
      w += vertex_area[m.faces[f][i]];
    }
    if(w > 0.) T /= w;
    const Eigen::Vector3d& u = frames.first_axis(f);
    const Eigen::Vector3d& v = frames.second_axis(f);
    Eigen::Matrix2d S;
    S << u.dot(T * u), u.dot(T * v), v.dot(T * u), v.dot(T * v);
    S = 0.5 * (S + S.transpose()).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
    out[f].k1 = es.eigenvalues()(1);
    out[f].k2 = es.eigenvalues()(0);
    const Eigen::Vector2d d = es.eigenvectors().col(1);
    out[f].direction = Complex(d(0), d(1));
    if(std::abs(out[f].direction) > 0.) out[f].direction /= std::abs(out[f].direction);
    else out[f].direction = Complex(1., 0.);
  }
  return out;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
