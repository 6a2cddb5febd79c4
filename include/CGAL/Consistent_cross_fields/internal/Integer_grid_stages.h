// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stages of `integer_grid_parametrization()` that solve the system of
// Integer_grid_system.h: greedy rounding (4), degenerate faces and local stiffening (5),
// untangling (6) and the exact values (7).

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_GRID_STAGES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_GRID_STAGES_H

#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>
#include <CGAL/Consistent_cross_fields/internal/Boundary_ears.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_grid_system.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_last_cholesky.h>
#include <CGAL/Consistent_cross_fields/internal/Parametrization_untangler.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

// ------------------------------------------------------------------------------------------
// 4. greedy rounding

/// What the greedy rounding did.
struct Greedy_rounding_report
{
  int steps = 0;                     ///< solves with the factorization (1, or 2 with integers)
  double max_rounding_distance = 0.; ///< how far the rounded unknowns moved, at most
};

/// Minimizes \f$ \frac12 y^T K y - \text{rhs}^T y \f$ with the unknowns `integers` rounded
/// greedily, one at a time, on the inverse C of K restricted to them: the unknown closest
/// to an integer is fixed there, which moves the others by \f$ (v - y_j) C_{:,j} / C_{jj} \f$
/// and conditions C on it, \f$ C \leftarrow C - C_{:,j} C_{j,:} / C_{jj} \f$. One
/// factorization in all: with CHOLMOD (`EigenSolver` its supernodal LLT) the integer unknowns
/// are ordered last and C is the inverse of the trailing block of the factor; otherwise C
/// is solved for 64 columns at a time, `progress` told of the fraction done (up to 1/2).
/// At the end the continuous unknowns are the minimizer with the integers fixed, through
/// their multipliers. The integers are returned exactly integral (the conditioning leaves
/// residues of the order of \f$ 10^{-16} \f$ at the unknowns fixed before; they are
/// overwritten with the values chosen). Throws `std::runtime_error` if the
/// factorization or the solve fails.
template <class EigenSolver>
Eigen::VectorXd greedy_rounding(const Sparse_matrix& K, const Eigen::VectorXd& rhs, const std::vector<int>& integers,
                                Greedy_rounding_report& report,
                                const std::function<void(double)>& progress = std::function<void(double)>())
{
  const int nfree = static_cast<int>(K.cols());
  const int ni = static_cast<int>(integers.size());
  report = Greedy_rounding_report();
  Eigen::VectorXd y;
  Eigen::MatrixXd C(ni, ni);
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> solve_K;
  EigenSolver solver;
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
  // with CHOLMOD, the integer unknowns are ordered last and C is the inverse of the
  // trailing block of the factor, L22 L22^T (the Schur complement): no solve per column
  Integer_last_cholesky schur;
  const bool use_schur = std::is_same<EigenSolver, Eigen::CholmodSupernodalLLT<Sparse_matrix> >::value && ni > 0 &&
                         schur.factor(K, integers);
#else
  const bool use_schur = false;
#endif
  if(use_schur) {
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
    solve_K = [&schur](const Eigen::VectorXd& b) { return schur.solve(b); };
    C = schur.inverse_on_last();
#endif
  } else {
    solver.compute(K);
    if(solver.info() != Eigen::Success) throw std::runtime_error("the factorization of the parametrization system failed");
    solve_K = [&solver](const Eigen::VectorXd& b) { return Eigen::VectorXd(solver.solve(b)); };
    const int chunk = 64;
    for(int c0 = 0; c0 < ni; c0 += chunk) {
      const int c = (std::min)(chunk, ni - c0);
      Eigen::MatrixXd E = Eigen::MatrixXd::Zero(nfree, c);
      for(int k = 0; k < c; ++k) E(integers[c0 + k], k) = 1.;
      const Eigen::MatrixXd X = solver.solve(E);
      for(int k = 0; k < c; ++k)
        for(int a = 0; a < ni; ++a) C(a, c0 + k) = X(integers[a], k);
      if(progress) progress(0.5 * double(c0 + c) / ni);
    }
  }
  y = solve_K(rhs);
  if(!y.allFinite()) throw std::runtime_error("the parametrization solve failed");
  ++report.steps;
  if(ni == 0) return y;
  const Eigen::MatrixXd M0 = C;
  Eigen::VectorXd yi(ni), y0i(ni);
  for(int a = 0; a < ni; ++a) y0i(a) = yi(a) = y(integers[a]);
  std::vector<char> done(ni, 0);
  std::vector<double> rounded(ni, 0.);
  for(int step = 0; step < ni; ++step) {
    int best = -1;
    double best_distance = 2.;
    for(int a = 0; a < ni; ++a)
      if(!done[a]) {
        const double dist = std::abs(yi(a) - std::nearbyint(yi(a)));
        if(dist < best_distance) {
          best_distance = dist;
          best = a;
        }
      }
    const double v = std::nearbyint(yi(best));
    report.max_rounding_distance = (std::max)(report.max_rounding_distance, best_distance);
    done[best] = 1;
    rounded[best] = v;
    const double cjj = C(best, best);
    if(cjj > 1e-14 * (1. + C.diagonal().cwiseAbs().maxCoeff())) {
      const Eigen::VectorXd cj = C.col(best);
      yi += ((v - yi(best)) / cjj) * cj;
      C.noalias() -= (cj / cjj) * cj.transpose();
    }
    yi(best) = v;
  }
  // the conditioning leaves residues of the order of 1e-16 at the unknowns fixed before
  for(int a = 0; a < ni; ++a) yi(a) = rounded[a];
  // the multipliers of the fixed unknowns, then the minimizer: K y = rhs + E lambda
  const Eigen::VectorXd lambda = M0.ldlt().solve(yi - y0i);
  Eigen::VectorXd r2 = rhs;
  for(int a = 0; a < ni; ++a) r2(integers[a]) += lambda(a);
  y = solve_K(r2);
  for(int a = 0; a < ni; ++a) y(integers[a]) = yi(a);
  ++report.steps;
  return y;
}

