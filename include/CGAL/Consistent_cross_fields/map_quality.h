// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How much a pointwise map between two triangle meshes can be trusted: its conformal
// distortion (the Dirichlet energy of the map against the area it covers) and, given the
// map back, how far a round trip lands from where it started.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_MAP_QUALITY_H
#define CGAL_CONSISTENT_CROSS_FIELDS_MAP_QUALITY_H

#include <CGAL/Consistent_cross_fields/exceptions.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The measures of `pointwise_map_quality()`. All are invariant under rigid motions and
/// scalings of either mesh.
struct Pointwise_map_quality
{
  /// the Dirichlet energy of the map, \f$ \frac{1}{2} \int_A \lvert d\phi \rvert^2 \f$ (the map
  /// linear in every source face), divided by the area of the target. It is at least the
  /// area the map covers over the target's area, so about 1 or more for a map onto the
  /// target, with 1 exactly for a conformal bijection (an isometry, a Moebius map); a map
  /// that stretches by r in one direction and 1/r in the other gives \f$ (r + 1/r)/2 \f$, one
  /// that tears or scatters its images much more.
  double dirichlet_ratio = 0.;
  /// the share of the source's area where the map is far from conformal: faces whose
  /// image's Dirichlet energy exceeds `max_distortion` times its area (an affine map of
  /// dilatation K has \f$ (K + 1/K)/2 \f$), faces whose image is a segment, and faces whose
  /// image is stretched more than `max_distortion` times the map's median stretch (tears)
  double distorted_area = 0.;
  /// the share of the source's area whose image turns the other way than the rest: the
  /// image of a face is oriented by the target's normal under it (the faces under it, or
  /// their vertices' normals), images collapsed or within 15 degrees of edge-on are left out, and the smaller of the areas mapped with and against it is counted, so that
  /// a mirror self-map (which reverses every face) counts 0 and a map that folds half of a
  /// character onto the other half about 0.5
  double folded_area = 0.;
  /// the median over the source faces of (longest edge of the image) / (longest edge of the
  /// face), both meshes scaled to unit area: 1 for an isometry
  double median_stretch = 0.;
  /// with the map back: the mean distance from a source vertex to its image carried back,
  /// in units of the square root of the source's area; -1 without it
  double round_trip_distance = -1.;
};

namespace internal {

/// images of faces within acos(this) of edge-on count neither as kept nor as reversed
constexpr double edge_on_cosine = 0.25;

/// The normal of a target mesh under the image of a source face, to orient the image: the
/// normal of the target face that the images of the three corners are the vertices of, if
/// they are (a map of vertices onto vertices); otherwise the sum over the corners of the
/// normal of the target face each lies in, or of the area-weighted normal of the target
/// vertex it is at. Normals are not normalized: larger faces weigh more. (Interpolated vertex normals alone would turn by more than 90 degrees
/// from a face at a sharp crease, and count the identity as folded there.)
class Normal_under_image
{
public:
  explicit Normal_under_image(const Triangle_mesh_arrays& target) : m_target(target)
  {
    m_vertex_normals.assign(std::size_t(target.number_of_vertices()), Eigen::Vector3d::Zero());
    for(int f = 0; f < target.number_of_faces(); ++f) {
      const Eigen::Vector3d c = face_normal(target.faces[f]);
      for(int v : target.faces[f]) m_vertex_normals[std::size_t(v)] += c;
      m_faces.emplace(key(target.faces[f]), f);
    }
  }

