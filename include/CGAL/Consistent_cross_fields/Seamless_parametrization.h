// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SEAMLESS_PARAMETRIZATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SEAMLESS_PARAMETRIZATION_H

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A seamless integer-grid parametrization of a triangle mesh, face by face (SPEC 5).
///
/// Every face has its own chart: `uv[f][i]` is the parameter of corner `i` of face `f`.
/// Across edge `i` of `f` (from corner `i` to corner `i+1`; the neighbor and its edge index
/// are those of `Triangle_mesh_arrays`) the chart of the neighbor g is
/// \f$ x_g = R^{r} x_f + t \f$, with \f$ R(u, v) = (-v, u) \f$ the rotation by 90 degrees,
/// \f$ r = \f$ `edge_rotation[f][i]` in {0, 1, 2, 3} and t an integer translation: a grid
/// automorphism. One unit of the parameter is one target edge length.
///
/// The values are exact in this sense: every coordinate is a multiple of
/// \f$ 2^{-\mathrm{fraction\_bits}} \f$ of magnitude below \f$ 2^{52-\mathrm{fraction\_bits}} \f$,
/// so that the transitions hold exactly in floating point (negation, swap and the addition
/// of an integer are exact on such values), and every corner at a singular vertex or at a
/// corner of the boundary is an integer point. Orientation predicates on these values (for
/// instance `CGAL::Epick::Orientation_2`) are exact.
struct Seamless_parametrization
{
  /// every coordinate is a multiple of \f$ 2^{-24} \f$
  static constexpr int fraction_bits = 24;

  std::vector<std::array<std::array<double, 2>, 3> > uv; ///< per face, per corner
  std::vector<std::array<int, 3> > edge_rotation;        ///< per face and edge; 0 on the boundary
  std::vector<char> vertex_is_singular;                  ///< per vertex: index != 0

  /// the number of faces (charts)
  int number_of_faces() const { return static_cast<int>(uv.size()); }

  /// twice the signed area of face f in its chart
  double doubled_parameter_area(int f) const
  {
    const auto& a = uv[f][0];
    const auto& b = uv[f][1];
    const auto& c = uv[f][2];
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  }

  /// true if face f is inverted in its chart: a non-positive area without two corners on
  /// one point (a degenerate face, where two singularities were rounded together, is not).
  /// The chart alone does not show the ears that lie flat on their boundary line (see
  /// `Parametrization_report::degenerate_triangles`): this is true for them, the reports
  /// count them as degenerate
  bool is_flipped(int f) const
  {
    if(doubled_parameter_area(f) > 0.) return false;
    for(int i = 0; i < 3; ++i)
      if(uv[f][i] == uv[f][(i + 1) % 3]) return false;
    return true;
  }

  /// the signed angle at corner i of the triangle `uv` (a face's corners in its chart), in
  /// \f$ (-\pi, \pi] \f$: negative where the triangle is inverted, 0 if an edge at the corner
  /// has length 0
  static double corner_angle(const std::array<std::array<double, 2>, 3>& uv, int i)
  {
    const auto& a = uv[i];
    const auto& b = uv[(i + 1) % 3];
    const auto& c = uv[(i + 2) % 3];
    const double x0 = b[0] - a[0], y0 = b[1] - a[1], x1 = c[0] - a[0], y1 = c[1] - a[1];
    return std::atan2(x0 * y1 - y0 * x1, x0 * x1 + y0 * y1);
  }

  /// \f$ R^r x \f$
  static std::array<double, 2> rotate(const std::array<double, 2>& x, int r)
  {
    switch(((r % 4) + 4) % 4) {
    case 0: return x;
    case 1: return {-x[1], x[0]};
    case 2: return {-x[0], -x[1]};
    default: return {x[1], -x[0]};
    }
  }
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