// ------------------------------------------------------------------------------------------
// 5. degenerate faces and local stiffening

/// The parameters of the three corners of f in the variables x (`wedge` per corner 3f+i).
inline std::array<std::array<double, 2>, 3> corner_parameters(const std::vector<int>& wedge, const Eigen::VectorXd& x,
                                                              int f)
{
  std::array<std::array<double, 2>, 3> uv;
  for(int i = 0; i < 3; ++i) {
    const int w = wedge[3 * f + i];
    uv[i] = {x(2 * w), x(2 * w + 1)};
  }
  return uv;
}

/// Twice the signed area of the triangle uv.
inline double doubled_area(const std::array<std::array<double, 2>, 3>& uv)
{
  return (uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[1][1] - uv[0][1]) * (uv[2][0] - uv[0][0]);
}

/// The coordinates (variable \f$ 2w + a \f$ of wedge w, a = 0 for u, 1 for v) whose values
/// depend on the integer free unknowns alone (independent of y).
inline std::vector<char> pinned_coordinates(const Grid_constraints& c, int number_of_wedges)
{
  std::vector<char> pinned(2 * number_of_wedges, 1);
  for(int r = 0; r < 2 * number_of_wedges; ++r)
    for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(c.Nr, r); it; ++it)
      if(!c.is_integer[it.col()]) pinned[r] = 0;
  return pinned;
}

/// Whether face f is degenerate in x (see `degenerate_faces()`), `pinned` from
/// `pinned_coordinates()`.
inline bool face_is_degenerate(const std::vector<int>& wedge, const std::vector<char>& pinned, const Eigen::VectorXd& x,
                               int f)
{
  auto same = [&](int a, int b, int coordinate) {
    const int ra = 2 * a + coordinate, rb = 2 * b + coordinate;
    return pinned[ra] && pinned[rb] && std::abs(x(ra) - x(rb)) < 1e-6;
  };
  const std::array<int, 3> w = {{wedge[3 * f], wedge[3 * f + 1], wedge[3 * f + 2]}};
  for(int i = 0; i < 3; ++i) {
    const int a = w[i], b = w[(i + 1) % 3];
    if(same(a, b, 0) && same(a, b, 1)) return true; // two corners on one point
  }
  for(int coordinate = 0; coordinate < 2; ++coordinate) // three corners on one line
    if(same(w[0], w[1], coordinate) && same(w[1], w[2], coordinate)) return true;
  return false;
}

