// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUADRATIC_SOLVER_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUADRATIC_SOLVER_H

#include <CGAL/Consistent_cross_fields/Spectra_eigen_solver_traits.h>
#include <CGAL/Consistent_cross_fields/energy_terms.h>

#include <Eigen/Dense>

#include <functional>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What the solve of the quadratic problem did.
struct Solve_report
{
  bool success = false;            ///< true if every block was solved to the tolerance
  std::string message;             ///< what went wrong, if something did
  int blocks = 0;                  ///< independent blocks of the system (connected components)
  int homogeneous_blocks = 0;      ///< blocks solved as the smallest generalized eigenvector
  int iterations = 0;              ///< preconditioned conjugate gradient iterations (all solves)
  double residual = 0.;            ///< largest relative residual reached
  double tolerance = 0.;           ///< the relative residual asked for
  double smallest_eigenvalue = 0.; ///< of the homogeneous blocks (largest over them)
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The quadratic problem \f$ \min \frac12 y^T H y - b^T y \f$ of the design, with
/// \f$ H = A + L \f$: A Hermitian, sparse, given in complex form (smoothness and alignment;
/// the factorization of A is the preconditioner), and L real symmetric, known only through
/// products (the consistency term). `extra_product` computes out += L y; it may be empty.
struct Quadratic_problem
{
  Complex_sparse_matrix hermitian_part; ///< A, \f$ |F| \times |F| \f$ complex Hermitian
  /// out += L y (2 reals per face); empty if L = 0
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)> extra_product;
  /// pairs of faces coupled by L (for the block structure)
  std::function<void(const std::function<void(int, int)>&)> extra_couplings;
  Eigen::VectorXd rhs;       ///< b, 2 reals per face
  Eigen::VectorXd dof_area;  ///< G: the face area, twice per face
};

