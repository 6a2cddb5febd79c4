// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SYMMETRY_MAP_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SYMMETRY_MAP_H

#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/internal/Parallel_for.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A mirror plane in world coordinates.
struct Reflection_plane
{
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< a point of the plane
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); ///< the unit normal of the plane

  /// the plane x = 0
  Reflection_plane() = default;
  /// the plane of a kernel's `Plane_3` (its point and its normalized orthogonal vector); not
  /// explicit, so that a `Plane_3` can be passed wherever a `Reflection_plane` is taken
  /// (`reflection_symmetry_map()`, `mirror_symmetric_quad_mesh()`, ...)
  /// \throws Invalid_input if the plane is degenerate (a zero orthogonal vector)
  template <class Plane_3, class = decltype(std::declval<const Plane_3&>().orthogonal_vector())>
  Reflection_plane(const Plane_3& plane)
  {
    const auto p = plane.point();
    const auto n = plane.orthogonal_vector();
    point = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    normal = Eigen::Vector3d(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
    if(!(normal.norm() > 0.) || !normal.allFinite() || !point.allFinite())
      throw Invalid_input("the reflection plane is degenerate (no orthogonal vector)");
    normal.normalize();
  }
  /// the plane as the kernel's `Plane_3` (through `point`, orthogonal to `normal`)
  template <class Kernel>
  typename Kernel::Plane_3 plane_3() const
  {
    return typename Kernel::Plane_3(typename Kernel::Point_3(point.x(), point.y(), point.z()),
                                    typename Kernel::Vector_3(normal.x(), normal.y(), normal.z()));
  }

  /// the mirror image of the point `p`
  Eigen::Vector3d reflect_point(const Eigen::Vector3d& p) const
  {
    return p - 2. * (p - point).dot(normal) * normal;
  }
  /// the mirror image of the vector `v` (the differential of the reflection)
  Eigen::Vector3d reflect_vector(const Eigen::Vector3d& v) const
  {
    return v - 2. * v.dot(normal) * normal;
  }
};

namespace internal {

/// Closest-point queries on a FaceGraph, answered as barycentric combinations of the
/// vertices of the closest face (CGAL's AABB tree).
template <class TriangleMesh, class VertexPointMap>
class Closest_surface_point
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel K;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, VertexPointMap> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  typedef boost::graph_traits<TriangleMesh> GT;

public:
  Closest_surface_point(const TriangleMesh& tm, VertexPointMap vpm)
      : m_tm(tm), m_vpm(vpm), m_tree(faces(tm).first, faces(tm).second, tm, vpm)
  {
    // both trees built now: the queries are const and may run on several threads
    m_tree.build();
    m_tree.accelerate_distance_queries();
  }

  /// a point of the surface, in face `face`: the start of a search (`query()`)
  struct Hint
  {
    Eigen::Vector3d point;
    typename GT::face_descriptor face;
  };

  /// the closest point of the surface to p, its face and the barycentric weights of the
  /// face's vertices (in `vertices_around_face` order). `hint`, if given, is a point of the
  /// surface near the answer: the search starts from it (the answer is the same, found
  /// faster); `hint_out`, if given, receives the answer as a hint for a query nearby.
  template <class VertexIndexMap>
  Surface_point query(const Eigen::Vector3d& p, VertexIndexMap vim, double* squared_distance = nullptr,
                      typename GT::face_descriptor* face_out = nullptr, const Hint* hint = nullptr,
                      Hint* hint_out = nullptr) const
  {
    const Point q(p.x(), p.y(), p.z());
    const auto pp = hint ? m_tree.closest_point_and_primitive(
                               q, std::make_pair(Point(hint->point.x(), hint->point.y(), hint->point.z()), hint->face))
                         : m_tree.closest_point_and_primitive(q);
    const typename GT::face_descriptor f = pp.second;
    std::array<Eigen::Vector3d, 3> c;
    Surface_point s;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, m_tm), m_tm)) {
      const Point& x = get(m_vpm, v);
      c[i] = Eigen::Vector3d(CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z()));
      s.vertices[i] = static_cast<int>(get(vim, v));
      if(++i == 3) break;
    }
    const Eigen::Vector3d x(CGAL::to_double(pp.first.x()), CGAL::to_double(pp.first.y()),
                            CGAL::to_double(pp.first.z()));
    s.weights = clamped_barycentric(c, x);
    if(squared_distance) *squared_distance = (x - p).squaredNorm();
    if(face_out) *face_out = f;
    if(hint_out) *hint_out = Hint{x, f};
    return s;
  }

private:
  const TriangleMesh& m_tm;
  VertexPointMap m_vpm;
  Tree m_tree;
};

