// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one place where the generic FaceGraph is read. Every numerical stage of the package
// works on these plain arrays (as in Directional), indexed by the vertex and face index
// maps of the input, so that a FaceGraph model is traversed once.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_TRIANGLE_MESH_ARRAYS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_TRIANGLE_MESH_ARRAYS_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
/// \ingroup PkgConsistentCrossFieldsRef
/// A triangle mesh as plain arrays, with coordinates normalized to unit total area: the form
/// in which every numerical stage of the package reads a mesh (`Cross_field_shape::mesh()`),
/// indexed by the vertex and face index maps of the input.
///
/// Corner `i` of face `f` is `faces[f][i]`; edge `i` of `f` goes from corner `i` to corner
/// `(i+1)%3`. `neighbor[f][i]` is the face across edge `i` (or -1 on the boundary) and
/// `neighbor_edge[f][i]` the index of the same edge in that face.
struct Triangle_mesh_arrays
{
  std::vector<Eigen::Vector3d> points;              ///< normalized: (world - `center`) * `scale`
  std::vector<std::array<int, 3> > faces;           ///< the three vertices of every face
  std::vector<std::array<int, 3> > neighbor;        ///< the face across every edge, or -1
  std::vector<std::array<int, 3> > neighbor_edge;   ///< the index of every edge in its neighbor
  std::vector<char> vertex_on_boundary;             ///< 1 for the vertices on the boundary
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); ///< the area-weighted centroid of the input
  double scale = 1.;                                ///< world lengths times `scale` = normalized

  /// the number of vertices
  int number_of_vertices() const { return static_cast<int>(points.size()); }
  /// the number of faces
  int number_of_faces() const { return static_cast<int>(faces.size()); }
  /// the normalized position of corner `i` of face `f`
  const Eigen::Vector3d& corner(int f, int i) const { return points[faces[f][i]]; }
  /// the edge vector from corner `i` to corner `i+1` of face `f`
  Eigen::Vector3d edge(int f, int i) const { return corner(f, (i + 1) % 3) - corner(f, i); }
  /// the world position of the normalized point `p`
  Eigen::Vector3d to_world(const Eigen::Vector3d& p) const { return center + p / scale; }
};

namespace internal {

typedef Consistent_cross_fields::Triangle_mesh_arrays Triangle_mesh_arrays;

/// Computes `neighbor`, `neighbor_edge` and `vertex_on_boundary` from `faces`. Throws
/// `Invalid_input` if an oriented edge is used twice (non-manifold or inconsistently
/// oriented faces). Vertices that no face uses are allowed (and not on the boundary).
inline void compute_adjacency(Triangle_mesh_arrays& m)
{
  const int nf = m.number_of_faces();
  const int nv = m.number_of_vertices();
  // adjacency through a vertex-sorted list of oriented edges
  std::vector<int> first(nv + 1, 0);
  for(const auto& t : m.faces)
    for(int i = 0; i < 3; ++i) ++first[t[i] + 1];
  for(int v = 0; v < nv; ++v) first[v + 1] += first[v];
  std::vector<int> fill(first.begin(), first.end() - 1), out_face(3 * nf), out_edge(3 * nf);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int k = fill[m.faces[f][i]]++;
      out_face[k] = f;
      out_edge[k] = i;
    }
  m.neighbor.assign(nf, {-1, -1, -1});
  m.neighbor_edge.assign(nf, {-1, -1, -1});
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int a = m.faces[f][i], b = m.faces[f][(i + 1) % 3];
      int found = 0;
      for(int k = first[a]; k < first[a + 1]; ++k) {
        const int g = out_face[k], j = out_edge[k];
        if(g != f && m.faces[g][(j + 1) % 3] == b)
          throw Invalid_input("edge (" + std::to_string(a) + ", " + std::to_string(b) +
                              ") is used twice in the same direction: the mesh is "
                              "non-manifold or not consistently oriented");
      }
      for(int k = first[b]; k < first[b + 1]; ++k) {
        const int g = out_face[k], j = out_edge[k];
        if(m.faces[g][(j + 1) % 3] == a) {
          if(++found > 1)
            throw Invalid_input("edge (" + std::to_string(a) + ", " + std::to_string(b) +
                                ") has more than two incident faces: the mesh is "
                                "non-manifold");
          m.neighbor[f][i] = g;
          m.neighbor_edge[f][i] = j;
        }
      }
    }
  m.vertex_on_boundary.assign(nv, 0);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(m.neighbor[f][i] < 0) {
        m.vertex_on_boundary[m.faces[f][i]] = 1;
        m.vertex_on_boundary[m.faces[f][(i + 1) % 3]] = 1;
      }
}

