// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INVERSE_POINTWISE_MAP_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INVERSE_POINTWISE_MAP_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The inverse of a pointwise map \f$ \phi : M_s \to M_t \f$, to derive the missing direction
/// of a pair: every source face is mapped to the triangle of the images of its corners
/// (points of the target surface); each target vertex q goes to the point of that image
/// soup closest to q (CGAL's AABB tree), and its barycentric coordinates in the image
/// triangle, put on the source face, give \f$ \phi^{-1}(q) \f$. Where \f$ \phi \f$ is a
/// bijection this is exact up to the piecewise linear interpolation of \f$ \phi \f$; where
/// it folds or misses parts of the target, the closest image is used. The result maps the
/// target's vertices into the source.
///
/// \param source the mesh of the source of `phi` (`Cross_field_shape::mesh()`)
/// \param target the mesh of its target
/// \param phi the map to invert, one image per vertex of `source`
/// \return \f$ \phi^{-1} \f$, one image (a face of `source` and barycentric weights) per vertex of `target`
/// \throws Invalid_input if `phi` collapses every face
inline Pointwise_map inverse_pointwise_map(const Triangle_mesh_arrays& source,
                                           const Triangle_mesh_arrays& target, const Pointwise_map& phi)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef K::Triangle_3 Triangle;
  typedef std::vector<Triangle>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

  auto image = [&](int v) {
    const Eigen::Vector3d p = surface_point_position(phi.images[v], target.points);
    return K::Point_3(p.x(), p.y(), p.z());
  };
  std::vector<Triangle> soup;
  std::vector<int> face_of;
  soup.reserve(source.number_of_faces());
  for(int f = 0; f < source.number_of_faces(); ++f) {
    const Triangle t(image(source.faces[f][0]), image(source.faces[f][1]), image(source.faces[f][2]));
    if(t.is_degenerate()) continue; // a face collapsed by the map holds no target point alone
    soup.push_back(t);
    face_of.push_back(f);
  }
  Pointwise_map inv;
  inv.number_of_target_vertices = source.number_of_vertices();
  inv.images.resize(target.number_of_vertices());
  if(soup.empty()) throw Invalid_input("the map collapses every face: it cannot be inverted");
  Tree tree(soup.begin(), soup.end());
  tree.accelerate_distance_queries();
  auto E = [](const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); };
  for(int q = 0; q < target.number_of_vertices(); ++q) {
    const Eigen::Vector3d& x = target.points[q];
    const auto pp = tree.closest_point_and_primitive(K::Point_3(x.x(), x.y(), x.z()));
    const std::size_t i = static_cast<std::size_t>(pp.second - soup.begin());
    const Triangle& t = soup[i];
    const std::array<double, 3> w =
        internal::clamped_barycentric({{E(t[0]), E(t[1]), E(t[2])}}, E(pp.first)); // in the image triangle
    const int f = face_of[i];
    Surface_point s;
    s.vertices = source.faces[f];
    s.weights = w;
    inv.images[q] = s;
  }
  return inv;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
