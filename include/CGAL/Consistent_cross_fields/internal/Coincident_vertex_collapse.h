// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Degenerate regions of an integer-grid map. When the rounding puts two singular vertices
// on the same grid point (two quarter singularities one or two edges apart, far closer than
// the quads' edge length), the triangles between them have zero area in the parameter
// domain: they are not folds, the map simply sends a small region of the surface to one
// point. The extraction cannot trace iso-lines through them, so before the extraction the
// edges of zero parameter length are collapsed: their vertices become one vertex of the
// mesh, whose index is the sum of theirs, and the faces between them disappear. The map of
// every other face is unchanged. A collapse that would change the topology of the mesh (a
// non-manifold edge or vertex, another Euler characteristic) is not made.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COINCIDENT_VERTEX_COLLAPSE_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COINCIDENT_VERTEX_COLLAPSE_H

#include <CGAL/Consistent_cross_fields/internal/Union_find.h>
#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The mesh and the map with the coincident vertices merged.
struct Coincident_vertex_collapse
{
  Triangle_mesh_arrays mesh;                 ///< the input's vertices (merged ones unused), fewer faces
  Seamless_parametrization parametrization; ///< the map of the remaining faces, unchanged
  std::vector<int> representative;           ///< per input vertex: the vertex it was merged into (itself if not)
  std::vector<int> face_origin;              ///< per face of `mesh`: its face in the input
  int merged_vertices = 0;                   ///< input vertices merged into another one
  int removed_faces = 0;                     ///< faces of zero parameter area removed
  int rejected_groups = 0;                   ///< groups of coincident vertices left as they were (topology)
};

/// Per vertex, the representative of its group of vertices joined by edges of zero
/// parameter length (the coordinates are exact dyadic numbers: coincidence is equality).
inline std::vector<int> coincident_vertex_groups(const Triangle_mesh_arrays& m, const Seamless_parametrization& p)
{
  Union_find groups(m.number_of_vertices());
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i)
      if(p.uv[f][i] == p.uv[f][(i + 1) % 3]) groups.join(m.faces[f][i], m.faces[f][(i + 1) % 3]);
  std::vector<int> rep(m.number_of_vertices());
  for(int v = 0; v < m.number_of_vertices(); ++v) rep[v] = groups.find(v);
  return rep;
}

/// The rotation r in 0..3 with R^r a = b for two edge vectors of the same length, or -1.
inline int rotation_between(const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  const double scale = std::abs(a[0]) + std::abs(a[1]);
  if(!(scale > 0.)) return -1;
  for(int r = 0; r < 4; ++r) {
    const std::array<double, 2> x = Seamless_parametrization::rotate(a, r);
    if(std::abs(x[0] - b[0]) + std::abs(x[1] - b[1]) <= 1e-9 * scale) return r;
  }
  return -1;
}

/// The Euler characteristic of the faces of `m` (vertices used by a face, edges, faces).
inline int euler_characteristic(const Triangle_mesh_arrays& m)
{
  std::vector<char> used(m.number_of_vertices(), 0);
  long long edges2 = 0, boundary = 0;
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      used[m.faces[f][i]] = 1;
      if(m.neighbor[f][i] < 0) ++boundary; else ++edges2;
    }
  const long long v = std::count(used.begin(), used.end(), char(1));
  return static_cast<int>(v - (edges2 / 2 + boundary) + m.number_of_faces());
}

/// true if the faces around every vertex form one fan (a disk or a half-disk)
inline bool vertices_are_manifold(const Triangle_mesh_arrays& m)
{
  const int nv = m.number_of_vertices(), nf = m.number_of_faces();
  std::vector<int> incident(nv, 0), corner(nv, -1);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      ++incident[m.faces[f][i]];
      corner[m.faces[f][i]] = 3 * f + i;
    }
  for(int v = 0; v < nv; ++v) {
    if(corner[v] < 0) continue;
    // clockwise to the boundary (or once around), then count counterclockwise
    int f = corner[v] / 3, c = corner[v] % 3;
    const int f0 = f, c0 = c;
    for(int step = 0; step < incident[v]; ++step) {
      const int g = m.neighbor[f][c];
      if(g < 0) break;
      c = (m.neighbor_edge[f][c] + 1) % 3;
      f = g;
      if(f == f0 && c == c0) break;
    }
    const int fs = f, cs = c;
    int count = 0;
    for(;;) {
      ++count;
      const int e = (c + 2) % 3; // the edge before corner c, counterclockwise
      const int g = m.neighbor[f][e];
      if(g < 0 || count > incident[v]) break;
      c = m.neighbor_edge[f][e];
      f = g;
      if(f == fs && c == cs) break;
    }
    if(count != incident[v]) return false;
  }
  return true;
}

