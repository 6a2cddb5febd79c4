// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COMBED_CROSS_FIELD_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COMBED_CROSS_FIELD_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/connection.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/internal/Triangle_mesh_arrays.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// A cross field combed along a dual spanning forest: one representative per face, the
/// period jump (matching) of every face edge, and the indices.
struct Combed_cross_field
{
  std::vector<Complex> combed;               // per face, unit, in the face frame
  std::vector<std::array<int, 3> > matching; // per face edge, k: z_g ~ i^k (z_f moved to g)
  std::vector<std::array<char, 3> > tree;    // per face edge: an edge of the dual forest
  std::vector<int> index;                    // per vertex, in quarters
};

/// The angle by which a tangent vector of f turns when it is seen in the frame of its
/// neighbor g across edge i of f: the angle of the edge in g minus its angle in f.
inline double frame_change_angle(const Triangle_mesh_arrays& m, const Face_frames& frames, int f, int i)
{
  const int g = m.neighbor[f][i];
  const Eigen::Vector3d e = m.edge(f, i);
  return std::arg(frames.to_complex(g, e)) - std::arg(frames.to_complex(f, e));
}

/// the k in {0, 1, 2, 3} for which \f$ i^k z \f$ is closest to `target`
inline int best_matching(const Complex& target, const Complex& z)
{
  const double a = std::arg(target / z); // (-pi, pi]
  return ((static_cast<int>(std::lround(a / (0.5 * M_PI))) % 4) + 4) % 4;
}

inline Complex power_of_i(int k)
{
  static const Complex p[4] = {Complex(1., 0.), Complex(0., 1.), Complex(-1., 0.), Complex(0., -1.)};
  return p[((k % 4) + 4) % 4];
}

/// Combs `crosses` (one representative per face, any length; zero gives the frame's first
/// axis) along a breadth-first dual spanning forest, then reads off the matchings and the
/// indices (those of `singularity_indices()`, so that indices and period jumps agree).
inline Combed_cross_field comb_cross_field(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                           const std::vector<Edge_transport>& transports,
                                           const std::vector<Complex>& crosses)
{
  const int nf = m.number_of_faces();
  Combed_cross_field c;
  c.combed.resize(nf);
  for(int f = 0; f < nf; ++f)
    c.combed[f] = std::abs(crosses[f]) > 0. ? crosses[f] / std::abs(crosses[f]) : Complex(1., 0.);
  auto moved = [&](int f, int i, const Complex& z) { return z * std::polar(1., frame_change_angle(m, frames, f, i)); };
  c.tree.assign(nf, {{0, 0, 0}});
  std::vector<char> seen(nf, 0);
  std::vector<int> queue;
  queue.reserve(nf);
  for(int s = 0; s < nf; ++s) {
    if(seen[s]) continue;
    seen[s] = 1;
    queue.clear();
    queue.push_back(s);
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(g < 0 || seen[g]) continue;
        seen[g] = 1;
        const int k = best_matching(c.combed[g], moved(f, i, c.combed[f]));
        c.combed[g] *= power_of_i(4 - k);
        c.tree[f][i] = c.tree[g][m.neighbor_edge[f][i]] = 1;
        queue.push_back(g);
      }
    }
  }
  c.matching.assign(nf, {{0, 0, 0}});
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(m.neighbor[f][i] >= 0) c.matching[f][i] = best_matching(c.combed[m.neighbor[f][i]], moved(f, i, c.combed[f]));
  std::vector<Complex> powers(nf);
  for(int f = 0; f < nf; ++f) powers[f] = power_vector(c.combed[f]);
  c.index = singularity_indices(m, transports, powers);
  return c;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
