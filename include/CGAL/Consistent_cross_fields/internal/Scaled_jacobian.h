// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The scaled Jacobian of a quad corner against the normal of the surface, as SPEC 5 measures
// it: shared by quad_mesh_quality() and the relaxation of the quad vertices, which must judge
// a corner the same way.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_SCALED_JACOBIAN_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_SCALED_JACOBIAN_H

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The scaled Jacobian of the corner `p` whose neighbours are `a` (next) and `b` (previous)
/// in the face's orientation, against the unit normal `n`: 0 if an edge has length 0.
inline double scaled_jacobian(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                              const Eigen::Vector3d& n)
{
  const double la = (a - p).norm(), lb = (b - p).norm();
  if(!(la > 0.) || !(lb > 0.)) return 0.;
  return n.dot((a - p).cross(b - p)) / (la * lb);
}

/// The point just inside the corner `p` (neighbours `a` and `b`) whose closest input face
/// gives the corner's normal: 1% along the sum of its two edges, so that at a crease of the
/// input it is the normal of the side the quad lies on.
inline Eigen::Vector3d corner_probe_point(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return p + 0.01 * ((a - p) + (b - p));
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_SCALED_JACOBIAN_H