/// The faces whose parameter area is zero whatever the continuous unknowns do: two corners
/// on one point (within \f$ 10^{-6} \f$ in both coordinates), or the three corners on one
/// line of constant u or v (within \f$ 10^{-6} \f$), where the coordinates in question
/// depend on the integer free unknowns alone. The first are a degenerate region of the map,
/// not a fold (two singularities rounded onto one grid point), collapsed before the
/// extraction; the second are ears (faces with two boundary edges) whose boundary lines are
/// one line, laid flat on it (see `is_flat_boundary_ear()`; elsewhere they count as folds in
/// the final map). The stiffening and the untangling leave them alone. `wedge` per corner
/// 3f+i, x the variables \f$ N y + d \f$ of `c`.
inline std::vector<char> degenerate_faces(const std::vector<int>& wedge, int number_of_wedges,
                                          const Grid_constraints& c, const Eigen::VectorXd& x)
{
  const int nf = static_cast<int>(wedge.size()) / 3;
  const std::vector<char> pinned = pinned_coordinates(c, number_of_wedges);
  std::vector<char> degenerate(nf, 0);
  for(int f = 0; f < nf; ++f) degenerate[f] = face_is_degenerate(wedge, pinned, x, f);
  return degenerate;
}

/// A region of the local re-solves: the continuous free unknowns that move, and the faces
/// whose energy they change.
struct Grid_region
{
  std::vector<int> unknowns;    ///< the free unknowns that move, in the order found
  std::vector<int> local_index; ///< per free unknown: its index in `unknowns`, or -1
  std::vector<char> support;    ///< per face: a face around a vertex that one of them moves
};

/// The factor of the rings of the local re-solves (`Grid_regions::region()`) on the mesh `m`
/// for quads of edge length `h` (on the unit-area mesh): the counts of rings of the stages
/// below hold where the mean edge of the triangles is at least a quarter of h; on a finer
/// triangulation of the same surface a ring is narrower, and the rings are multiplied by
/// h / (4 mean edge) (rounded after the multiplication), so that a region covers the same
/// part of the surface, in edge lengths of the quads, whatever the resolution of the input.
/// At least 1, at most 64.
inline double ring_scale(const Triangle_mesh_arrays& m, double h)
{
  double sum = 0.;
  long long edges = 0;
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      sum += m.edge(f, i).norm();
      ++edges;
    }
  const double mean = edges > 0 ? sum / double(edges) : 0.;
  if(!(mean > 0.) || !(h > 0.) || !std::isfinite(h / mean)) return 1.;
  return (std::max)(1., (std::min)(64., h / (4. * mean)));
}

/// Builds the regions of the local re-solves on a cut mesh and its constraints (which it
/// refers to); their rings are multiplied by `ring_factor` (`ring_scale()`) and rounded.
class Grid_regions
{
public:
  Grid_regions(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Grid_unknowns& u, const Grid_constraints& c,
               double ring_factor = 1.)
      : m_m(m), m_cm(cm), m_u(u), m_c(c), m_vertex_faces(m.number_of_vertices()), m_ring_factor((std::max)(1., ring_factor))
  {
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i) m_vertex_faces[m.faces[f][i]].push_back(f);
  }

  /// per vertex: the faces around it
  const std::vector<std::vector<int> >& vertex_faces() const { return m_vertex_faces; }

  /// `rings` rings times the factor of the rings (`ring_scale()`), rounded
  int scaled_rings(int rings) const { return static_cast<int>(std::lround(rings * m_ring_factor)); }

  /// The continuous free unknowns of the wedges of the faces within `rings` rings (through
  /// vertices, `scaled_rings()` of them) of the `marked` faces, and the faces around every vertex
  /// that one of them moves (through any row of N, a seam moves the copies on both sides).
  Grid_region region(const std::vector<char>& marked, int rings) const
  {
    const int nf = m_m.number_of_faces();
    const int nfree = m_c.number_of_free_unknowns();
    std::vector<char> in(marked);
    // ring by ring from the faces added last (the same faces as growing the whole set)
    std::vector<int> front;
    for(int f = 0; f < nf; ++f)
      if(in[f]) front.push_back(f);
    for(int r = 0, n = scaled_rings(rings); r < n && !front.empty(); ++r) {
      std::vector<int> next;
      for(int f : front)
        for(int i = 0; i < 3; ++i)
          for(int g : m_vertex_faces[m_m.faces[f][i]])
            if(!in[g]) {
              in[g] = 1;
              next.push_back(g);
            }
      front.swap(next);
    }
    Grid_region region;
    region.local_index.assign(nfree, -1);
    for(int f = 0; f < nf; ++f) {
      if(!in[f]) continue;
      for(int i = 0; i < 3; ++i) {
        const int w = m_cm.wedge[3 * f + i];
        for(int a = 0; a < 2; ++a)
          for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m_c.Nr, 2 * w + a); it; ++it)
            if(!m_c.is_integer[it.col()] && region.local_index[it.col()] < 0) {
              region.local_index[it.col()] = static_cast<int>(region.unknowns.size());
              region.unknowns.push_back(static_cast<int>(it.col()));
            }
      }
    }
    region.support.assign(nf, 0);
    for(int j : region.unknowns)
      for(Sparse_matrix::InnerIterator it(m_c.N, j); it; ++it)
        if(it.row() < 2 * m_u.number_of_wedges)
          for(int g : m_vertex_faces[m_u.wedge_vertex[it.row() / 2]]) region.support[g] = 1;
    return region;
  }

  /// The connected components of the `marked` faces, two faces being connected when they
  /// share a vertex.
  std::vector<std::vector<int> > clusters(const std::vector<char>& marked) const
  {
    const int nf = m_m.number_of_faces();
    std::vector<char> seen(nf, 0);
    std::vector<std::vector<int> > result;
    for(int s = 0; s < nf; ++s) {
      if(!marked[s] || seen[s]) continue;
      seen[s] = 1;
      std::vector<int> cluster(1, s);
      for(std::size_t k = 0; k < cluster.size(); ++k)
        for(int i = 0; i < 3; ++i)
          for(int g : m_vertex_faces[m_m.faces[cluster[k]][i]])
            if(marked[g] && !seen[g]) {
              seen[g] = 1;
              cluster.push_back(g);
            }
      result.push_back(std::move(cluster));
    }
    return result;
  }

