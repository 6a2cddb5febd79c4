// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_LAPLACE_BELTRAMI_BASIS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_LAPLACE_BELTRAMI_BASIS_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Spectra_eigen_solver_traits.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The cotan Laplacian \f$ L \f$ (positive semi-definite: \f$ f^T L f = \int |\nabla f|^2 \f$
/// for piecewise linear f). Cotangents are clamped to [-1e3, 1e3] so that degenerate
/// triangles cannot produce infinite weights.
///
/// \param m the mesh (`Cross_field_shape::mesh()`, unit total area)
/// \return the \f$ |V| \times |V| \f$ symmetric matrix
inline Sparse_matrix cotan_laplacian(const Triangle_mesh_arrays& m)
{
  std::vector<Eigen::Triplet<double> > t;
  t.reserve(12 * m.number_of_faces());
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int a = m.faces[f][(i + 1) % 3], b = m.faces[f][(i + 2) % 3];
      const Eigen::Vector3d u = m.points[a] - m.corner(f, i), v = m.points[b] - m.corner(f, i);
      const double s = u.cross(v).norm();
      double c = s > 0. ? u.dot(v) / s : 1e3;
      c = std::max(-1e3, std::min(1e3, c));
      const double w = 0.5 * c;
      t.emplace_back(a, b, -w);
      t.emplace_back(b, a, -w);
      t.emplace_back(a, a, w);
      t.emplace_back(b, b, w);
    }
  Sparse_matrix L(m.number_of_vertices(), m.number_of_vertices());
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The lumped (barycentric) vertex mass: a third of the area of every incident face, on
/// the mesh scaled to unit area. The package uses the lumped mass everywhere.
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \return one mass per vertex, summing to 1
inline Eigen::VectorXd lumped_vertex_mass(const Triangle_mesh_arrays& m)
{
  Eigen::VectorXd M = Eigen::VectorXd::Zero(m.number_of_vertices());
  for(int f = 0; f < m.number_of_faces(); ++f) {
    const double a = 0.5 * m.edge(f, 0).cross(-m.edge(f, 2)).norm();
    for(int i = 0; i < 3; ++i) M(m.faces[f][i]) += a / 3.;
  }
  return M;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The first k Laplace-Beltrami eigenpairs \f$ L \phi = \lambda M \phi \f$, M-orthonormal
/// (\f$ B^T M B = I \f$), eigenvalues ascending, on the mesh scaled to unit area.
class Laplace_beltrami_basis
{
public:
  Laplace_beltrami_basis() = default;

  /// Computes the basis. Throws `std::runtime_error` if the eigensolver fails and
  /// `Invalid_input` if k is not in [1, |V|-1].
  ///
  /// \tparam EigenSolverTraits a model of `SparseGeneralizedEigenSolverTraits`
  /// \param m the mesh (`Cross_field_shape::mesh()`)
  /// \param k the number of eigenpairs, the constant functions included (one per connected component)
  /// \param solver the eigensolver
  template <class EigenSolverTraits = Spectra_eigen_solver_traits<> >
  Laplace_beltrami_basis(const Triangle_mesh_arrays& m, int k,
                         EigenSolverTraits solver = EigenSolverTraits())
  {
    const int n = m.number_of_vertices();
    if(k < 1 || k > n - 1)
      throw Invalid_input("the number of eigenfunctions must lie in [1, " +
                          std::to_string(n - 1) + "]");
    m_mass = lumped_vertex_mass(m);
    const Sparse_matrix L = cotan_laplacian(m);
    Sparse_matrix M(n, n);
    std::vector<Eigen::Triplet<double> > t;
    for(int v = 0; v < n; ++v) t.emplace_back(v, v, (std::max)(m_mass(v), 1e-14));
    M.setFromTriplets(t.begin(), t.end());
    // The shift sits below 0 by a small fraction of the typical first eigenvalue (about 10
    // on a unit-area surface), so L - shift M is positive definite and well conditioned.
    if(!solver.smallest_eigenpairs(L, M, k, -1e-3, m_values, m_vectors))
      throw std::runtime_error("the Laplace-Beltrami eigensolver did not converge");
  }

  /// A basis given by its eigenvalues, eigenfunctions (|V| x k) and the mass they are
  /// orthonormal for (e.g. read from a file). Throws `Invalid_input` if the sizes
  /// do not agree.
  ///
  /// \param values the k eigenvalues, ascending
  /// \param vectors the eigenfunctions, one per column
  /// \param mass the vertex mass they are orthonormal for (`lumped_vertex_mass()`)
  Laplace_beltrami_basis(Eigen::VectorXd values, Eigen::MatrixXd vectors, Eigen::VectorXd mass)
      : m_values(std::move(values)), m_vectors(std::move(vectors)), m_mass(std::move(mass))
  {
    if(m_vectors.cols() != m_values.size() || m_vectors.rows() != m_mass.size())
      throw Invalid_input("the eigenvalues, eigenfunctions and mass of a basis do not agree in size");
  }

  /// The first k eigenpairs of this basis.
  Laplace_beltrami_basis first(int k) const
  {
    if(k < 0 || k > size()) throw Invalid_input("the basis has only " + std::to_string(size()) + " functions");
    return Laplace_beltrami_basis(m_values.head(k), m_vectors.leftCols(k), m_mass);
  }

  /// the number k of eigenpairs
  int size() const { return static_cast<int>(m_values.size()); }
  /// eigenvalues, ascending
  const Eigen::VectorXd& eigenvalues() const { return m_values; }
  /// |V| x k, column i is the i-th eigenfunction
  const Eigen::MatrixXd& eigenfunctions() const { return m_vectors; }
  /// the lumped mass the basis is orthonormal for
  const Eigen::VectorXd& mass() const { return m_mass; }

private:
  Eigen::VectorXd m_values;
  Eigen::MatrixXd m_vectors;
  Eigen::VectorXd m_mass;
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
