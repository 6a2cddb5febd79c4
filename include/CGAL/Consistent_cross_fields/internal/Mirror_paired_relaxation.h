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

  // the pairing of the relaxation (`relaxation_sweep()`; `Single_vertices` is the other):
  // a vertex moves with its image, a vertex on the plane along the plane
  int partner_of(int v) const { return partner[std::size_t(v)]; }
  Eigen::Vector3d own_position(int v, const Eigen::Vector3d& c) const
  {
    return partner[std::size_t(v)] == v ? onto_plane(c) : c;
  }
  Eigen::Vector3d partner_position(const Eigen::Vector3d& c) const { return reflect(c); }
};

/// What `relax_mirror_pairs()` did.
struct Mirror_pair_relaxation_result
{
  int sweeps = 0;       ///< sweeps that ran
  int moved_pairs = 0;  ///< pairs (and plane vertices) moved at least once
  long long trials = 0; ///< trial moves made
  bool exhausted = false; ///< stopped by the budget of trial moves
};

/// The relaxation (`relaxation_sweeps()`) of the vertices in mirror pairs, from nothing
/// stuck; `moved` receives per vertex whether it moved.
inline Mirror_pair_relaxation_result relax_mirror_pairs(Relaxed_quads& r, const Surface_projector& surface,
                                                        const Mirror_pairing& pairing, int sweeps,
                                                        std::vector<char>& moved,
                                                        long long trials_per_vertex = relaxation_trials_per_vertex)
{
  moved.assign(r.x.size(), 0);
  const Relaxation_sweeps done =
      relaxation_sweeps(r, surface, pairing, sweeps, std::vector<char>(r.x.size(), 0), moved, trials_per_vertex);
  Mirror_pair_relaxation_result result;
  result.sweeps = done.sweeps;
  result.trials = done.trials;
  result.exhausted = done.exhausted;
  for(std::size_t v = 0; v < r.x.size(); ++v)
    result.moved_pairs += moved[v] && pairing.partner[v] >= static_cast<int>(v);
  return result;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_PAIRED_RELAXATION_H