  /// the normal under the images of the vertices `corners` of a source face, by `map`
  Eigen::Vector3d normal(const Pointwise_map& map, const std::array<int, 3>& corners) const
  {
    std::array<int, 3> at;
    bool at_vertices = true;
    for(int i = 0; i < 3; ++i) {
      const Surface_point& sp = map.images[std::size_t(corners[i])];
      at[i] = vertex_of(sp);
      at_vertices = at_vertices && at[i] >= 0;
    }
    if(at_vertices) {
      const auto it = m_faces.find(key(at));
      if(it != m_faces.end()) return face_normal(m_target.faces[it->second]);
    }
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for(int i = 0; i < 3; ++i) n += at[i] >= 0 ? m_vertex_normals[std::size_t(at[i])] : normal_at(map.images[std::size_t(corners[i])]);
    return n;
  }

private:
  /// the normal of the target face a point lies in (its vertices are in any order), or the
  /// interpolated vertex normals if they are not a face
  Eigen::Vector3d normal_at(const Surface_point& sp) const
  {
    const auto it = m_faces.find(key(sp.vertices));
    if(it != m_faces.end()) return face_normal(m_target.faces[it->second]);
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for(int k = 0; k < 3; ++k) n += sp.weights[k] * m_vertex_normals[std::size_t(sp.vertices[k])];
    return n;
  }
  /// the vertex a surface point is at (a weight of 1 within rounding), or -1
  static int vertex_of(const Surface_point& sp)
  {
    for(int k = 0; k < 3; ++k)
      if(sp.weights[k] > 1. - 1e-12) return sp.vertices[k];
    if(sp.vertices[0] == sp.vertices[1] && sp.vertices[1] == sp.vertices[2]) return sp.vertices[0];
    return -1;
  }
  Eigen::Vector3d face_normal(const std::array<int, 3>& v) const
  {
    const Eigen::Vector3d& a = m_target.points[std::size_t(v[0])];
    return (m_target.points[std::size_t(v[1])] - a).cross(m_target.points[std::size_t(v[2])] - a);
  }
  static std::array<int, 3> key(std::array<int, 3> v)
  {
    std::sort(v.begin(), v.end());
    return v;
  }

