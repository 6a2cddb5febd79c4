/*!
\ingroup PkgConsistentCrossFieldsConcepts

The concept SparseGeneralizedEigenSolverTraits computes the smallest eigenpairs of a sparse
generalized symmetric eigenproblem \f$ A x = \lambda B x \f$, with A symmetric positive
semi-definite and B symmetric positive definite.

\cgalConcept

\cgal has no concept for sparse eigensolvers (`SparseLinearAlgebraWithFactorTraits_d` covers
linear systems only); this one is written in the same style. The package uses it for the
Laplace-Beltrami eigenfunctions (CGAL::Consistent_cross_fields::Laplace_beltrami_basis).

\cgalHasModel CGAL::Consistent_cross_fields::Spectra_eigen_solver_traits
*/
class SparseGeneralizedEigenSolverTraits
{
public:
  /// Computes the `k` smallest eigenpairs of \f$ A x = \lambda B x \f$: the eigenvalues in
  /// ascending order in `values`, the B-orthonormal eigenvectors in the columns of `vectors`.
  /// `shift` lies below the smallest eigenvalue (\f$ A - \mathrm{shift}\, B \f$ is positive
  /// definite). Returns `false` if the computation failed or did not converge.
  bool smallest_eigenpairs(const CGAL::Consistent_cross_fields::Sparse_matrix& A,
                           const CGAL::Consistent_cross_fields::Sparse_matrix& B, int k, double shift,
                           Eigen::VectorXd& values, Eigen::MatrixXd& vectors);
};