private:
  const Triangle_mesh_arrays& m_m;
  const Cut_mesh& m_cm;
  const Grid_unknowns& m_u;
  const Grid_constraints& m_c;
  std::vector<std::vector<int> > m_vertex_faces;
  double m_ring_factor;
};

/// The local re-solve of region r for the (weighted) energy, every other unknown of y held:
/// an exact block Gauss-Seidel step, the rows of the region assembled from its whole
/// support. The region's block is factorized once; `solve()` then re-solves any y whose other
/// unknowns changed (the integers moved, say). Throws `std::runtime_error` if the
/// factorization fails.
template <class EigenSolver>
class Local_solver
{
public:
  Local_solver(const Grid_energy& energy, const Grid_constraints& c, const Grid_region& r) : m_region(r)
  {
    const std::vector<int>& local = r.unknowns;
    const std::vector<int>& map = r.local_index;
    if(local.empty()) return;
    energy.reduced_system(c.N, c.d, m_K, m_rhs, &r.support);
    std::vector<Eigen::Triplet<double> > t;
    for(int j : local)
      for(Sparse_matrix::InnerIterator it(m_K, j); it; ++it)
        if(map[it.row()] >= 0) t.emplace_back(map[it.row()], map[j], it.value());
    const int nl = static_cast<int>(local.size());
    Sparse_matrix Kl(nl, nl);
    Kl.setFromTriplets(t.begin(), t.end());
    m_solver.compute(Kl);
    if(m_solver.info() != Eigen::Success)
      throw std::runtime_error("the factorization of the stiffened parametrization system failed");
  }
  Local_solver(const Local_solver&) = delete;
  Local_solver& operator=(const Local_solver&) = delete;

  /// the unknowns of the region in y re-solved, the others held
  void solve(Eigen::VectorXd& y)
  {
    const std::vector<int>& local = m_region.unknowns;
    if(local.empty()) return;
    Eigen::VectorXd y_rest = y;
    for(int j : local) y_rest(j) = 0.;
    const Eigen::VectorXd K_rest = m_K * y_rest;
    const int nl = static_cast<int>(local.size());
    Eigen::VectorXd bl(nl);
    for(int a = 0; a < nl; ++a) bl(a) = m_rhs(local[a]) - K_rest(local[a]);
    const Eigen::VectorXd yl = m_solver.solve(bl);
    for(int a = 0; a < nl; ++a) y(local[a]) = yl(a);
  }

private:
  const Grid_region& m_region;
  Sparse_matrix m_K;
  Eigen::VectorXd m_rhs;
  EigenSolver m_solver;
};

/// Re-solves the unknowns of region r for the (weighted) energy, every other unknown of y
/// held (`Local_solver`, used once). Throws `std::runtime_error` if the factorization fails.
template <class EigenSolver>
void solve_local(const Grid_energy& energy, const Grid_constraints& c, const Grid_region& r, Eigen::VectorXd& y)
{
  Local_solver<EigenSolver> local(energy, c, r);
  local.solve(y);
}

