// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The quad mesh as the stages after the extraction see it (the relaxation, the untangling of
// the corners): arrays of positions and quads, the input surface under every vertex and the
// normal every corner is judged against, and the rule a new position of a vertex must follow
// to stay on the surface and on its side of it.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_RELAXED_QUADS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_RELAXED_QUADS_H

#include <CGAL/Consistent_cross_fields/internal/Normal_under_point.h>
#include <CGAL/Consistent_cross_fields/internal/Scaled_jacobian.h>
#include <CGAL/Consistent_cross_fields/internal/Triangle_grid.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <iterator>
#include <unordered_map>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {
/// Closest points on a triangle mesh, in world coordinates, with the unit normal of the
/// surface there (`normal_under_point()`: the face's, or the mean of the faces' through an
/// edge or a vertex). A search from a nearby face is answered by a grid of the triangles
/// (`Triangle_grid`), other searches by an AABB tree.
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
  /// The faces of `whole` that meet `box`, with the face indices of `whole` (in and out of
  /// `project()`): the closest points of the points whose closest point on `whole` lies
  /// well inside `box` are the same, and found faster on a large mesh. Empty if no face
  /// meets the box.
  Surface_projector(const Surface_projector& whole, const CGAL::Bbox_3& box)
  {
    std::vector<Triangles::const_iterator> hits;
    whole.m_tree.all_intersected_primitives(box, std::back_inserter(hits));
    std::sort(hits.begin(), hits.end()); // in the order of the whole mesh
    std::vector<std::array<Eigen::Vector3d, 3> > triangles;
    triangles.reserve(hits.size());
    for(Triangles::const_iterator t : hits) {
      m_local.emplace(whole.global_index(t), m_global.size());
      m_global.push_back(whole.global_index(t));
      triangles.push_back({{vector(t->vertex(0)), vector(t->vertex(1)), vector(t->vertex(2))}});
    }
    if(!triangles.empty()) build(triangles);
  }
  Surface_projector(const Surface_projector&) = delete;
  Surface_projector& operator=(const Surface_projector&) = delete;

  bool empty() const { return m_triangles.empty(); }

  /// the closest point of the surface to `p` and the unit normal there (zero on a degenerate
  /// face); `face`, if given, receives the index of a face that holds the point
  std::pair<Eigen::Vector3d, Eigen::Vector3d> project(const Eigen::Vector3d& p, std::size_t* face = nullptr) const
  {
    return result(m_tree.closest_point_and_primitive(point(p)), face);
  }
  /// the same, starting the search from `hint`, a point of face `hint_face` (a nearby point of
  /// the surface: faster than a search from scratch)
  std::pair<Eigen::Vector3d, Eigen::Vector3d> project(const Eigen::Vector3d& p, const Eigen::Vector3d& hint,
                                                      std::size_t hint_face, std::size_t* face = nullptr) const
  {
    std::size_t local = hint_face;
    if(!m_global.empty()) {
      const auto it = m_local.find(hint_face);
      if(it == m_local.end()) return project(p, face); // the hint lies outside the subset
      local = it->second;
    }
    K::Point_3 closest;
    std::size_t t;
    if(m_grid->closest_point(point(p), local, closest, t)) return result(std::make_pair(closest, m_triangles.cbegin() + t), face);
    return result(m_tree.closest_point_and_primitive(point(p), std::make_pair(point(hint), m_triangles.cbegin() + local)),
                  face);
  }