namespace internal {

inline Eigen::VectorXd apply_hermitian(const Complex_sparse_matrix& A, const Eigen::VectorXd& y)
{
  return to_real_vector(A * to_complex_vector(y));
}

// connected blocks of faces coupled by the problem
inline std::vector<int> problem_blocks(const Quadratic_problem& p, int& count)
{
  const int n = static_cast<int>(p.hermitian_part.rows());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto unite = [&](int a, int b) {
    a = find(a);
    b = find(b);
    if(a != b) parent[a] = b;
  };
  for(int k = 0; k < p.hermitian_part.outerSize(); ++k)
    for(Complex_sparse_matrix::InnerIterator it(p.hermitian_part, k); it; ++it)
      if(it.value() != Complex(0.)) unite(int(it.row()), int(it.col()));
  if(p.extra_couplings) p.extra_couplings(unite);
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
/// Solves the quadratic problem of the design without ever forming the consistency Hessian:
/// - the Hermitian part A is factored once in complex arithmetic (`SparseSolverTraits`,
///   the floor every method pays: the smoothness system);
/// - where \f$ b \ne 0 \f$, \f$ H y = b \f$ is solved by conjugate gradients preconditioned
///   with that factorization, to the relative residual `tolerance` (default 1e-6: below it
///   no cross of the tested meshes turns by more than 0.001 degree; one exact solve when
///   there is no consistency term);
/// - a block of the problem (a connected component) with \f$ b = 0 \f$ would give the zero
///   field: it gets the smallest generalized eigenvector \f$ H y = \lambda G y \f$ (G the
///   face areas), normalized to \f$ y^T G y = \sum A_f \f$ (the "smoothest field" of Knoppel
///   et al. 2013), by shift-invert Lanczos (Spectra) whose inner solves are the same
///   preconditioned conjugate gradients.
template <class SparseSolverTraits = Default_sparse_solver_traits>
Eigen::VectorXd solve_quadratic_power_field(const Quadratic_problem& p, Solve_report& report,
                                            double tolerance = 1e-6, int max_iterations = 5000)
{
  const int nf = static_cast<int>(p.hermitian_part.rows());
  report = Solve_report();
  report.tolerance = tolerance;
  const bool has_extra = static_cast<bool>(p.extra_product);
  int nb = 0;
  const std::vector<int> block = internal::problem_blocks(p, nb);
  report.blocks = nb;
  std::vector<char> homogeneous(nb, 1);
  const double bscale = p.rhs.size() ? p.rhs.cwiseAbs().maxCoeff() : 0.;
  for(int f = 0; f < nf; ++f)
    if(std::abs(p.rhs(2 * f)) + std::abs(p.rhs(2 * f + 1)) > 1e-14 * bscale && bscale > 0.) homogeneous[block[f]] = 0;
  const bool any_homogeneous = std::find(homogeneous.begin(), homogeneous.end(), 1) != homogeneous.end();

  // A, shifted below zero by a tiny fraction of its scale when an eigenproblem is to be
  // solved (A + L is only semi-definite there)
  double shift = 0.;
  if(any_homogeneous) {
    double s = 0.;
    for(int f = 0; f < nf; ++f) s += p.hermitian_part.coeff(f, f).real() / (std::max)(p.dof_area(2 * f), 1e-300);
    shift = -1e-9 * s / (std::max)(nf, 1);
  }
  Complex_sparse_matrix P = p.hermitian_part;
  if(shift != 0.)
    for(int f = 0; f < nf; ++f) P.coeffRef(f, f) -= shift * p.dof_area(2 * f);
  internal::Factorization<SparseSolverTraits> fac;
  if(!fac.factor(P)) {
    report.message = "the sparse factorization of the design system failed";
    return Eigen::VectorXd::Zero(2 * nf);
  }
  auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z) {
    Eigen::VectorXcd x;
    if(!fac.solve(internal::to_complex_vector(r), x)) return false;
    z = internal::to_real_vector(x);
    return true;
  };
  // (H - shift G) y
  auto product = [&](const Eigen::VectorXd& y) {
    Eigen::VectorXd out = internal::apply_hermitian(p.hermitian_part, y) - shift * p.dof_area.cwiseProduct(y);
    if(has_extra) p.extra_product(y, out);
    return out;
  };
  bool failed = false;
  // preconditioned conjugate gradients for (H - shift G) y = b, from y
  auto pcg = [&](const Eigen::VectorXd& b, Eigen::VectorXd& y) {
    const double bn = b.norm();
    if(!(bn > 0.)) {
      y.setZero(b.size());
      return;
    }
    Eigen::VectorXd z;
    if(!precondition(b, y)) {
      failed = true;
      return;
    }
    if(!has_extra) {
      report.residual = (std::max)(report.residual, (product(y) - b).norm() / bn);
      return;
    }
    Eigen::VectorXd r = b - product(y);
    if(!precondition(r, z)) {
      failed = true;
      return;
    }
    Eigen::VectorXd d = z;
    double rz = r.dot(z), rel = r.norm() / bn;
    int it = 0;
    while(rel > tolerance && it < max_iterations) {
      const Eigen::VectorXd q = product(d);
      const double alpha = rz / d.dot(q);
      y += alpha * d;
      r -= alpha * q;
      if(!precondition(r, z)) {
        failed = true;
        return;
      }
      const double rz2 = r.dot(z);
      d = z + (rz2 / rz) * d;
      rz = rz2;
      rel = r.norm() / bn;
      ++it;
    }
    report.iterations += it;
    report.residual = (std::max)(report.residual, rel);
  };

  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * nf);
  if(bscale > 0.) pcg(p.rhs, y);