/// Counts the folded faces of x (non-positive Jacobian or parameter area), degenerate ones
/// and faces of zero area aside, and sets their distortion,
/// \f$ 1 + |\det J| + |J|_F \f$ with J the Jacobian in the face frame times the face's
/// target edge length (0 elsewhere).
inline int fold_distortions(const Grid_energy& energy, const std::vector<int>& wedge,
                            const std::vector<char>& degenerate, const Eigen::VectorXd& x, double h,
                            std::vector<double>& distortion)
{
  const int nf = energy.number_of_faces();
  distortion.assign(nf, 0.);
  int flips = 0;
  for(int f = 0; f < nf; ++f) {
    if(energy.area(f) == 0. || degenerate[f]) continue;
    const auto uv = corner_parameters(wedge, x, f);
    const auto& grads = energy.gradients(f);
    // the Jacobian in the frame, times the target edge length: a rotation for a perfect face
    double J[2][2] = {{0., 0.}, {0., 0.}};
    for(int a = 0; a < 2; ++a)
      for(int i = 0; i < 3; ++i) {
        J[a][0] += uv[i][a] * grads[i][0] * h * energy.size(f);
        J[a][1] += uv[i][a] * grads[i][1] * h * energy.size(f);
      }
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if(det <= 0. || !(doubled_area(uv) > 0.)) {
      distortion[f] = 1. + std::abs(det) + std::sqrt(J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] +
                                                     J[1][1] * J[1][1]);
      ++flips;
    }
  }
  return flips;
}

/// MIQ's local stiffening of the free unknowns y: while faces fold over, multiply the
/// weights of the folded faces by \f$ 1 + \text{distortion} \f$ and those of their
/// neighbors by \f$ 1 + \text{distortion}/2 \f$ (the largest), and re-solve the continuous
/// unknowns within 4 rings of the folds (`solve_local()`), at most `iterations` times. y
/// becomes the round with the fewest folds (the given one included), which the function
/// returns; it stops when two rounds in a row do not reduce them. `steps` counts the
/// re-solves, `progress` is told of the rounds done (over `iterations`).
template <class EigenSolver>
int stiffen_folds(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Grid_constraints& c,
                  const Grid_regions& regions, const std::vector<char>& degenerate, double h, int iterations,
                  Grid_energy& energy, Eigen::VectorXd& y, int& steps,
                  const std::function<void(double)>& progress = std::function<void(double)>())
{
  const int nf = m.number_of_faces();
  const int rings = 4;
  Eigen::VectorXd x = c.parameters(y);
  Eigen::VectorXd best_y = y;
  int best_flips = -1, stale = 0;
  for(int it = 0; it <= iterations; ++it) {
    std::vector<double> distortion;
    const int flips = fold_distortions(energy, cm.wedge, degenerate, x, h, distortion);
    if(best_flips < 0 || flips < best_flips) {
      best_flips = flips;
      best_y = y;
      stale = 0;
    } else if(++stale >= 2) {
      break;
    }
    if(flips == 0 || it == iterations) break;
    std::vector<double> grow(nf, 0.);
    for(int f = 0; f < nf; ++f) {
      if(distortion[f] == 0.) continue;
      grow[f] = (std::max)(grow[f], distortion[f]);
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(g >= 0) grow[g] = (std::max)(grow[g], 0.5 * distortion[f]);
      }
    }
    energy.stiffen(grow);
    if(progress) progress(double(it + 1) / iterations);
    std::vector<char> folded(nf, 0);
    for(int f = 0; f < nf; ++f) folded[f] = distortion[f] > 0.;
    solve_local<EigenSolver>(energy, c, regions.region(folded, rings), y);
    x = c.parameters(y);
    ++steps;
  }
  y = best_y;
  return best_flips;
}

// ------------------------------------------------------------------------------------------
// 6. untangling

/// Whether face f has a non-positive parameter area in x, unless it is `degenerate` or of
/// zero area on the surface.
inline bool face_is_folded(const Grid_energy& energy, const std::vector<int>& wedge, bool degenerate,
                           const Eigen::VectorXd& x, int f)
{
  return energy.area(f) > 0. && !degenerate && !(doubled_area(corner_parameters(wedge, x, f)) > 0.);
}