/// The closest-point queries on `tm`, with the vertex point map of `np`.
template <class TriangleMesh, class NamedParameters>
auto closest_surface_point(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  return Closest_surface_point<TriangleMesh, decltype(vpm)>(tm, vpm);
}

/// The vertex indices of `tm` in breadth-first order over its edges, component after
/// component, and the parent of each (the neighbor it was reached from, or -1 at the start
/// of a component): consecutive queries about neighbors start from each other's answers.
template <class TriangleMesh, class VertexIndexMap>
std::pair<std::vector<int>, std::vector<int> > breadth_first_vertices(const TriangleMesh& tm, VertexIndexMap vim)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const std::size_t nv = num_vertices(tm);
  std::vector<vertex_descriptor> by_index(nv);
  for(vertex_descriptor v : vertices(tm)) by_index[get(vim, v)] = v;
  std::vector<int> order, parent(nv, -1);
  std::vector<char> seen(nv, 0);
  order.reserve(nv);
  for(std::size_t s = 0; s < nv; ++s) {
    if(seen[s]) continue;
    seen[s] = 1;
    const std::size_t begin = order.size();
    order.push_back(static_cast<int>(s));
    for(std::size_t k = begin; k < order.size(); ++k) {
      const vertex_descriptor v = by_index[order[k]];
      if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) continue;
      for(auto h : CGAL::halfedges_around_target(v, tm)) {
        const int w = static_cast<int>(get(vim, source(h, tm)));
        if(seen[w]) continue;
        seen[w] = 1;
        parent[w] = order[k];
        order.push_back(w);
      }
    }
  }
  return {order, parent};
}

/// The mean distance from the mirror images across `plane` of the vertices `order` (of
/// positions `p`) to the surface of `closest`, each search starting from the answer of the
/// vertex's `parent` where it has one (`breadth_first_vertices()`: its mirror image is an
/// edge away, so the same closest points are found faster). The images go to `images` (per
/// vertex index) if it is not null; the mean is summed in the order of the indices.
/// The queries run on the hardware's threads, in blocks of `order` of a fixed size, each
/// block in order and starting from the answers of parents in the same block only: the
/// result does not depend on the number of threads.
template <class Closest, class VertexIndexMap>
double mirror_distance(const Closest& closest, const std::vector<Eigen::Vector3d>& p, VertexIndexMap vim,
                       const Reflection_plane& plane, const std::vector<int>& order, const std::vector<int>& parent,
                       std::vector<Surface_point>* images = nullptr)
{
  constexpr int block = 1024;
  std::vector<typename Closest::Hint> answer(p.size());
  std::vector<double> distance(p.size(), -1.);
  std::vector<int> position(p.size(), -1); // of every vertex in `order`
  for(std::size_t k = 0; k < order.size(); ++k) position[std::size_t(order[k])] = static_cast<int>(k);
  parallel_for(static_cast<int>(order.size()), thread_count(0), block, [&](int begin, int end) {
    for(int k = begin; k < end; ++k) {
      const int v = order[std::size_t(k)];
      double d2 = 0.;
      const int from = parent.empty() ? -1 : parent[v];
      const bool hinted = from >= 0 && position[std::size_t(from)] >= begin && position[std::size_t(from)] < k;
      const Surface_point s =
          closest.query(plane.reflect_point(p[v]), vim, &d2, nullptr, hinted ? &answer[from] : nullptr, &answer[v]);
      if(images) (*images)[v] = s;
      distance[v] = std::sqrt(d2);
    }
  });
  double sum = 0.;
  std::size_t n = 0;
  for(double d : distance)
    if(d >= 0.) {
      sum += d;
      ++n;
    }
  return n == 0 ? 0. : sum / double(n);
}

template <class TriangleMesh, class NamedParameters>
std::vector<Eigen::Vector3d> vertex_positions(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<Eigen::Vector3d> out(num_vertices(tm));
  Index_range_check vertex_index(out.size(), "vertex");
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    out[vertex_index(get(vim, v))] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                       CGAL::to_double(p.z()));
  }
  vertex_index.check_complete();
  return out;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The self-map of the reflection across `plane`, mapped back onto the surface by closest
