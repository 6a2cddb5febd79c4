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

#include <CGAL/Consistent_cross_fields/internal/Quad_corner_untangling.h>
#include <CGAL/Consistent_cross_fields/internal/Relaxed_quads.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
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
  /// regions of corners with a scaled Jacobian below 0.5 after the first sweeps, each (with
  /// two rings of quads around it) optimized as a whole on a barrier energy of the corners
  int untangled_regions = 0;
  /// those of `untangled_regions` whose corners got better (fewer inverted, then fewer below
  /// 0.5, then a better worst corner): their new positions are kept
  int untangled_regions_kept = 0;
  /// corners whose scaled Jacobian stays below 0.5 after the relaxation (inverted ones
  /// included)
  int poor_corners = 0;
  /// relaxations stopped by their budget of trial moves (`relaxation_trials_per_vertex` per
  /// vertex) before their sweeps converged: on noisy surfaces, where the corners against the
  /// input's normals stay poor and every sweep finds tiny improvements
  int budgets_exhausted = 0;
  /// trial moves of vertices made, over all the relaxation's sweeps
  long long trial_moves = 0;
  /// steps of the untangling of the regions, and the regions cut short by its budget (at
  /// most `untangling_steps_per_vertex` per quad vertex in all)
  long long untangling_steps = 0;
  int untangling_budgets_exhausted = 0; ///< see `untangling_steps`
  /// for each of `poor_corners`, the input face under its vertex (several corners may name
  /// the same face)
  std::vector<int> poor_corner_faces;
};

