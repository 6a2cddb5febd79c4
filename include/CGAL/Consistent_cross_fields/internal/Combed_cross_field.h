// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COMBED_CROSS_FIELD_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_COMBED_CROSS_FIELD_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/connection.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <array>
#include <cmath>
#include <stdexcept>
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

/// What the indices of many fields on one mesh share, computed once
/// (`index_geometry()`): the frame change across every face edge, as an angle
/// (`frame_change_angle()`) and as a rotation (0 and 1 on the boundary), and the fans and
/// angle defects of the vertices (`fan_geometry()`). Passed to the functions below, it gives the
/// same numbers, bit for bit, without their trigonometry.
struct Index_geometry
{
  std::vector<std::array<double, 3> > frame_change;
  std::vector<std::array<Complex, 3> > rotation;
  Fan_geometry fans;
};

inline Index_geometry index_geometry(const Triangle_mesh_arrays& m, const Face_frames& frames)
{
  const int nf = m.number_of_faces();
  Index_geometry g;
  g.frame_change.assign(nf, {{0., 0., 0.}});
  g.rotation.assign(nf, {{Complex(1., 0.), Complex(1., 0.), Complex(1., 0.)}});
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(m.neighbor[f][i] >= 0) {
        g.frame_change[f][i] = frame_change_angle(m, frames, f, i);
        g.rotation[f][i] = std::polar(1., g.frame_change[f][i]);
      }
  g.fans = fan_geometry(m);
  return g;
}

/// the rotation of the frame change across edge i of f: from `geometry` if given
inline Complex frame_change_rotation(const Triangle_mesh_arrays& m, const Face_frames& frames, int f, int i,
                                     const Index_geometry* geometry)
{
  return geometry ? geometry->rotation[f][i] : std::polar(1., frame_change_angle(m, frames, f, i));
}

/// the k in {0, 1, 2, 3} for which \f$ i^k z \f$ is closest to `target`
inline int best_matching(const Complex& target, const Complex& z)
{
  const double a = relative_angle(target, z); // (-pi, pi]
  return ((static_cast<int>(std::lround(a / (0.5 * M_PI))) % 4) + 4) % 4;
}

inline Complex power_of_i(int k)
{
  static const Complex p[4] = {Complex(1., 0.), Complex(0., 1.), Complex(-1., 0.), Complex(0., -1.)};
  return p[((k % 4) + 4) % 4];
}

/// the period jumps of `crosses` that are the nearest rotations (the field's own matching)
inline std::vector<std::array<int, 3> > nearest_period_jumps(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                                             const std::vector<Complex>& crosses,
                                                             const Index_geometry* geometry = nullptr)
{
  std::vector<std::array<int, 3> > k(m.number_of_faces(), {{0, 0, 0}});
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g >= 0) k[f][i] = best_matching(crosses[g], crosses[f] * frame_change_rotation(m, frames, f, i, geometry));
    }
  return k;
}

/// The turn of the field `crosses` with the period jumps `jumps` across edge e of face f into
/// its neighbor g, in power-field radians: \f$ 4 \arg(z_g / (i^k z_f \text{ moved to } g)) \f$,
/// 0 where a cross is zero. `geometry`, if not null, is `index_geometry()` of the mesh.
inline auto turns_with_jumps(const Triangle_mesh_arrays& m, const Face_frames& frames,
                             const std::vector<Complex>& crosses, const std::vector<std::array<int, 3> >& jumps,
                             const Index_geometry* geometry)
{
  return [&m, &frames, &crosses, &jumps, geometry](int f, int e, int g) {
    const Complex moved = crosses[f] * frame_change_rotation(m, frames, f, e, geometry) * power_of_i(jumps[f][e]);
    return is_nonzero(moved) && is_nonzero(crosses[g]) ? 4. * relative_angle(crosses[g], moved) : 0.;
  };
}