/// point: every vertex goes to the closest surface point of its mirror image, as a point in
/// a face with barycentric weights (SPEC 8, `--symmetry`). If `mean_distance` is given, it
/// receives the mean distance (over the vertices, in the units of the mesh) of the mirror
/// images to the surface: 0 for an exact symmetry.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh, the source and the target of the map
/// \param plane the mirror plane, in the coordinates of `tm`
/// \param np an optional sequence of named parameters among the ones listed below
/// \param mean_distance if not null, receives the mean distance of the mirror images to the surface
/// \return the self-map, one image per vertex (a face of `tm` and barycentric weights)
/// \throws Invalid_input if the plane has no unit normal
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
///                           `[0, num_vertices(tm))`, the vertex order of the map}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Pointwise_map reflection_symmetry_map(const TriangleMesh& tm, const Reflection_plane& plane,
                                      const NamedParameters& np = CGAL::parameters::default_values(),
                                      double* mean_distance = nullptr)
{
  if(!plane.point.allFinite() || !plane.normal.allFinite() || std::abs(plane.normal.norm() - 1.) > 1e-6)
    throw Invalid_input("the reflection plane must have a finite point and a unit normal");
  const auto closest = internal::closest_surface_point(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::vector<Eigen::Vector3d> p = internal::vertex_positions(tm, np);
  const auto [order, parent] = internal::breadth_first_vertices(tm, vim);
  Pointwise_map phi;
  phi.number_of_target_vertices = static_cast<int>(p.size());
  phi.images.resize(p.size());
  const double mean = internal::mirror_distance(closest, p, vim, plane, order, parent, &phi.images);
  if(mean_distance) *mean_distance = mean;
  return phi;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The plane through the area centroid of the mesh normal to the world axis `axis`
/// (0 = x, 1 = y, 2 = z).
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh
/// \param axis 0, 1 or 2 (x, y, z); any other value throws `Invalid_input`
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
///                           `[0, num_vertices(tm))`, the vertex order of the map}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Reflection_plane axis_reflection_plane(const TriangleMesh& tm, int axis,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  if(axis < 0 || axis > 2) throw Invalid_input("the axis of the reflection plane must be 0 (x), 1 (y) or 2 (z), not " + std::to_string(axis));
  const std::vector<Eigen::Vector3d> p = internal::vertex_positions(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0.;
  for(auto f : faces(tm)) {
    std::array<Eigen::Vector3d, 3> x;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
      x[i] = p[get(vim, v)];
      if(++i == 3) break;
    }
    const double a = 0.5 * (x[1] - x[0]).cross(x[2] - x[0]).norm();
    c += a * (x[0] + x[1] + x[2]) / 3.;
    area += a;
  }
  Reflection_plane plane;
  plane.point = area > 0. ? Eigen::Vector3d(c / area) : Eigen::Vector3d::Zero();
  plane.normal = Eigen::Vector3d::Unit(axis);
  return plane;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The best mirror plane among candidates through the area centroid: normal to the x, y
/// and z axes and to the three principal axes of the vertex cloud. The best plane is the
/// one whose mirror images of the vertices lie closest to the surface on average (the
/// `mean_distance` of `reflection_symmetry_map()`). The candidates are compared on at most
/// about 4096 vertices, and those within 25% of the best again on all the vertices: on a
/// mesh with a clear symmetry, about two closest-point maps in all.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only
/// \tparam NamedParameters a sequence of named parameters
/// \param tm the mesh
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
///                           `[0, num_vertices(tm))`, the vertex order of the map}
///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Reflection_plane best_reflection_plane(const TriangleMesh& tm,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  const std::vector<Eigen::Vector3d> p = internal::vertex_positions(tm, np);
  Reflection_plane base = axis_reflection_plane(tm, 0, np);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& x : p) cov += (x - base.point) * (x - base.point).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  std::vector<Eigen::Vector3d> normals = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                          Eigen::Vector3d::UnitZ()};
  for(int i = 0; i < 3; ++i) normals.push_back(es.eigenvectors().col(i).normalized());
  const auto closest = internal::closest_surface_point(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  std::vector<Reflection_plane> candidates(normals.size(), base);
  for(std::size_t i = 0; i < normals.size(); ++i) candidates[i].normal = normals[i];
  // every candidate measured on at most about 4096 vertices (evenly spread over the indices);
  // those within a quarter of the best measured again on all of them, the first best kept
  const std::size_t stride = (std::max)(std::size_t(1), p.size() / 4096);
  std::vector<int> sample;
  for(std::size_t v = 0; v < p.size(); v += stride) sample.push_back(static_cast<int>(v));
  std::vector<double> measured(candidates.size());
  for(std::size_t i = 0; i < candidates.size(); ++i)
    measured[i] = internal::mirror_distance(closest, p, vim, candidates[i], sample, {});
  if(stride > 1) {
    const double best_sampled = *std::min_element(measured.begin(), measured.end());
    const auto [order, parent] = internal::breadth_first_vertices(tm, vim);
    for(std::size_t i = 0; i < candidates.size(); ++i)
      measured[i] = measured[i] <= 1.25 * best_sampled
                        ? internal::mirror_distance(closest, p, vim, candidates[i], order, parent)
                        : std::numeric_limits<double>::infinity();
  }
  return candidates[std::min_element(measured.begin(), measured.end()) - measured.begin()];
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