private:
  void build(const std::vector<std::array<Eigen::Vector3d, 3> >& triangles)
  {
    m_triangles.reserve(triangles.size());
    for(const std::array<Eigen::Vector3d, 3>& t : triangles) m_triangles.emplace_back(point(t[0]), point(t[1]), point(t[2]));
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.accelerate_distance_queries();
    m_grid = std::make_unique<Triangle_grid>(m_triangles);
  }
  /// the faces through a small box, for `normal_under_point()`: from the grid, or from the
  /// tree where the box is large
  struct Faces_through
  {
    const Surface_projector& s;
    template <class OutputIterator>
    void all_intersected_primitives(const CGAL::Bbox_3& box, OutputIterator out) const
    {
      std::vector<std::size_t> hits;
      if(!s.m_grid->triangles_meeting(box, hits)) {
        s.m_tree.all_intersected_primitives(box, out);
        return;
      }
      for(std::size_t t : hits) *out++ = s.m_triangles.cbegin() + t;
    }
  };
  static K::Point_3 point(const Eigen::Vector3d& p) { return K::Point_3(p.x(), p.y(), p.z()); }
  static Eigen::Vector3d vector(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }
  /// the index of face `t` in the whole mesh
  std::size_t global_index(Triangles::const_iterator t) const
  {
    const std::size_t f = static_cast<std::size_t>(t - m_triangles.begin());
    return m_global.empty() ? f : m_global[f];
  }
  template <class Hit>
  std::pair<Eigen::Vector3d, Eigen::Vector3d> result(const Hit& hit, std::size_t* face) const
  {
    if(face) *face = global_index(hit.second);
    const Eigen::Vector3d c(hit.first.x(), hit.first.y(), hit.first.z());
    auto corners = [](Triangles::const_iterator t) {
      std::array<Eigen::Vector3d, 3> out;
      for(int i = 0; i < 3; ++i) out[i] = Eigen::Vector3d(t->vertex(i).x(), t->vertex(i).y(), t->vertex(i).z());
      return out;
    };
    return {c, normal_under_point(Faces_through{*this}, c, hit.second, corners)};
  }

  Triangles m_triangles;
  Tree m_tree;
  std::unique_ptr<Triangle_grid> m_grid;
  // for a subset of another projector: the whole mesh's index of every face, and back
  std::vector<std::size_t> m_global;
  std::unordered_map<std::size_t, std::size_t> m_local;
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
  /// the relaxation's measure of corner `k` of quad `q` (`relaxation_corner_measure()` with
  /// `relaxation_edge_weight`): its scaled Jacobian, lower where an edge of the corner collapses
  double corner_measure(int q, int k) const
  {
    const std::array<int, 4>& f = quads[q];
    const Eigen::Vector3d &p = x[f[k]], &a = x[f[(k + 1) % 4]], &b = x[f[(k + 3) % 4]];
    const Eigen::Vector3d& normal = corner_normal[4 * q + k];
    return relaxation_corner_measure(scaled_jacobian(p, a, b, normal), conformal_corner_quality(p, a, b, normal),
                                     relaxation_edge_weight);
  }
  /// the corners of the quads around `v` by `corner_measure()`: the worst, their sum, and how
  /// many are inverted
  void measure_around(int v, double& worst, double& sum, int& inverted) const
  {
    worst = 1.;
    sum = 0.;
    inverted = 0;
    for(const auto& qk : around[v])
      for(int k = 0; k < 4; ++k) {
        const double j = corner_measure(qk.first, k);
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

/// Puts the movable vertices of `r` onto the surface (the extraction's points, up to
/// rounding) and computes the input face and normal under every vertex and the probe normal
/// of every corner.
inline void attach_to_surface(Relaxed_quads& r, const Surface_projector& surface)
{
  r.face.resize(r.x.size());
  for(std::size_t v = 0; v < r.x.size(); ++v) {
    const std::pair<Eigen::Vector3d, Eigen::Vector3d> proj = surface.project(r.x[v], &r.face[v]);
    if(r.movable[v]) r.x[v] = proj.first;
    r.n[v] = proj.second;
  }
  r.corner_normal.resize(4 * r.quads.size());
  for(int q = 0; q < static_cast<int>(r.quads.size()); ++q)
    for(int k = 0; k < 4; ++k) r.corner_normal[4 * q + k] = r.probe_normal(q, k, surface);
}

/// how far from the surface the midpoint of an edge may go, relative to its length, if it
/// was not farther before the move
constexpr double chord_gap = 0.25;

/// The first half of `admissible_position()`: the closest point `proj` of `candidate` on the
/// surface (on face `face`) lies on a face that looks the same way as the one under `v` (not
/// across a thin sheet) and within the radius of an anchored vertex.
inline bool projects_admissibly(const Relaxed_quads& r, int v, const Eigen::Vector3d& candidate,
                                const Surface_projector& surface, std::pair<Eigen::Vector3d, Eigen::Vector3d>& proj,
                                std::size_t& face)
{
  proj = surface.project(candidate, r.x[v], r.face[v], &face);
  return proj.second.dot(r.n[v]) > 0.5 && (proj.first - r.anchor[v]).norm() <= r.radius[v];
}

/// The second half: with `v` at `p` (on face `face`), no edge at `v` has a midpoint farther
/// than `chord_gap` times its length from the surface (a chord that cuts across a crease or
/// a thin feature), unless it was farther before.
inline bool chords_stay_near_surface(const Relaxed_quads& r, int v, const Eigen::Vector3d& p, std::size_t face,
                                     const Surface_projector& surface)
{
  for(int w : r.neighbors[v]) {
    auto gap = [&](const Eigen::Vector3d& y) {
      const Eigen::Vector3d mid = 0.5 * (y + r.x[w]);
      return (surface.project(mid, p, face).first - mid).norm();
    };
    const double after = gap(p);
    if(after > chord_gap * (p - r.x[w]).norm() && after > gap(r.x[v])) return false;
  }
  return true;
}

/// Whether vertex `v` may move to `candidate`: `projects_admissibly()` and
/// `chords_stay_near_surface()`; `proj` and `face` receive the projection.
inline bool admissible_position(const Relaxed_quads& r, int v, const Eigen::Vector3d& candidate,
                                const Surface_projector& surface, std::pair<Eigen::Vector3d, Eigen::Vector3d>& proj,
                                std::size_t& face)
{
  return projects_admissibly(r, v, candidate, surface, proj, face) &&
         chords_stay_near_surface(r, v, proj.first, face, surface);
}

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

/// Brings the probe normals of the corners that depend on vertex `v` (`dependent_corner()`)
/// up to date; `saved`, if given, receives the old ones (for `restore_dependent_normals()`).
inline void update_dependent_normals(Relaxed_quads& r, int v, const Surface_projector& surface,
                                     std::vector<Eigen::Vector3d>* saved = nullptr)
{
  if(saved) saved->clear();
  for(std::size_t i = 0; i < r.around[v].size(); ++i)
    for(int d = 0; d < 3; ++d) {
      const int c = dependent_corner(r, v, i, d);
      if(saved) saved->push_back(r.corner_normal[c]);
      r.corner_normal[c] = r.probe_normal(c / 4, c % 4, surface);
    }
}

/// Puts back the probe normals `update_dependent_normals()` saved.
inline void restore_dependent_normals(Relaxed_quads& r, int v, const std::vector<Eigen::Vector3d>& saved)
{
  for(std::size_t i = 0; i < r.around[v].size(); ++i)
    for(int d = 0; d < 3; ++d) r.corner_normal[dependent_corner(r, v, i, d)] = saved[3 * i + d];
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_RELAXED_QUADS_H
