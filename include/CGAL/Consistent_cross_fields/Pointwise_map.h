// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_POINTWISE_MAP_H
#define CGAL_CONSISTENT_CROSS_FIELDS_POINTWISE_MAP_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A point of a target surface, as a convex combination of (at most three) target vertices:
/// a vertex (weights 1, 0, 0) or a point in a face (its barycentric coordinates).
struct Surface_point
{
  /// indices of the target vertices (0-based, in the order of the target mesh); for a point
  /// in a face, the face's three vertices in any order
  std::array<int, 3> vertices = {{0, 0, 0}};
  /// the weight of each of `vertices`: non-negative, summing to 1
  std::array<double, 3> weights = {{1., 0., 0.}};

  /// the point at target vertex `v`
  static Surface_point at_vertex(int v) { return Surface_point{{{v, v, v}}, {{1., 0., 0.}}}; }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The position of the surface point `s`, given the positions of the target vertices:
/// \f$ \sum_k w_k \, p_{v_k} \f$. `points[i]` is the position of target vertex `i`, an
/// `Eigen::Vector3d` (as in `Triangle_mesh_arrays::points`); the indices of `s` are not
/// checked (see `check_pointwise_map()`).
template <class PointRange>
Eigen::Vector3d surface_point_position(const Surface_point& s, const PointRange& points)
{
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for(int k = 0; k < 3; ++k) x += s.weights[k] * points[std::size_t(s.vertices[k])];
  return x;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// A pointwise map \f$ \phi : M_{source} \to M_{target} \f$ given at the source vertices:
/// `images[v]` is \f$ \phi(v) \f$. A self-map (symmetry) has the same mesh on both sides.
struct Pointwise_map
{
  /// one image per source vertex, in the order of the source mesh
  std::vector<Surface_point> images;
  /// the number of vertices of the target mesh (the range of the indices of `images`)
  int number_of_target_vertices = 0;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// Checks that `phi` is a map from a mesh of `source_vertices` vertices into a mesh of
/// `target_vertices` vertices: one image per source vertex, `number_of_target_vertices` equal to
/// `target_vertices`, and every image a point of the target: vertex indices in
/// [0, `target_vertices`), weights finite, non-negative (down to -1e-9) and summing to 1 within
/// 1e-6. `what` names the map in the message.
/// \throws Invalid_input naming the first vertex whose image is wrong, and why
inline void check_pointwise_map(const Pointwise_map& phi, int source_vertices, int target_vertices,
                                const std::string& what = "the map")
{
  if(int(phi.images.size()) != source_vertices)
    throw Invalid_input(what + " has " + std::to_string(phi.images.size()) + " images, one per source vertex (" +
                        std::to_string(source_vertices) + ") expected");
  if(phi.number_of_target_vertices != target_vertices)
    throw Invalid_input(what + " is into a mesh of " + std::to_string(phi.number_of_target_vertices) +
                        " vertices, its target has " + std::to_string(target_vertices));
  for(std::size_t v = 0; v < phi.images.size(); ++v) {
    const Surface_point& x = phi.images[v];
    const std::string at = what + ": the image of vertex " + std::to_string(v);
    double sum = 0.;
    for(int i = 0; i < 3; ++i) {
      if(x.vertices[i] < 0 || x.vertices[i] >= target_vertices)
        throw Invalid_input(at + " refers to vertex " + std::to_string(x.vertices[i]) + ", out of [0, " +
                            std::to_string(target_vertices) + ")");
      if(!std::isfinite(x.weights[i]) || x.weights[i] < -1e-9)
        throw Invalid_input(at + " has the weight " + std::to_string(x.weights[i]) +
                            " (barycentric weights are finite and non-negative)");
      sum += x.weights[i];
    }
    if(std::abs(sum - 1.) > 1e-6)
      throw Invalid_input(at + " has weights summing to " + std::to_string(sum) + ", not 1");
  }
}

namespace internal {

/// The barycentric coordinates of x (a point on or near the plane of the triangle c) in
/// the triangle, clamped to [0, 1] and renormalized: a convex combination of the corners.
inline std::array<double, 3> clamped_barycentric(const std::array<Eigen::Vector3d, 3>& c, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d e1 = c[1] - c[0], e2 = c[2] - c[0], d = x - c[0];
  const double a = e1.dot(e1), b = e1.dot(e2), cc = e2.dot(e2), p = d.dot(e1), q = d.dot(e2);
  const double det = a * cc - b * b;
  std::array<double, 3> w = {{1., 0., 0.}};
  if(det > 1e-300) {
    const double l1 = (cc * p - b * q) / det, l2 = (a * q - b * p) / det;
    w = {{1. - l1 - l2, l1, l2}};
  }
  double s = 0.;
  for(double& x_ : w) {
    x_ = (std::max)(0., (std::min)(1., x_));
    s += x_;
  }
  for(double& x_ : w) x_ /= (s > 0. ? s : 1.);
  return w;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The functional map of \f$ \phi \f$ in the full (hat) basis: the pull-back
/// \f$ f \mapsto f \circ \phi \f$, a sparse \f$ |V_{source}| \times |V_{target}| \f$ matrix
/// with the barycentric weights of the images (SPEC 3). For \f$ \phi_{21} : M_2 \to M_1 \f$
/// it is \f$ C_{12} \f$, which takes functions on \f$ M_1 \f$ to functions on \f$ M_2 \f$.
///
/// \param phi the pointwise map
/// \return the \f$ |V_{source}| \times |V_{target}| \f$ pull-back matrix (rows sum to 1)
/// \throws Invalid_input if an image is not a point of the target (`check_pointwise_map()`)
inline Sparse_matrix pull_back_matrix(const Pointwise_map& phi)
{
  check_pointwise_map(phi, int(phi.images.size()), phi.number_of_target_vertices);
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(3 * phi.images.size());
  for(std::size_t v = 0; v < phi.images.size(); ++v)
    for(int i = 0; i < 3; ++i)
      if(phi.images[v].weights[i] != 0.)
        t.emplace_back(int(v), phi.images[v].vertices[i], phi.images[v].weights[i]);
  Sparse_matrix C(int(phi.images.size()), phi.number_of_target_vertices);
  C.setFromTriplets(t.begin(), t.end());
  return C;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