/// Marks the faces of non-positive parameter area in x, degenerate ones and faces of zero
/// area aside; returns their number.
inline int folded_faces(const Grid_energy& energy, const std::vector<int>& wedge, const std::vector<char>& degenerate,
                        const Eigen::VectorXd& x, std::vector<char>& folded)
{
  const int nf = energy.number_of_faces();
  folded.assign(nf, 0);
  int count = 0;
  for(int f = 0; f < nf; ++f)
    if(face_is_folded(energy, wedge, degenerate[f] != 0, x, f)) count += folded[f] = 1;
  return count;
}

/// Adds the signed parameter angle of corner i of the face of parameters q to `angle`, or sets
/// `skip` if one of its edges has length 0 (the winding is then not judged).
inline void add_corner_angle(const std::array<std::array<double, 2>, 3>& q, int i, double& angle, bool& skip)
{
  if(q[i] == q[(i + 1) % 3] || q[i] == q[(i + 2) % 3]) skip = true;
  else angle += Seamless_parametrization::corner_angle(q, i);
}

/// Whether the corner angles around an interior vertex of quarter index `index` add up to
/// something other than \f$ 2\pi - k\pi/2 \f$ (more than a radian away).
inline bool winds_wrongly(double angle, int index)
{
  return std::abs(angle - (2. * M_PI - 0.5 * M_PI * index)) > 1.;
}

/// The interior vertices whose one-ring winds around them a wrong number of times: the
/// signed angles of their corners in the parameter domain add up to something other than
/// \f$ 2\pi - k\pi/2 \f$, k the index in quarters. Such a vertex has no fold around it (every
/// face can be positive) yet it is a cone of another angle (90 degrees for a -1/4 whose ring
/// covers one quadrant instead of five): a grid point of the wrong valence, which the
/// extraction cannot close into quads. Vertices with a corner edge of length 0 are skipped.
inline std::vector<int> winding_defects(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Eigen::VectorXd& x)
{
  // per vertex: the corner angles (`add_corner_angle()`), then `winds_wrongly()`
  const int nv = m.number_of_vertices();
  std::vector<double> angle(nv, 0.);
  std::vector<char> skip(nv, 0);
  for(int f = 0; f < m.number_of_faces(); ++f) {
    const auto q = corner_parameters(cm.wedge, x, f);
    for(int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      bool s = skip[v] != 0;
      add_corner_angle(q, i, angle[v], s);
      skip[v] = s;
    }
  }
  std::vector<int> out;
  for(int v = 0; v < nv; ++v)
    if(!m.vertex_on_boundary[v] && !skip[v] && winds_wrongly(angle[v], cm.index[v])) out.push_back(v);
  return out;
}

/// The defects of the map x: its folded faces (`folded_faces()`) and its winding defects
/// (`winding_defects()`). `marked` receives the folded faces and the faces around the winding
/// defects; returns the number of folded faces plus the number of winding defects.
inline int layout_defects(const Triangle_mesh_arrays& m, const Grid_energy& energy, const Cut_mesh& cm,
                          const std::vector<char>& degenerate, const Eigen::VectorXd& x, std::vector<char>& marked)
{
  const int folds = folded_faces(energy, cm.wedge, degenerate, x, marked);
  const std::vector<int> windings = winding_defects(m, cm, x);
  if(windings.empty()) return folds;
  std::vector<char> defect(m.number_of_vertices(), 0);
  for(int v : windings) defect[v] = 1;
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int v : m.faces[f])
      if(defect[v]) marked[f] = 1;
  return folds + static_cast<int>(windings.size());
}

/// One run of `Parametrization_untangler` on the unknowns of region r (the faces of its
/// support that carry energy), stopping after `patience` rounds without fewer folds.
inline void untangle_region(const Grid_energy& energy, const Cut_mesh& cm, const Grid_constraints& c, Grid_region r,
                            const std::vector<char>& degenerate, double h, int patience, Eigen::VectorXd& y)
{
  const int nf = energy.number_of_faces();
  std::vector<Untangling_face> uf;
  for(int f = 0; f < nf; ++f) {
    if(!r.support[f] || energy.area(f) == 0. || degenerate[f]) continue;
    Untangling_face u;
    u.wedge = {cm.wedge[3 * f], cm.wedge[3 * f + 1], cm.wedge[3 * f + 2]};
    u.gradient = energy.gradients(f);
    u.area = energy.area(f);
    // the combed cross times the size: the untangler measures the Jacobian against the
    // target edge length of the face
    u.cos_angle = energy.size(f) * cm.combed[f].real();
    u.sin_angle = energy.size(f) * cm.combed[f].imag();
    uf.push_back(u);
  }
  const Parametrization_untangler untangler(c.Nr, c.d, y, std::move(r.unknowns), std::move(uf), h);
  untangler.untangle(y, 200, 200, patience);
}

