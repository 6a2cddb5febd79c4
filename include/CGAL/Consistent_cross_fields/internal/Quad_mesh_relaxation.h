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

/// One attempt to move vertex `v` to `candidate` (projected onto the surface). It is kept if
/// the position is admissible (`admissible_position()`), does not add an inverted corner
/// around `v`, and either raises the worst corner or raises the sum of the corners while
/// keeping the worst above `min(worst, good_corner)`.
inline bool try_move(Relaxed_quads& r, int v, const Eigen::Vector3d& candidate, const Surface_projector& surface,
                     Corners_around& now, double good_corner)
{
  std::size_t new_face = 0;
  std::pair<Eigen::Vector3d, Eigen::Vector3d> proj;
  if(!admissible_position(r, v, candidate, surface, proj, new_face)) return false;
  const Eigen::Vector3d old_x = r.x[v], old_n = r.n[v];
  const std::size_t old_face = r.face[v];
  r.face[v] = new_face;
  r.x[v] = proj.first;
  r.n[v] = proj.second;
  // the corners whose normal depends on v: its own and its two neighbours' in every quad
  std::vector<Eigen::Vector3d> saved;
  update_dependent_normals(r, v, surface, &saved);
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
  restore_dependent_normals(r, v, saved);
  return false;
}

/// One sweep over the movable vertices in index order (deterministic). A vertex whose
/// corners around are all at least `settled_corner` stays; another tries the regular-grid
/// position, then halfway and a quarter of the way to it; a vertex whose worst
/// corner is below `pattern_threshold` then tries steps in 8 directions of its tangent plane.
/// A vertex that found no move is `stuck` until a vertex of its quads moves. Returns the
/// number of vertices moved and the largest move relative to the shortest edge. `trials` counts
/// the trial moves; the sweep stops where it reaches `max_trials`.
inline int relaxation_sweep(Relaxed_quads& r, const Surface_projector& surface, std::vector<char>& moved,
                            std::vector<char>& stuck,
                            double settled_corner, double good_corner, double pattern_threshold,
                            double& largest_move, long long& trials, long long max_trials)
{
  int count = 0;
  largest_move = 0.;
  auto attempt = [&](const Eigen::Vector3d& candidate, int v, Corners_around& now, double good) {
    ++trials;
    return try_move(r, v, candidate, surface, now, good);
  };
  for(int v = 0; v < static_cast<int>(r.x.size()) && trials < max_trials; ++v) {
    if(!r.movable[v]) continue;
    if(r.around[v].size() > 8 || stuck[v]) continue; // valence > 8, or nothing changed since it failed
    const Eigen::Vector3d start = r.x[v];
    Corners_around now;
    r.measure_around(v, now.worst, now.sum, now.inverted);
    if(now.worst >= settled_corner) continue; // the quads around v are good: it stays
    const Eigen::Vector3d t = r.target(v);
    bool ok = false;
    for(double step : {1., 0.5, 0.25})
      if(attempt(start + step * (t - start), v, now, good_corner)) {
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
          ok = attempt(c, v, now, now.worst) || ok;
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

/// At most `sweeps` sweeps of `relaxation_sweep()` over the vertices not `stuck` (and those
/// whose quads change), until no vertex moves by more than 0.1% of its shortest edge, within
/// `trials_per_vertex` trial moves per movable vertex.
inline void relax_vertices(Relaxed_quads& r, const Surface_projector& surface, int sweeps, std::vector<char> stuck,
                           std::vector<char>& moved, Quad_relaxation_report& report,
                           long long trials_per_vertex = relaxation_trials_per_vertex)
{
  const long long movable = std::count_if(r.movable.begin(), r.movable.end(), [](char c) { return c != 0; });
  const long long max_trials = trials_per_vertex * movable;
  long long trials = 0;
  for(int s = 0; s < sweeps; ++s) {
    double largest = 0.;
    ++report.sweeps;
    const int count = relaxation_sweep(r, surface, moved, stuck, 0.8, 0.5, 0.5, largest, trials, max_trials);
    if(trials >= max_trials) {
      ++report.budgets_exhausted;
      break;
    }
    if(count == 0 || largest < 1e-3) break;
  }
  report.trial_moves += trials;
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
