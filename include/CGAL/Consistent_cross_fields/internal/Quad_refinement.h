// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The sizes of a second parametrization where the quads of the first one stay poor. A
// corner whose scaled Jacobian stays below 0.5 after the relaxation lies, on real meshes,
// where the surface has a feature smaller than the quads: the tip of a horn or a claw, the
// rim of a thin sheet, a groove. The curvature sizing sees a smooth tube, but not a feature
// made of a few triangles whose curvature the smoothing of the sizes dilutes. Here the
// quads themselves say where they are too large: within one edge length of the input faces
// under the poor corners, the size is halved, going back to the size asked for over about
// half an edge length beyond, and the map is computed again (`quad_mesh()`,
// `Quad_mesh_options::refinement_rounds`). The same refinement, asked for before the first
// parametrization, lets the quads go around the handles of the input that are smaller than
// them (`Quad_mesh_options::handle_sizing`).

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_REFINEMENT_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_REFINEMENT_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/internal/Grid_sizing.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The faces whose centroid lies within `radius` of the centroid of one of `seeds`, along
/// paths between the centroids of edge-adjacent faces (a Dijkstra on the dual graph, in the
/// units of `m.points`).
inline std::vector<char> faces_within(const Triangle_mesh_arrays& m, const std::vector<int>& seeds, double radius)
{
  const int nf = m.number_of_faces();
  std::vector<Eigen::Vector3d> centroid(nf);
  for(int f = 0; f < nf; ++f) centroid[f] = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.;
  std::vector<double> d(nf, std::numeric_limits<double>::infinity());
  typedef std::pair<double, int> Item;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
  for(int f : seeds)
    if(f >= 0 && f < nf && d[f] > 0.) {
      d[f] = 0.;
      queue.emplace(0., f);
    }
  std::vector<char> within(nf, 0);
  while(!queue.empty()) {
    const Item top = queue.top();
    queue.pop();
    const int f = top.second;
    if(top.first > d[f]) continue;
    within[f] = 1;
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0) continue;
      const double dg = d[f] + (centroid[g] - centroid[f]).norm();
      if(dg <= radius && dg < d[g]) {
        d[g] = dg;
        queue.emplace(dg, g);
      }
    }
  }
  return within;
}

/// Multiplies `sizes` (one factor per face, all 1 if empty) by the refinement around the
/// faces `poor`: `factor` within `h` of them (in the units of `m.points`), going back to 1
/// over about h/2 beyond (the logarithm smoothed outside); made symmetric
/// under `vertex_symmetry` if it is not empty. The result stays within [1e-3, 1].
inline void refine_face_sizes(const Triangle_mesh_arrays& m, const Face_frames& frames, const std::vector<int>& poor,
                              double h, double factor, const std::vector<int>& vertex_symmetry,
                              std::vector<double>& sizes)
{
  const int nf = m.number_of_faces();
  if(int(sizes.size()) != nf) sizes.assign(nf, 1.);
  if(poor.empty() || !(factor > 0. && factor < 1.)) return;
  const std::vector<char> near = faces_within(m, poor, h);
  std::vector<double> log_factor(nf, 0.);
  for(int f = 0; f < nf; ++f)
    if(near[f]) log_factor[f] = std::log(factor);
  const double mean_edge = mean_face_edge(frames, nf);
  const double faces_across = mean_edge > 0. ? 0.5 * h / mean_edge : 1.;
  const int rounds = std::max(1, std::min(200, int(std::ceil(faces_across * faces_across))));
  smooth_face_field(m, frames, rounds, log_factor);
  for(int f = 0; f < nf; ++f)
    if(near[f]) log_factor[f] = std::log(factor); // the smoothing only widens the transition
  std::vector<double> refined(nf);
  for(int f = 0; f < nf; ++f) refined[f] = std::exp(log_factor[f]);
  if(!vertex_symmetry.empty()) symmetrize_face_sizes(m, frames, vertex_symmetry, refined);
  for(int f = 0; f < nf; ++f) sizes[f] = std::max(1e-3, std::min(1., sizes[f] * refined[f]));
}

/// A handle of the input smaller than the quads: the center vertex and the radius of the
/// ball that holds it (`small_handles()`), in the units of `Triangle_mesh_arrays::points`.
struct Handle_ball
{
  int vertex = 0;
  double radius = 0.;
};

/// Multiplies `sizes` by the refinement that lets the quads go around the handles smaller
/// than them: a handle in a ball of radius r has a loop of length about 2 r or less, which
/// quads of edge h > r cannot follow (the quad mesh loses the genus, and the map folds where
/// it tries). Within `h` of the center of each ball the size becomes `fraction` r / h (at
/// least 0.05, at most 0.5), going back to 1 over about h/2 beyond, as in
/// `refine_face_sizes()`. Returns the number of handles refined.
inline int refine_face_sizes_at_handles(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                        const std::vector<Handle_ball>& handles, double h, double fraction,
                                        const std::vector<int>& vertex_symmetry, std::vector<double>& sizes)
{
  if(!(fraction > 0.) || !(h > 0.)) return 0;
  int refined = 0;
  for(const Handle_ball& b : handles) {
    if(!(b.radius < h)) continue;
    std::vector<int> seeds;
    for(int f = 0; f < m.number_of_faces(); ++f)
      if(m.faces[f][0] == b.vertex || m.faces[f][1] == b.vertex || m.faces[f][2] == b.vertex) seeds.push_back(f);
    if(seeds.empty()) continue;
    const double factor = std::max(0.05, std::min(0.5, fraction * b.radius / h));
    refine_face_sizes(m, frames, seeds, h, factor, vertex_symmetry, sizes);
    ++refined;
  }
  return refined;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_QUAD_REFINEMENT_H
