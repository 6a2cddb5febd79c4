// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The shape of the quads after the extraction. The extraction puts every quad vertex at the
// integer point of the parametrization, on the input surface; where the map is distorted (the
// clusters of singularities, thin features, the quads that close holes) the quads come out
// sheared or with inverted corners although their connectivity is right. The relaxation moves
// the interior vertices along the input surface, towards the position that a regular
// grid would give them, one vertex at a time, and keeps a move only if the worst corner of
// the quads around the vertex does not get worse: a local, monotone improvement of the
// worst scaled Jacobian that never changes the connectivity. Every corner is measured as
// quad_mesh_quality() measures it, against the normal of the input face under a point just
// inside the corner, so that at a crease each corner is judged on its own side. Boundary
// vertices stay where the extraction put them; the irregular vertices (the singularities of
// the layout) move at most a given fraction of an edge.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_MESH_RELAXATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_MESH_RELAXATION_H

#include <CGAL/Consistent_cross_fields/internal/Scaled_jacobian.h>
#include <CGAL/Consistent_cross_fields/internal/Triangle_mesh_arrays.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <iterator>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What the relaxation of the quad vertices in `quad_mesh()` did (see
/// `Quad_mesh_options::relaxation_sweeps`). The corners are measured as in
/// `quad_mesh_quality()`, against the normal of the input face just inside each corner.
struct Quad_relaxation_report
{
  int sweeps = 0;                 ///< sweeps over the vertices that ran
  int moved_vertices = 0;         ///< quad vertices moved at least once
  int inverted_corners_before = 0; ///< corners with a scaled Jacobian <= 0 before the relaxation
  int inverted_corners_after = 0;  ///< the same after
  double min_scaled_jacobian_before = 1.; ///< the worst corner before
  double min_scaled_jacobian_after = 1.;  ///< the worst corner after
};

namespace internal {

/// Closest points on a triangle mesh, in world coordinates, with the unit normal of the face
/// they lie on.
class Surface_projector
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<K::Triangle_3> Triangles;
  typedef CGAL::AABB_triangle_primitive<K, Triangles::const_iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

public:
  explicit Surface_projector(const Triangle_mesh_arrays& m)
  {
    std::vector<std::array<Eigen::Vector3d, 3> > triangles;
    triangles.reserve(m.faces.size());
    for(int f = 0; f < m.number_of_faces(); ++f)
      triangles.push_back({{m.to_world(m.corner(f, 0)), m.to_world(m.corner(f, 1)), m.to_world(m.corner(f, 2))}});
    build(triangles);
  }
  /// the same on triangles given by their corners in world coordinates (not empty)
  explicit Surface_projector(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles) { build(triangles); }
  Surface_projector(const Surface_projector&) = delete;
  Surface_projector& operator=(const Surface_projector&) = delete;

  /// the closest point of the surface to `p` and the unit normal of its face (zero if that
  /// face is degenerate); `face`, if given, receives the index of that face
  std::pair<Eigen::Vector3d, Eigen::Vector3d> project(const Eigen::Vector3d& p, std::size_t* face = nullptr) const
  {
    return result(m_tree.closest_point_and_primitive(point(p)), face);
  }
  /// the same, starting the search from `hint`, a point of face `hint_face` (a nearby point of
  /// the surface: faster than a search from scratch)
  std::pair<Eigen::Vector3d, Eigen::Vector3d> project(const Eigen::Vector3d& p, const Eigen::Vector3d& hint,
                                                      std::size_t hint_face, std::size_t* face = nullptr) const
  {
    return result(m_tree.closest_point_and_primitive(point(p), std::make_pair(point(hint), m_triangles.cbegin() + hint_face)),
                  face);
  }

private:
  void build(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles)
  {
    m_triangles.reserve(triangles.size());
    m_normals.reserve(triangles.size());
    for(const std::array<Eigen::Vector3d, 3>& t : triangles) {
      m_triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
      const Eigen::Vector3d n = (t[1] - t[0]).cross(t[2] - t[0]);
      const double l = n.norm();
      m_normals.push_back(l > 0. ? Eigen::Vector3d(n / l) : Eigen::Vector3d::Zero());
    }
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.accelerate_distance_queries();
  }
  static K::Point_3 point(const Eigen::Vector3d& p) { return K::Point_3(p.x(), p.y(), p.z()); }
  template <class Hit>
  std::pair<Eigen::Vector3d, Eigen::Vector3d> result(const Hit& hit, std::size_t* face) const
  {
    const std::size_t f = static_cast<std::size_t>(hit.second - m_triangles.begin());
    if(face) *face = f;
    return {Eigen::Vector3d(hit.first.x(), hit.first.y(), hit.first.z()), m_normals[f]};
  }

  Triangles m_triangles;
  std::vector<Eigen::Vector3d> m_normals;
  Tree m_tree;
};

