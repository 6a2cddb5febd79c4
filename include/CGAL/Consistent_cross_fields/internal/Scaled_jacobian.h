// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The scaled Jacobian of a quad corner against the normal of the surface, as SPEC 5 measures
// it: shared by quad_mesh_quality() and the relaxation of the quad vertices, which must judge
// a corner the same way; and the conformal quality of a corner, which the untangling of the
// corners minimizes a barrier of.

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

/// The conformal quality of the corner `p` with next neighbour `a` and previous neighbour `b`
/// against the unit normal `n`: 2 n.((a - p) x (b - p)) / (|a - p|^2 + |b - p|^2), in [-1, 1],
/// 1 only for a square corner (a right angle between edges of the same length); 0 if both
/// edges have length 0.
inline double conformal_corner_quality(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                       const Eigen::Vector3d& n)
{
  const Eigen::Vector3d ea = a - p, eb = b - p;
  const double s = ea.squaredNorm() + eb.squaredNorm();
  return s > 0. ? 2. * n.dot(ea.cross(eb)) / s : 0.;
}

/// How the relaxation and the untangling of the quad vertices judge a corner whose scaled
/// Jacobian is `j` and conformal quality `q` (against the same normal): min(j, w q). The
/// scaled Jacobian judges the angle alone, and a quad whose edge collapses to a point keeps
/// two corners of 90 degrees there; w q = j 2 w r / (1 + r^2) for the ratio r < 1 of the two
/// edges, below j only where r is under about 1 / (2 w). So the measure is the scaled
/// Jacobian on the quads of a grid, and falls to 0 as an edge collapses.
inline double relaxation_corner_measure(double j, double q, double w) { return j < w * q ? j : w * q; }

/// the weight w of `relaxation_corner_measure()` in the relaxation: an edge under about 1/16
/// of the other edge at its corner lowers the corner (measured on libcgal-demo's meshes: 3,
/// about 1/6, held the relaxation back on coarse quads, 30 of 46 runs valid at 4% of the
/// diagonal against 28)
constexpr double relaxation_edge_weight = 8.;
/// the weight w of `relaxation_corner_measure()` in the penalty of the untangling
/// (`corner_penalty()`): an edge under about 1/6 of the other
constexpr double untangling_edge_weight = 3.;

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
