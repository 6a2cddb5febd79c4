// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SMALL_HANDLES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SMALL_HANDLES_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/internal/Small_handles.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A handle of a surface that fits in a small geodesic ball (`small_handles()`): a tunnel or
/// a bridge of a few triangles, as scans leave where two sheets of the surface touch.
struct Small_handle
{
  /// the index of the vertex at the center of the smallest ball found to hold the handle
  std::size_t vertex = 0;
  /// the radius of that ball, along the edges, in the units of the mesh
  double radius = 0.;
  /// the genus of the faces of that ball (usually 1)
  int genus = 0;
};

namespace internal {

/// `small_handles()` on the arrays of a mesh, `radius` in the units of the mesh
inline std::vector<Small_handle> small_handles_of_arrays(const Triangle_mesh_arrays& m, double radius)
{
  std::vector<Small_handle> out;
  for(const Small_handle_ball& b : small_handle_balls(m, radius * m.scale)) {
    Small_handle h;
    h.vertex = std::size_t(b.seed);
    h.radius = b.radius / m.scale;
    h.genus = b.genus;
    out.push_back(h);
  }
  return out;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The handles of a triangle mesh that fit in a geodesic ball of radius `radius`.
///
/// A ball is the set of vertices within `radius` of a center vertex along the edges, with
/// the faces whose three corners lie in it; it holds a handle when those faces, seen as a
/// surface of their own, have a positive genus (a vertex where the faces only touch
/// themselves is no handle). Every handle that fits in a ball of radius `radius` is found, and
/// none that needs a ball larger than 1.5 `radius`. Each comes with the smallest ball found
/// around it; handles whose balls share faces are reported once. On a mesh of genus 0 the
/// answer is empty at once.
///
/// Quads of edge length h cannot keep a handle that fits in a ball of radius h: where
/// `quad_mesh()` loses the input's genus, these are the handles it lost
/// (`Quad_mesh_report::small_handles`).
///
/// The cost is about one ball of radius 1.5 `radius` per `radius` / 2 of surface, nothing on
/// a mesh of genus 0.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only, oriented consistently
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh
/// \param radius the radius of the balls, in the units of the mesh
/// \param np an optional sequence of named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and a \cgal 3D point as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in
///                           `[0, num_vertices(tm))`, the index `Small_handle::vertex` refers to}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input if `radius` is not positive and finite, if a face is not a
///         triangle or if the mesh has no area
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Small_handle> small_handles(const TriangleMesh& tm, double radius,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  if(!(radius > 0.) || !std::isfinite(radius))
    throw Invalid_input("small_handles: the radius must be positive and finite");
  if(num_faces(tm) == 0) return std::vector<Small_handle>();
  return internal::small_handles_of_arrays(internal::make_triangle_mesh_arrays(tm, np), radius);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
