// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Handles of a surface small enough to fit in a ball: the tunnels and bridges a scan leaves
// where two sheets touch (topological noise). A quad mesh whose quads are larger than such a
// handle cannot keep it, so the quad stage can say why its quad mesh lost the input's genus.
//
// A set of faces is a surface with boundary of its own; its genus is (2c - chi - b) / 2 over
// its c components, b boundary loops and Euler characteristic chi, where a vertex at which the
// set only touches itself counts once per fan of faces around it (a pinch is no handle). A
// handle lies in the geodesic ball B(s, r) when the faces of the ball have a positive genus.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_SMALL_HANDLES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_SMALL_HANDLES_H

#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The genus of sets of faces of one mesh, each seen as a surface of its own (see the file's
/// comment). Keeps its work arrays between calls: one object serves many regions.
class Region_genus
{
public:
  explicit Region_genus(const Triangle_mesh_arrays& m)
      : m_(m), local_(m.number_of_faces(), -1)
  {}

  /// the genus of the faces `faces` (each at most once), summed over its components
  int operator()(const std::vector<int>& faces)
  {
    const int n = int(faces.size());
    if(n == 0) return 0;
    for(int k = 0; k < n; ++k) local_[faces[k]] = k;
    corner_.resize(3 * n);
    face_.resize(n);
    std::iota(corner_.begin(), corner_.end(), 0);
    std::iota(face_.begin(), face_.end(), 0);
    boundary_.clear();
    int edges = 0;
    for(int k = 0; k < n; ++k) {
      const int f = faces[k];
      for(int i = 0; i < 3; ++i) {
        const int g = m_.neighbor[f][i];
        const int kg = g >= 0 ? local_[g] : -1;
        if(kg < 0) { // a boundary edge of the set
          ++edges;
          boundary_.push_back(3 * k + i);
          continue;
        }
        if(g < f) continue; // each inner edge once
        ++edges;
        // edge i of f runs from corner i to corner i + 1; edge j of g the other way
        const int j = m_.neighbor_edge[f][i];
        unite(corner_, 3 * k + i, 3 * kg + (j + 1) % 3);
        unite(corner_, 3 * k + (i + 1) % 3, 3 * kg + j);
        unite(face_, k, kg);
      }
    }
    int wedges = 0, components = 0;
    for(int c = 0; c < 3 * n; ++c) wedges += find(corner_, c) == c;
    for(int k = 0; k < n; ++k) components += find(face_, k) == k;
    // a wedge on the boundary has two boundary edges: joined along them, the wedges of one
    // boundary loop become one class
    for(int e : boundary_) unite(corner_, e, 3 * (e / 3) + (e % 3 + 1) % 3);
    int loops = 0;
    mark_.assign(3 * n, 0);
    for(int e : boundary_) {
      const int r = find(corner_, e);
      if(!mark_[r]) {
        mark_[r] = 1;
        ++loops;
      }
    }
    for(int f : faces) local_[f] = -1;
    const int chi = wedges - edges + n;
    return (2 * components - chi - loops) / 2;
  }

private:
  static int find(std::vector<int>& parent, int x)
  {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  static void unite(std::vector<int>& parent, int a, int b)
  {
    a = find(parent, a);
    b = find(parent, b);
    if(a != b) parent[std::max(a, b)] = std::min(a, b);
  }

  const Triangle_mesh_arrays& m_;
  std::vector<int> local_; // face -> its index in the current set, -1 outside
  std::vector<int> corner_, face_, boundary_;
  std::vector<char> mark_;
};

/// Geodesic balls of one mesh: Dijkstra along the edges from a seed vertex up to a radius.
class Edge_balls
{
public:
  explicit Edge_balls(const Triangle_mesh_arrays& m)
      : m_(m), first_(m.number_of_vertices() + 1, 0), distance_(m.number_of_vertices(), 0.),
        stamp_(m.number_of_vertices(), 0)
  {
    for(const auto& t : m.faces)
      for(int v : t) ++first_[v + 1];
    for(int v = 0; v < m.number_of_vertices(); ++v) first_[v + 1] += first_[v];
    incident_.resize(first_.back());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int v : m.faces[f]) incident_[fill[v]++] = f;
  }

  /// the vertices within `radius` of `seed` along the edges, nearest first; `distance()`
  /// then answers for them
  const std::vector<int>& grow(int seed, double radius)
  {
    ++current_;
    reached_.clear();
    typedef std::pair<double, int> Entry;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
    set(seed, 0.);
    queue.emplace(0., seed);
    while(!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if(d > distance_[v]) continue;
      reached_.push_back(v);
      for(int k = first_[v]; k < first_[v + 1]; ++k) {
        const auto& t = m_.faces[incident_[k]];
        for(int u : t) {
          if(u == v) continue;
          const double du = d + (m_.points[u] - m_.points[v]).norm();
          if(du <= radius && (stamp_[u] != current_ || du < distance_[u])) {
            set(u, du);
            queue.emplace(du, u);
          }
        }
      }
    }
    // a vertex is popped once: at its final distance (stale entries are skipped)
    return reached_;
  }

  /// the distance of a vertex of the last ball, infinity for the others
  double distance(int v) const
  {
    return stamp_[v] == current_ ? distance_[v] : std::numeric_limits<double>::infinity();
  }

