// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The holes that the extraction leaves where the integer-grid map folds over or the traces
// fail, closed with quads. A hole is a boundary loop of the quad mesh none of whose vertices
// lies on the boundary of the input. A loop of an even number of vertices is the boundary of
// a quadrangulated polygon without new vertices; among all such quadrangulations the one
// whose worst corner is the best (the scaled Jacobian against the normal of the loop) is
// chosen by dynamic programming, and its quads are added even if that corner is inverted:
// a closed mesh with a few bad quads, which the relaxation then moves along the surface, is
// worth more than a hole (the inverted corners that remain are counted by the quality
// measures). Holes of odd length, longer than a cap, or that cannot be closed without a
// non-manifold edge or a quad through one vertex twice stay open and are counted.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_HOLE_FILLING_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_HOLE_FILLING_H

#include <CGAL/Consistent_cross_fields/internal/Border_cycles.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// the smallest scaled Jacobian of the corners of the quad a, b, c, d against the normal n
/// (unit), or -infinity when two of its vertices coincide (a loop may pass twice through a
/// vertex of the mesh)
inline double quad_min_scaled_jacobian(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                       const Eigen::Vector3d& d, const Eigen::Vector3d& n)
{
  const std::array<const Eigen::Vector3d*, 4> q = {{&a, &b, &c, &d}};
  if(a == c || b == d) return -std::numeric_limits<double>::infinity();
  double worst = 1.;
  for(int i = 0; i < 4; ++i) {
    const Eigen::Vector3d e0 = *q[(i + 1) % 4] - *q[i];
    const Eigen::Vector3d e1 = *q[(i + 3) % 4] - *q[i];
    const double l = e0.norm() * e1.norm();
    if(!(l > 0.)) return -std::numeric_limits<double>::infinity();
    worst = (std::min)(worst, e0.cross(e1).dot(n) / l);
  }
  return worst;
}

/// A quadrangulation of the closed polygon `p` (an even number of vertices, in the order of
/// the faces it will bound) without new vertices, maximizing the smallest scaled Jacobian of
/// its corners against the normal of the polygon. `allowed(i, j)` says whether the diagonal
/// between vertices i and j may be used. Returns the quads as indices into `p` (empty if the
/// polygon has an odd number of vertices or no quadrangulation exists), and their worst
/// corner in `worst`.
template <class DiagonalAllowed>
std::vector<std::array<int, 4> > best_polygon_quadrangulation(const std::vector<Eigen::Vector3d>& p,
                                                              const DiagonalAllowed& allowed, double& worst)
{
  const int n = static_cast<int>(p.size());
  const double none = -std::numeric_limits<double>::infinity();
  worst = none;
  if(n < 4 || n % 2 != 0) return {};
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for(int i = 0; i < n; ++i) normal += p[i].cross(p[(i + 1) % n]);
  if(!(normal.norm() > 0.)) return {};
  normal.normalize();
  // S(i, j), j - i odd: the best worst corner of the sub-polygon i, i + 1, ..., j closed by
  // the edge (j, i); a single edge (j = i + 1) has nothing to quadrangulate
  std::vector<double> S(n * n, none);
  std::vector<std::array<int, 2> > choice(n * n, {{-1, -1}});
  auto edge_ok = [&](int i, int j) { return j == i + 1 || (i == 0 && j == n - 1) || allowed(i, j); };
  for(int i = 0; i + 1 < n; ++i) S[i * n + i + 1] = std::numeric_limits<double>::infinity();
  for(int len = 3; len < n; len += 2)
    for(int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if(!edge_ok(i, j)) continue;
      double best = none;
      for(int k = i + 1; k < j; k += 2)
        for(int l = k + 1; l < j; l += 2) {
          const double sub = (std::min)((std::min)(S[i * n + k], S[k * n + l]), S[l * n + j]);
          if(!(sub > best) || !edge_ok(i, k) || !edge_ok(k, l) || !edge_ok(l, j)) continue;
          const double q = (std::min)(sub, quad_min_scaled_jacobian(p[i], p[k], p[l], p[j], normal));
          if(q > best) {
            best = q;
            choice[i * n + j] = {{k, l}};
          }
        }
      S[i * n + j] = best;
    }
  worst = S[n - 1];
  if(!(worst > none)) return {};
  std::vector<std::array<int, 4> > quads;
  std::vector<std::array<int, 2> > stack(1, {{0, n - 1}});
  while(!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    if(j == i + 1) continue;
    const auto [k, l] = choice[i * n + j];
    quads.push_back({{i, k, l, j}});
    stack.push_back({{i, k}});
    stack.push_back({{k, l}});
    stack.push_back({{l, j}});
  }
  return quads;
}

/// What `fill_quad_mesh_holes()` did.
struct Quad_hole_filling_report
{
  int filled_holes = 0; ///< holes closed
  int added_quads = 0;  ///< quads added to close them
  int open_holes = 0;   ///< holes left open (odd, too long, or no manifold quadrangulation)
  int inverted_fills = 0; ///< holes closed whose best quadrangulation has an inverted corner
};

/// Closes the holes of `quads` (boundary loops with no vertex for which `on_input_boundary`
/// is true) of at most `max_length` vertices with quads, see the top of this file.
template <class PolygonMesh, class OnInputBoundary>
Quad_hole_filling_report fill_quad_mesh_holes(PolygonMesh& quads, const OnInputBoundary& on_input_boundary,
                                              int max_length = 64)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  Quad_hole_filling_report report;
  // the border cycles, found before any face is added
  const std::vector<halfedge_descriptor> loops = border_cycles(quads, "extract_quad_mesh");
  auto point = [&](vertex_descriptor v) {
    const auto& q = get(CGAL::vertex_point, quads, v);
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  for(halfedge_descriptor h : loops) {
    std::vector<vertex_descriptor> loop;
    bool hole = true;
    for(halfedge_descriptor x : CGAL::halfedges_around_face(h, quads)) {
      loop.push_back(source(x, quads));
      if(on_input_boundary(source(x, quads))) hole = false;
    }
    if(!hole) continue;
    const int n = static_cast<int>(loop.size());
    std::vector<std::array<int, 4> > fill;
    double worst = -1.;
    if(n <= max_length) {
      std::vector<Eigen::Vector3d> p(n);
      for(int i = 0; i < n; ++i) p[i] = point(loop[i]);
      // a diagonal must not be an edge already, nor join a vertex to itself (a loop may pass
      // twice through the same vertex)
      auto allowed = [&](int i, int j) { return loop[i] != loop[j] && !halfedge(loop[i], loop[j], quads).second; };
      fill = best_polygon_quadrangulation(p, allowed, worst);
    }
    if(fill.empty()) {
      ++report.open_holes;
      continue;
    }
    std::vector<typename GT::face_descriptor> added;
    bool ok = true;
    for(const auto& q : fill) {
      const std::array<vertex_descriptor, 4> f = {{loop[q[0]], loop[q[1]], loop[q[2]], loop[q[3]]}};
      const auto fd = CGAL::Euler::add_face(f, quads);
      if(fd == GT::null_face()) {
        ok = false;
        break;
      }
      added.push_back(fd);
    }
    if(!ok) {
      for(auto fd : added) CGAL::Euler::remove_face(halfedge(fd, quads), quads);
      ++report.open_holes;
      continue;
    }
    ++report.filled_holes;
    if(!(worst > 0.)) ++report.inverted_fills;
    report.added_quads += static_cast<int>(fill.size());
  }
  return report;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
