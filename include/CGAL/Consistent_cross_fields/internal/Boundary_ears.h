// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Ears of a mesh with boundary: faces with two boundary edges. Where the seamless map gives
// both boundary edges of an ear one integer line, the ear lies flat on that line: zero
// parameter area, its tip between its other two corners. It is then a sliver of the boundary
// line, not a fold, and the quad vertices on its third edge belong on its two boundary edges.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_BOUNDARY_EARS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_BOUNDARY_EARS_H

#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <array>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The corner of face f whose two edges are boundary edges (the tip of an ear), or -1.
inline int ear_tip(const Triangle_mesh_arrays& m, int f)
{
  for(int i = 0; i < 3; ++i)
    if(m.neighbor[f][i] < 0 && m.neighbor[f][(i + 2) % 3] < 0) return i;
  return -1;
}

/// Whether face f is an ear that lies flat on one integer line of the map: its three corners
/// `uv` share a u or a v exactly, no two of them on one point, and its tip strictly between
/// the other two corners.
inline bool is_flat_boundary_ear(const Triangle_mesh_arrays& m, const std::array<std::array<double, 2>, 3>& uv, int f)
{
  const int tip = ear_tip(m, f);
  if(tip < 0) return false;
  const auto& t = uv[tip];
  const auto& a = uv[(tip + 1) % 3];
  const auto& b = uv[(tip + 2) % 3];
  for(int k = 0; k < 2; ++k)
    if(a[k] == t[k] && b[k] == t[k]) // on the line of constant coordinate k
      return (a[1 - k] - t[1 - k]) * (b[1 - k] - t[1 - k]) < 0.;
  return false;
}

/// Whether face f is inverted in the map p: `Seamless_parametrization::is_flipped()`, other
/// than an ear flat on its boundary line (`is_flat_boundary_ear()`).
inline bool is_inverted_face(const Triangle_mesh_arrays& m, const Seamless_parametrization& p, int f)
{
  return p.is_flipped(f) && !is_flat_boundary_ear(m, p.uv[f], f);
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_BOUNDARY_EARS_H
