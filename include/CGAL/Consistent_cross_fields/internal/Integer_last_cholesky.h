// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A sparse Cholesky factorization (CHOLMOD) with a chosen set of unknowns ordered last, so
// that the inverse of the matrix restricted to them is read off the trailing block of the
// factor: the greedy rounding of the parametrization needs it for its integer unknowns.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_LAST_CHOLESKY_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_LAST_CHOLESKY_H

#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <cholmod.h>

#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// \f$ K = P^T L L^T P \f$ with the unknowns `last` ordered last (the others by AMD), so that
/// \f$ (K^{-1})_{last,last} = (L_{22} L_{22}^T)^{-1} \f$, \f$ L_{22} \f$ the trailing block of L.
class Integer_last_cholesky
{
public:
  Integer_last_cholesky() { cholmod_start(&m_c); }
  ~Integer_last_cholesky()
  {
    if(m_L) cholmod_free_factor(&m_L, &m_c);
    cholmod_finish(&m_c);
  }
  Integer_last_cholesky(const Integer_last_cholesky&) = delete;
  Integer_last_cholesky& operator=(const Integer_last_cholesky&) = delete;

  /// factors K (symmetric positive definite, both triangles stored)
  bool factor(const Eigen::SparseMatrix<double>& K, const std::vector<int>& last)
  {
    const int n = static_cast<int>(K.rows());
    m_n = n;
    m_last = static_cast<int>(last.size());
    std::vector<char> is_last(n, 0);
    for(int j : last) is_last[j] = 1;
    std::vector<int> first, position(n, -1);
    for(int j = 0; j < n; ++j)
      if(!is_last[j]) {
        position[j] = static_cast<int>(first.size());
        first.push_back(j);
      }
    // AMD on the block of the other unknowns
    std::vector<int> perm(n);
    if(!first.empty()) {
      std::vector<Eigen::Triplet<double> > t;
      t.reserve(K.nonZeros());
      for(int c = 0; c < K.outerSize(); ++c)
        for(Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
          if(position[it.row()] >= 0 && position[c] >= 0) t.emplace_back(position[it.row()], position[c], it.value());
      Eigen::SparseMatrix<double> Kff(first.size(), first.size());
      Kff.setFromTriplets(t.begin(), t.end());
      Kff.makeCompressed();
      cholmod_sparse A = view(Kff);
      std::vector<int> p(first.size());
      if(!cholmod_amd(&A, nullptr, 0, p.data(), &m_c)) return false;
      for(std::size_t k = 0; k < first.size(); ++k) perm[k] = first[p[k]];
    }
    for(int a = 0; a < m_last; ++a) perm[first.size() + a] = last[a];
    m_K = K;
    m_K.makeCompressed();
    cholmod_sparse A = view(m_K);
    m_c.nmethods = 1;
    m_c.method[0].ordering = CHOLMOD_GIVEN;
    m_c.postorder = 0;
    m_c.supernodal = CHOLMOD_SUPERNODAL;
    m_L = cholmod_analyze_p(&A, perm.data(), nullptr, 0, &m_c);
    if(!m_L) return false;
    if(!cholmod_factorize(&A, m_L, &m_c) || m_c.status != CHOLMOD_OK) return false;
    // the trailing block, from the simplicial form of the factor
    if(!cholmod_change_factor(CHOLMOD_REAL, 1, 0, 1, 1, m_L, &m_c)) return false;
    const int* Lperm = static_cast<const int*>(m_L->Perm);
    for(int k = 0; k < n; ++k)
      if(Lperm[k] != perm[k]) return false; // the order was not kept
    const int* Lp = static_cast<const int*>(m_L->p);
    const int* Li = static_cast<const int*>(m_L->i);
    const double* Lx = static_cast<const double*>(m_L->x);
    const int n1 = n - m_last;
    m_L22 = Eigen::MatrixXd::Zero(m_last, m_last);
    for(int k = n1; k < n; ++k)
      for(int q = Lp[k]; q < Lp[k + 1]; ++q) m_L22(Li[q] - n1, k - n1) = Lx[q];
    return true;
  }

  /// \f$ (K^{-1})_{last,last} \f$, in the order of `last`
  Eigen::MatrixXd inverse_on_last() const
  {
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(m_last, m_last);
    const Eigen::MatrixXd Linv = m_L22.triangularView<Eigen::Lower>().solve(I);
    return Linv.transpose() * Linv;
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& b)
  {
    cholmod_dense B;
    B.nrow = B.nzmax = b.size();
    B.ncol = 1;
    B.d = b.size();
    B.x = const_cast<double*>(b.data());
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, m_L, &B, &m_c);
    Eigen::VectorXd x = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(X->x), b.size());
    cholmod_free_dense(&X, &m_c);
    return x;
  }

private:
  static cholmod_sparse view(Eigen::SparseMatrix<double>& M)
  {
    cholmod_sparse A;
    A.nrow = M.rows();
    A.ncol = M.cols();
    A.nzmax = M.nonZeros();
    A.p = M.outerIndexPtr();
    A.i = M.innerIndexPtr();
    A.x = M.valuePtr();
    A.z = nullptr;
    A.nz = nullptr;
    A.stype = -1; // the lower triangle is used
    A.itype = CHOLMOD_INT;
    A.xtype = CHOLMOD_REAL;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 1;
    A.packed = 1;
    return A;
  }

  cholmod_common m_c;
  cholmod_factor* m_L = nullptr;
  Eigen::SparseMatrix<double> m_K;
  Eigen::MatrixXd m_L22;
  int m_n = 0, m_last = 0;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
#endif