/// The quad mesh as arrays: positions, the normal of the input surface under every vertex,
/// the quads, for every vertex the quads around it (quad, corner), and for every corner the
/// normal of the input face just inside it.
struct Relaxed_quads
{
  std::vector<Eigen::Vector3d> x, n;
  std::vector<std::size_t> face; ///< the input face under every vertex, the hint of the searches
  std::vector<std::array<int, 4> > quads;
  std::vector<Eigen::Vector3d> corner_normal; ///< per corner 4 q + k
  std::vector<std::vector<std::pair<int, int> > > around;
  std::vector<std::vector<int> > neighbors; ///< edge neighbours of every vertex
  std::vector<char> movable;
  std::vector<Eigen::Vector3d> anchor; ///< where an anchored vertex started
  std::vector<double> radius;          ///< how far from `anchor` it may go (infinite if not anchored)

  /// the normal of the input face under `corner_probe_point()` of corner `k` of quad `q`, as in
  /// `quad_mesh_quality()`
  Eigen::Vector3d probe_normal(int q, int k, const Surface_projector& surface) const
  {
    const std::array<int, 4>& f = quads[q];
    const Eigen::Vector3d& p = x[f[k]];
    return surface.project(corner_probe_point(p, x[f[(k + 1) % 4]], x[f[(k + 3) % 4]]), p, face[f[k]]).second;
  }
  /// the scaled Jacobian of corner `k` of quad `q`, against the normal at that corner
  double corner(int q, int k) const
  {
    const std::array<int, 4>& f = quads[q];
    return scaled_jacobian(x[f[k]], x[f[(k + 1) % 4]], x[f[(k + 3) % 4]], corner_normal[4 * q + k]);
  }
  /// the corners of the quads around `v`: the worst, their sum, and how many are inverted
  void measure_around(int v, double& worst, double& sum, int& inverted) const
  {
    worst = 1.;
    sum = 0.;
    inverted = 0;
    for(const auto& qk : around[v])
      for(int k = 0; k < 4; ++k) {
        const double j = corner(qk.first, k);
        worst = (std::min)(worst, j);
        sum += j;
        inverted += j <= 0.;
      }
  }
  /// where a regular grid would put vertex `v`: the mean of its edge neighbours and of the
  /// parallelogram points (a + b - c) of its quads
  Eigen::Vector3d target(int v) const
  {
    Eigen::Vector3d edge_mean = Eigen::Vector3d::Zero(), parallelogram = Eigen::Vector3d::Zero();
    for(int w : neighbors[v]) edge_mean += x[w];
    edge_mean /= double(neighbors[v].size());
    for(const auto& qk : around[v]) {
      const std::array<int, 4>& f = quads[qk.first];
      const int k = qk.second;
      parallelogram += x[f[(k + 1) % 4]] + x[f[(k + 3) % 4]] - x[f[(k + 2) % 4]];
    }
    parallelogram /= double(around[v].size());
    return 0.5 * (edge_mean + parallelogram);
  }
  /// the smallest length of the edges at `v`
  double shortest_edge(int v) const
  {
    double l = std::numeric_limits<double>::infinity();
    for(int w : neighbors[v]) l = (std::min)(l, (x[w] - x[v]).norm());
    return l;
  }
  void corner_summary(int& inverted, double& worst) const
  {
    inverted = 0;
    worst = 1.;
    for(int q = 0; q < static_cast<int>(quads.size()); ++q)
      for(int k = 0; k < 4; ++k) {
        const double j = corner(q, k);
        inverted += j <= 0.;
        worst = (std::min)(worst, j);
      }
  }
};

/// Reads `quads` into arrays. Boundary vertices and the vertices of faces that are not quads
/// do not move; the anchored ones stay within `anchor_radius` times their shortest edge of
/// where they are.
template <class PolygonMesh, class VertexIndexMap>
Relaxed_quads relaxed_quads_from_mesh(const PolygonMesh& quads, VertexIndexMap vim, const std::vector<char>& anchored,
                                      double anchor_radius)
{
  Relaxed_quads r;
  const std::size_t nv = num_vertices(quads);
  r.x.resize(nv);
  r.n.assign(nv, Eigen::Vector3d::Zero());
  r.around.resize(nv);
  r.neighbors.resize(nv);
  r.movable.assign(nv, 1);
  for(auto v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    const auto& p = get(CGAL::vertex_point, quads, v);
    r.x[i] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    if(CGAL::is_border(v, quads) || halfedge(v, quads) == boost::graph_traits<PolygonMesh>::null_halfedge())
      r.movable[i] = 0;
    for(auto w : CGAL::vertices_around_target(v, quads)) r.neighbors[i].push_back(static_cast<int>(get(vim, w)));
  }
  for(auto f : faces(quads)) {
    std::vector<int> fv;
    for(auto v : CGAL::vertices_around_face(halfedge(f, quads), quads)) fv.push_back(static_cast<int>(get(vim, v)));
    if(fv.size() != 4) {
      for(int v : fv) r.movable[v] = 0;
      continue;
    }
    const int q = static_cast<int>(r.quads.size());
    r.quads.push_back({{fv[0], fv[1], fv[2], fv[3]}});
    for(int k = 0; k < 4; ++k) r.around[fv[k]].emplace_back(q, k);
  }
  r.anchor = r.x;
  r.radius.assign(nv, std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < nv; ++i) {
    if(r.around[i].empty()) r.movable[i] = 0;
    if(i < anchored.size() && anchored[i]) r.radius[i] = anchor_radius * r.shortest_edge(int(i));
  }
  return r;
}

