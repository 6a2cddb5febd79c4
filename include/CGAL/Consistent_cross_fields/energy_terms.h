// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The three energy terms of the paper as quadratic forms in the power field
// y in R^{2|F|} (real and imaginary part per face, in the face frames):
//   smoothness  E_s = 1/2 y^T H_s y                     (paper eq. 1, SPEC 2)
//   alignment   E_l = 1/2 (y - w)^T H_l (y - w)          (paper eq. 2)
//   consistency E_c = 1/2 sum_i |C D(f_i) y - D(C f_i) y|^2   (paper eqs. 6 and 10)

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_ENERGY_TERMS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_ENERGY_TERMS_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>
#include <CGAL/Consistent_cross_fields/connection.h>
#include <CGAL/Consistent_cross_fields/principal_curvature_directions.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The Hessian \f$ H_s \f$ of \f$ E_s = \frac12 \sum_e w_e |u_g - r_{fg} u_f|^2 \f$,
/// \f$ 2|F| \times 2|F| \f$, lower and upper parts stored.
inline Sparse_matrix smoothness_hessian(const std::vector<Edge_transport>& transports, int nf)
{
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(16 * transports.size());
  for(const Edge_transport& e : transports) {
    const int f = 2 * e.face, g = 2 * e.other_face;
    const double c = e.rotation.real(), s = e.rotation.imag(), w = e.weight;
    for(int k = 0; k < 2; ++k) {
      t.emplace_back(f + k, f + k, w);
      t.emplace_back(g + k, g + k, w);
    }
    // block (g, f) = -w R, block (f, g) = -w R^T, R = [[c, -s], [s, c]]
    const double R[2][2] = {{c, -s}, {s, c}};
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b) {
        t.emplace_back(g + a, f + b, -w * R[a][b]);
        t.emplace_back(f + b, g + a, -w * R[a][b]);
      }
  }
  Sparse_matrix H(2 * nf, 2 * nf);
  H.setFromTriplets(t.begin(), t.end());
  return H;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The alignment term \f$ E_l = \frac12 \sum_f A_f s_f |u_f - w_f|^2 \f$: its (diagonal)
/// Hessian and the right-hand side \f$ H_l w \f$.
struct Alignment_term
{
  Eigen::VectorXd hessian_diagonal; ///< \f$ A_f s_f \f$, twice per face
  Eigen::VectorXd rhs;              ///< \f$ H_l w \f$
  Eigen::VectorXd target;           ///< w

  bool is_zero() const { return !(hessian_diagonal.size() > 0 && hessian_diagonal.maxCoeff() > 0.); }
  double energy(const Eigen::VectorXd& y) const
  {
    return 0.5 * (y - target).cwiseAbs2().dot(hessian_diagonal);
  }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The alignment term from per-face directions (complex, any length) and weights.
inline Alignment_term alignment_term(const Face_frames& frames, const std::vector<Complex>& directions,
                                     const std::vector<double>& weights)
{
  const int nf = frames.number_of_faces();
  Alignment_term a;
  a.hessian_diagonal.resize(2 * nf);
  a.rhs.resize(2 * nf);
  a.target.resize(2 * nf);
  for(int f = 0; f < nf; ++f) {
    const double d = std::abs(directions[f]);
    const Complex w = d > 0. ? power_vector(directions[f] / d) : Complex(0., 0.);
    const double h = d > 0. ? frames.area(f) * weights[f] : 0.;
    a.target(2 * f) = w.real();
    a.target(2 * f + 1) = w.imag();
    a.hessian_diagonal(2 * f) = a.hessian_diagonal(2 * f + 1) = h;
    a.rhs(2 * f) = h * w.real();
    a.rhs(2 * f + 1) = h * w.imag();
  }
  return a;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// \f$ I_V^F \f$: face values to vertex values, the area-weighted average over the incident
/// faces (\f$ |V| \times |F| \f$).
inline Sparse_matrix face_to_vertex_interpolation(const internal::Triangle_mesh_arrays& m,
                                                  const Face_frames& frames)
{
  std::vector<double> total(m.number_of_vertices(), 0.);
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) total[m.faces[f][i]] += frames.area(f);
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(3 * m.number_of_faces());
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      // a vertex whose faces all have zero area takes the plain average
      const double w = total[v] > 0. ? frames.area(f) / total[v] : 1. / 3.;
      t.emplace_back(v, f, w);
    }
  Sparse_matrix I(m.number_of_vertices(), m.number_of_faces());
  I.setFromTriplets(t.begin(), t.end());
  return I;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The gradient of the piecewise linear function `f` (values at the vertices) in every face,
/// as complex numbers in the face frames.
inline std::vector<Complex> face_gradients(const internal::Triangle_mesh_arrays& m,
                                           const Face_frames& frames, const Eigen::VectorXd& f)
{
  std::vector<Complex> g(m.number_of_faces());
  for(int t = 0; t < m.number_of_faces(); ++t) {
    const double a2 = 2. * frames.area(t);
    if(!(a2 > 0.)) {
      g[t] = Complex(0., 0.);
      continue;
    }
    Eigen::Vector3d grad = Eigen::Vector3d::Zero();
    for(int i = 0; i < 3; ++i) {
      // edge opposite to corner i, in the face's orientation
      const Eigen::Vector3d e = m.edge(t, (i + 1) % 3);
      grad += f(m.faces[t][i]) * frames.normal(t).cross(e);
    }
    g[t] = frames.to_complex(t, grad / a2);
  }
  return g;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The operator \f$ \tilde D(f) \f$ of SPEC 2 (\f$ |V| \times 2|F| \f$):
/// \f$ \tilde D(f)\, y = I_V^F \langle y, (\nabla f)_p \rangle \f$, the power vector of the
/// gradient keeping its magnitude. It does not depend on the frames (Proposition 1).
inline Sparse_matrix directional_derivative_operator(const internal::Triangle_mesh_arrays& m,
                                                     const Face_frames& frames,
                                                     const Sparse_matrix& interpolation,
                                                     const Eigen::VectorXd& f)
{
  const std::vector<Complex> g = face_gradients(m, frames, f);
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(6 * m.number_of_faces());
  for(int k = 0; k < interpolation.outerSize(); ++k)
    for(Sparse_matrix::InnerIterator it(interpolation, k); it; ++it) {
      const Complex p = power_vector(g[it.col()]);
      t.emplace_back(it.row(), 2 * it.col(), it.value() * p.real());
      t.emplace_back(it.row(), 2 * it.col() + 1, it.value() * p.imag());
    }
  Sparse_matrix D(m.number_of_vertices(), 2 * m.number_of_faces());
  D.setFromTriplets(t.begin(), t.end());
  return D;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