namespace internal {

/// The trial moves one relaxation (`relax_vertices()`) may make, per vertex it may move: on
/// libcgal-demo's smooth and organic meshes it makes 1 to 40; on a noisy scan, where every
/// sweep finds tiny improvements of corners judged against noisy normals, 200 to 350 (and
/// minutes on a few thousand quads).
constexpr long long relaxation_trials_per_vertex = 100;

/// the corners around `v` and, if `w != v`, around `w`, together
inline void measure_pair(const Relaxed_quads& r, int v, int w, Corners_around& c)
{
  r.measure_around(v, c.worst, c.sum, c.inverted);
  if(w == v) return;
  Corners_around other;
  r.measure_around(w, other.worst, other.sum, other.inverted);
  c.worst = (std::min)(c.worst, other.worst);
  c.sum += other.sum;
  c.inverted += other.inverted;
}

/// One attempt to move vertex `v` to `cv` and, if `w != v`, its partner `w` to `cw` (both
/// projected onto the surface). Both are kept if both positions are admissible
/// (`admissible_position()`), no corner around them gets inverted, and either the worst of
/// their corners rises or their sum rises while the worst stays above
/// `min(worst, good_corner)`. `now` holds the corners before and receives those after.
inline bool try_move(Relaxed_quads& r, int v, int w, const Eigen::Vector3d& cv, const Eigen::Vector3d& cw,
                     const Surface_projector& surface, Corners_around& now, double good_corner)
{
  struct Saved
  {
    int vertex;
    Eigen::Vector3d x, n;
    std::size_t face;
    std::vector<Eigen::Vector3d> normals; // the corners whose normal depends on the vertex
  };
  std::vector<Saved> saved;
  auto restore = [&]() {
    for(auto it = saved.rbegin(); it != saved.rend(); ++it) {
      r.x[it->vertex] = it->x;
      r.n[it->vertex] = it->n;
      r.face[it->vertex] = it->face;
      restore_dependent_normals(r, it->vertex, it->normals);
    }
  };
  auto move = [&](int u, const Eigen::Vector3d& candidate) {
    std::size_t new_face = 0;
    std::pair<Eigen::Vector3d, Eigen::Vector3d> proj;
    if(!admissible_position(r, u, candidate, surface, proj, new_face)) return false;
    saved.push_back(Saved{u, r.x[u], r.n[u], r.face[u], {}});
    r.x[u] = proj.first;
    r.n[u] = proj.second;
    r.face[u] = new_face;
    // its own corners' normals and its two neighbours' in every quad
    update_dependent_normals(r, u, surface, &saved.back().normals);
    return true;
  };
  if(!move(v, cv) || (w != v && !move(w, cw))) {
    restore();
    return false;
  }
  Corners_around next;
  measure_pair(r, v, w, next);
  const double floor = (std::min)(now.worst, good_corner);
  if(next.inverted <= now.inverted &&
     (next.worst > now.worst + 1e-12 || (next.worst >= floor - 1e-12 && next.sum > now.sum + 1e-9))) {
    now = next;
    return true;
  }
  restore();
  return false;
}

/// How the relaxation moves the vertices: each on its own. A pairing (the other model is
/// `Mirror_pairing`) names the partner that moves with a vertex (itself here; a negative
/// partner keeps the vertex where it is), the position a candidate gives the vertex, and
/// the position that gives its partner.
struct Single_vertices
{
  int partner_of(int v) const { return v; }
  Eigen::Vector3d own_position(int, const Eigen::Vector3d& c) const { return c; }
  Eigen::Vector3d partner_position(const Eigen::Vector3d& c) const { return c; }
};

/// One sweep over the movable vertices in index order (deterministic), each together with
/// its partner in `pairing` (one vertex of each pair moves, the one of smaller index, and
/// its partner follows). A vertex whose corners around (and its partner's) are all at least
/// `settled_corner` stays; another tries the regular-grid position, then halfway and a
/// quarter of the way to it; a vertex whose worst corner is below `pattern_threshold` then
/// tries steps in 8 directions of its tangent plane. A vertex that found no move is `stuck`
/// (and its partner) until a vertex of their quads moves. Returns the number of vertices
/// (pairs) moved and the largest move relative to the shortest edge. `trials` counts the
/// trial moves; the sweep stops where it reaches `max_trials`.
template <class Pairing>
int relaxation_sweep(Relaxed_quads& r, const Surface_projector& surface, const Pairing& pairing,
                     std::vector<char>& moved, std::vector<char>& stuck, double settled_corner, double good_corner,
                     double pattern_threshold, double& largest_move, long long& trials, long long max_trials)
{
  int count = 0;
  largest_move = 0.;
  for(int v = 0; v < static_cast<int>(r.x.size()) && trials < max_trials; ++v) {
    const int w = pairing.partner_of(v);
    if(w < v || !r.movable[v] || !r.movable[w]) continue;
    if(r.around[v].size() > 8 || (stuck[v] && stuck[w])) continue; // valence > 8, or nothing changed since it failed
    const Eigen::Vector3d start = r.x[v];
    Corners_around now;
    measure_pair(r, v, w, now);
    if(now.worst >= settled_corner) continue; // the quads around v are good: it stays
    auto attempt = [&](const Eigen::Vector3d& candidate, double good) {
      ++trials;
      const Eigen::Vector3d cv = pairing.own_position(v, candidate);
      return try_move(r, v, w, cv, pairing.partner_position(cv), surface, now, good);
    };
    const Eigen::Vector3d t = r.target(v);
    bool ok = false;
    for(double step : {1., 0.5, 0.25})
      if(attempt(start + step * (t - start), good_corner)) {
        ok = true;
        break;
      }
    if(now.worst < pattern_threshold) {
      // pattern search on the worst corner: the regular-grid position does not untangle
      const Eigen::Vector3d nv = r.n[v];
      const Eigen::Vector3d e0 = nv.unitOrthogonal(), e1 = nv.cross(e0);
      for(double h : {0.3, 0.1, 0.03}) {
        const double len = h * r.shortest_edge(v);
        if(!(len > 0.)) break;
        for(int d = 0; d < 8; ++d) {
          const double a = 0.25 * M_PI * d;
          ok = attempt(r.x[v] + len * (std::cos(a) * e0 + std::sin(a) * e1), now.worst) || ok;
        }
      }
    }
    stuck[v] = stuck[w] = !ok;
    if(!ok) continue;
    // the vertices whose quads changed try again
    for(int u : {v, w}) {
      moved[u] = 1;
      for(const auto& qk : r.around[u])
        for(int y : r.quads[qk.first]) stuck[y] = 0;
    }
    ++count;
    const double l = r.shortest_edge(v);
    if(l > 0.) largest_move = (std::max)(largest_move, (r.x[v] - start).norm() / l);
  }
  return count;
}

/// What `relaxation_sweeps()` did.
struct Relaxation_sweeps
{
  int sweeps = 0;         ///< sweeps that ran
  long long trials = 0;   ///< trial moves made
  bool exhausted = false; ///< stopped by the budget of trial moves
};

/// At most `sweeps` sweeps of `relaxation_sweep()` (corners settled at 0.8, good at 0.6, the
/// pattern search below 0.6: a margin above the 0.5 of `Quad_mesh_quality::valid()`, so that
/// the corners just above it are not traded for the sum of the others) over the vertices not
/// `stuck` (and those whose quads change),
/// until no vertex moves by more than 0.1% of its shortest edge, within `trials_per_vertex`
/// trial moves per movable vertex that has a partner. `moved` marks the vertices moved.
template <class Pairing>
Relaxation_sweeps relaxation_sweeps(Relaxed_quads& r, const Surface_projector& surface, const Pairing& pairing,
                                    int sweeps, std::vector<char> stuck, std::vector<char>& moved,
                                    long long trials_per_vertex)
{
  Relaxation_sweeps result;
  long long movable = 0;
  for(int v = 0; v < static_cast<int>(r.x.size()); ++v) movable += r.movable[v] && pairing.partner_of(v) >= 0;
  const long long max_trials = trials_per_vertex * movable;
  for(int s = 0; s < sweeps; ++s) {
    double largest = 0.;
    ++result.sweeps;
    const int count =
        relaxation_sweep(r, surface, pairing, moved, stuck, 0.8, 0.6, 0.6, largest, result.trials, max_trials);
    if(result.trials >= max_trials) {
      result.exhausted = true;
      break;
    }
    if(count == 0 || largest < 1e-3) break;
  }
  return result;
}

/// `relaxation_sweeps()` of every vertex on its own, into `report`.
inline void relax_vertices(Relaxed_quads& r, const Surface_projector& surface, int sweeps, std::vector<char> stuck,
                           std::vector<char>& moved, Quad_relaxation_report& report,
                           long long trials_per_vertex = relaxation_trials_per_vertex)
{
  const Relaxation_sweeps done =
      relaxation_sweeps(r, surface, Single_vertices(), sweeps, std::move(stuck), moved, trials_per_vertex);
  report.sweeps += done.sweeps;
  report.budgets_exhausted += done.exhausted ? 1 : 0;
  report.trial_moves += done.trials;
}

/// The regions of corners below 0.5 untangled as a whole (`untangle_quad_corners()`), then
/// the relaxation's sweeps around the vertices they moved, which `moved` marks.
inline void untangle_and_polish(Relaxed_quads& r, const Surface_projector& surface, int sweeps,
                                std::vector<char>& moved, Quad_relaxation_report& report,
                                long long trials_per_vertex = relaxation_trials_per_vertex)
{
  std::vector<char> untangled(r.x.size(), 0);
  const Corner_untangling_result u = untangle_quad_corners(r, surface, untangled);
  report.untangled_regions += u.regions;
  report.untangled_regions_kept += u.kept;
  report.untangling_steps += u.steps;
  report.untangling_budgets_exhausted += u.exhausted;
  if(u.kept == 0) return;
  std::vector<char> stuck(r.x.size(), 1);
  for(std::size_t v = 0; v < r.x.size(); ++v)
    if(untangled[v]) {
      moved[v] = 1;
      for(const std::pair<int, int>& qk : r.around[v])
        for(int w : r.quads[qk.first]) stuck[w] = 0;
    }
  relax_vertices(r, surface, sweeps, stuck, moved, report, trials_per_vertex);
}

/// Moves the vertices of `quads` along `surface`: with `everywhere`, the relaxation's sweeps
/// over all vertices (see the top of this file), then, with `untangle`,
/// `untangle_and_polish()` where corners stay below 0.5; without `everywhere`, only the
/// latter, so that the vertices away from the poor corners stay exactly where they are.
/// `anchored[v]` (by vertex index) marks the vertices that carry a singularity: they move at
/// most `anchor_radius` times their shortest edge. `moved`, if given, receives per vertex
/// index whether the vertex was moved. Each relaxation makes at most `trials_per_vertex`
/// trial moves per vertex it may move.
template <class PolygonMesh>
Quad_relaxation_report improve_quad_mesh(PolygonMesh& quads, const Surface_projector& surface,
                                         const std::vector<char>& anchored, int sweeps, bool everywhere,
                                         bool untangle, std::vector<char>* moved = nullptr,
                                         double anchor_radius = 1.,
                                         long long trials_per_vertex = relaxation_trials_per_vertex)
{
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  Quad_relaxation_report report;
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  Relaxed_quads r = relaxed_quads_from_mesh(quads, vim, anchored, anchor_radius);
  std::vector<char> was_moved(r.x.size(), 0);
  if(sweeps > 0 && !r.quads.empty()) {
    attach_to_surface(r, surface);
    r.corner_summary(report.inverted_corners_before, report.min_scaled_jacobian_before);
    if(everywhere)
      relax_vertices(r, surface, sweeps, std::vector<char>(r.x.size(), 0), was_moved, report, trials_per_vertex);
    if(untangle) untangle_and_polish(r, surface, sweeps, was_moved, report, trials_per_vertex);
    r.corner_summary(report.inverted_corners_after, report.min_scaled_jacobian_after);
    for(int q = 0; q < static_cast<int>(r.quads.size()); ++q)
      for(int k = 0; k < 4; ++k)
        if(r.corner(q, k) < 0.5) {
          ++report.poor_corners;
          report.poor_corner_faces.push_back(static_cast<int>(r.face[r.quads[q][k]]));
        }
  }
  VPM vpm = get(CGAL::vertex_point, quads);
  for(auto v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    if(!r.movable[i] || sweeps <= 0 || (!everywhere && !was_moved[i])) continue;
    report.moved_vertices += was_moved[i];
    put(vpm, v, Point(r.x[i].x(), r.x[i].y(), r.x[i].z()));
  }
  if(moved) moved->swap(was_moved);
  return report;
}

/// Moves the regular interior vertices of `quads` along the input surface `m`:
/// `improve_quad_mesh()` everywhere, the poor corners then untangled if `untangle`.
template <class PolygonMesh>
Quad_relaxation_report relax_quad_mesh(PolygonMesh& quads, const Triangle_mesh_arrays& m,
                                       const std::vector<char>& anchored, int sweeps,
                                       std::vector<char>* moved = nullptr, double anchor_radius = 1.,
                                       bool untangle = true,
                                       long long trials_per_vertex = relaxation_trials_per_vertex)
{
  if(sweeps <= 0 || num_faces(quads) == 0) {
    if(moved) moved->assign(num_vertices(quads), 0);
    return Quad_relaxation_report();
  }
  const Surface_projector surface(m);
  return improve_quad_mesh(quads, surface, anchored, sweeps, true, untangle, moved, anchor_radius, trials_per_vertex);
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_MESH_RELAXATION_H
