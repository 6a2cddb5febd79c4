// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The untangling of the quad corners that the relaxation leaves inverted or poor. The
// relaxation (Quad_mesh_relaxation.h) moves one vertex at a time and only if the worst corner
// around it does not get worse; where two or more vertices must move together (the tip of a
// thin feature, a cluster of irregular vertices) it stops. Here every region of poor corners,
// with two rings of quads around it, is optimized as a whole: its vertices minimize, along
// the input surface, the sum over the corners of
//
//     f(q) = 2 / (q + sqrt(q^2 + eps^2)),   q = 2 n.(ea x eb) / (|ea|^2 + |eb|^2),
//
// where ea and eb are the edges of the corner and n the normal of the surface at it: q is 1
// for a square corner, at most 0 for an inverted or degenerate one. f is smooth and finite
// for every eps > 0, and tends to the barrier 1/q (infinite at inversion) as eps goes to 0;
// minimizing it for decreasing eps pulls the inverted corners out first, then keeps them out
// while the corners get square (the regularization of Garanzha et al., "Foldover-free maps in
// 50 lines of code", 2021, here on the corners of quads on a surface). The minimization is a
// nonlinear Gauss-Seidel: one damped Newton step per vertex, in its tangent plane, followed by
// the projection onto the surface and kept only if it lowers the energy of the corners around
// the vertex. A region's new positions are kept only if its corners are better as
// quad_mesh_quality() measures them: fewer inverted corners, then fewer corners below the
// threshold, then a better worst corner. The connectivity does not change.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_CORNER_UNTANGLING_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_CORNER_UNTANGLING_H

#include <CGAL/Consistent_cross_fields/internal/Relaxed_quads.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The untangling energy of a corner of conformal quality `q`: 2 / (q + sqrt(q^2 + eps^2)),
/// written without cancellation for q < 0. At least about 1, decreasing in q.
inline double untangling_corner_energy(double q, double eps)
{
  const double root = std::sqrt(q * q + eps * eps);
  return q >= 0. ? 2. / (q + root) : 2. * (root - q) / (eps * eps);
}

/// The penalty of a corner whose scaled Jacobian is `j` and conformal quality `q` (against
/// the same normal): (t - m)^2 where m = `relaxation_corner_measure(j, q,
/// untangling_edge_weight)` is below the threshold `t`, 0 above; the measure keeps the edges
/// from collapsing.
inline double corner_penalty(double j, double q, double t)
{
  const double m = relaxation_corner_measure(j, q, untangling_edge_weight);
  return m < t ? (t - m) * (t - m) : 0.;
}

/// The energy of the corners that depend on vertex `v` (its own corner and those of its two
/// neighbours in every quad around it) with `v` at `y`, each judged against its probe normal
/// (`Relaxed_quads::corner_normal`): with `eps` > 0 the sum of `untangling_corner_energy()`
/// of their conformal qualities, with `eps` = 0 the sum of their `corner_penalty()` for the
/// threshold `threshold`.
inline double untangling_vertex_energy(const Relaxed_quads& r, int v, const Eigen::Vector3d& y, double eps,
                                       double threshold)
{
  auto position = [&](int w) -> const Eigen::Vector3d& { return w == v ? y : r.x[w]; };
  double e = 0.;
  for(std::size_t i = 0; i < r.around[v].size(); ++i)
    for(int d = 0; d < 3; ++d) {
      const int corner = dependent_corner(r, v, i, d);
      const std::array<int, 4>& f = r.quads[corner / 4];
      const int c = corner % 4;
      const Eigen::Vector3d& p = position(f[c]);
      const Eigen::Vector3d& a = position(f[(c + 1) % 4]);
      const Eigen::Vector3d& b = position(f[(c + 3) % 4]);
      const Eigen::Vector3d& n = r.corner_normal[corner];
      const double q = conformal_corner_quality(p, a, b, n);
      e += eps > 0. ? untangling_corner_energy(q, eps) : corner_penalty(scaled_jacobian(p, a, b, n), q, threshold);
    }
  return e;
}

