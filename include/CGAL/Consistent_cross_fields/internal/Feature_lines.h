// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sharp edges of the input that the quads should follow. A quad that straddles a crease (the
// blade of a rotor, the crest of a nose) has a corner whose two edges lie on the two sides:
// against the surface normal at the corner its scaled Jacobian drops to the cosine of the
// dihedral angle, and to 0 at a right-angled crease. The curvature alignment already turns
// the crosses along such a crease; the parametrization makes the crease an integer iso-line
// (as MIQ does for feature lines), so that a row of quad edges lies on it.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_FEATURE_LINES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_FEATURE_LINES_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The angle, in radians in [0, pi/4], between the direction `d` and the nearest axis of the
/// cross `cross` (both complex numbers in one face frame).
inline double cross_axis_deviation(const Complex& d, const Complex& cross)
{
  if(std::abs(d) == 0. || std::abs(cross) == 0.) return 0.25 * M_PI;
  const double a = std::arg(d / cross);
  const double q = 0.5 * M_PI;
  return std::abs(a - q * std::round(a / q));
}

/// The angle between the normals of the two faces of interior edge i of f, in radians
/// (0 for a flat edge, pi for a sheet folded onto itself), 0 on a boundary edge.
inline double dihedral_turn(const Triangle_mesh_arrays& m, const Face_frames& frames, int f, int i)
{
  const int g = m.neighbor[f][i];
  if(g < 0) return 0.;
  const double c = frames.normal(f).dot(frames.normal(g));
  return std::acos(std::max(-1., std::min(1., c)));
}

/// Removes from `feature` (marked on both sides) the chains, connected through vertices,
/// shorter than `min_length`.
inline void remove_short_feature_chains(const Triangle_mesh_arrays& m, double min_length,
                                        std::vector<std::array<char, 3> >& feature)
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int v) {
    while(parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(feature[f][i]) parent[find(m.faces[f][i])] = find(m.faces[f][(i + 1) % 3]);
  std::vector<double> length(nv, 0.);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(feature[f][i]) length[find(m.faces[f][i])] += 0.5 * m.edge(f, i).norm(); // both sides
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(feature[f][i] && length[find(m.faces[f][i])] < min_length) feature[f][i] = 0;
}

/// One feature edge for the spacing test of `separate_feature_lines()`.
struct Feature_segment
{
  int face, edge;      // the side of the smaller face
  Eigen::Vector3d a, b; // endpoints
  int va, vb;          // vertices
  double turn;         // dihedral angle
  double spacing;      // the smallest distance to a parallel line it may have
};

/// Removes feature edges that run parallel to another feature line closer than its
/// `spacing` (the two sides of a chamfer narrower than a quad): two integer iso-lines of
/// one coordinate that close either round onto one line or stretch the quads between them.
/// Of two such edges the less sharp one goes. Parallel: within 30 degrees, offset
/// sideways by more than a tenth of the spacing (not the next edge of the same line).
inline void separate_feature_lines(const std::vector<Feature_segment>& s, std::vector<char>& removed)
{
  const std::size_t n = s.size();
  removed.assign(n, 0);
  if(n == 0) return;
  // two segments closer than their spacing have midpoints closer than the largest spacing
  // plus the largest length: with cells that large, they lie in neighboring cells
  double largest_spacing = 0., largest_length = 0.;
  for(const Feature_segment& x : s) {
    largest_spacing = std::max(largest_spacing, x.spacing);
    largest_length = std::max(largest_length, (x.b - x.a).norm());
  }
  if(!(largest_spacing > 0.)) return;
  const double cell = largest_spacing + largest_length;
  std::map<std::array<long, 3>, std::vector<int> > grid;
  auto key = [&](const Eigen::Vector3d& p) {
    return std::array<long, 3>{{long(std::floor(p.x() / cell)), long(std::floor(p.y() / cell)),
                                long(std::floor(p.z() / cell))}};
  };
  for(std::size_t k = 0; k < n; ++k) grid[key(0.5 * (s[k].a + s[k].b))].push_back(int(k));
  auto segment_distance = [](const Feature_segment& x, const Feature_segment& y) {
    auto point_segment = [](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      const Eigen::Vector3d e = b - a;
      const double l = e.squaredNorm();
      const double t = l > 0. ? std::max(0., std::min(1., (p - a).dot(e) / l)) : 0.;
      return (a + t * e - p).norm();
    };
    return std::min({point_segment(x.a, y.a, y.b), point_segment(x.b, y.a, y.b), point_segment(y.a, x.a, x.b),
                     point_segment(y.b, x.a, x.b)});
  };
  // sharpest first: an edge is removed if a kept one conflicts with it
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return s[x].turn > s[y].turn; });
  std::vector<char> kept(n, 0);
  for(int k : order) {
    const Feature_segment& x = s[k];
    const Eigen::Vector3d dx = (x.b - x.a).normalized(), mx = 0.5 * (x.a + x.b);
    const std::array<long, 3> c = key(mx);
    bool conflict = false;
    for(long i = -1; i <= 1 && !conflict; ++i)
      for(long j = -1; j <= 1 && !conflict; ++j)
        for(long l = -1; l <= 1 && !conflict; ++l) {
          auto it = grid.find({{c[0] + i, c[1] + j, c[2] + l}});
          if(it == grid.end()) continue;
          for(int o : it->second) {
            if(!kept[o]) continue;
            const Feature_segment& y = s[o];
            if(y.va == x.va || y.va == x.vb || y.vb == x.va || y.vb == x.vb) continue;
            const Eigen::Vector3d dy = (y.b - y.a).normalized();
            if(std::abs(dx.dot(dy)) < std::cos(M_PI / 6.)) continue;
            const double spacing = std::min(x.spacing, y.spacing);
            const Eigen::Vector3d my = 0.5 * (y.a + y.b) - mx;
            const double offset = (my - my.dot(dx) * dx).norm();
            if(offset > 0.1 * spacing && segment_distance(x, y) < spacing) {
              conflict = true;
              break;
            }
          }
        }
    if(conflict)
      removed[k] = 1;
    else
      kept[k] = 1;
  }
}

