// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Doublets: an interior vertex of valence 2 is shared by two quads that have two consecutive
// edges in common, and its two corners are flat (a scaled Jacobian of 0 at best). It is
// what a singularity of index +1/2 becomes in the quads, typically two +1/4 singularities
// that the rounding put on one grid point. Removing the vertex merges the two quads into
// one, and the two vertices it was joined to lose an edge each: the +1/2 is split into two
// +1/4 one edge apart, which is the layout the quads can carry. Both vertices then carry
// the singularity of the removed vertex (its input vertex, for the check of the irregular
// vertices against the singularities).

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_DOUBLETS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_DOUBLETS_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// Removes the doublets of the quad mesh `quads` (indices into `nv` vertices), repeatedly
/// since a removal can make a new one. `on_boundary[v]` marks the vertices that must stay.
/// Removed vertices get `alive[v] = 0`; for the two vertices of a merged quad that the
/// removed vertex was joined to, `carrier` receives the removed vertex's `carrier` when
/// `is_singularity(carrier)` holds for it and not for theirs. Returns the number of doublets
/// removed.
template <class IsSingularity>
int remove_doublets(std::vector<std::array<int, 4> >& quads, int nv, const std::vector<char>& on_boundary,
                    std::vector<int>& carrier, std::vector<char>& alive, const IsSingularity& is_singularity)
{
  alive.assign(nv, 1);
  std::vector<char> quad_alive(quads.size(), 1);
  std::vector<std::vector<int> > around(nv);
  for(int q = 0; q < static_cast<int>(quads.size()); ++q)
    for(int v : quads[q]) around[v].push_back(q);
  auto live_quads = [&](int v) {
    std::vector<int> out;
    for(int q : around[v])
      if(quad_alive[q]) out.push_back(q);
    return out;
  };
  auto corner_of = [&](int q, int v) {
    for(int k = 0; k < 4; ++k)
      if(quads[q][k] == v) return k;
    return -1;
  };
  int removed = 0;
  std::vector<int> queue;
  for(int v = 0; v < nv; ++v) queue.push_back(v);
  while(!queue.empty()) {
    const int v = queue.back();
    queue.pop_back();
    if(!alive[v] || on_boundary[v]) continue;
    const std::vector<int> qs = live_quads(v);
    if(qs.size() != 2) continue;
    const int q1 = qs[0], q2 = qs[1];
    const int k1 = corner_of(q1, v), k2 = corner_of(q2, v);
    // q1 = (v, b, c, a), q2 = (v, a, d, b): two consecutive edges in common
    const int b = quads[q1][(k1 + 1) % 4], c = quads[q1][(k1 + 2) % 4], a = quads[q1][(k1 + 3) % 4];
    if(quads[q2][(k2 + 1) % 4] != a || quads[q2][(k2 + 3) % 4] != b) continue;
    const int d = quads[q2][(k2 + 2) % 4];
    if(c == d) continue; // the whole mesh is these two quads
    quads[q1] = {{b, c, a, d}};
    quad_alive[q2] = 0;
    alive[v] = 0;
    around[d].push_back(q1);
    for(int w : {a, b})
      if(is_singularity(carrier[v]) && !is_singularity(carrier[w])) carrier[w] = carrier[v];
    ++removed;
    queue.push_back(a);
    queue.push_back(b);
  }
  std::vector<std::array<int, 4> > kept;
  for(std::size_t q = 0; q < quads.size(); ++q)
    if(quad_alive[q]) kept.push_back(quads[q]);
  quads.swap(kept);
  return removed;
}

/// Removes the doublets of the polygon mesh `quads` (see the top of this file) and writes it
/// again if there were any, with `source` (per vertex index, the input vertex a quad vertex
/// carries, or -1) following the vertices. `singular[s]` says whether input vertex s is a
/// singularity. Does nothing if a face is not a quad. Returns the number of doublets removed.
template <class PolygonMesh>
int remove_quad_mesh_doublets(PolygonMesh& quads, std::vector<int>& source, const std::vector<char>& singular)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  const int nv = static_cast<int>(num_vertices(quads));
  if(static_cast<int>(source.size()) != nv) throw Invalid_input("remove_quad_mesh_doublets: one source per vertex");
  std::vector<Point> points(nv);
  std::vector<char> on_boundary(nv, 0);
  for(vertex_descriptor v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    points[i] = get(CGAL::vertex_point, quads, v);
    on_boundary[i] = CGAL::is_border(v, quads) || halfedge(v, quads) == GT::null_halfedge();
  }
  std::vector<std::array<int, 4> > faces_of;
  for(auto f : faces(quads)) {
    std::vector<int> fv;
    for(vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, quads), quads)) fv.push_back(int(get(vim, v)));
    if(fv.size() != 4) return 0;
    faces_of.push_back({{fv[0], fv[1], fv[2], fv[3]}});
  }
  std::vector<char> alive;
  auto is_singularity = [&](int s) { return s >= 0 && s < int(singular.size()) && singular[s] != 0; };
  const int removed = remove_doublets(faces_of, nv, on_boundary, source, alive, is_singularity);
  if(removed == 0) return 0;
  CGAL::clear(quads);
  VPM vpm = get(CGAL::vertex_point, quads);
  std::vector<vertex_descriptor> vd(nv, GT::null_vertex());
  std::vector<int> kept_source;
  for(int i = 0; i < nv; ++i) {
    if(!alive[i]) continue;
    vd[i] = add_vertex(quads);
    put(vpm, vd[i], points[i]);
    kept_source.push_back(source[i]);
  }
  for(const auto& q : faces_of) {
    const std::array<vertex_descriptor, 4> f = {{vd[q[0]], vd[q[1]], vd[q[2]], vd[q[3]]}};
    if(CGAL::Euler::add_face(f, quads) == GT::null_face())
      throw std::logic_error("remove_quad_mesh_doublets: a merged quad could not be added");
  }
  source.swap(kept_source);
  return removed;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_DOUBLETS_H