/// how far from the surface the midpoint of an edge may go, relative to its length, if it
/// was not farther before the move
constexpr double chord_gap = 0.25;

/// How good the corners around a vertex are, to compare two positions of it.
struct Corners_around
{
  double worst, sum;
  int inverted;
};

/// The corners whose probe normal depends on where vertex `v` is: in the `i`-th quad around
/// it, for d = 0, 1, 2, its own corner and those of its next and previous neighbours (index
/// 4 q + k into `Relaxed_quads::corner_normal`).
inline int dependent_corner(const Relaxed_quads& r, int v, std::size_t i, int d)
{
  static constexpr int offset[3] = {0, 1, 3};
  const std::pair<int, int>& qk = r.around[v][i];
  return 4 * qk.first + (qk.second + offset[d]) % 4;
}

/// One attempt to move vertex `v` to `candidate` (projected onto the surface). It is kept if
/// it does not add an inverted corner around `v`, and either raises the worst corner or
/// raises the sum of the corners while keeping the worst above `min(worst, good_corner)`;
/// and if the surface under the new position faces the same way (not across a thin sheet)
/// and no edge at `v` gets a midpoint farther than `chord_gap` times its length from the
/// surface (unless it was farther before).
inline bool try_move(Relaxed_quads& r, int v, const Eigen::Vector3d& candidate, const Surface_projector& surface,
                     Corners_around& now, double good_corner)
{
  std::size_t new_face = 0;
  const std::pair<Eigen::Vector3d, Eigen::Vector3d> proj = surface.project(candidate, r.x[v], r.face[v], &new_face);
  if(!(proj.second.dot(r.n[v]) > 0.5)) return false;
  if(!((proj.first - r.anchor[v]).norm() <= r.radius[v])) return false;
  // the edges at v must stay close to the surface: a chord far from it cuts across a
  // crease or a thin feature
  for(int w : r.neighbors[v]) {
    auto gap = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector3d mid = 0.5 * (p + r.x[w]);
      return (surface.project(mid, proj.first, new_face).first - mid).norm();
    };
    const double after = gap(proj.first);
    if(after > chord_gap * (proj.first - r.x[w]).norm() && after > gap(r.x[v])) return false;
  }
  const Eigen::Vector3d old_x = r.x[v], old_n = r.n[v];
  const std::size_t old_face = r.face[v];
  r.face[v] = new_face;
  // the corners whose normal depends on v: its own and its two neighbours' in every quad
  std::array<Eigen::Vector3d, 3 * 8> saved;
  const std::size_t nq = (std::min)(r.around[v].size(), std::size_t(8));
  r.x[v] = proj.first;
  r.n[v] = proj.second;
  for(std::size_t i = 0; i < nq; ++i)
    for(int d = 0; d < 3; ++d) {
      const int c = dependent_corner(r, v, i, d);
      saved[3 * i + d] = r.corner_normal[c];
      r.corner_normal[c] = r.probe_normal(c / 4, c % 4, surface);
    }
  Corners_around next;
  r.measure_around(v, next.worst, next.sum, next.inverted);
  const double floor = (std::min)(now.worst, good_corner);
  if(next.inverted <= now.inverted &&
     (next.worst > now.worst + 1e-12 || (next.worst >= floor - 1e-12 && next.sum > now.sum + 1e-9))) {
    now = next;
    return true;
  }
  r.x[v] = old_x;
  r.n[v] = old_n;
  r.face[v] = old_face;
  for(std::size_t i = 0; i < nq; ++i)
    for(int d = 0; d < 3; ++d) r.corner_normal[dependent_corner(r, v, i, d)] = saved[3 * i + d];
  return false;
}

