// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_FUNCTIONAL_MAP_H
#define CGAL_CONSISTENT_CROSS_FIELDS_FUNCTIONAL_MAP_H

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
/// \throws std::invalid_argument if the sizes of `full` and of the bases do not agree
inline Functional_map reduced_functional_map(const Sparse_matrix& full,
                                             std::shared_ptr<const Laplace_beltrami_basis> source_basis,
                                             std::shared_ptr<const Laplace_beltrami_basis> target_basis)
{
  if(full.cols() != source_basis->eigenfunctions().rows() || full.rows() != target_basis->eigenfunctions().rows())
    throw std::invalid_argument("the pull-back matrix does not fit the bases");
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

namespace internal {

inline void write_basis(std::ostream& out, const Laplace_beltrami_basis& b)
{
  for(int j = 0; j < b.size(); ++j) out << (j ? " " : "") << b.eigenvalues()(j);
  out << '\n';
  const Eigen::MatrixXd& B = b.eigenfunctions();
  for(Eigen::Index v = 0; v < B.rows(); ++v) {
    for(Eigen::Index j = 0; j < B.cols(); ++j) out << (j ? " " : "") << B(v, j);
    out << '\n';
  }
}

// reads one line of exactly n finite numbers; false with a message naming the line
inline bool read_numbers(std::istream& in, int n, int& line, double* x, std::string& error)
{
  std::string s;
  ++line;
  if(!std::getline(in, s)) {
    error = "line " + std::to_string(line) + ": unexpected end of file (" + std::to_string(n) + " numbers expected)";
    return false;
  }
  std::istringstream is(s);
  for(int j = 0; j < n; ++j)
    if(!(is >> x[j]) || !std::isfinite(x[j])) {
      error = "line " + std::to_string(line) + ": " + std::to_string(n) + " finite numbers expected";
      return false;
    }
  std::string rest;
  if(is >> rest) {
    error = "line " + std::to_string(line) + ": more than " + std::to_string(n) + " numbers";
    return false;
  }
  return true;
}

inline bool read_basis(std::istream& in, int nv, int k, const Eigen::VectorXd& mass, int& line,
                       std::shared_ptr<const Laplace_beltrami_basis>& basis, std::string& error)
{
  Eigen::VectorXd values(k);
  Eigen::MatrixXd B(nv, k);
  if(!read_numbers(in, k, line, values.data(), error)) return false;
  std::vector<double> row(k);
  for(int v = 0; v < nv; ++v) {
    if(!read_numbers(in, k, line, row.data(), error)) return false;
    for(int j = 0; j < k; ++j) B(v, j) = row[j];
  }
  // the basis must be orthonormal for the mass of the mesh it is read with
  const Eigen::MatrixXd G = B.transpose() * mass.asDiagonal() * B;
  const double dev = (G - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff();
  if(!(dev < 1e-3)) {
    error = "line " + std::to_string(line) + ": the basis is not orthonormal for the mass of this mesh (deviation " +
            std::to_string(dev) + "): it belongs to another mesh";
    return false;
  }
  basis = std::make_shared<const Laplace_beltrami_basis>(values, B, mass);
  return true;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Writes a functional map with the bases it refers to, as text:
///
///     functional_map <|V_s|> <k_s> <|V_t|> <k_t>
///     k_t lines of k_s numbers: the rows of C
///     1 line of k_s numbers: the source eigenvalues
///     |V_s| lines of k_s numbers: the source eigenfunctions, one vertex per line
///     1 line of k_t numbers: the target eigenvalues
///     |V_t| lines of k_t numbers: the target eigenfunctions, one vertex per line
///
/// Vertices are in the order of the mesh files; the eigenfunctions are orthonormal for the
/// lumped mass of the meshes scaled to unit area (`lumped_vertex_mass()`), which is how
/// `read_functional_map()` checks that a basis belongs to a mesh. C maps source
/// coefficients to target coefficients (the pull-back through a map from the target to
/// the source: a file for `--map12` holds \f$ C_{21} \f$, source \f$ M_2 \f$, target \f$ M_1 \f$).
///
/// \param out the stream to write to (17 significant digits)
/// \param fm the functional map; its bases are written up to its sizes \f$ k_s, k_t \f$
inline void write_functional_map(std::ostream& out, const Functional_map& fm)
{
  const Laplace_beltrami_basis& bs = *fm.source_basis;
  const Laplace_beltrami_basis& bt = *fm.target_basis;
  out << std::setprecision(17);
  out << "functional_map " << bs.eigenfunctions().rows() << ' ' << fm.source_size() << ' '
      << bt.eigenfunctions().rows() << ' ' << fm.target_size() << '\n';
  for(int i = 0; i < fm.target_size(); ++i) {
    for(int j = 0; j < fm.source_size(); ++j) out << (j ? " " : "") << fm.C(i, j);
    out << '\n';
  }
  internal::write_basis(out, bs.first(fm.source_size()));
  internal::write_basis(out, bt.first(fm.target_size()));
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Reads what `write_functional_map()` writes, for a source mesh and a target mesh of the
/// given lumped masses. Returns false with `error` naming the line on a malformed file, on
/// vertex counts that do not match the meshes, or on a basis that is not orthonormal for
/// its mesh.
///
/// \param in the stream to read
/// \param source_mass the lumped vertex mass of the source mesh (`Cross_field_shape::vertex_mass()`)
/// \param target_mass the lumped vertex mass of the target mesh
/// \param fm receives the map and its two bases
/// \param error receives the reason of a failure, with the line number
/// \return true on success
inline bool read_functional_map(std::istream& in, const Eigen::VectorXd& source_mass, const Eigen::VectorXd& target_mass,
                                Functional_map& fm, std::string& error)
{
  std::string s;
  int line = 1;
  if(!std::getline(in, s)) {
    error = "line 1: empty file";
    return false;
  }
  std::istringstream is(s);
  std::string word;
  long long nvs = 0, ks = 0, nvt = 0, kt = 0;
  if(!(is >> word >> nvs >> ks >> nvt >> kt) || word != "functional_map") {
    error = "line 1: 'functional_map <source vertices> <source basis size> <target vertices> <target basis size>' expected";
    return false;
  }
  if(nvs != source_mass.size() || nvt != target_mass.size()) {
    error = "line 1: the map is between meshes of " + std::to_string(nvs) + " and " + std::to_string(nvt) +
            " vertices, the meshes have " + std::to_string(source_mass.size()) + " and " +
            std::to_string(target_mass.size());
    return false;
  }
  if(ks < 1 || kt < 1 || ks >= nvs || kt >= nvt) {
    error = "line 1: basis sizes must lie in [1, vertices - 1]";
    return false;
  }
  fm.C.resize(kt, ks);
  std::vector<double> row(ks);
  for(int i = 0; i < kt; ++i) {
    if(!internal::read_numbers(in, int(ks), line, row.data(), error)) return false;
    for(int j = 0; j < ks; ++j) fm.C(i, j) = row[j];
  }
  if(!internal::read_basis(in, int(nvs), int(ks), source_mass, line, fm.source_basis, error)) return false;
  if(!internal::read_basis(in, int(nvt), int(kt), target_mass, line, fm.target_basis, error)) return false;
  return true;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
