// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_FUNCTIONAL_MAP_H
#define CGAL_CONSISTENT_CROSS_FIELDS_FUNCTIONAL_MAP_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Laplace_beltrami_basis.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>

#include <CGAL/Epick_d.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Search_traits_d.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <iomanip>
#include <istream>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A functional map in reduced bases (SPEC 3): \f$ C \in \mathbb{R}^{k_t \times k_s} \f$ takes
/// the coefficients of a function on the source in `source_basis` to the coefficients of
/// its image on the target in `target_basis`. The map of functions is the pull-back through
/// a pointwise map from the target to the source: \f$ C_{12} \f$ (source \f$ M_1 \f$, target
/// \f$ M_2 \f$) comes from \f$ \phi_{21} : M_2 \to M_1 \f$.
struct Functional_map
{
  /// the \f$ k_t \times k_s \f$ matrix: column j holds the target coefficients of the image
  /// of the j-th source eigenfunction
  Eigen::MatrixXd C;
  /// the basis of the source: its first \f$ k_s \f$ eigenfunctions are those of C (it may hold more)
  std::shared_ptr<const Laplace_beltrami_basis> source_basis;
  /// the basis of the target: its first \f$ k_t \f$ eigenfunctions are those of C (it may hold more)
  std::shared_ptr<const Laplace_beltrami_basis> target_basis;

  /// \f$ k_s \f$, the number of source basis functions used (the columns of C)
  int source_size() const { return static_cast<int>(C.cols()); }
  /// \f$ k_t \f$, the number of target basis functions used (the rows of C)
  int target_size() const { return static_cast<int>(C.rows()); }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The reduced functional map of a pull-back matrix \f$ C_{full} \f$ (\f$ |V_t| \times |V_s| \f$,
/// see `pull_back_matrix()`): \f$ C = B_t^+ C_{full} B_s \f$ with \f$ B^+ = B^T M \f$.
///
/// \param full the pull-back matrix, taking functions on the source to functions on the target
/// \param source_basis the basis of the source (\f$ k_s \f$ = its size)
/// \param target_basis the basis of the target (\f$ k_t \f$ = its size)
/// \return the \f$ k_t \times k_s \f$ functional map, which shares the two bases
/// \throws Invalid_input if the sizes of `full` and of the bases do not agree
inline Functional_map reduced_functional_map(const Sparse_matrix& full,
                                             std::shared_ptr<const Laplace_beltrami_basis> source_basis,
                                             std::shared_ptr<const Laplace_beltrami_basis> target_basis)
{
  if(full.cols() != source_basis->eigenfunctions().rows() || full.rows() != target_basis->eigenfunctions().rows())
    throw Invalid_input("the pull-back matrix does not fit the bases");
  Functional_map fm;
  const Eigen::MatrixXd CB = full * source_basis->eigenfunctions();
  fm.C = target_basis->eigenfunctions().transpose() * (target_basis->mass().asDiagonal() * CB);
  fm.source_basis = std::move(source_basis);
  fm.target_basis = std::move(target_basis);
  return fm;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The functional map of the other direction when only one is known: the pseudo-inverse
/// \f$ C^+ \f$ (for an area-preserving map between orthonormal bases C is orthogonal and this
/// is \f$ C^T \f$, the inverse map; otherwise it is the least-squares inverse).
///
/// \param fm the known direction
/// \return the map from the target of `fm` to its source (\f$ k_s \times k_t \f$), with the
/// bases of `fm` swapped
inline Functional_map inverse_functional_map(const Functional_map& fm)
{
  Functional_map inv;
  inv.C = fm.C.completeOrthogonalDecomposition().pseudoInverse();
  inv.source_basis = fm.target_basis;
  inv.target_basis = fm.source_basis;
  return inv;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Converts a functional map back to a pointwise map, for diagnostics: every target vertex
/// q goes to the source vertex p nearest in the spectral embedding,
/// \f$ \arg\min_p \| B_t(q,:)\, C - B_s(p,:) \| \f$ (the pull-back of a function
/// \f$ B_s a \f$ is \f$ B_t C a \f$, so \f$ B_t(q,:) C = B_s(\phi(q),:) \f$ for an exact map).
/// The result maps the target's vertices into the source (vertex to vertex).
///
/// \param fm a functional map with its bases
/// \return the pointwise map from the target of `fm` to its source (CGAL's
/// `Orthogonal_k_neighbor_search` in dimension \f$ k_s \f$)
inline Pointwise_map pointwise_map_from_functional_map(const Functional_map& fm)
{
  typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> Kd;
  typedef Kd::Point_d Point_d;
  typedef CGAL::Search_traits_d<Kd> Traits_base;
  typedef CGAL::Pointer_property_map<Point_d>::type Point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Traits_base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef Search::Tree Tree;
  typedef Search::Distance Distance;

  const Eigen::MatrixXd& Bs = fm.source_basis->eigenfunctions();
  const Eigen::MatrixXd& Bt = fm.target_basis->eigenfunctions();
  const int ks = fm.source_size(), kt = fm.target_size();
  std::vector<Point_d> points;
  points.reserve(Bs.rows());
  std::vector<double> x(ks);
  for(Eigen::Index p = 0; p < Bs.rows(); ++p) {
    for(int j = 0; j < ks; ++j) x[j] = Bs(p, j);
    points.emplace_back(ks, x.begin(), x.end());
  }
  Point_map pm = CGAL::make_property_map(points);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
            Tree::Splitter(), Traits(pm));
  Distance distance(pm);
  Pointwise_map phi;
  phi.number_of_target_vertices = static_cast<int>(Bs.rows());
  phi.images.resize(Bt.rows());
  const Eigen::MatrixXd E = Bt.leftCols(kt) * fm.C; // |V_t| x k_s
  for(Eigen::Index q = 0; q < Bt.rows(); ++q) {
    for(int j = 0; j < ks; ++j) x[j] = E(q, j);
    Search search(tree, Point_d(ks, x.begin(), x.end()), 1, 0., true, distance);
    phi.images[q] = Surface_point::at_vertex(static_cast<int>(search.begin()->first));
  }
  return phi;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