/// Refuses edges of zero length (coincident vertices joined by an edge) on the mesh scaled to
/// unit area: the direction of such an edge is undefined, and so are the angles of its faces
/// at its ends, the transport of the connection across it and the indices of its vertices
/// (the index sum of a sphere with one such edge came out 3). Zero-area triangles with three
/// distinct vertices (needles, caps) keep defined angles and are taken.
inline void check_edge_lengths(const Triangle_mesh_arrays& m)
{
  const int nf = m.number_of_faces();
  double mean = 0.;
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) mean += (m.corner(f, (i + 1) % 3) - m.corner(f, i)).norm();
  mean /= std::max(1, 3 * nf);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int a = m.faces[f][i], b = m.faces[f][(i + 1) % 3];
      if(a == b || !((m.points[a] - m.points[b]).norm() > 1e-12 * mean))
        throw Invalid_input("vertices " + std::to_string(a) + " and " + std::to_string(b) + " of face " +
                            std::to_string(f) + " coincide: an edge of zero length has no direction, so the "
                            "indices of its vertices are undefined; merge such vertices first (for instance "
                            "with CGAL::Polygon_mesh_processing::remove_degenerate_edges())");
    }
}

/// Fills the arrays from plain coordinates and faces (0-based), then computes adjacency and
/// the normalization. Throws `Invalid_input` if an oriented edge is used twice
/// (non-manifold or inconsistently oriented input).
inline void finish_triangle_mesh_arrays(Triangle_mesh_arrays& m)
{
  const int nf = m.number_of_faces();
  // area-weighted centroid and total area
  double area = 0.;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(int f = 0; f < nf; ++f) {
    const Eigen::Vector3d& a = m.corner(f, 0);
    const Eigen::Vector3d& b = m.corner(f, 1);
    const Eigen::Vector3d& d = m.corner(f, 2);
    const double af = 0.5 * (b - a).cross(d - a).norm();
    area += af;
    c += af * (a + b + d) / 3.;
  }
  if(!(area > 0.) || !std::isfinite(area))
    throw Invalid_input("the mesh has zero or non-finite total area");
  c /= area;
  m.center = c;
  m.scale = 1. / std::sqrt(area);
  for(Eigen::Vector3d& p : m.points) p = (p - c) * m.scale;
  check_edge_lengths(m);
  compute_adjacency(m);
}

/// Checks that an index map numbers n elements 0..n-1, each once (a `CGAL::Surface_mesh` with
/// removed elements not yet collected numbers them with gaps, past the end of any array of n).
class Index_range_check
{
public:
  Index_range_check(std::size_t n, const char* what) : m_seen(n, 0), m_what(what) {}
  /// `index`, if it is in range and new; throws `Invalid_input` otherwise
  template <class Index>
  std::size_t operator()(Index index)
  {
    const std::size_t i = static_cast<std::size_t>(index);
    if(i >= m_seen.size() || m_seen[i])
      throw Invalid_input("the " + m_what + " index map does not number the " + m_what + "s 0.." +
                          std::to_string(m_seen.size()) + "-1, each once (index " + std::to_string(i) +
                          "); a CGAL::Surface_mesh with removed elements needs collect_garbage() first");
    m_seen[i] = 1;
    ++m_count;
    return i;
  }
  /// throws `Invalid_input` if some index in 0..n-1 was not given (BGL's `num_faces()` of a
  /// `Surface_mesh` counts its removed faces)
  void check_complete() const
  {
    if(m_count != m_seen.size())
      throw Invalid_input("the " + m_what + " index map numbers " + std::to_string(m_count) + " " + m_what +
                          "s, but the mesh says it has " + std::to_string(m_seen.size()) +
                          "; a CGAL::Surface_mesh with removed elements needs collect_garbage() first");
  }

private:
  std::vector<char> m_seen;
  std::size_t m_count = 0;
  std::string m_what;
};

/// Reads a FaceGraph through its vertex point map and index maps.
template <class TriangleMesh, class NamedParameters>
Triangle_mesh_arrays make_triangle_mesh_arrays(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, tm));
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  auto fim = CGAL::get_initialized_face_index_map(tm, np);

  const std::size_t nv = num_vertices(tm), nf = num_faces(tm);
  Triangle_mesh_arrays m;
  m.points.resize(nv);
  Index_range_check vertex_index(nv, "vertex");
  for(typename GT::vertex_descriptor v : vertices(tm)) {
    const auto& p = get(vpm, v);
    m.points[vertex_index(get(vim, v))] =
        Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  vertex_index.check_complete();
  Index_range_check face_index(nf, "face");
  for(typename GT::face_descriptor f : faces(tm)) face_index(get(fim, f));
  face_index.check_complete();
  m.faces.resize(nf);
  for(typename GT::face_descriptor f : faces(tm)) {
    std::array<int, 3> t;
    int i = 0;
    for(typename GT::vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      if(i == 3) throw Invalid_input("the mesh has a face that is not a triangle");
      t[i++] = static_cast<int>(get(vim, v));
    }
    if(i != 3) throw Invalid_input("the mesh has a face that is not a triangle");
    m.faces[get(fim, f)] = t;
  }
  finish_triangle_mesh_arrays(m);
  return m;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