/// Unfolds the folded faces of the free unknowns y with `Parametrization_untangler` (a
/// barrier energy; the integers, seams and boundary lines held exactly) on the continuous
/// unknowns within 3, 6 and 12 rings of the folds, as long as the larger region reduces
/// them. Every cluster of folds (faces joined through their vertices) is untangled on its
/// own, with its own schedule of \f$ \varepsilon \f$, so that a cluster that cannot be
/// unfolded does not hold back the others; beyond `max_clusters` clusters (a map folded all
/// over, whose folds no untangling removes) they are untangled together, with less patience
/// (5 rounds without fewer folds instead of 20), which bounds the time. An untangling that leaves more folds than it was given is undone. With `within`, only
/// the clusters of the folds among those faces are untangled (the others were tried
/// before). Returns the folds left (`folded_faces()`), never more than before.
inline int untangle_folds(const Grid_energy& energy, const Cut_mesh& cm, const Grid_constraints& c,
                          const Grid_regions& regions, const std::vector<char>& degenerate, double h, Eigen::VectorXd& y,
                          std::size_t max_clusters = 32, const std::vector<char>* within = nullptr)
{
  const int nf = energy.number_of_faces();
  Eigen::VectorXd x = c.parameters(y);
  std::vector<char> folded;
  int folds = folded_faces(energy, cm.wedge, degenerate, x, folded);
  for(int rings = 3, before = folds + 1; folds > 0 && folds < before && rings <= 12; rings *= 2) {
    before = folds;
    if(within)
      for(int f = 0; f < nf; ++f) folded[f] = folded[f] && (*within)[f];
    std::vector<std::vector<int> > clusters = regions.clusters(folded);
    const bool together = clusters.size() > max_clusters;
    if(together) {
      for(std::size_t k = 1; k < clusters.size(); ++k)
        clusters.front().insert(clusters.front().end(), clusters[k].begin(), clusters[k].end());
      clusters.resize(1);
    }
    for(const std::vector<int>& cluster : clusters) {
      std::vector<char> marked(nf, 0);
      for(int f : cluster) marked[f] = 1;
      const int folds_before = folds;
      const Eigen::VectorXd y_before = y;
      untangle_region(energy, cm, c, regions.region(marked, rings), degenerate, h, together ? 5 : 20, y);
      x = c.parameters(y);
      std::vector<char> now;
      folds = folded_faces(energy, cm.wedge, degenerate, x, now);
      if(folds >= folds_before) { // no better (the faces at the rim of the region can fold)
        y = y_before;
        folds = folds_before;
      }
    }
    x = c.parameters(y);
    folds = folded_faces(energy, cm.wedge, degenerate, x, folded);
  }
  return folds;
}

// ------------------------------------------------------------------------------------------
// 7. exact values

/// What the exact values are like.
struct Exact_parametrization_report
{
  int seam_mismatches = 0;      ///< copies of a vertex whose values break an exact transition
  int flipped_triangles = 0;    ///< faces of non-positive parameter area, other than the degenerate ones
  /// faces of non-positive parameter area with two corners on one point, or ears flat on
  /// their boundary line (`is_flat_boundary_ear()`)
  int degenerate_triangles = 0;
};

/// The copies of every vertex joined across its cut edges: per wedge, (the copy in the
/// neighbor g, f, i) for every interior cut edge i of f it is an endpoint of, both sides.
inline std::vector<std::vector<std::array<int, 3> > > wedge_links(const Triangle_mesh_arrays& m, const Cut_mesh& cm)
{
  const int nf = m.number_of_faces();
  std::vector<std::vector<std::array<int, 3> > > links(cm.number_of_wedges);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || !cm.cut[f][i]) continue;
      const int j = m.neighbor_edge[f][i];
      for(const auto& [cf, cg] : {std::make_pair(3 * f + i, 3 * g + (j + 1) % 3),
                                  std::make_pair(3 * f + (i + 1) % 3, 3 * g + j)})
        links[cm.wedge[cf]].push_back({cm.wedge[cg], f, i});
    }
  return links;
}

