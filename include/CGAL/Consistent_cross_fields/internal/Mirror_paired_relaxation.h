// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The relaxation of a mirror-symmetric quad mesh in pairs. The mirror layout relaxes the
// half's quads with the cut fixed (it is the half's boundary), then glues their mirror image
// to them: the quads that meet at the plane are judged together only after the glue, and the
// mirrored copy lies on the other side of an input that is symmetric only up to its
// triangulation. Here every vertex moves together with its mirror image (a vertex on the
// plane along the plane), as the relaxation of `quad_mesh()` moves one vertex: towards the
// position a regular grid would give it, kept only if the corners around both get no worse.
// The mesh stays its own mirror image, up to how far the input is from the symmetry.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_PAIRED_RELAXATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_PAIRED_RELAXATION_H

#include <CGAL/Consistent_cross_fields/internal/Quad_mesh_relaxation.h>
#include <CGAL/Consistent_cross_fields/internal/Relaxed_quads.h>

#include <Eigen/Core>

#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// Which quad vertex is the mirror image of which, across the plane through `point` with
/// unit normal `normal`: `partner[v]` is the image of `v` (`v` itself on the plane, -1 if
/// `v` has none and must stay where it is).
struct Mirror_pairing
{
  std::vector<int> partner;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();

  Eigen::Vector3d reflect(const Eigen::Vector3d& p) const { return p - 2. * (p - point).dot(normal) * normal; }
  /// the closest point of the plane to `p`
  Eigen::Vector3d onto_plane(const Eigen::Vector3d& p) const { return p - (p - point).dot(normal) * normal; }
};

/// What `relax_mirror_pairs()` did.
struct Mirror_pair_relaxation_result
{
  int sweeps = 0;       ///< sweeps that ran
  int moved_pairs = 0;  ///< pairs (and plane vertices) moved at least once
  long long trials = 0; ///< trial moves made
  bool exhausted = false; ///< stopped by the budget of trial moves
};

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

/// Moves `v` to `cv` and, if `w != v`, its image `w` to `cw` (both projected onto the surface),
/// and keeps both if both positions are admissible (`admissible_position()`), no corner around
/// them gets inverted, and either the worst of their corners rises or their sum rises with
/// the worst above `min(worst, good_corner)`: the rule of `try_move()` on the corners of both.
inline bool try_paired_move(Relaxed_quads& r, int v, int w, const Eigen::Vector3d& cv, const Eigen::Vector3d& cw,
                            const Surface_projector& surface, Corners_around& now, double good_corner)
{
  struct Saved
  {
    int vertex;
    Eigen::Vector3d x, n;
    std::size_t face;
    std::vector<Eigen::Vector3d> normals;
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

/// One sweep of `relaxation_sweep()` in pairs: every vertex `v` with `partner[v] >= v` (one
/// of each pair, and the plane's vertices) whose pair may move tries the regular-grid
/// position of `v` (its image goes to the mirror image of it), halfway and a quarter of the
/// way; where the worst corner stays below 0.5, steps in 8 directions of its tangent plane.
/// A vertex on the plane moves along the plane. Returns the number of pairs moved.
inline int paired_relaxation_sweep(Relaxed_quads& r, const Surface_projector& surface, const Mirror_pairing& pairing,
                                   std::vector<char>& moved, std::vector<char>& stuck, long long& trials,
                                   long long max_trials, double& largest_move)
{
  const double settled_corner = 0.8, good_corner = 0.5, pattern_threshold = 0.5;
  int count = 0;
  largest_move = 0.;
  for(int v = 0; v < static_cast<int>(r.x.size()) && trials < max_trials; ++v) {
    const int w = pairing.partner[v];
    if(w < v || !r.movable[v] || !r.movable[w] || r.around[v].size() > 8 || (stuck[v] && stuck[w])) continue;
    Corners_around now;
    measure_pair(r, v, w, now);
    if(now.worst >= settled_corner) continue;
    const Eigen::Vector3d start = r.x[v];
    auto attempt = [&](const Eigen::Vector3d& c, double good) {
      ++trials;
      const Eigen::Vector3d cv = w == v ? pairing.onto_plane(c) : c;
      return try_paired_move(r, v, w, cv, pairing.reflect(cv), surface, now, good);
    };
    const Eigen::Vector3d t = r.target(v);
    bool ok = false;
    for(double step : {1., 0.5, 0.25})
      if(attempt(start + step * (t - start), good_corner)) {
        ok = true;
        break;
      }
    if(now.worst < pattern_threshold) {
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

/// At most `sweeps` sweeps of `paired_relaxation_sweep()`, until no vertex moves by more than
/// 0.1% of its shortest edge, within `trials_per_vertex` trial moves per movable vertex;
/// `moved` receives per vertex whether it moved.
inline Mirror_pair_relaxation_result relax_mirror_pairs(Relaxed_quads& r, const Surface_projector& surface,
                                                        const Mirror_pairing& pairing, int sweeps,
                                                        std::vector<char>& moved,
                                                        long long trials_per_vertex = relaxation_trials_per_vertex)
{
  Mirror_pair_relaxation_result result;
  moved.assign(r.x.size(), 0);
  long long movable = 0;
  for(std::size_t v = 0; v < r.x.size(); ++v) movable += r.movable[v] && pairing.partner[v] >= 0;
  const long long max_trials = trials_per_vertex * movable;
  std::vector<char> stuck(r.x.size(), 0);
  for(int s = 0; s < sweeps; ++s) {
    ++result.sweeps;
    double largest = 0.;
    const int count = paired_relaxation_sweep(r, surface, pairing, moved, stuck, result.trials, max_trials, largest);
    if(result.trials >= max_trials) {
      result.exhausted = true;
      break;
    }
    if(count == 0 || largest < 1e-3) break;
  }
  for(std::size_t v = 0; v < r.x.size(); ++v)
    result.moved_pairs += moved[v] && pairing.partner[v] >= static_cast<int>(v);
  return result;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_PAIRED_RELAXATION_H