/// One damped Newton step of vertex `v` on `untangling_vertex_energy()`, in the tangent plane
/// at `v` (the derivatives by central differences), its length at most half the shortest edge
/// at `v`, halved until the projected position is admissible (`admissible_position()`) and
/// lowers the energy (first with the probe normals of the old position, which is cheap, then
/// with those of the new one); the gradient direction is tried if the Newton one fails.
/// Returns the length of the move relative to the shortest edge, 0 if `v` did not move.
inline double untangling_step(Relaxed_quads& r, int v, const Surface_projector& surface, double eps, double threshold)
{
  const double l = r.shortest_edge(v);
  if(!(l > 0.) || !std::isfinite(l)) return 0.;
  const Eigen::Vector3d nv = r.n[v], x = r.x[v];
  if(!(nv.squaredNorm() > 0.5)) return 0.;
  const Eigen::Vector3d e0 = nv.unitOrthogonal(), e1 = nv.cross(e0);
  const double h = 1e-3 * l;
  auto energy = [&](double s, double t) { return untangling_vertex_energy(r, v, x + s * e0 + t * e1, eps, threshold); };
  const double e00 = energy(0., 0.);
  const double ep0 = energy(h, 0.), em0 = energy(-h, 0.), e0p = energy(0., h), e0m = energy(0., -h);
  const double epp = energy(h, h), epm = energy(h, -h), emp = energy(-h, h), emm = energy(-h, -h);
  const Eigen::Vector2d g((ep0 - em0) / (2. * h), (e0p - e0m) / (2. * h));
  if(!(e00 > 0.) || !(g.norm() > 0.) || !std::isfinite(g.norm())) return 0.;
  Eigen::Matrix2d H;
  H(0, 0) = (ep0 - 2. * e00 + em0) / (h * h);
  H(1, 1) = (e0p - 2. * e00 + e0m) / (h * h);
  H(0, 1) = H(1, 0) = (epp - epm - emp + emm) / (4. * h * h);
  // Levenberg-Marquardt damping: the Hessian made positive definite
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H);
  const double lowest = eig.eigenvalues()(0), highest = eig.eigenvalues()(1);
  const double mu = (std::max)(0., 1e-6 * std::abs(highest) - lowest);
  Eigen::Vector2d newton = -(H + mu * Eigen::Matrix2d::Identity()).ldlt().solve(g);
  const double longest = 0.5 * l;
  std::array<Eigen::Vector2d, 2> directions = {{newton, Eigen::Vector2d(-g.normalized() * 0.25 * l)}};
  for(Eigen::Vector2d& d : directions)
    if(!std::isfinite(d.norm())) d.setZero();
    else if(d.norm() > longest) d *= longest / d.norm();
  std::vector<Eigen::Vector3d> saved;
  for(const Eigen::Vector2d& d : directions) {
    if(!(d.norm() > 1e-9 * l)) continue;
    for(double t = 1.; t > 1. / 64.; t *= 0.5) {
      std::pair<Eigen::Vector3d, Eigen::Vector3d> proj;
      std::size_t face = 0;
      if(!projects_admissibly(r, v, x + t * (d(0) * e0 + d(1) * e1), surface, proj, face)) continue;
      // across a thin feature, the face under a corner can change sides with the move
      if(!(untangling_vertex_energy(r, v, proj.first, eps, threshold) < e00 * (1. - 1e-12))) continue;
      if(!chords_stay_near_surface(r, v, proj.first, face, surface)) continue;
      const std::size_t old_face = r.face[v];
      const Eigen::Vector3d old_n = r.n[v];
      r.x[v] = proj.first;
      r.n[v] = proj.second;
      r.face[v] = face;
      update_dependent_normals(r, v, surface, &saved);
      if(untangling_vertex_energy(r, v, proj.first, eps, threshold) < e00 * (1. - 1e-12))
        return (proj.first - x).norm() / l;
      r.x[v] = x;
      r.n[v] = old_n;
      r.face[v] = old_face;
      restore_dependent_normals(r, v, saved);
    }
  }
  return 0.;
}

/// How good a set of corners is, as quad_mesh_quality() judges them: inverted ones first,
/// then those below the threshold, then the worst.
struct Corner_tally
{
  int inverted = 0;
  int poor = 0;
  double worst = 1.;
  bool better_than(const Corner_tally& o) const
  {
    if(inverted != o.inverted) return inverted < o.inverted;
    if(poor != o.poor) return poor < o.poor;
    return worst > o.worst + 1e-12;
  }
};