/// The collapse of the groups given by `rep` (per vertex, its representative). Returns
/// false, leaving `out` unspecified, if the result is not a manifold mesh of the same Euler
/// characteristic or if a remaining edge has zero length in the parameter domain.
inline bool collapse_vertex_groups(const Triangle_mesh_arrays& m, const Seamless_parametrization& p,
                                   const std::vector<int>& rep, Coincident_vertex_collapse& out)
{
  out = Coincident_vertex_collapse();
  Triangle_mesh_arrays& mc = out.mesh;
  mc.points = m.points;
  mc.center = m.center;
  mc.scale = m.scale;
  out.representative = rep;
  Seamless_parametrization& pc = out.parametrization;
  for(int f = 0; f < m.number_of_faces(); ++f) {
    const std::array<int, 3> t = {rep[m.faces[f][0]], rep[m.faces[f][1]], rep[m.faces[f][2]]};
    if(t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      // only a face whose merged corners coincide in its own chart goes away
      for(int i = 0; i < 3; ++i)
        if(t[i] == t[(i + 1) % 3] && p.uv[f][i] != p.uv[f][(i + 1) % 3]) return false;
      ++out.removed_faces;
      continue;
    }
    mc.faces.push_back(t);
    pc.uv.push_back(p.uv[f]);
    out.face_origin.push_back(f);
  }
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(rep[v] != v) ++out.merged_vertices;
  try {
    compute_adjacency(mc);
  } catch(const std::invalid_argument&) {
    return false;
  }
  if(!vertices_are_manifold(mc) || euler_characteristic(mc) != euler_characteristic(m)) return false;
  // the transitions, from the edge vectors (exact: the map of each face is unchanged)
  pc.edge_rotation.assign(mc.number_of_faces(), {{0, 0, 0}});
  for(int f = 0; f < mc.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = mc.neighbor[f][i];
      if(g < 0) continue;
      const int j = mc.neighbor_edge[f][i];
      const auto& a0 = pc.uv[f][i];
      const auto& a1 = pc.uv[f][(i + 1) % 3];
      const auto& b0 = pc.uv[g][(j + 1) % 3];
      const auto& b1 = pc.uv[g][j];
      const int r = rotation_between({a1[0] - a0[0], a1[1] - a0[1]}, {b1[0] - b0[0], b1[1] - b0[1]});
      if(r < 0) return false;
      pc.edge_rotation[f][i] = r;
    }
  // singular vertices: the merged ones by the sum of the parameter angles around them
  pc.vertex_is_singular = p.vertex_is_singular;
  std::vector<double> angle(m.number_of_vertices(), 0.);
  std::vector<char> merged(m.number_of_vertices(), 0);
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(rep[v] != v) {
      merged[rep[v]] = 1;
      pc.vertex_is_singular[rep[v]] = pc.vertex_is_singular[rep[v]] || pc.vertex_is_singular[v];
      pc.vertex_is_singular[v] = 0;
    }
  for(int f = 0; f < mc.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int v = mc.faces[f][i];
      if(merged[v]) angle[v] += Seamless_parametrization::corner_angle(pc.uv[f], i);
    }
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(merged[v] && !mc.vertex_on_boundary[v]) {
      // 2 pi - k pi / 2 around a vertex of quarter index k
      const long k = std::lround((2. * M_PI - angle[v]) / (0.5 * M_PI));
      pc.vertex_is_singular[v] = k != 0;
    }
  return true;
}

/// Collapses the edges of zero parameter length of `p` (see the top of this file). Groups
/// whose collapse would change the topology stay as they are (`rejected_groups`); the
/// extraction then skips their zero-area faces and says so. Returns false if there is
/// nothing to collapse (and `out` is not filled).
inline bool collapse_coincident_vertices(const Triangle_mesh_arrays& m, const Seamless_parametrization& p,
                                         Coincident_vertex_collapse& out)
{
  std::vector<int> rep = coincident_vertex_groups(m, p);
  std::vector<int> groups;
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(rep[v] != v && (groups.empty() || groups.back() != rep[v])) groups.push_back(rep[v]);
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  if(groups.empty()) return false;
  if(collapse_vertex_groups(m, p, rep, out)) return true;
  // one group at a time: keep those whose collapse, with the ones kept before, is valid
  std::vector<int> accepted(m.number_of_vertices());
  std::iota(accepted.begin(), accepted.end(), 0);
  int rejected = 0;
  for(int g : groups) {
    std::vector<int> trial = accepted;
    for(int v = 0; v < m.number_of_vertices(); ++v)
      if(rep[v] == g) trial[v] = g;
    Coincident_vertex_collapse c;
    if(collapse_vertex_groups(m, p, trial, c)) accepted.swap(trial);
    else ++rejected;
  }
  if(rejected == static_cast<int>(groups.size())) return false;
  if(!collapse_vertex_groups(m, p, accepted, out))
    throw std::logic_error("collapse_coincident_vertices: an accepted collapse became invalid");
  out.rejected_groups = rejected;
  return true;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
