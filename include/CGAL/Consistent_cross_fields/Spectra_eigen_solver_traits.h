// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SPECTRA_EIGEN_SOLVER_TRAITS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SPECTRA_EIGEN_SOLVER_TRAITS_H

#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The default model of the concept `SparseGeneralizedEigenSolverTraits`: the smallest
/// eigenpairs of \f$ A x = \lambda B x \f$ (A symmetric positive semi-definite, B symmetric
/// positive definite) by Spectra's Lanczos iteration in shift-invert mode, the shifted
/// matrix factored once with `SparseSolverTraits`.
///
/// \cgalModels `SparseGeneralizedEigenSolverTraits`
///
/// \tparam SparseSolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d` for real
///         symmetric matrices, which factors \f$ A - \sigma B \f$
template <class SparseSolverTraits = Default_real_sparse_solver_traits>
class Spectra_eigen_solver_traits
{
public:
  /// Computes the `k` smallest eigenpairs, eigenvalues ascending, eigenvectors
  /// B-orthonormal in the columns of `vectors`. `shift` must lie below the smallest
  /// eigenvalue (A - shift B positive definite). Returns false if Spectra did not converge.
  bool smallest_eigenpairs(const Sparse_matrix& A, const Sparse_matrix& B, int k, double shift,
                           Eigen::VectorXd& values, Eigen::MatrixXd& vectors)
  {
    const Eigen::Index n = A.rows();
    if(k < 1 || k >= n) return false;
    Shift_invert op(A, B);
    Spectra::SparseSymMatProd<double> bop(B);
    const Eigen::Index ncv = (std::min)(n, (std::max)(2 * Eigen::Index(k) + 1, Eigen::Index(20)));
    Spectra::SymGEigsShiftSolver<Shift_invert, Spectra::SparseSymMatProd<double>,
                                 Spectra::GEigsMode::ShiftInvert>
        solver(op, bop, k, ncv, shift);
    solver.init();
    solver.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
    if(solver.info() != Spectra::CompInfo::Successful || !op.ok()) return false;
    // Spectra sorts by decreasing 1/(lambda - shift): ascending lambda
    values = solver.eigenvalues();
    vectors = solver.eigenvectors();
    std::vector<int> order(values.size());
    for(int i = 0; i < int(order.size()); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return values(a) < values(b); });
    Eigen::VectorXd v2(values.size());
    Eigen::MatrixXd V2(vectors.rows(), vectors.cols());
    for(int i = 0; i < int(order.size()); ++i) {
      v2(i) = values(order[i]);
      V2.col(i) = vectors.col(order[i]);
    }
    values.swap(v2);
    vectors.swap(V2);
    return true;
  }

private:
  // y = (A - sigma B)^{-1} x, the operation Spectra's shift-invert mode needs
  class Shift_invert
  {
  public:
    typedef double Scalar;
    Shift_invert(const Sparse_matrix& A, const Sparse_matrix& B) : m_A(A), m_B(B) {}
    Eigen::Index rows() const { return m_A.rows(); }
    Eigen::Index cols() const { return m_A.cols(); }
    void set_shift(double sigma)
    {
      Sparse_matrix S = m_A - sigma * m_B;
      m_ok = m_factorization.factor(S);
    }
    void perform_op(const double* x_in, double* y_out) const
    {
      Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
      Eigen::VectorXd y;
      if(!m_ok || !m_factorization.solve(x, y)) {
        m_ok = false;
        y = Eigen::VectorXd::Zero(rows());
      }
      Eigen::Map<Eigen::VectorXd>(y_out, rows()) = y;
    }
    bool ok() const { return m_ok; }

  private:
    const Sparse_matrix& m_A;
    const Sparse_matrix& m_B;
    mutable internal::Factorization<SparseSolverTraits> m_factorization;
    mutable bool m_ok = false;
  };
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