  /// the faces of the last ball whose three corners lie in it, with the distance of their
  /// farthest corner, nearest first
  std::vector<std::pair<double, int> > faces() const
  {
    std::vector<std::pair<double, int> > out;
    for(int v : reached_)
      for(int k = first_[v]; k < first_[v + 1]; ++k) {
        const int f = incident_[k];
        const auto& t = m_.faces[f];
        // counted once: from the corner of smallest index
        if(v != std::min(t[0], std::min(t[1], t[2]))) continue;
        const double d = std::max(distance(t[0]), std::max(distance(t[1]), distance(t[2])));
        if(d < std::numeric_limits<double>::infinity()) out.emplace_back(d, f);
      }
    std::sort(out.begin(), out.end());
    return out;
  }

private:
  void set(int v, double d)
  {
    stamp_[v] = current_;
    distance_[v] = d;
  }

  const Triangle_mesh_arrays& m_;
  std::vector<int> first_, incident_;
  std::vector<double> distance_;
  std::vector<unsigned> stamp_;
  unsigned current_ = 0;
  std::vector<int> reached_;
};

/// One small handle: the seed of the smallest ball found around it, that ball's radius (in
/// the units of the arrays) and the genus of its faces.
struct Small_handle_ball
{
  int seed = -1;
  double radius = 0.;
  int genus = 0;
  std::vector<int> faces;
};

/// The smallest ball around `seed`, of radius at most `limit`, whose faces have a positive
/// genus; false if the ball of radius `limit` has none. The genus of a part is at most the
/// genus of the whole, so the smallest one is found by bisection on the faces, nearest first.
inline bool smallest_handle_ball(Edge_balls& balls, Region_genus& genus, int seed, double limit,
                                 Small_handle_ball& out)
{
  balls.grow(seed, limit);
  const std::vector<std::pair<double, int> > faces = balls.faces();
  std::vector<int> prefix;
  auto genus_of_prefix = [&](std::size_t count) {
    prefix.clear();
    for(std::size_t k = 0; k < count; ++k) prefix.push_back(faces[k].second);
    return genus(prefix);
  };
  if(genus_of_prefix(faces.size()) <= 0) return false;
  std::size_t lo = 0, hi = faces.size(); // genus(lo) == 0 < genus(hi)
  while(hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (genus_of_prefix(mid) > 0 ? hi : lo) = mid;
  }
  // all faces at the distance of the last one belong to the ball of that radius
  while(hi < faces.size() && faces[hi].first == faces[hi - 1].first) ++hi;
  out.seed = seed;
  out.radius = faces[hi - 1].first;
  out.genus = genus_of_prefix(hi);
  out.faces.assign(prefix.begin(), prefix.end());
  return true;
}

/// The handles of `m` that fit in a ball of radius `radius` along the edges: every such handle
/// is found, and no handle that needs a ball larger than 1.5 `radius`. The seeds are a net of
/// vertices half a radius apart, each grown to 1.5 `radius`; around a seed whose ball holds a
/// handle, every vertex within half a radius is tried as the center of a smaller ball. Balls
/// that share faces count once (the smallest). Nothing to do on a mesh of genus 0.
inline std::vector<Small_handle_ball> small_handle_balls(const Triangle_mesh_arrays& m, double radius)
{
  std::vector<Small_handle_ball> out;
  const int nv = m.number_of_vertices(), nf = m.number_of_faces();
  if(!(radius > 0.) || nf == 0) return out;
  Region_genus genus(m);
  {
    std::vector<int> all(nf);
    std::iota(all.begin(), all.end(), 0);
    if(genus(all) <= 0) return out;
  }
  Edge_balls balls(m);
  // the seeds: every vertex is within radius / 2 of one
  std::vector<int> seeds;
  std::vector<char> covered(nv, 0);
  for(int v = 0; v < nv; ++v) {
    if(covered[v]) continue;
    seeds.push_back(v);
    for(int u : balls.grow(v, 0.5 * radius)) covered[u] = 1;
  }
  std::vector<Small_handle_ball> found;
  for(int s : seeds) {
    Small_handle_ball best;
    if(!smallest_handle_ball(balls, genus, s, 1.5 * radius, best)) continue;
    const std::vector<int> centers = balls.grow(s, 0.5 * radius);
    for(int c : centers) {
      Small_handle_ball b;
      if(c != s && smallest_handle_ball(balls, genus, c, best.radius, b) &&
         (b.radius < best.radius || (b.radius == best.radius && b.seed < best.seed)))
        best = std::move(b);
    }
    found.push_back(std::move(best));
  }
  std::sort(found.begin(), found.end(), [](const Small_handle_ball& a, const Small_handle_ball& b) {
    return a.radius < b.radius || (a.radius == b.radius && a.seed < b.seed);
  });
  std::vector<char> taken(nf, 0);
  for(Small_handle_ball& b : found) {
    const bool overlaps = std::any_of(b.faces.begin(), b.faces.end(), [&](int f) { return taken[f] != 0; });
    if(overlaps) continue;
    for(int f : b.faces) taken[f] = 1;
    out.push_back(std::move(b));
  }
  return out;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
