// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SPARSE_SOLVER_TRAITS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SPARSE_SOLVER_TRAITS_H

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <complex>
#include <memory>
#include <type_traits>

namespace CGAL {
namespace Consistent_cross_fields {

/// The real sparse matrix type of the package (Laplacians, consistency operators).
typedef Eigen::SparseMatrix<double> Sparse_matrix;
/// The complex sparse matrix type of the Hermitian power-field systems.
typedef Eigen::SparseMatrix<std::complex<double> > Complex_sparse_matrix;

/// \ingroup PkgConsistentCrossFieldsRef
/// The default model of `SparseLinearAlgebraWithFactorTraits_d` for the Hermitian positive
/// (semi-)definite power-field systems, in complex arithmetic (|F| unknowns):
/// CHOLMOD's simplicial LDL^T where the package was built with
/// `CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD` (CMake option
/// `CGAL_CONSISTENT_CROSS_FIELDS_WITH_CHOLMOD`), Eigen's `SimplicialLDLT` otherwise.
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSimplicialLDLT<Complex_sparse_matrix> >
    Default_sparse_solver_traits;
#else
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Complex_sparse_matrix> >
    Default_sparse_solver_traits;
#endif

/// \ingroup PkgConsistentCrossFieldsRef
/// The default model of `SparseLinearAlgebraWithFactorTraits_d` for the real symmetric
/// systems (the shifted Laplacian of the eigenbasis): Eigen's `SimplicialLDLT`.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Sparse_matrix> > Default_real_sparse_solver_traits;

namespace internal {

/// Converts an assembled Eigen matrix to the traits' matrix type: directly when the type
/// can be built from an Eigen matrix (CGAL's Eigen wrappers), through `set_coef` otherwise.
template <class SolverTraits, class EigenMatrix>
typename SolverTraits::Matrix to_traits_matrix(const EigenMatrix& A)
{
  typedef typename SolverTraits::Matrix Matrix;
  if constexpr(std::is_constructible<Matrix, const EigenMatrix&>::value) {
    return Matrix(A);
  } else {
    Matrix M(A.rows(), A.cols());
    for(int k = 0; k < A.outerSize(); ++k)
      for(typename EigenMatrix::InnerIterator it(A, k); it; ++it)
        M.set_coef(it.row(), it.col(), it.value(), true);
    return M;
  }
}

/// A factorization held for repeated solves: the traits object and the matrix it points to.
template <class SolverTraits>
class Factorization
{
public:
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;
  typedef Eigen::SparseMatrix<NT> Eigen_matrix;
  typedef Eigen::Matrix<NT, Eigen::Dynamic, 1> Dense_vector;

  bool factor(const Eigen_matrix& A)
  {
    m_matrix = std::make_unique<typename SolverTraits::Matrix>(to_traits_matrix<SolverTraits>(A));
    m_n = A.rows();
    typename SolverTraits::NT D;
    m_ok = m_solver.factor(*m_matrix, D);
    return m_ok;
  }
  bool ok() const { return m_ok; }
  Eigen::Index size() const { return m_n; }

  /// x = A^{-1} b; returns false if the solver failed
  bool solve(const Dense_vector& b, Dense_vector& x)
  {
    Vector B(b.size()), X(b.size());
    for(Eigen::Index i = 0; i < b.size(); ++i) B.set(i, b(i));
    if(!m_solver.linear_solver(B, X)) return false;
    x.resize(b.size());
    for(Eigen::Index i = 0; i < b.size(); ++i) x(i) = X(i);
    return x.allFinite();
  }

private:
  SolverTraits m_solver;
  std::unique_ptr<typename SolverTraits::Matrix> m_matrix;
  Eigen::Index m_n = 0;
  bool m_ok = false;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