/// The integer translation t of the cut edge i of f, \f$ x_g = R^{-k} x_f + t \f$ at corner
/// i of f, rounded from the variables x.
inline std::array<double, 2> seam_translation(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                              const Eigen::VectorXd& x, int f, int i)
{
  const int g = m.neighbor[f][i], j = m.neighbor_edge[f][i];
  const int wf = cm.wedge[3 * f + i], wg = cm.wedge[3 * g + (j + 1) % 3];
  const std::array<double, 2> xf = {x(2 * wf), x(2 * wf + 1)};
  const auto rx = Seamless_parametrization::rotate(xf, -cm.matching[f][i]);
  return std::array<double, 2>{std::nearbyint(x(2 * wg) - rx[0]), std::nearbyint(x(2 * wg + 1) - rx[1])};
}

/// The exact value of every wedge: per vertex, the first copy snapped to a multiple of
/// \f$ 2^{-b} \f$, the others reached depth first through `links` by the exact transitions
/// with the translations of `seam_translation()`.
inline std::vector<std::array<double, 2> > exact_wedge_values(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                                              const std::vector<std::vector<std::array<int, 3> > >& links,
                                                              const Eigen::VectorXd& x, int b)
{
  const int nw = cm.number_of_wedges;
  std::vector<std::array<double, 2> > value(nw);
  std::vector<char> done(nw, 0);
  for(int w0 = 0; w0 < nw; ++w0) {
    if(done[w0]) continue;
    value[w0] = {snap_to_dyadic(x(2 * w0), b), snap_to_dyadic(x(2 * w0 + 1), b)};
    done[w0] = 1;
    std::vector<int> stack(1, w0);
    while(!stack.empty()) {
      const int w = stack.back();
      stack.pop_back();
      for(const auto& [w2, f, i] : links[w]) {
        if(done[w2]) continue;
        // link (f, i) maps the copy in f to the copy in g
        const auto t = seam_translation(m, cm, x, f, i);
        const auto rx = Seamless_parametrization::rotate(value[w], -cm.matching[f][i]);
        value[w2] = {rx[0] + t[0], rx[1] + t[1]};
        done[w2] = 1;
        stack.push_back(w2);
      }
    }
  }
  return value;
}

/// The links whose transition the wedge values break, around regular and singular
/// vertices alike (0 when they are exact).
inline int count_seam_mismatches(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                 const std::vector<std::vector<std::array<int, 3> > >& links,
                                 const Eigen::VectorXd& x, const std::vector<std::array<double, 2> >& value)
{
  int mismatches = 0;
  for(int w = 0; w < cm.number_of_wedges; ++w)
    for(const auto& [w2, f, i] : links[w]) {
      const auto t = seam_translation(m, cm, x, f, i);
      const auto rx = Seamless_parametrization::rotate(value[w], -cm.matching[f][i]);
      if(value[w2][0] != rx[0] + t[0] || value[w2][1] != rx[1] + t[1]) ++mismatches;
    }
  return mismatches;
}

/// Stage 7: the `Seamless_parametrization` of the variables x, exact (`exact_wedge_values()`
/// with \f$ b = \f$ `Seamless_parametrization::fraction_bits`), with the report of its seam
/// mismatches and of its flipped and degenerate faces.
inline Seamless_parametrization exact_parametrization(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                                      const Eigen::VectorXd& x, Exact_parametrization_report& report)
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  report = Exact_parametrization_report();
  const auto links = wedge_links(m, cm);
  const auto value = exact_wedge_values(m, cm, links, x, Seamless_parametrization::fraction_bits);
  report.seam_mismatches = count_seam_mismatches(m, cm, links, x, value);

  Seamless_parametrization p;
  p.uv.resize(nf);
  p.edge_rotation.assign(nf, {{0, 0, 0}});
  p.vertex_is_singular.assign(nv, 0);
  for(int v = 0; v < nv; ++v) p.vertex_is_singular[v] = cm.index[v] != 0;
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      p.uv[f][i] = value[cm.wedge[3 * f + i]];
      if(m.neighbor[f][i] >= 0) p.edge_rotation[f][i] = ((-cm.matching[f][i]) % 4 + 4) % 4;
    }
  for(int f = 0; f < nf; ++f) {
    if(p.doubled_parameter_area(f) > 0.) continue;
    if(is_inverted_face(m, p, f)) ++report.flipped_triangles;
    else ++report.degenerate_triangles;
  }
  return p;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
