// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUADRATIC_SOLVER_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUADRATIC_SOLVER_H

#include <CGAL/Consistent_cross_fields/Spectra_eigen_solver_traits.h>

#include <Eigen/Dense>

#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What the solve of the quadratic problem did.
struct Solve_report
{
  bool success = false;
  std::string message;
  int blocks = 0;             ///< independent blocks of the system (connected components)
  int homogeneous_blocks = 0; ///< blocks solved as the smallest generalized eigenvector
  double residual = 0.;       ///< largest relative residual over the blocks
  double smallest_eigenvalue = 0.; ///< of the homogeneous blocks (largest over them)
};

namespace internal {

// connected blocks of a symmetric matrix with 2x2 face blocks
inline std::vector<int> matrix_blocks(const Sparse_matrix& H, int& count)
{
  const int n = static_cast<int>(H.rows()) / 2;
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(int k = 0; k < H.outerSize(); ++k)
    for(Sparse_matrix::InnerIterator it(H, k); it; ++it)
      if(it.value() != 0.) {
        const int a = find(int(it.row()) / 2), b = find(int(it.col()) / 2);
        if(a != b) parent[a] = b;
      }
  std::vector<int> id(n, -1), block(n);
  count = 0;
  for(int i = 0; i < n; ++i) {
    const int r = find(i);
    if(id[r] < 0) id[r] = count++;
    block[i] = id[r];
  }
  return block;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Minimizes \f$ \frac12 y^T H y - b^T y \f$ (H symmetric positive semi-definite,
/// \f$ 2|F| \times 2|F| \f$) block by block, over the connected components of H:
/// - a block with a non-zero right-hand side solves \f$ H y = b \f$ with one sparse
///   factorization (`SparseSolverTraits`);
/// - a block with \f$ b = 0 \f$ (no alignment, SPEC 4) would give the zero field: it gets the
///   smallest generalized eigenvector \f$ H y = \lambda G y \f$, G the diagonal of face
///   areas, normalized to \f$ y^T G y = \sum A_f \f$ (the "smoothest field" of Knoppel et
///   al. 2013), by shift-invert Lanczos.
template <class SparseSolverTraits = Default_sparse_solver_traits>
Eigen::VectorXd solve_quadratic_power_field(const Sparse_matrix& H, const Eigen::VectorXd& b,
                                            const Eigen::VectorXd& dof_area, Solve_report& report)
{
  const int n = static_cast<int>(H.rows());
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  int nb = 0;
  const std::vector<int> block = internal::matrix_blocks(H, nb);
  report = Solve_report();
  report.blocks = nb;
  // local numbering inside each block
  std::vector<std::vector<int> > dofs(nb);
  std::vector<int> local(n);
  for(int i = 0; i < n; ++i) {
    local[i] = static_cast<int>(dofs[block[i / 2]].size());
    dofs[block[i / 2]].push_back(i);
  }
  const double bscale = b.cwiseAbs().maxCoeff();
  for(int c = 0; c < nb; ++c) {
    const std::vector<int>& d = dofs[c];
    const int nc = static_cast<int>(d.size());
    Sparse_matrix Hc;
    if(nb == 1) Hc = H;
    else {
      std::vector<Eigen::Triplet<double> > t;
      for(int j : d)
        for(Sparse_matrix::InnerIterator it(H, j); it; ++it) t.emplace_back(local[it.row()], local[j], it.value());
      Hc.resize(nc, nc);
      Hc.setFromTriplets(t.begin(), t.end());
    }
    Eigen::VectorXd bc(nc), ac(nc), yc;
    for(int i = 0; i < nc; ++i) {
      bc(i) = b(d[i]);
      ac(i) = (std::max)(dof_area(d[i]), 1e-300);
    }
    const bool homogeneous = !(bc.cwiseAbs().maxCoeff() > 1e-14 * (bscale > 0. ? bscale : 1.));
    if(!homogeneous) {
      internal::Factorization<SparseSolverTraits> fac;
      if(!fac.factor(Hc) || !fac.solve(bc, yc)) {
        report.message = "the sparse factorization of the design system failed";
        return y;
      }
      const double r = (Hc * yc - bc).norm() / bc.norm();
      report.residual = (std::max)(report.residual, r);
    } else {
      ++report.homogeneous_blocks;
      Sparse_matrix G(nc, nc);
      std::vector<Eigen::Triplet<double> > t;
      for(int i = 0; i < nc; ++i) t.emplace_back(i, i, ac(i));
      G.setFromTriplets(t.begin(), t.end());
      double lambda = 0.;
      if(nc <= 64) {
        // tiny block: dense symmetric eigensolver on G^{-1/2} H G^{-1/2}
        const Eigen::VectorXd s = ac.cwiseSqrt().cwiseInverse();
        const Eigen::MatrixXd D = s.asDiagonal() * Eigen::MatrixXd(Hc) * s.asDiagonal();
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(D);
        yc = s.asDiagonal() * es.eigenvectors().col(0);
        lambda = es.eigenvalues()(0);
      } else {
        // H is only semi-definite: shift below zero by a tiny fraction of its scale
        const double scale = (Hc.diagonal().array() / ac.array()).mean();
        Spectra_eigen_solver_traits<SparseSolverTraits> es;
        Eigen::VectorXd values;
        Eigen::MatrixXd vectors;
        if(!es.smallest_eigenpairs(Hc, G, 1, -1e-9 * scale, values, vectors)) {
          report.message = "the eigensolver for the smoothest field did not converge";
          return y;
        }
        yc = vectors.col(0);
        lambda = values(0);
      }
      yc *= std::sqrt(ac.sum() / (std::max)(yc.cwiseAbs2().dot(ac), 1e-300));
      const Eigen::VectorXd r = Hc * yc - lambda * ac.cwiseProduct(yc);
      report.residual = (std::max)(report.residual, r.norm() / (std::max)((Hc * yc).norm(), 1e-300));
      report.smallest_eigenvalue = (std::max)(report.smallest_eigenvalue, lambda);
    }
    for(int i = 0; i < nc; ++i) y(d[i]) = yc(i);
  }
  report.success = y.allFinite();
  if(!report.success) report.message = "the solve produced non-finite values";
  return y;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