/// The index of every vertex, in quarters, of the field `crosses` with the period jumps
/// `jumps` (see `Cross_field::period_jumps`): around an interior vertex the turns
/// \f$ \arg(z_g / (i^k z_f \text{ moved to } g)) \f$, each in \f$ (-\pi, \pi] \f$, and the
/// angle defect, as in `singularity_indices()`; the same indices as that function where
/// every k is the nearest rotation. `geometry`, if given, is `index_geometry()` of the mesh.
inline std::vector<int> quarter_indices_with_jumps(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                                   const std::vector<Complex>& crosses,
                                                   const std::vector<std::array<int, 3> >& jumps,
                                                   const Index_geometry* geometry = nullptr)
{
  return quarter_indices_from_turns(m, turns_with_jumps(m, frames, crosses, jumps, geometry),
                                    geometry ? &geometry->fans : nullptr);
}

/// `quarter_indices_with_jumps()` at `vertices` only, into `index` (the others kept): the
/// indices of a field changed on the faces and edges around those vertices.
inline void update_quarter_indices_with_jumps(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                              const std::vector<Complex>& crosses,
                                              const std::vector<std::array<int, 3> >& jumps,
                                              const std::vector<int>& vertices, const Index_geometry& geometry,
                                              std::vector<int>& index)
{
  update_quarter_indices_from_turns(m, turns_with_jumps(m, frames, crosses, jumps, &geometry), vertices,
                                    geometry.fans, index);
}

/// Combs `crosses` (one representative per face, any length; zero gives the frame's first
/// axis) along a breadth-first dual spanning forest, then reads off the matchings and the
/// indices. Without `jumps` the period jump of an edge is the nearest rotation and the
/// indices are those of `singularity_indices()`; with `jumps` (per face edge, of `crosses`,
/// see `Cross_field::period_jumps`) those are kept, whatever the turns. Either way indices
/// and matchings agree.
/// `geometry`, if given, is `index_geometry()` of the mesh (the same result, faster).
inline Combed_cross_field comb_cross_field(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                           const std::vector<Edge_transport>& transports,
                                           const std::vector<Complex>& crosses,
                                           const std::vector<std::array<int, 3> >& jumps = {},
                                           const Index_geometry* geometry = nullptr)
{
  const int nf = m.number_of_faces();
  const bool given = !jumps.empty();
  if(given) {
    if(int(jumps.size()) != nf) throw Invalid_input("the period jumps need one entry per face");
    for(int f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(g >= 0 && (jumps[f][i] + jumps[g][m.neighbor_edge[f][i]]) % 4 != 0)
          throw Invalid_input("the period jumps of the two sides of an edge must be opposite");
      }
  }
  Combed_cross_field c;
  c.combed.resize(nf);
  for(int f = 0; f < nf; ++f)
    c.combed[f] = std::abs(crosses[f]) > 0. ? crosses[f] / std::abs(crosses[f]) : Complex(1., 0.);
  const std::vector<Complex> unit = c.combed;
  // the period jumps between the representatives `unit`; combed[f] = unit[f] i^-turned[f]
  std::vector<std::array<int, 3> > nearest;
  if(!given) nearest = nearest_period_jumps(m, frames, unit, geometry);
  const std::vector<std::array<int, 3> >& jump = given ? jumps : nearest;
  std::vector<int> turned(nf, 0);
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
        // unit[g] ~ i^k moved(unit[f]): combed[g] ~ i^(k + turned[f] - turned[g]) moved(combed[f])
        turned[g] = ((jump[f][i] + turned[f]) % 4 + 4) % 4;
        c.combed[g] = unit[g] * power_of_i(4 - turned[g]);
        c.tree[f][i] = c.tree[g][m.neighbor_edge[f][i]] = 1;
        queue.push_back(g);
      }
    }
  }
  c.matching.assign(nf, {{0, 0, 0}});
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i)
      if(m.neighbor[f][i] >= 0) c.matching[f][i] = ((jump[f][i] + turned[f] - turned[m.neighbor[f][i]]) % 4 + 4) % 4;
  if(given) {
    c.index = quarter_indices_with_jumps(m, frames, c.combed, c.matching, geometry);
  } else {
    std::vector<Complex> powers(nf);
    for(int f = 0; f < nf; ++f) powers[f] = power_vector(c.combed[f]);
    c.index = singularity_indices(m, transports, powers);
  }
  return c;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