  const Triangle_mesh_arrays& m_target;
  std::vector<Eigen::Vector3d> m_vertex_normals;
  std::map<std::array<int, 3>, int> m_faces;
};

/// the Dirichlet energy of the affine map from the triangle `c` onto the triangle `y`:
/// \f$ \frac{1}{4} \sum_i \cot\theta_i \lvert y_j - y_k \rvert^2 \f$, or -1 if `c` is degenerate
inline double affine_dirichlet_energy(const std::array<Eigen::Vector3d, 3>& c, const std::array<Eigen::Vector3d, 3>& y)
{
  const double twice_area = (c[1] - c[0]).cross(c[2] - c[0]).norm();
  if(!(twice_area > 0.)) return -1.;
  double e = 0.;
  for(int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    const double cot = (c[j] - c[i]).dot(c[k] - c[i]) / twice_area;
    e += 0.25 * cot * (y[j] - y[k]).squaredNorm();
  }
  return std::max(0., e); // the energy of an affine map is a sum of squares: only rounding goes below 0
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Measures how far the pointwise map `map` from `source` to `target` is from a continuous,
/// conformal one (`Pointwise_map_quality`), and with `inverse` (a map from `target` to
/// `source`) how far a round trip lands from its start. A correspondence between two
/// poses of a character or two scans of one object has a Dirichlet ratio near 1, little
/// distorted area and no folded area; a map of random errors of a few rings has a much
/// larger ratio, a map that tears the surface apart distorted area along the tear, and a map
/// that flips a part of the shape onto another (left onto right) folded area. The cost is
/// linear in the sizes of the meshes.
///
/// \param source the arrays of the source mesh (`Triangle_mesh_arrays`, e.g.
///        `Cross_field_shape::mesh()`)
/// \param target the arrays of the target mesh
/// \param map one image on `target` per vertex of `source`
/// \param inverse null, or a map from `target` to `source`
/// \param max_distortion the threshold of `Pointwise_map_quality::distorted_area`, above 1
/// \throws Invalid_input if a map does not fit the meshes (`check_pointwise_map()`) or
///         `max_distortion` is not above 1
inline Pointwise_map_quality pointwise_map_quality(const Triangle_mesh_arrays& source, const Triangle_mesh_arrays& target,
                                                   const Pointwise_map& map, const Pointwise_map* inverse = nullptr,
                                                   double max_distortion = 10.)
{
  check_pointwise_map(map, source.number_of_vertices(), target.number_of_vertices(), "pointwise_map_quality(): the map");
  if(inverse)
    check_pointwise_map(*inverse, target.number_of_vertices(), source.number_of_vertices(),
                        "pointwise_map_quality(): the inverse map");
  if(!(max_distortion > 1.) || !std::isfinite(max_distortion))
    throw Invalid_input("pointwise_map_quality(): max_distortion must be finite and above 1");
  Pointwise_map_quality q;
  const int nf = source.number_of_faces();
  std::vector<Eigen::Vector3d> image(map.images.size());
  for(std::size_t v = 0; v < image.size(); ++v) image[v] = surface_point_position(map.images[v], target.points);

  double target_area = 0.;
  for(int f = 0; f < target.number_of_faces(); ++f)
    target_area += 0.5 * target.edge(f, 0).cross(-target.edge(f, 2)).norm();
  std::vector<double> stretch(std::size_t(nf), 0.), area(std::size_t(nf), 0.);
  std::vector<char> distorted(std::size_t(nf), 0);
  double energy = 0., source_area = 0., kept_area = 0., reversed_area = 0.;
  const internal::Normal_under_image under(target);
  for(int f = 0; f < nf; ++f) {
    const std::array<Eigen::Vector3d, 3> c = {source.corner(f, 0), source.corner(f, 1), source.corner(f, 2)};
    const std::array<Eigen::Vector3d, 3> y = {image[std::size_t(source.faces[f][0])], image[std::size_t(source.faces[f][1])],
                                             image[std::size_t(source.faces[f][2])]};
    area[std::size_t(f)] = 0.5 * (c[1] - c[0]).cross(c[2] - c[0]).norm();
    source_area += area[std::size_t(f)];
    const double e = internal::affine_dirichlet_energy(c, y);
    if(e < 0.) continue; // a zero-area source face carries no energy
    energy += e;
    const double image_area = 0.5 * (y[1] - y[0]).cross(y[2] - y[0]).norm();
    double longest_image = 0., longest_face = 0.;
    for(int i = 0; i < 3; ++i) {
      longest_image = std::max(longest_image, (y[(i + 1) % 3] - y[i]).norm());
      longest_face = std::max(longest_face, (c[(i + 1) % 3] - c[i]).norm());
    }
    stretch[std::size_t(f)] = longest_image / longest_face;
    // a face mapped to a point is not distorted (a coarser target); to a segment it is
    distorted[std::size_t(f)] = e > max_distortion * image_area && longest_image > 0.;
    // the cosine of the image's normal with the target's: an image collapsed onto a segment
    // or a point, or seen edge-on (within 15 degrees), where rounding decides the sign, is
    // neither kept nor reversed
    const Eigen::Vector3d image_normal = (y[1] - y[0]).cross(y[2] - y[0]), normal = under.normal(map, source.faces[f]);
    const bool collapsed = !(image_normal.norm() > 1e-6 * longest_image * longest_image);
    const double cosine = collapsed ? 0. : image_normal.dot(normal) / (image_normal.norm() * normal.norm());
    if(cosine > internal::edge_on_cosine) kept_area += area[std::size_t(f)];
    else if(cosine < -internal::edge_on_cosine) reversed_area += area[std::size_t(f)];
  }
  std::vector<double> sorted = stretch;
  if(!sorted.empty()) {
    std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
    q.median_stretch = sorted[sorted.size() / 2];
  }
  double distorted_area = 0.;
  for(int f = 0; f < nf; ++f)
    if(distorted[std::size_t(f)] || stretch[std::size_t(f)] > max_distortion * q.median_stretch)
      distorted_area += area[std::size_t(f)];
  q.dirichlet_ratio = target_area > 0. ? energy / target_area : 0.;
  q.distorted_area = source_area > 0. ? distorted_area / source_area : 0.;
  q.folded_area = source_area > 0. ? std::min(kept_area, reversed_area) / source_area : 0.;

  if(inverse) {
    std::vector<Eigen::Vector3d> back(inverse->images.size());
    for(std::size_t w = 0; w < back.size(); ++w) back[w] = surface_point_position(inverse->images[w], source.points);
    double sum = 0.;
    for(std::size_t v = 0; v < map.images.size(); ++v) {
      const Surface_point& s = map.images[v];
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for(int k = 0; k < 3; ++k) x += s.weights[k] * back[std::size_t(s.vertices[k])];
      sum += (x - source.points[v]).norm();
    }
    // the source is scaled to unit area: its lengths are already in units of the root of its area
    q.round_trip_distance = map.images.empty() ? 0. : sum / double(map.images.size());
  }
  return q;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