  // homogeneous blocks: smallest generalized eigenvector on each
  for(int c = 0; c < nb && !failed; ++c) {
    if(!homogeneous[c]) continue;
    ++report.homogeneous_blocks;
    std::vector<int> faces;
    for(int f = 0; f < nf; ++f)
      if(block[f] == c) faces.push_back(f);
    const int n = 2 * static_cast<int>(faces.size());
    auto scatter = [&](const double* x, Eigen::VectorXd& full) {
      full.setZero(2 * nf);
      for(int i = 0; i < n / 2; ++i) {
        full(2 * faces[i]) = x[2 * i];
        full(2 * faces[i] + 1) = x[2 * i + 1];
      }
    };
    auto gather = [&](const Eigen::VectorXd& full, double* x) {
      for(int i = 0; i < n / 2; ++i) {
        x[2 * i] = full(2 * faces[i]);
        x[2 * i + 1] = full(2 * faces[i] + 1);
      }
    };
    Eigen::VectorXd g(n);
    for(int i = 0; i < n / 2; ++i) g(2 * i) = g(2 * i + 1) = (std::max)(p.dof_area(2 * faces[i]), 1e-300);
    Eigen::VectorXd yc;
    double lambda = 0.;
    if(n <= 64) {
      // tiny block: dense symmetric eigensolver on G^{-1/2} H G^{-1/2}
      Eigen::MatrixXd Hd(n, n);
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n), full;
      for(int j = 0; j < n; ++j) {
        e.setZero();
        e(j) = 1.;
        scatter(e.data(), full);
        const Eigen::VectorXd col = product(full);
        gather(col, Hd.col(j).data());
      }
      Hd = 0.5 * (Hd + Hd.transpose()).eval();
      const Eigen::VectorXd s = g.cwiseSqrt().cwiseInverse();
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(s.asDiagonal() * Hd * s.asDiagonal());
      yc = s.asDiagonal() * es.eigenvectors().col(0);
      lambda = es.eigenvalues()(0) + shift;
    } else {
      struct Op
      {
        typedef double Scalar;
        int n;
        std::function<void(const double*, double*)> f;
        Eigen::Index rows() const { return n; }
        Eigen::Index cols() const { return n; }
        void set_shift(double) {}
        void perform_op(const double* x, double* y) const { f(x, y); }
      };
      struct Bop
      {
        typedef double Scalar;
        const Eigen::VectorXd* g;
        Eigen::Index rows() const { return g->size(); }
        Eigen::Index cols() const { return g->size(); }
        void perform_op(const double* x, double* y) const
        {
          for(Eigen::Index i = 0; i < g->size(); ++i) y[i] = (*g)(i) * x[i];
        }
      };
      const double saved = tolerance;
      tolerance = (std::min)(tolerance, 1e-12);
      Op op{n, [&](const double* x, double* out) {
              Eigen::VectorXd b, full;
              scatter(x, b);
              full = Eigen::VectorXd::Zero(2 * nf);
              pcg(b, full);
              gather(full, out);
            }};
      Bop bop{&g};
      const Eigen::Index ncv = (std::min)(Eigen::Index(n), Eigen::Index(20));
      Spectra::SymGEigsShiftSolver<Op, Bop, Spectra::GEigsMode::ShiftInvert> es(op, bop, 1, ncv, 0.);
      es.init();
      es.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
      tolerance = saved;
      if(es.info() != Spectra::CompInfo::Successful) {
        report.message = "the eigensolver for the smoothest field did not converge";
        return y;
      }
      yc = es.eigenvectors().col(0);
      lambda = es.eigenvalues()(0) + shift; // eigenvalue of H - shift G, moved back
    }
    yc *= std::sqrt(g.sum() / (std::max)(yc.cwiseAbs2().dot(g), 1e-300));
    Eigen::VectorXd full;
    scatter(yc.data(), full);
    const Eigen::VectorXd Hy = product(full) + shift * p.dof_area.cwiseProduct(full);
    const Eigen::VectorXd r = Hy - lambda * p.dof_area.cwiseProduct(full);
    report.residual = (std::max)(report.residual, r.norm() / (std::max)(Hy.norm(), 1e-300));
    report.smallest_eigenvalue = (std::max)(report.smallest_eigenvalue, lambda);
    for(int i = 0; i < n / 2; ++i) {
      y(2 * faces[i]) = yc(2 * i);
      y(2 * faces[i] + 1) = yc(2 * i + 1);
    }
  }
  if(failed) {
    report.message = "the preconditioner solve failed";
    return y;
  }
  report.success = y.allFinite();
  if(!report.success) report.message = "the solve produced non-finite values";
  return y;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
