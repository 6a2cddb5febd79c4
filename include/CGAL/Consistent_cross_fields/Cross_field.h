// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_CROSS_FIELD_H
#define CGAL_CONSISTENT_CROSS_FIELDS_CROSS_FIELD_H

#include <CGAL/Consistent_cross_fields/connection.h>

#include <Eigen/Core>

#include <array>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A designed cross field on one shape.
///
/// Its topology (the singularities) is that of its period jumps: across edge i of face f,
/// into the neighbor g, the cross of g is \f$ i^k \f$ times the cross of f moved to g by the
/// discrete Levi-Civita connection, up to a turn. Without `period_jumps`, k is the rotation
/// that makes the turn smallest (below 45 degrees), the field's own matching; the
/// simplification at the scale of the quads (`simplify_singularities()`) fixes them instead,
/// as MIQ does (Bommes et al. 2009), so that a field re-solved on a noisy mesh keeps the
/// singularities it was given where it has to turn by more than that across an edge.
struct Cross_field
{
  Eigen::VectorXd power;          ///< y: the power vectors, 2 reals per face, in the face frames
  std::vector<Complex> crosses;   ///< one unit vector of the cross per face, in the face frames
  std::vector<int> indices;       ///< per vertex, in quarters (those of the period jumps)
  /// empty, or per face and edge the period jump k in {0, 1, 2, 3} of `crosses` (see above);
  /// across a boundary edge 0
  std::vector<std::array<int, 3> > period_jumps;
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
