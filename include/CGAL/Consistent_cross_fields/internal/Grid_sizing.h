// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The size of the quads where the surface bends faster than the quads can follow. A quad of
// edge h on a tube of radius r < h/2 (a tail, a horn, a finger) cannot lie on the surface
// with right angles: its corners cut through the tube and their scaled Jacobian against the
// surface normal drops (a cube's corner on a sphere already has 0.58), and the singularities
// that close the tube end up within one quad of each other. The sizing asks for quads of
// edge at most beta times the radius of curvature (beta = 1: about six quads around a
// tube), within [min_ratio h, h], with a size that varies over a distance of about h.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_GRID_SIZING_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_GRID_SIZING_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>
#include <CGAL/Consistent_cross_fields/principal_curvature_directions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// Smooths a per-face field by Jacobi averaging with the edge neighbors, area weighted,
/// `rounds` times: a diffusion over a distance of about sqrt(rounds) faces.
inline void smooth_face_field(const Triangle_mesh_arrays& m, const Face_frames& frames, int rounds,
                              std::vector<double>& x)
{
  const int nf = m.number_of_faces();
  std::vector<double> next(nf);
  for(int r = 0; r < rounds; ++r) {
    for(int f = 0; f < nf; ++f) {
      double s = frames.area(f) * x[f], w = frames.area(f);
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(g < 0) continue;
        s += frames.area(g) * x[g];
        w += frames.area(g);
      }
      next[f] = w > 0. ? s / w : x[f];
    }
    x.swap(next);
  }
}

/// The mean over the faces of sqrt(2 area): the edge length of a face, on average (0 without faces).
inline double mean_face_edge(const Face_frames& frames, int number_of_faces)
{
  double mean_edge = 0.;
  for(int f = 0; f < number_of_faces; ++f) mean_edge += std::sqrt(std::max(0., 2. * frames.area(f)));
  return number_of_faces > 0 ? mean_edge / double(number_of_faces) : 0.;
}

/// The size factor of every face, in [min_ratio, 1]: the quads over face f should have the
/// edge length s_f h. s_f = beta / (h max(|k1|, |k2|)) clamped, its logarithm smoothed over
/// about h so that the size varies slowly. All 1 if beta <= 0.
inline std::vector<double> curvature_sizing(const Triangle_mesh_arrays& m, const Face_frames& frames, double h,
                                            double beta, double min_ratio)
{
  const int nf = m.number_of_faces();
  if(!(beta > 0.) || nf == 0) return std::vector<double>(nf, 1.);
  std::vector<double> s(nf, 0.);
  min_ratio = std::max(1e-3, std::min(1., min_ratio));
  const std::vector<Face_curvature> k = principal_curvatures(m, frames);
  const double mean_edge = mean_face_edge(frames, nf);
  for(int f = 0; f < nf; ++f) {
    const double kappa = std::max(std::abs(k[f].k1), std::abs(k[f].k2));
    const double r = kappa * h > beta ? beta / (kappa * h) : 1.;
    s[f] = std::log(std::max(min_ratio, std::min(1., r)));
  }
  // a diffusion over about one quad: (h / mean edge)^2 rounds
  const double faces_per_quad = mean_edge > 0. ? h / mean_edge : 1.;
  const int rounds = std::max(1, std::min(200, int(std::ceil(faces_per_quad * faces_per_quad))));
  smooth_face_field(m, frames, rounds, s);
  for(double& x : s) x = std::max(min_ratio, std::min(1., std::exp(x)));
  return s;
}

/// Makes per-face sizes symmetric under a map of the vertices onto themselves (a mirror
/// symmetry, which need not map faces onto faces): the logarithm of the sizes is carried to
/// the vertices (area-weighted), averaged between every vertex and its image, and a face gets
/// the exponential of the mean of its three vertices. Entries of `symmetry` out of range
/// leave their vertex alone. Sizes stay within [min, max] of the input.
inline void symmetrize_face_sizes(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                  const std::vector<int>& symmetry, std::vector<double>& size)
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(int(symmetry.size()) != nv || int(size.size()) != nf) return;
  std::vector<double> sum(nv, 0.), weight(nv, 0.);
  for(int f = 0; f < nf; ++f)
    for(int v : m.faces[f]) {
      sum[v] += frames.area(f) * std::log(size[f]);
      weight[v] += frames.area(f);
    }
  std::vector<double> at(nv, 0.);
  for(int v = 0; v < nv; ++v) at[v] = weight[v] > 0. ? sum[v] / weight[v] : 0.;
  std::vector<double> mirrored(at);
  for(int v = 0; v < nv; ++v) {
    const int w = symmetry[v];
    if(w >= 0 && w < nv && weight[w] > 0.) mirrored[v] = 0.5 * (at[v] + at[w]);
  }
  for(int f = 0; f < nf; ++f) {
    const std::array<int, 3>& t = m.faces[f];
    size[f] = std::exp((mirrored[t[0]] + mirrored[t[1]] + mirrored[t[2]]) / 3.);
  }
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