/// The corners of the quads `quads` of `r` (their probe normals up to date).
inline Corner_tally tally_corners(const Relaxed_quads& r, const std::vector<int>& quads, double poor_corner)
{
  Corner_tally t;
  for(int q : quads)
    for(int k = 0; k < 4; ++k) {
      const double j = r.corner(q, k);
      t.inverted += j <= 0.;
      t.poor += j < poor_corner;
      t.worst = (std::min)(t.worst, j);
    }
  return t;
}

/// The regions to untangle: the vertices of the quads with a corner below `poor_corner`, grown
/// by `rings` rings of quads, split into the sets connected through quads. Every region comes
/// with the quads around its vertices (no quad is in two regions).
struct Tangled_region
{
  std::vector<int> vertices, quads;
};

inline std::vector<Tangled_region> tangled_regions(const Relaxed_quads& r, double poor_corner, int rings)
{
  const int nv = static_cast<int>(r.x.size());
  std::vector<char> in(nv, 0);
  for(int q = 0; q < static_cast<int>(r.quads.size()); ++q)
    for(int k = 0; k < 4; ++k)
      if(r.corner(q, k) < poor_corner)
        for(int w : r.quads[q]) in[w] = 1;
  for(int ring = 0; ring < rings; ++ring) {
    std::vector<char> grown = in;
    for(int v = 0; v < nv; ++v)
      if(in[v])
        for(const std::pair<int, int>& qk : r.around[v])
          for(int w : r.quads[qk.first]) grown[w] = 1;
    in.swap(grown);
  }
  std::vector<Tangled_region> regions;
  std::vector<char> seen(nv, 0), quad_seen(r.quads.size(), 0);
  for(int s = 0; s < nv; ++s) {
    if(!in[s] || seen[s]) continue;
    Tangled_region region;
    std::vector<int> stack(1, s);
    seen[s] = 1;
    while(!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      region.vertices.push_back(v);
      for(const std::pair<int, int>& qk : r.around[v]) {
        if(!quad_seen[qk.first]) {
          quad_seen[qk.first] = 1;
          region.quads.push_back(qk.first);
        }
        for(int w : r.quads[qk.first])
          if(in[w] && !seen[w]) {
            seen[w] = 1;
            stack.push_back(w);
          }
      }
    }
    std::sort(region.vertices.begin(), region.vertices.end());
    regions.push_back(std::move(region));
  }
  return regions;
}

/// The steps of `untangling_step()` that the untangling of all the regions of a quad mesh
/// may take, per quad vertex. A vertex takes at most one per sweep and value of eps (80 with
/// the default schedule and sweeps); on libcgal-demo's organic meshes the regions take 5 to
/// 10 per quad vertex in all, on a noisy scan one region can cover the whole quad mesh and
/// take them all.
constexpr long long untangling_steps_per_vertex = 40;

/// Minimizes the untangling energy of the movable vertices of `region` for decreasing eps
/// (see the top of this file), at most `sweeps` sweeps for each eps, on `surface` (the
/// input, or its part around the region), within `max_steps` steps (`steps` counts them;
/// `exhausted` is set where they run out). Returns the vertices moved.
inline std::vector<int> minimize_untangling_energy(Relaxed_quads& r, const Tangled_region& region,
                                                   const Surface_projector& surface, int sweeps,
                                                   const std::vector<double>& schedule, double threshold,
                                                   long long max_steps, long long& steps, bool& exhausted)
{
  long long taken = 0;
  std::vector<char> moved(r.x.size(), 0);
  // a vertex is tried again in the next sweep only if it or a vertex of its quads moved by
  // more than 0.1% of its shortest edge (the energy around it changed); every vertex is
  // tried at the start of every eps
  std::vector<char> active(r.x.size(), 0), next(r.x.size(), 0);
  for(double eps : schedule) {
    for(int v : region.vertices) active[v] = r.movable[v];
    for(int s = 0; s < sweeps; ++s) {
      bool any = false;
      for(int v : region.vertices) {
        if(!active[v]) continue;
        if(taken >= max_steps) {
          exhausted = true;
          break;
        }
        ++taken;
        const double step = untangling_step(r, v, surface, eps, threshold);
        if(step > 0.) moved[v] = 1;
        if(step < 1e-3) continue;
        any = true;
        for(const std::pair<int, int>& qk : r.around[v])
          for(int w : r.quads[qk.first]) next[w] = r.movable[w];
      }
      if(!any || exhausted) break;
      for(int v : region.vertices) {
        active[v] = next[v];
        next[v] = 0;
      }
    }
    for(int v : region.vertices) next[v] = 0;
    if(exhausted) break;
  }
  steps += taken;
  std::vector<int> out;
  for(int v : region.vertices)
    if(moved[v]) out.push_back(v);
  return out;
}