/// Per vertex, whether it lies within Euclidean distance `radius` of one of `sources`,
/// through the edges of `m` (a ball on the surface, not across a thin gap).
inline std::vector<char> vertices_near(const Triangle_mesh_arrays& m, const std::vector<int>& sources, double radius)
{
  const int nv = m.number_of_vertices(), nf = m.number_of_faces();
  std::vector<char> near(nv, 0);
  if(sources.empty()) return near;
  std::vector<std::vector<int> > ring(nv);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) ring[m.faces[f][i]].push_back(m.faces[f][(i + 1) % 3]);
  std::vector<int> seen(nv, -1), queue;
  for(int s : sources) {
    if(s < 0 || s >= nv) continue;
    queue.assign(1, s);
    seen[s] = s;
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const int v = queue[q];
      near[v] = 1;
      for(int w : ring[v])
        if(seen[w] != s && (m.points[w] - m.points[s]).norm() <= radius) {
          seen[w] = s;
          queue.push_back(w);
        }
    }
  }
  return near;
}

/// Per face edge (marked on both sides), the feature edges: interior edges whose faces turn
/// by at least `min_angle` radians, along which the crosses of both faces have an axis
/// within `max_deviation` radians, in connected chains (through vertices) of total length at
/// least `h`, and no closer than half the local edge length (`h` times `size` of the face,
/// if given) to a parallel feature line; and no edge with an endpoint marked in `released` (per vertex, if not empty) or within `h` of a vertex marked in `singular` that
/// is not on a feature line itself.
inline std::vector<std::array<char, 3> > feature_edges(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                                      const std::vector<Complex>& crosses, double min_angle,
                                                      double max_deviation, double h,
                                                      const std::vector<double>& size = {},
                                                      const std::vector<char>& released = {},
                                                      const std::vector<char>& singular = {})
{
  const int nf = m.number_of_faces();
  std::vector<std::array<char, 3> > feature(nf, {{0, 0, 0}});
  if(!(min_angle > 0.)) return feature;
  auto candidate = [&](int f, int i) {
    const int g = m.neighbor[f][i];
    if(g < 0 || dihedral_turn(m, frames, f, i) < min_angle) return false;
    if(!released.empty() && (released[m.faces[f][i]] || released[m.faces[f][(i + 1) % 3]])) return false;
    const int j = m.neighbor_edge[f][i];
    return cross_axis_deviation(frames.to_complex(f, m.edge(f, i)), crosses[f]) <= max_deviation &&
           cross_axis_deviation(frames.to_complex(g, m.edge(g, j)), crosses[g]) <= max_deviation;
  };
  auto smaller_side = [&](int f, int i) {
    const int g = m.neighbor[f][i];
    return g >= 0 && (f < g || (f == g && i < m.neighbor_edge[f][i]));
  };
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(smaller_side(f, i) && candidate(f, i)) feature[f][i] = feature[m.neighbor[f][i]][m.neighbor_edge[f][i]] = 1;
  remove_short_feature_chains(m, h, feature);

  std::vector<Feature_segment> segments;
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(feature[f][i] && smaller_side(f, i)) {
        const int g = m.neighbor[f][i];
        const double local = size.empty() ? 1. : std::min(size[f], size[g]);
        const int va = m.faces[f][i], vb = m.faces[f][(i + 1) % 3];
        segments.push_back({f, i, m.points[va], m.points[vb], va, vb, dihedral_turn(m, frames, f, i), 0.5 * h * local});
      }
  std::vector<char> removed;
  separate_feature_lines(segments, removed);
  // singularities beside a feature line (not on it) closer than an edge length: the
  // integer point and the integer line would meet or stretch the quads between them
  if(!singular.empty()) {
    std::vector<char> on_line(m.number_of_vertices(), 0);
    for(const Feature_segment& x : segments) on_line[x.va] = on_line[x.vb] = 1;
    std::vector<int> beside;
    for(int v = 0; v < m.number_of_vertices(); ++v)
      if(singular[v] && !on_line[v]) beside.push_back(v);
    const std::vector<char> near = vertices_near(m, beside, h);
    for(std::size_t k = 0; k < segments.size(); ++k)
      if(near[segments[k].va] || near[segments[k].vb]) removed[k] = 1;
  }
  for(std::size_t k = 0; k < segments.size(); ++k)
    if(removed[k]) {
      const int f = segments[k].face, i = segments[k].edge;
      feature[f][i] = feature[m.neighbor[f][i]][m.neighbor_edge[f][i]] = 0;
    }
  remove_short_feature_chains(m, h, feature);
  return feature;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_FEATURE_LINES_H