/// One sweep over the movable vertices in index order (deterministic). A vertex whose
/// corners around are all at least `settled_corner` stays; another tries the regular-grid
/// position, then halfway and a quarter of the way to it; a vertex whose worst
/// corner is below `pattern_threshold` then tries steps in 8 directions of its tangent plane.
/// A vertex that found no move is `stuck` until a vertex of its quads moves. Returns the
/// number of vertices moved and the largest move relative to the shortest edge.
inline int relaxation_sweep(Relaxed_quads& r, const Surface_projector& surface, std::vector<char>& moved,
                            std::vector<char>& stuck,
                            double settled_corner, double good_corner, double pattern_threshold,
                            double& largest_move)
{
  int count = 0;
  largest_move = 0.;
  for(int v = 0; v < static_cast<int>(r.x.size()); ++v) {
    if(!r.movable[v]) continue;
    if(r.around[v].size() > 8 || stuck[v]) continue; // valence > 8, or nothing changed since it failed
    const Eigen::Vector3d start = r.x[v];
    Corners_around now;
    r.measure_around(v, now.worst, now.sum, now.inverted);
    if(now.worst >= settled_corner) continue; // the quads around v are good: it stays
    const Eigen::Vector3d t = r.target(v);
    bool ok = false;
    for(double step : {1., 0.5, 0.25})
      if(try_move(r, v, start + step * (t - start), surface, now, good_corner)) {
        ok = true;
        break;
      }
    if(now.worst < pattern_threshold) {
      // pattern search on the worst corner: the regular-grid position does not untangle
      const Eigen::Vector3d nv = r.n[v];
      Eigen::Vector3d e0 = nv.unitOrthogonal(), e1 = nv.cross(e0);
      for(double h : {0.3, 0.1, 0.03}) {
        const double len = h * r.shortest_edge(v);
        if(!(len > 0.)) break;
        for(int d = 0; d < 8; ++d) {
          const double a = 0.25 * M_PI * d;
          const Eigen::Vector3d c = r.x[v] + len * (std::cos(a) * e0 + std::sin(a) * e1);
          ok = try_move(r, v, c, surface, now, now.worst) || ok;
        }
      }
    }
    stuck[v] = !ok;
    if(ok) {
      // the vertices whose quads changed try again
      for(const auto& qk : r.around[v])
        for(int w : r.quads[qk.first]) stuck[w] = 0;
      ++count;
      moved[v] = 1;
      const double l = r.shortest_edge(v);
      if(l > 0.) largest_move = (std::max)(largest_move, (r.x[v] - start).norm() / l);
    }
  }
  return count;
}

/// Moves the regular interior vertices of `quads` along the input surface `m` (see the top
/// of this file), at most `sweeps` times over all vertices, until no vertex moves by more than
/// 0.1% of its shortest edge. `anchored[v]` (by vertex index) marks the vertices that carry a
/// singularity: they move at most `anchor_radius` times their shortest edge. `moved`, if
/// given, receives per vertex index whether the vertex was moved.
template <class PolygonMesh>
Quad_relaxation_report relax_quad_mesh(PolygonMesh& quads, const Triangle_mesh_arrays& m,
                                       const std::vector<char>& anchored, int sweeps,
                                       std::vector<char>* moved = nullptr, double anchor_radius = 1.)
{
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  Quad_relaxation_report report;
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  Relaxed_quads r = relaxed_quads_from_mesh(quads, vim, anchored, anchor_radius);
  std::vector<char> was_moved(r.x.size(), 0);
  if(sweeps > 0 && !r.quads.empty()) {
    const Surface_projector surface(m);
    r.face.resize(r.x.size());
    for(std::size_t v = 0; v < r.x.size(); ++v) {
      const std::pair<Eigen::Vector3d, Eigen::Vector3d> proj = surface.project(r.x[v], &r.face[v]);
      if(r.movable[v]) r.x[v] = proj.first; // the extraction's point, up to rounding
      r.n[v] = proj.second;
    }
    r.corner_normal.resize(4 * r.quads.size());
    for(int q = 0; q < static_cast<int>(r.quads.size()); ++q)
      for(int k = 0; k < 4; ++k) r.corner_normal[4 * q + k] = r.probe_normal(q, k, surface);
    r.corner_summary(report.inverted_corners_before, report.min_scaled_jacobian_before);
    std::vector<char> stuck(r.x.size(), 0);
    for(int s = 0; s < sweeps; ++s) {
      double largest = 0.;
      ++report.sweeps;
      if(relaxation_sweep(r, surface, was_moved, stuck, 0.8, 0.5, 0.5, largest) == 0 || largest < 1e-3) break;
    }
    r.corner_summary(report.inverted_corners_after, report.min_scaled_jacobian_after);
  }
  VPM vpm = get(CGAL::vertex_point, quads);
  for(auto v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    if(!r.movable[i] || sweeps <= 0) continue;
    report.moved_vertices += was_moved[i];
    put(vpm, v, Point(r.x[i].x(), r.x[i].y(), r.x[i].z()));
  }
  if(moved) moved->swap(was_moved);
  return report;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_MESH_RELAXATION_H