/// The box around the vertices of the quads of `region`, grown on every side by three times
/// their longest edge: the part of the input its vertices can reach.
inline CGAL::Bbox_3 region_box(const Relaxed_quads& r, const Tangled_region& region)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double longest = 0.;
  for(int q : region.quads)
    for(int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& p = r.x[r.quads[q][k]];
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      longest = (std::max)(longest, (r.x[r.quads[q][(k + 1) % 4]] - p).norm());
    }
  const double m = 3. * longest;
  return CGAL::Bbox_3(lo.x() - m, lo.y() - m, lo.z() - m, hi.x() + m, hi.y() + m, hi.z() + m);
}

/// What `untangle_quad_corners()` did.
struct Corner_untangling_result
{
  int regions = 0; ///< regions of poor corners optimized
  int kept = 0;    ///< regions whose corners got better, their new positions kept
  long long steps = 0; ///< steps of `untangling_step()` taken
  int exhausted = 0;   ///< regions cut short by the budget (`untangling_steps_per_vertex`)
};

/// Untangles the regions of corners below `poor_corner` (see the top of this file), each
/// with `rings` rings of quads around it; `moved` (by vertex) marks the vertices whose new
/// position was kept. The probe normals of `r` must be up to date; they stay so.
inline Corner_untangling_result untangle_quad_corners(Relaxed_quads& r, const Surface_projector& surface,
                                                      std::vector<char>& moved, double poor_corner = 0.5,
                                                      int rings = 2, int sweeps = 10,
                                                      const std::vector<double>& schedule = {1., 0.3, 0.1, 0.03, 0.01,
                                                                                             0.003, 0.001, 0.},
                                                      double threshold = 0.6)
{
  Corner_untangling_result result;
  for(const Tangled_region& region : tangled_regions(r, poor_corner, rings)) {
    const Corner_tally before = tally_corners(r, region.quads, poor_corner);
    if(before.poor == 0) continue;
    ++result.regions;
    std::vector<Eigen::Vector3d> x, n, corner_normal;
    std::vector<std::size_t> face;
    for(int v : region.vertices) {
      x.push_back(r.x[v]);
      n.push_back(r.n[v]);
      face.push_back(r.face[v]);
    }
    for(int q : region.quads)
      for(int k = 0; k < 4; ++k) corner_normal.push_back(r.corner_normal[4 * q + k]);
    // on the input around the region (faster on a large mesh), the corners then judged on
    // the whole input
    const Surface_projector local(surface, region_box(r, region));
    if(local.empty()) continue;
    bool exhausted = false;
    const long long budget = untangling_steps_per_vertex * static_cast<long long>(r.x.size());
    const std::vector<int> changed = minimize_untangling_energy(r, region, local, sweeps, schedule, threshold,
                                                                (std::max)(0LL, budget - result.steps), result.steps,
                                                                exhausted);
    result.exhausted += exhausted;
    for(int q : region.quads)
      for(int k = 0; k < 4; ++k) r.corner_normal[4 * q + k] = r.probe_normal(q, k, surface);
    if(!changed.empty() && tally_corners(r, region.quads, poor_corner).better_than(before)) {
      ++result.kept;
      for(int v : changed) moved[v] = 1;
      continue;
    }
    for(std::size_t i = 0; i < region.vertices.size(); ++i) {
      const int v = region.vertices[i];
      r.x[v] = x[i];
      r.n[v] = n[i];
      r.face[v] = face[i];
    }
    for(std::size_t i = 0; i < region.quads.size(); ++i)
      for(int k = 0; k < 4; ++k) r.corner_normal[4 * region.quads[i] + k] = corner_normal[4 * i + k];
  }
  return result;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_CORNER_UNTANGLING_H
