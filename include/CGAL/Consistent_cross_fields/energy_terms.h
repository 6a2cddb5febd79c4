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

#include <array>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The Hessian of \f$ E_s = \frac12 \sum_e w_e |u_g - r_{fg} u_f|^2 \f$ as the Hermitian
/// \f$ |F| \times |F| \f$ complex matrix \f$ A_s \f$ with \f$ E_s = \frac12 u^* A_s u \f$
/// (the connection Laplacian of power vectors); its real form on \f$ y \in R^{2|F|} \f$ is
/// the real Hessian \f$ H_s \f$. Both triangles are stored.
///
/// \param transports the connection (`power_connection()`)
/// \param nf the number of faces
inline Complex_sparse_matrix smoothness_matrix(const std::vector<Edge_transport>& transports, int nf)
{
  std::vector<Eigen::Triplet<Complex> > t;
  t.reserve(4 * transports.size());
  for(const Edge_transport& e : transports) {
    t.emplace_back(e.face, e.face, e.weight);
    t.emplace_back(e.other_face, e.other_face, e.weight);
    t.emplace_back(e.other_face, e.face, -e.weight * e.rotation);
    t.emplace_back(e.face, e.other_face, -e.weight * std::conj(e.rotation));
  }
  Complex_sparse_matrix A(nf, nf);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

namespace internal {

inline Eigen::VectorXcd to_complex_vector(const Eigen::VectorXd& y)
{
  Eigen::VectorXcd u(y.size() / 2);
  for(Eigen::Index f = 0; f < u.size(); ++f) u(f) = Complex(y(2 * f), y(2 * f + 1));
  return u;
}

inline Eigen::VectorXd to_real_vector(const Eigen::VectorXcd& u)
{
  Eigen::VectorXd y(2 * u.size());
  for(Eigen::Index f = 0; f < u.size(); ++f) {
    y(2 * f) = u(f).real();
    y(2 * f + 1) = u(f).imag();
  }
  return y;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// \f$ \frac12 y^T H y \f$ for a Hermitian H given in complex form.
///
/// \param A the complex form of H (\f$ |F| \times |F| \f$, e.g. `smoothness_matrix()`)
/// \param y the power field, 2 reals per face
inline double hermitian_energy(const Complex_sparse_matrix& A, const Eigen::VectorXd& y)
{
  const Eigen::VectorXcd u = internal::to_complex_vector(y);
  return 0.5 * u.dot(A * u).real();
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The alignment term \f$ E_l = \frac12 \sum_f A_f s_f |u_f - w_f|^2 \f$: its (diagonal)
/// Hessian and the right-hand side \f$ H_l w \f$.
struct Alignment_term
{
  Eigen::VectorXd hessian_diagonal; ///< \f$ A_f s_f \f$, twice per face
  Eigen::VectorXd rhs;              ///< \f$ H_l w \f$
  Eigen::VectorXd target;           ///< w

  /// true if no face has a positive weight: the term is zero and the design problem without
  /// it is homogeneous (see `solve_quadratic_power_field()`)
  bool is_zero() const { return !(hessian_diagonal.size() > 0 && hessian_diagonal.maxCoeff() > 0.); }
  /// \f$ E_l(y) \f$ of the power field `y` (2 reals per face, in the face frames)
  double energy(const Eigen::VectorXd& y) const
  {
    return 0.5 * (y - target).cwiseAbs2().dot(hessian_diagonal);
  }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The alignment term from per-face directions (complex, any length) and weights.
///
/// \param frames the face frames (for the areas \f$ A_f \f$)
/// \param directions per face, the direction to align to, in the face frame; a zero
///        direction gives the face no alignment
/// \param weights per face, the weight \f$ s_f \f$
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
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param frames its face frames (for the areas)
inline Sparse_matrix face_to_vertex_interpolation(const Triangle_mesh_arrays& m,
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

namespace internal {

/// Per face, the gradients of the three hat functions of its corners, in the face frame:
/// the gradient of a piecewise linear f in face t is \f$ \sum_i f(v_i) w_{t,i} \f$
/// (zero on a face of zero area).
inline std::vector<std::array<Complex, 3> > gradient_coefficients(const Triangle_mesh_arrays& m, const Face_frames& frames)
{
  std::vector<std::array<Complex, 3> > w(m.number_of_faces());
  for(int t = 0; t < m.number_of_faces(); ++t) {
    const double a2 = 2. * frames.area(t);
    for(int i = 0; i < 3; ++i) {
      // edge opposite to corner i, in the face's orientation, turned by 90 degrees
      w[t][i] = a2 > 0. ? frames.to_complex(t, frames.normal(t).cross(m.edge(t, (i + 1) % 3)) / a2) : Complex(0.);
    }
  }
  return w;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The gradient of the piecewise linear function `f` (values at the vertices) in every face,
/// as complex numbers in the face frames.
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param frames its face frames
/// \param f the values of the function at the vertices
inline std::vector<Complex> face_gradients(const Triangle_mesh_arrays& m,
                                           const Face_frames& frames, const Eigen::VectorXd& f)
{
  const std::vector<std::array<Complex, 3> > w = internal::gradient_coefficients(m, frames);
  std::vector<Complex> g(m.number_of_faces());
  for(int t = 0; t < m.number_of_faces(); ++t)
    g[t] = f(m.faces[t][0]) * w[t][0] + f(m.faces[t][1]) * w[t][1] + f(m.faces[t][2]) * w[t][2];
  return g;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The operator \f$ \tilde D(f) \f$ of SPEC 2 (\f$ |V| \times 2|F| \f$):
/// \f$ \tilde D(f)\, y = I_V^F \langle y, (\nabla f)_p \rangle \f$, the power vector of the
/// gradient keeping its magnitude. It does not depend on the frames (Proposition 1).
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param frames its face frames
/// \param interpolation \f$ I_V^F \f$ (`face_to_vertex_interpolation()`)
/// \param f the values of the function at the vertices
inline Sparse_matrix directional_derivative_operator(const Triangle_mesh_arrays& m,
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
