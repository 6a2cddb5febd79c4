// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The normal of a triangle mesh under a point near it, as quad_mesh_quality() and the stages
// that improve the quads judge a corner: the normal of the face that holds the closest point.
// Where the closest point lies on an edge or a vertex, that face is not unique (the point
// above a ridge is as close to both sides): the normal is then the mean of the unit normals
// of all the faces through the closest point, weighted by their angles there, so that the
// answer does not depend on which of them a search happens to return first.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_NORMAL_UNDER_POINT_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_NORMAL_UNDER_POINT_H

#include <CGAL/Bbox_3.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// the unit normal of the triangle `t`, zero if it is degenerate
inline Eigen::Vector3d triangle_unit_normal(const std::array<Eigen::Vector3d, 3>& t)
{
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double l = n.norm();
  return l > 0. ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero();
}

/// Whether the point `c` of triangle `t` lies on one of its edges (or vertices), up to a
/// relative tolerance: its smallest barycentric coordinate is nearly 0.
inline bool on_triangle_border(const Eigen::Vector3d& c, const std::array<Eigen::Vector3d, 3>& t)
{
  const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
  const double area2 = n.squaredNorm();
  if(!(area2 > 0.)) return true;
  double smallest = 1.;
  for(int i = 0; i < 3; ++i) {
    const double b = ((t[(i + 2) % 3] - t[(i + 1) % 3]).cross(c - t[(i + 1) % 3])).dot(n) / area2;
    smallest = (std::min)(smallest, b);
  }
  return smallest < 1e-7;
}

/// The normal under a point whose closest point on the mesh is `c`, on the face `face` (see
/// the top of this file). `tree` is an AABB tree of the faces; `corners(id)` gives the three
/// corners of the face of primitive id `id`, in world coordinates.
template <class Tree, class Id, class Corners>
Eigen::Vector3d normal_under_point(const Tree& tree, const Eigen::Vector3d& c, const Id& face, const Corners& corners)
{
  const std::array<Eigen::Vector3d, 3> t = corners(face);
  if(!on_triangle_border(c, t)) return triangle_unit_normal(t);
  double size = 0.;
  for(int i = 0; i < 3; ++i) size = (std::max)(size, (t[(i + 1) % 3] - t[i]).norm());
  const double r = 1e-9 * size + 1e-14 * c.cwiseAbs().maxCoeff();
  std::vector<Id> through;
  tree.all_intersected_primitives(CGAL::Bbox_3(c.x() - r, c.y() - r, c.z() - r, c.x() + r, c.y() + r, c.z() + r),
                                  std::back_inserter(through));
  // each face weighted by its angle at the point: pi on an edge, its corner's angle at a
  // vertex (the tessellation around a vertex does not change the mean)
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for(const Id& id : through) {
    const std::array<Eigen::Vector3d, 3> u = corners(id);
    double weight = M_PI;
    for(int i = 0; i < 3; ++i)
      if((u[i] - c).norm() <= 2. * r) {
        const Eigen::Vector3d a = u[(i + 1) % 3] - u[i], b = u[(i + 2) % 3] - u[i];
        weight = std::atan2(a.cross(b).norm(), a.dot(b));
      }
    sum += weight * triangle_unit_normal(u);
  }
  if(through.empty()) sum = triangle_unit_normal(t);
  const double l = sum.norm();
  return l > 1e-12 ? Eigen::Vector3d(sum / l) : Eigen::Vector3d::Zero();
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_NORMAL_UNDER_POINT_H
