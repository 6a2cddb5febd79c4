// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_CONNECTION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_CONNECTION_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The power vector \f$ |z| (z/|z|)^4 \f$ of the cross represented by `z` (SPEC 2): it keeps
/// the length of `z`, and is the same for `z`, `iz`, `-z` and `-iz`. Zero maps to zero.
///
/// \param z a representative of the cross, a complex number in the face frame
inline Complex power_vector(const Complex& z)
{
  // in real arithmetic: std::complex products check for infinities and NaNs at every call
  const double n = z.real() * z.real() + z.imag() * z.imag();
  if(!(n > 0.)) return Complex(0., 0.);
  const double x2 = (z.real() * z.real() - z.imag() * z.imag()) / n, y2 = 2. * z.real() * z.imag() / n; // u^2
  return std::sqrt(n) * Complex(x2 * x2 - y2 * y2, 2. * x2 * y2);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// One representative of the cross of power vector `u`, of length \f$ |u| \f$: the inverse
/// of `power_vector()` up to a rotation by a multiple of 90 degrees.
///
/// \param u a power vector, in the face frame
inline Complex cross_from_power_vector(const Complex& u)
{
  const double r = std::abs(u);
  if(r == 0.) return Complex(0., 0.);
  return std::polar(r, std::arg(u) / 4.);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The transport of power vectors across one interior edge (the discrete Levi-Civita
/// connection raised to the 4th power, SPEC 2), with the weight of the edge in the
/// covariant Dirichlet energy.
struct Edge_transport
{
  int face;         ///< f
  int other_face;   ///< g
  int edge_in_face; ///< index of the edge in `face`
  Complex rotation; ///< \f$ r_{fg} = e^{4i(a_g - a_f)} \f$: \f$ u_f \f$ seen in the frame of g is \f$ r_{fg} u_f \f$
  double weight;    ///< \f$ w_e \f$
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The transports of all interior edges, each edge once (`face < other_face`, or both
/// orientations of an edge shared twice by the same faces).
///
/// Weight: \f$ w_e = |e| / d_e \f$, with \f$ d_e = (h_f + h_g)/3 \f$ the distance of the two
/// centroids measured across the edge (\f$ h \f$ the heights over \f$ e \f$), i.e.
/// \f$ w_e = 3|e|^2 / (2(A_f + A_g)) \f$: the finite-volume discretization of the Dirichlet
/// energy \f$ \frac12 \int |\nabla u|^2 \f$ on the diamond of e. It is dimensionless (no
/// dependence on the mesh's size) and converges under refinement (tested). It is bounded
/// by 1e4 so that needle triangles cannot make the system singular.
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param frames its face frames
inline std::vector<Edge_transport> power_connection(const Triangle_mesh_arrays& m,
                                                    const Face_frames& frames)
{
  std::vector<Edge_transport> out;
  out.reserve(3 * m.number_of_faces() / 2 + 1);
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || g < f) continue;
      const Eigen::Vector3d e = m.edge(f, i);
      const double af = std::arg(frames.to_complex(f, e));
      // same edge vector, expressed in g (it is edge neighbor_edge reversed)
      const double ag = std::arg(frames.to_complex(g, e));
      const double len2 = e.squaredNorm();
      const double area = frames.area(f) + frames.area(g);
      double w = area > 0. ? 1.5 * len2 / area : 1e4;
      w = (std::min)(w, 1e4);
      out.push_back({f, g, i, std::polar(1., 4. * (ag - af)), w});
    }
  return out;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
