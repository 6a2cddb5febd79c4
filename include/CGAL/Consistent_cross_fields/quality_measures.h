// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measures of quality of SPEC 6, used by the tests, the benchmark and `--stats`.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUALITY_MEASURES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUALITY_MEASURES_H

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// An area-weighted distribution of per-face angle errors, in degrees.
struct Angle_error_summary
{
  double median = 0.;          ///< area-weighted median
  double mean = 0.;            ///< area-weighted mean
  double area_above_10 = 0.;   ///< share of the surface area with an error above 10 degrees
  std::vector<double> per_face; ///< the error of every face, in degrees
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The angle between two crosses given by representatives `a` and `b` of the same tangent
/// plane, modulo 90 degrees: in [0, 45] degrees (45 if one of them is zero).
///
/// \param a a representative of the first cross, a complex number in the frame of the face
/// \param b a representative of the second cross, in the same frame
inline double cross_angle_degrees(const Complex& a, const Complex& b)
{
  if(std::abs(a) == 0. || std::abs(b) == 0.) return 45.;
  const Complex pa = power_vector(a / std::abs(a)), pb = power_vector(b / std::abs(b));
  return std::abs(std::arg(pa / pb)) / 4. * 180. / M_PI;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Area-weighted median, mean and share above 10 degrees of per-face errors.
///
/// \param error the error of every face, in degrees
/// \param area the area of every face (any unit)
inline Angle_error_summary summarize_angle_errors(const std::vector<double>& error,
                                                  const std::vector<double>& area)
{
  Angle_error_summary s;
  s.per_face = error;
  std::vector<int> order(error.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return error[a] < error[b]; });
  double total = 0.;
  for(std::size_t i = 0; i < error.size(); ++i) {
    total += area[i];
    s.mean += area[i] * error[i];
    if(error[i] > 10.) s.area_above_10 += area[i];
  }
  if(!(total > 0.)) return s;
  s.mean /= total;
  s.area_above_10 /= total;
  double acc = 0.;
  for(int i : order) {
    acc += area[i];
    if(acc >= 0.5 * total) {
      s.median = error[i];
      break;
    }
  }
  return s;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The symmetry angle error of SPEC 6 for a mirror symmetry: the cross of every face is
/// reflected by the differential of the reflection (the reflection itself), carried to the
/// face closest to the mirror image of the face's centroid, projected on that face's plane
/// and compared with the cross there, modulo 90 degrees.
///
/// `crosses` holds one representative per face in the frames of `shape`; `plane` is in the
/// world coordinates of the input mesh.
///
/// \param shape the shape the field was designed on
/// \param crosses one representative per face (`Cross_field::crosses`)
/// \param plane the mirror plane of the symmetry (e.g. `best_reflection_plane()`)
inline Angle_error_summary symmetry_angle_error(const Cross_field_shape& shape,
                                                const std::vector<Complex>& crosses,
                                                const Reflection_plane& plane)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  const internal::Triangle_mesh_arrays& m = shape.mesh();
  const Face_frames& frames = shape.frames();
  const int nf = m.number_of_faces();
  auto P = [](const Eigen::Vector3d& p) { return K::Point_3(p.x(), p.y(), p.z()); };
  std::vector<K::Triangle_3> tri(nf);
  for(int f = 0; f < nf; ++f) tri[f] = K::Triangle_3(P(m.corner(f, 0)), P(m.corner(f, 1)), P(m.corner(f, 2)));
  Tree tree(tri.begin(), tri.end());
  tree.accelerate_distance_queries();
  // the plane in normalized coordinates
  Reflection_plane np = plane;
  np.point = (plane.point - m.center) * m.scale;
  std::vector<double> error(nf);
  for(int f = 0; f < nf; ++f) {
    const Eigen::Vector3d c = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.;
    const Eigen::Vector3d rc = np.reflect_point(c);
    const auto hit = tree.closest_point_and_primitive(P(rc));
    const int g = int(hit.second - tri.begin());
    const Eigen::Vector3d d = np.reflect_vector(frames.to_vector(f, crosses[f]));
    error[f] = cross_angle_degrees(frames.to_complex(g, d), crosses[g]);
  }
  return summarize_angle_errors(error, frames.areas());
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The push-forward error of SPEC 6 (paper Fig. 16) for a pair with a known map and
/// differential: `pushed(g)` is, for face g of the target, the cross of the source at the
/// preimage of g pushed forward by the map's differential (a world vector, any length);
/// the error of g is its angle, modulo 90 degrees, to the target's cross `crosses[g]`
/// after projection on g's plane, and the summary is weighted by the target's face areas.
///
/// \tparam PushedCross a callable `Eigen::Vector3d(int g)`
/// \param target the target shape
/// \param crosses the crosses of the target, one representative per face
/// \param pushed the pushed-forward cross of the source at every face of the target
template <class PushedCross>
Angle_error_summary pushforward_angle_error(const Cross_field_shape& target, const std::vector<Complex>& crosses,
                                           PushedCross pushed)
{
  const Face_frames& frames = target.frames();
  std::vector<double> error(crosses.size());
  for(std::size_t g = 0; g < crosses.size(); ++g) {
    const Eigen::Vector3d v = pushed(int(g));
    error[g] = cross_angle_degrees(frames.to_complex(int(g), v), crosses[g]);
  }
  return summarize_angle_errors(error, frames.areas());
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
