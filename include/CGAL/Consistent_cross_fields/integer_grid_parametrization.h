// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTEGER_GRID_PARAMETRIZATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTEGER_GRID_PARAMETRIZATION_H

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/internal/Combed_cross_field.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_last_cholesky.h>
#include <CGAL/Consistent_cross_fields/internal/Linear_constraint_eliminator.h>
#include <CGAL/Consistent_cross_fields/internal/Parametrization_untangler.h>

#include <CGAL/Real_timer.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <queue>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The default sparse Cholesky factorization of the parametrization systems (real,
/// symmetric positive definite): CHOLMOD's supernodal one where the package uses CHOLMOD,
/// Eigen's `SimplicialLDLT` otherwise. Any Eigen sparse solver with `compute()`, `info()`
/// and `solve()` of dense matrices (several right-hand sides at once) can replace it.
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
typedef Eigen::CholmodSupernodalLLT<Sparse_matrix> Default_parametrization_solver;
#else
typedef Eigen::SimplicialLDLT<Sparse_matrix> Default_parametrization_solver;
#endif

/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of the seamless parametrization.
struct Parametrization_options
{
  /// target edge length of the quads, in the units of the input mesh (must be positive)
  double edge_length = 0.;
  /// at most this many re-solves with the faces that fold over (and their neighbors)
  /// made stiffer (MIQ's local stiffening)
  int stiffening_iterations = 8;
  /// remove the fold-overs that the stiffening leaves with a barrier energy (the integers and
  /// the seams held exactly)
  bool untangle = true;
  /// told of the progress of long stages
  std::function<void(const std::string&, double)> progress;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// What the parametrization computed, and how long each stage took.
struct Parametrization_report
{
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran
  int singularities = 0;         ///< vertices of nonzero index, from the combed field
  int index_mismatches = 0;      ///< vertices whose index differs from the field's `indices`
  int cut_edges = 0;             ///< interior edges of the cut graph
  int wedges = 0;                ///< vertex copies of the cut-open mesh
  int integer_variables = 0;     ///< free integer unknowns that were rounded
  int rounding_steps = 0;        ///< factorizations of the greedy rounding
  int inconsistent_constraints = 0; ///< constraints that contradict the others (0 if valid)
  int seam_mismatches = 0;       ///< copies of a vertex whose values break an exact transition (0 if valid)
  int non_unimodular_constraints = 0; ///< integer constraints without a unit coefficient (may stay fractional)
  int flipped_triangles = 0;     ///< faces of non-positive parameter area at the end, other than the degenerate ones
  /// faces with two corners on the same point of the parameter domain (two singularities
  /// rounded onto one grid point): a degenerate region, not a fold; `quad_mesh()` merges
  /// those corners before the extraction
  int degenerate_triangles = 0;
  int stiffening_steps = 0;      ///< re-solves of the local stiffening
  int flipped_before_untangling = 0; ///< faces still folded after the stiffening, before the untangling
  double energy = 0.;            ///< \f$ \sum_f A_f |\nabla x_f - X_f/h|^2 \f$, A_f on the unit-area mesh
  double max_rounding_distance = 0.; ///< how far the rounded variables moved, at most
};

namespace internal {

inline std::array<std::array<double, 2>, 2> rotation_matrix(int r)
{
  switch(((r % 4) + 4) % 4) {
  case 0: return {{{1., 0.}, {0., 1.}}};
  case 1: return {{{0., -1.}, {1., 0.}}};
  case 2: return {{{-1., 0.}, {0., -1.}}};
  default: return {{{0., 1.}, {-1., 0.}}};
  }
}

/// \f$ x \f$ rounded to a multiple of \f$ 2^{-b} \f$
inline double snap_to_dyadic(double x, int b) { return std::ldexp(std::nearbyint(std::ldexp(x, b)), -b); }

/// The combinatorial structure of the cut-open mesh: combed crosses, matchings, cut edges
/// and wedges (vertex copies).
struct Cut_mesh
{
  std::vector<Complex> combed;           // per face, in the face frame
  std::vector<std::array<int, 3> > matching; // k: z_g ~ i^k (z_f moved to g)
  std::vector<std::array<char, 3> > cut;     // per face edge: on the cut (boundary edges included)
  std::vector<int> index;                // per vertex, in quarters
  std::vector<int> wedge;                // per corner 3f+i
  int number_of_wedges = 0;
  int interior_cut_edges = 0;
};

inline Cut_mesh cut_mesh(const Triangle_mesh_arrays& m, const Face_frames& frames,
                         const std::vector<Edge_transport>& transports, const std::vector<Complex>& crosses)
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  Cut_mesh c;
  Combed_cross_field combing = comb_cross_field(m, frames, transports, crosses);
  c.combed.swap(combing.combed);
  c.matching.swap(combing.matching);
  c.index.swap(combing.index);
  const std::vector<std::array<char, 3> >& tree = combing.tree;

  // the cut graph: the edges the dual forest does not cross, pruned of the branches that
  // end at regular vertices; boundary edges always belong to it
  c.cut.assign(nf, {{0, 0, 0}});
  std::vector<int> degree(nv, 0);
  std::vector<std::vector<std::pair<int, int> > > incident(nv); // interior cut edges (f, i), f the smaller side
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      const int a = m.faces[f][i], b = m.faces[f][(i + 1) % 3];
      if(g < 0) {
        c.cut[f][i] = 1;
        ++degree[a];
        ++degree[b];
      } else if(!tree[f][i] && (f < g || (f == g && i < m.neighbor_edge[f][i]))) {
        c.cut[f][i] = c.cut[g][m.neighbor_edge[f][i]] = 1;
        ++degree[a];
        ++degree[b];
        incident[a].emplace_back(f, i);
        incident[b].emplace_back(f, i);
      }
    }
  std::vector<int> leaves;
  for(int v = 0; v < nv; ++v)
    if(degree[v] == 1 && c.index[v] == 0) leaves.push_back(v);
  while(!leaves.empty()) {
    const int v = leaves.back();
    leaves.pop_back();
    if(degree[v] != 1 || c.index[v] != 0) continue;
    for(const auto& [f, i] : incident[v]) {
      if(!c.cut[f][i]) continue;
      const int g = m.neighbor[f][i];
      c.cut[f][i] = c.cut[g][m.neighbor_edge[f][i]] = 0;
      const int a = m.faces[f][i], b = m.faces[f][(i + 1) % 3];
      const int w = a == v ? b : a;
      --degree[v];
      --degree[w];
      if(degree[w] == 1 && c.index[w] == 0) leaves.push_back(w);
      break;
    }
  }
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0) continue;
      if(c.cut[f][i]) {
        if(f < g || (f == g && i < m.neighbor_edge[f][i])) ++c.interior_cut_edges;
      } else if(c.matching[f][i] != 0) {
        throw std::runtime_error("the combing left a period jump off the cut graph (face " + std::to_string(f) +
                                 "): the cross field is not consistent with its singularities");
      }
    }

  // wedges: corners of one vertex joined across the edges that are not cut
  std::vector<int> parent(3 * nf);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || c.cut[f][i]) continue;
      const int j = m.neighbor_edge[f][i];
      // corner i of f is corner j+1 of g, corner i+1 of f is corner j of g
      parent[find(3 * f + i)] = find(3 * g + (j + 1) % 3);
      parent[find(3 * f + (i + 1) % 3)] = find(3 * g + j);
    }
  c.wedge.assign(3 * nf, -1);
  std::vector<int> id(3 * nf, -1);
  for(int x = 0; x < 3 * nf; ++x) {
    const int r = find(x);
    if(id[r] < 0) id[r] = c.number_of_wedges++;
    c.wedge[x] = id[r];
  }
  return c;
}

/// Gradients of the three hat functions of face f, in the frame of f.
inline std::array<std::array<double, 2>, 3> hat_gradients(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                                          int f)
{
  std::array<std::array<double, 2>, 3> q;
  for(int i = 0; i < 3; ++i) {
    const Complex z = frames.to_complex(f, m.corner(f, i) - m.corner(f, 0));
    q[i] = {z.real(), z.imag()};
  }
  const double a2 = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
  std::array<std::array<double, 2>, 3> g;
  for(int i = 0; i < 3; ++i) {
    const auto& p = q[(i + 1) % 3];
    const auto& r = q[(i + 2) % 3];
    // the edge opposite to i turned by +90 degrees, over twice the area
    g[i] = {-(r[1] - p[1]) / a2, (r[0] - p[0]) / a2};
  }
  return g;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Computes a seamless integer-grid parametrization aligned to a cross field (SPEC 5; MIQ,
/// Bommes et al. 2009).
///
/// 1. The crosses are combed along a breadth-first dual spanning forest; the period jump
///    (matching) of every edge is the rotation by a multiple of 90 degrees that best maps the
///    cross of one face, transported by the connection, to the other's. The indices of the
///    combed field are those of `singularity_indices()`.
/// 2. The cut graph is the set of edges the forest does not cross, pruned of every branch
///    that ends at a regular vertex: it passes through every singularity and around every
///    handle, and the mesh cut along it (and its boundary) is a set of disks. Off the cut the
///    period jumps vanish, so every disk has one chart.
/// 3. Unknowns are the parameters (u, v) of every wedge (a vertex copy of the cut-open mesh),
///    one integer translation per cut edge and one integer line per boundary edge. The
///    energy is \f$ \sum_f w_f A_f (|\nabla u - X_f/h|^2 + |\nabla v - Y_f/h|^2) \f$ with
///    \f$ X_f \f$ the combed cross, \f$ Y_f \f$ its rotation by 90 degrees and h the edge
///    length. The constraints: across a cut edge the two copies of each endpoint differ by
///    the period jump's rotation and the edge's translation; the wedges of a singular vertex
///    are integer points; a boundary edge is an integer iso-line of the parameter its
///    direction keeps constant (the one across the nearest axis of the cross); one wedge per
///    component is pinned at the origin. The constraints are eliminated exactly
///    (`internal::Linear_constraint_eliminator`).
/// 4. Greedy rounding (as in CoMISo, but exact): one at a time, the free integer unknown
///    closest to an integer is fixed there and the minimizer of the others updated, through
///    the inverse of the system restricted to the integer unknowns; one factorization (with
///    CHOLMOD the integer unknowns are ordered last and the inverse is that of the trailing
///    block of the factor).
/// 5. Local stiffening: while faces fold over, multiply the weights of the folded faces and
///    their neighbors by \f$ 1 + |\text{distortion}| \f$ and re-solve the continuous
///    unknowns within 4 rings of the folds, the others held (integers stay fixed); keep the
///    round with the fewest folds, stop when two rounds in a row do not reduce them.
/// 6. Untangling (`Parametrization_options::untangle`): what the stiffening leaves folded is
///    unfolded by L-BFGS on a regularized barrier energy (Garanzha et al. 2021) over the
///    continuous unknowns within 3, 6 and 12 rings of the folds, as long as a larger region
///    helps; the integers, seams and boundary lines stay exact.
/// 7. The parameters are snapped to multiples of \f$ 2^{-24} \f$ and every copy rebuilt from
///    one per vertex through the exact transitions, so that the result satisfies the
///    exactness contract of `Seamless_parametrization`.
///
/// \tparam EigenSolver an Eigen sparse solver with `compute()`, `info()` and `solve()` of
///         dense matrices (see `Default_parametrization_solver`)
/// \param shape the shape the field was designed on
/// \param crosses one representative of the cross of every face, in the face frames
///        (`Cross_field::crosses`)
/// \param field_indices the indices of the field, in quarters (`Cross_field::indices`): the
///        report counts the vertices where the combed field disagrees
/// \param options the target edge length (in the units of the input mesh) and the stiffening rounds
/// \param report receives what the parametrization did
/// \return the parametrization, one chart per face
///
/// Throws `std::invalid_argument` on a non-positive edge length, `std::runtime_error` if a
/// factorization fails.
template <class EigenSolver = Default_parametrization_solver>
Seamless_parametrization integer_grid_parametrization(const Cross_field_shape& shape,
                                                      const std::vector<Complex>& crosses,
                                                      const std::vector<int>& field_indices,
                                                      const Parametrization_options& options,
                                                      Parametrization_report& report)
{
  using internal::Linear_constraint_eliminator;
  const internal::Triangle_mesh_arrays& m = shape.mesh();
  const Face_frames& frames = shape.frames();
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(!(options.edge_length > 0.) || !std::isfinite(options.edge_length))
    throw std::invalid_argument("the edge length must be positive");
  if(int(crosses.size()) != nf) throw std::invalid_argument("one cross per face is needed");
  report = Parametrization_report();
  CGAL::Real_timer timer;
  timer.start();
  auto lap = [&](const std::string& stage) {
    report.stage_seconds.emplace_back(stage, timer.time());
    timer.reset();
  };
  auto progress = [&](const std::string& s, double x) {
    if(options.progress) options.progress(s, x);
  };
  const double h = options.edge_length * m.scale; // on the unit-area mesh

  // 1-2. combing, matchings, cut graph, wedges
  progress("cutting the mesh to disks", 0.);
  const internal::Cut_mesh cm = internal::cut_mesh(m, frames, shape.transports(), crosses);
  for(int v = 0; v < nv; ++v) {
    if(cm.index[v] != 0) ++report.singularities;
    if(v < int(field_indices.size()) && field_indices[v] != cm.index[v]) ++report.index_mismatches;
  }
  report.cut_edges = cm.interior_cut_edges;
  report.wedges = cm.number_of_wedges;
  lap("cut graph");

  // 3. unknowns: wedges (u, v), then translations of cut edges, then boundary lines
  const int nw = cm.number_of_wedges;
  std::vector<std::array<int, 3> > edge_var(nf, {{-1, -1, -1}});
  int n = 2 * nw;
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(!cm.cut[f][i]) continue;
      if(g < 0) {
        edge_var[f][i] = n++;
      } else if(f < g || (f == g && i < m.neighbor_edge[f][i])) {
        edge_var[f][i] = n;
        n += 2;
      }
    }
  std::vector<char> is_integer(n, 0);
  for(int j = 2 * nw; j < n; ++j) is_integer[j] = 1;
  std::vector<int> wedge_vertex(nw, -1);
  for(int x = 0; x < 3 * nf; ++x) wedge_vertex[cm.wedge[x]] = m.faces[x / 3][x % 3];
  for(int w = 0; w < nw; ++w)
    if(cm.index[wedge_vertex[w]] != 0) is_integer[2 * w] = is_integer[2 * w + 1] = 1;

  Linear_constraint_eliminator elim(is_integer);
  // cut edges: x_g = R^r x_f + t, r = -k, at both endpoints
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || edge_var[f][i] < 0) continue;
      const int j = m.neighbor_edge[f][i];
      const auto R = internal::rotation_matrix(-cm.matching[f][i]);
      const int t = edge_var[f][i];
      const std::array<std::pair<int, int>, 2> ends = {{{3 * f + i, 3 * g + (j + 1) % 3},
                                                        {3 * f + (i + 1) % 3, 3 * g + j}}};
      for(const auto& [cf, cg] : ends) {
        const int wf = cm.wedge[cf], wg = cm.wedge[cg];
        for(int a = 0; a < 2; ++a) {
          Linear_constraint_eliminator::Row row;
          row.emplace_back(2 * wg + a, 1.);
          for(int b = 0; b < 2; ++b)
            if(R[a][b] != 0.) row.emplace_back(2 * wf + b, -R[a][b]);
          row.emplace_back(t + a, -1.);
          elim.add(row, 0.);
        }
      }
    }
  // boundary edges: the coordinate across the edge is an integer constant
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      if(m.neighbor[f][i] >= 0) continue;
      const double a = std::arg(frames.to_complex(f, m.edge(f, i)) / cm.combed[f]);
      const int k = ((static_cast<int>(std::lround(a / (0.5 * M_PI))) % 4) + 4) % 4;
      const int coordinate = (k % 2 == 0) ? 1 : 0; // along u: v is constant
      for(int c : {3 * f + i, 3 * f + (i + 1) % 3})
        elim.add({{2 * cm.wedge[c] + coordinate, 1.}, {edge_var[f][i], -1.}}, 0.);
    }
  // one pinned wedge per component: a singular or boundary one when there is one
  {
    std::vector<int> comp(nf, -1);
    std::vector<int> queue;
    for(int s = 0; s < nf; ++s) {
      if(comp[s] >= 0) continue;
      comp[s] = s;
      queue.assign(1, s);
      int pin = -1, pin_rank = -1;
      for(std::size_t q = 0; q < queue.size(); ++q) {
        const int f = queue[q];
        for(int i = 0; i < 3; ++i) {
          const int v = m.faces[f][i];
          const int rank = cm.index[v] != 0 ? 2 : (m.vertex_on_boundary[v] ? 1 : 0);
          if(rank > pin_rank) {
            pin_rank = rank;
            pin = cm.wedge[3 * f + i];
          }
          const int g = m.neighbor[f][i];
          if(g >= 0 && comp[g] < 0) {
            comp[g] = s;
            queue.push_back(g);
          }
        }
      }
      elim.add({{2 * pin, 1.}}, 0.);
      elim.add({{2 * pin + 1, 1.}}, 0.);
    }
  }
  report.inconsistent_constraints = elim.inconsistent_constraints();
  report.non_unimodular_constraints = elim.non_unimodular_constraints();
  Sparse_matrix N;
  Eigen::VectorXd d;
  std::vector<int> free_index, free_variables;
  elim.finish(N, d, free_index, free_variables);
  const int nfree = static_cast<int>(free_variables.size());
  const Eigen::SparseMatrix<double, Eigen::RowMajor> Nr = N;
  lap("constraints");

  // the energy in the wedge unknowns: per face, 3x3 blocks (the same for u and v)
  std::vector<std::array<std::array<double, 2>, 3> > grads(nf);
  std::vector<double> area(nf);
  for(int f = 0; f < nf; ++f) {
    area[f] = frames.area(f);
    // degenerate faces carry no energy: their gradients are meaningless
    if(area[f] > 1e-14 / double(nf)) {
      grads[f] = internal::hat_gradients(m, frames, f);
      for(const auto& g : grads[f])
        if(!std::isfinite(g[0]) || !std::isfinite(g[1])) area[f] = 0.;
    } else {
      area[f] = 0.;
    }
    if(area[f] == 0.) grads[f] = {{{0., 0.}, {0., 0.}, {0., 0.}}};
  }
  std::vector<double> weight(nf, 1.);
  auto assemble = [&](Sparse_matrix& L, Eigen::VectorXd& b, const std::vector<char>* faces_in) {
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(faces_in ? 18 * std::count(faces_in->begin(), faces_in->end(), char(1)) : 18 * nf);
    b = Eigen::VectorXd::Zero(n);
    for(int f = 0; f < nf; ++f) {
      if(faces_in && !(*faces_in)[f]) continue;
      const double wa = weight[f] * area[f];
      if(wa == 0.) continue;
      const Complex z = cm.combed[f] / h;
      const std::array<std::array<double, 2>, 2> target = {{{z.real(), z.imag()}, {-z.imag(), z.real()}}};
      for(int i = 0; i < 3; ++i) {
        const int wi = cm.wedge[3 * f + i];
        for(int j = 0; j < 3; ++j) {
          const int wj = cm.wedge[3 * f + j];
          const double k = wa * (grads[f][i][0] * grads[f][j][0] + grads[f][i][1] * grads[f][j][1]);
          t.emplace_back(2 * wi, 2 * wj, k);
          t.emplace_back(2 * wi + 1, 2 * wj + 1, k);
        }
        for(int a = 0; a < 2; ++a)
          b(2 * wi + a) += wa * (grads[f][i][0] * target[a][0] + grads[f][i][1] * target[a][1]);
      }
    }
    L.resize(n, n);
    L.setFromTriplets(t.begin(), t.end());
  };
  auto energy_of = [&](const Eigen::VectorXd& x) {
    double e = 0.;
    for(int f = 0; f < nf; ++f) {
      if(area[f] == 0.) continue;
      const Complex z = cm.combed[f] / h;
      const std::array<std::array<double, 2>, 2> target = {{{z.real(), z.imag()}, {-z.imag(), z.real()}}};
      for(int a = 0; a < 2; ++a) {
        double gx = -target[a][0], gy = -target[a][1];
        for(int i = 0; i < 3; ++i) {
          const double xi = x(2 * cm.wedge[3 * f + i] + a);
          gx += xi * grads[f][i][0];
          gy += xi * grads[f][i][1];
        }
        e += area[f] * (gx * gx + gy * gy);
      }
    }
    return e;
  };

  // the energy in the free unknowns: K y = rhs
  auto reduced_system = [&](Sparse_matrix& K, Eigen::VectorXd& rhs, const std::vector<char>* faces_in) {
    Sparse_matrix L;
    Eigen::VectorXd b;
    assemble(L, b, faces_in);
    const Sparse_matrix Nt = N.transpose();
    K = Nt * L * N;
    rhs = Nt * (b - L * d);
    // a tiny Tikhonov term keeps unknowns that carry no energy (isolated degenerate faces) at 0
    Sparse_matrix I(nfree, nfree);
    I.setIdentity();
    K += 1e-12 * I;
  };
  std::vector<int> integers;
  for(int j = 0; j < nfree; ++j)
    if(elim.is_integer(free_variables[j])) integers.push_back(j);
  const int ni = static_cast<int>(integers.size());
  report.integer_variables = ni;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(nfree);

  // 4. greedy rounding, one variable at a time, on the inverse of K restricted to the
  // integer unknowns (C): fixing y_j to v moves the minimizer by (v - y_j) C(:, j) / C(j, j),
  // and conditions C on y_j, C -= C(:, j) C(j, :) / C(j, j). One factorization in all.
  if(nfree > 0) {
    progress("solving the parametrization", 0.);
    Sparse_matrix K;
    Eigen::VectorXd rhs;
    reduced_system(K, rhs, nullptr);
    Eigen::MatrixXd C(ni, ni);
    std::function<Eigen::VectorXd(const Eigen::VectorXd&)> solve_K;
    EigenSolver solver;
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
    // with CHOLMOD, the integer unknowns are ordered last and C is the inverse of the
    // trailing block of the factor, L22 L22^T (the Schur complement): no solve per column
    internal::Integer_last_cholesky schur;
    const bool use_schur = std::is_same<EigenSolver, Eigen::CholmodSupernodalLLT<Sparse_matrix> >::value &&
                           ni > 0 && schur.factor(K, integers);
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
      if(solver.info() != Eigen::Success)
        throw std::runtime_error("the factorization of the parametrization system failed");
      solve_K = [&solver](const Eigen::VectorXd& b) { return Eigen::VectorXd(solver.solve(b)); };
      const int chunk = 64;
      for(int c0 = 0; c0 < ni; c0 += chunk) {
        const int c = (std::min)(chunk, ni - c0);
        Eigen::MatrixXd E = Eigen::MatrixXd::Zero(nfree, c);
        for(int k = 0; k < c; ++k) E(integers[c0 + k], k) = 1.;
        const Eigen::MatrixXd X = solver.solve(E);
        for(int k = 0; k < c; ++k)
          for(int a = 0; a < ni; ++a) C(a, c0 + k) = X(integers[a], k);
        progress("rounding the parametrization", 0.5 * double(c0 + c) / ni);
      }
    }
    y = solve_K(rhs);
    if(!y.allFinite()) throw std::runtime_error("the parametrization solve failed");
    ++report.rounding_steps;
    if(ni > 0) {
      const Eigen::MatrixXd M0 = C;
      Eigen::VectorXd yi(ni), y0i(ni);
      for(int a = 0; a < ni; ++a) y0i(a) = yi(a) = y(integers[a]);
      std::vector<char> done(ni, 0);
      std::vector<int> order;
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
        order.push_back(best);
        const double cjj = C(best, best);
        if(cjj > 1e-14 * (1. + C.diagonal().cwiseAbs().maxCoeff())) {
          const Eigen::VectorXd cj = C.col(best);
          yi += ((v - yi(best)) / cjj) * cj;
          C.noalias() -= (cj / cjj) * cj.transpose();
        }
        yi(best) = v;
      }
      // the multipliers of the fixed unknowns, then the minimizer: K y = rhs + E lambda
      const Eigen::VectorXd lambda = M0.ldlt().solve(yi - y0i);
      Eigen::VectorXd r2 = rhs;
      for(int a = 0; a < ni; ++a) r2(integers[a]) += lambda(a);
      y = solve_K(r2);
      for(int a = 0; a < ni; ++a) y(integers[a]) = yi(a);
      ++report.rounding_steps;
    }
  }
  lap("rounding");

  // The stiffening re-solves, local: the continuous unknowns of the vertices within a few
  // rings of the folded faces move, everything else (integers included) stays. The rows of
  // these unknowns are assembled from every face around their vertices, so that each
  // re-solve is an exact block Gauss-Seidel step on the stiffened energy.
  const int rings = 4;
  std::vector<char> is_fixed_integer(nfree, 0);
  for(int j : integers) is_fixed_integer[j] = 1;
  std::vector<std::vector<int> > vertex_faces(nv);
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) vertex_faces[m.faces[f][i]].push_back(f);
  // the continuous unknowns of the wedges within `rings` rings of the marked faces, and the
  // faces around every vertex that one of them moves
  auto region_unknowns = [&](const std::vector<char>& marked, int rings_, std::vector<int>& local,
                             std::vector<int>& map, std::vector<char>& support) {
    std::vector<char> region(marked);
    for(int r = 0; r < rings_; ++r) {
      std::vector<char> grown(region);
      for(int f = 0; f < nf; ++f)
        if(region[f])
          for(int i = 0; i < 3; ++i)
            for(int g : vertex_faces[m.faces[f][i]]) grown[g] = 1;
      region.swap(grown);
    }
    map.assign(nfree, -1);
    local.clear();
    for(int f = 0; f < nf; ++f) {
      if(!region[f]) continue;
      for(int i = 0; i < 3; ++i) {
        const int w = cm.wedge[3 * f + i];
        for(int a = 0; a < 2; ++a)
          for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Nr, 2 * w + a); it; ++it)
            if(!is_fixed_integer[it.col()] && map[it.col()] < 0) {
              map[it.col()] = static_cast<int>(local.size());
              local.push_back(static_cast<int>(it.col()));
            }
      }
    }
    support.assign(nf, 0);
    for(int j : local)
      for(Sparse_matrix::InnerIterator it(N, j); it; ++it)
        if(it.row() < 2 * nw)
          for(int g : vertex_faces[wedge_vertex[it.row() / 2]]) support[g] = 1;
  };
  auto solve_local = [&](const std::vector<char>& folded) {
    std::vector<int> map, local;
    std::vector<char> support;
    region_unknowns(folded, rings, local, map, support);
    if(local.empty()) return;
    Sparse_matrix K;
    Eigen::VectorXd rhs;
    reduced_system(K, rhs, &support);
    Eigen::VectorXd y_rest = y;
    for(int j : local) y_rest(j) = 0.;
    const Eigen::VectorXd K_rest = K * y_rest;
    std::vector<Eigen::Triplet<double> > t;
    for(int j : local)
      for(Sparse_matrix::InnerIterator it(K, j); it; ++it)
        if(map[it.row()] >= 0) t.emplace_back(map[it.row()], map[j], it.value());
    const int nl = static_cast<int>(local.size());
    Sparse_matrix Kl(nl, nl);
    Kl.setFromTriplets(t.begin(), t.end());
    Eigen::VectorXd bl(nl);
    for(int a = 0; a < nl; ++a) bl(a) = rhs(local[a]) - K_rest(local[a]);
    EigenSolver solver;
    solver.compute(Kl);
    if(solver.info() != Eigen::Success)
      throw std::runtime_error("the factorization of the stiffened parametrization system failed");
    const Eigen::VectorXd yl = solver.solve(bl);
    for(int a = 0; a < nl; ++a) y(local[a]) = yl(a);
  };

  // 5. local stiffening
  auto corner_values = [&](const Eigen::VectorXd& x, int f) {
    std::array<std::array<double, 2>, 3> uv;
    for(int i = 0; i < 3; ++i) {
      const int w = cm.wedge[3 * f + i];
      uv[i] = {x(2 * w), x(2 * w + 1)};
    }
    return uv;
  };
  auto doubled_area = [](const std::array<std::array<double, 2>, 3>& uv) {
    return (uv[1][0] - uv[0][0]) * (uv[2][1] - uv[0][1]) - (uv[1][1] - uv[0][1]) * (uv[2][0] - uv[0][0]);
  };
  Eigen::VectorXd x = N * y + d;
  // Faces with two corners on one grid point, both held there by the integers alone: their
  // area is zero whatever the continuous unknowns do. They are a degenerate region of the
  // map, not a fold (two singularities rounded onto one grid point), and are collapsed
  // before the extraction; the stiffening and the untangling leave them alone.
  std::vector<char> degenerate(nf, 0);
  {
    std::vector<char> pinned(nw, 1); // wedges whose values depend on the integers alone
    for(int r = 0; r < 2 * nw; ++r)
      for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Nr, r); it; ++it)
        if(!is_fixed_integer[it.col()]) pinned[r / 2] = 0;
    for(int f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const int a = cm.wedge[3 * f + i], b = cm.wedge[3 * f + (i + 1) % 3];
        if(pinned[a] && pinned[b] && std::abs(x(2 * a) - x(2 * b)) < 1e-6 && std::abs(x(2 * a + 1) - x(2 * b + 1)) < 1e-6)
          degenerate[f] = 1;
      }
  }
  {
    // the stiffened solution with the fewest fold-overs wins; stop when two rounds in a row
    // do not reduce them
    Eigen::VectorXd best_y = y;
    int best_flips = -1, stale = 0;
    for(int it = 0; it <= options.stiffening_iterations; ++it) {
      std::vector<double> distortion(nf, 0.);
      int flips = 0;
      for(int f = 0; f < nf; ++f) {
        if(area[f] == 0. || degenerate[f]) continue;
        const auto uv = corner_values(x, f);
        // the Jacobian in the frame, times h: the identity rotated for a perfect face
        double J[2][2] = {{0., 0.}, {0., 0.}};
        for(int a = 0; a < 2; ++a)
          for(int i = 0; i < 3; ++i) {
            J[a][0] += uv[i][a] * grads[f][i][0] * h;
            J[a][1] += uv[i][a] * grads[f][i][1] * h;
          }
        const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        if(det <= 0. || !(doubled_area(uv) > 0.)) {
          distortion[f] = 1. + std::abs(det) + std::sqrt(J[0][0] * J[0][0] + J[0][1] * J[0][1] +
                                                         J[1][0] * J[1][0] + J[1][1] * J[1][1]);
          ++flips;
        }
      }
      if(best_flips < 0 || flips < best_flips) {
        best_flips = flips;
        best_y = y;
        stale = 0;
      } else if(++stale >= 2) {
        break;
      }
      if(flips == 0 || it == options.stiffening_iterations) break;
      std::vector<double> grow(nf, 0.);
      for(int f = 0; f < nf; ++f) {
        if(distortion[f] == 0.) continue;
        grow[f] = (std::max)(grow[f], distortion[f]);
        for(int i = 0; i < 3; ++i) {
          const int g = m.neighbor[f][i];
          if(g >= 0) grow[g] = (std::max)(grow[g], 0.5 * distortion[f]);
        }
      }
      for(int f = 0; f < nf; ++f) weight[f] *= 1. + grow[f];
      progress("stiffening fold-overs", double(it + 1) / options.stiffening_iterations);
      std::vector<char> folded(nf, 0);
      for(int f = 0; f < nf; ++f) folded[f] = distortion[f] > 0.;
      solve_local(folded);
      x = N * y + d;
      ++report.stiffening_steps;
    }
    y = best_y;
    x = N * y + d;
    report.flipped_before_untangling = best_flips;
  }
  lap("stiffening");

  // 6. untangling: what the stiffening left folded is unfolded with a barrier energy, the
  // integers and the seams held exactly
  if(report.flipped_before_untangling > 0 && options.untangle) {
    progress("untangling fold-overs", 0.);
    // around the folds, on growing regions
    auto folded_faces = [&](std::vector<char>& folded) {
      folded.assign(nf, 0);
      int count = 0;
      for(int f = 0; f < nf; ++f)
        if(area[f] > 0. && !degenerate[f] && !(doubled_area(corner_values(x, f)) > 0.)) count += folded[f] = 1;
      return count;
    };
    std::vector<char> folded;
    int folds = folded_faces(folded);
    // grow the region while that helps
    for(int rings_ = 3, before = folds + 1; folds > 0 && folds < before && rings_ <= 12; rings_ *= 2) {
      before = folds;
      std::vector<int> map, local;
      std::vector<char> support;
      region_unknowns(folded, rings_, local, map, support);
      std::vector<internal::Untangling_face> uf;
      for(int f = 0; f < nf; ++f) {
        if(!support[f] || area[f] == 0. || degenerate[f]) continue;
        internal::Untangling_face u;
        u.wedge = {cm.wedge[3 * f], cm.wedge[3 * f + 1], cm.wedge[3 * f + 2]};
        u.gradient = grads[f];
        u.area = area[f];
        u.cos_angle = cm.combed[f].real();
        u.sin_angle = cm.combed[f].imag();
        uf.push_back(u);
      }
      const internal::Parametrization_untangler untangler(N, d, y, std::move(local), std::move(uf), h);
      untangler.untangle(y);
      x = N * y + d;
      folds = folded_faces(folded);
    }
    lap("untangling");
  }

  // 7. exact values: one copy per vertex snapped, the others through the exact transitions
  weight.assign(nf, 1.);
  report.energy = energy_of(x);
  const int bits = Seamless_parametrization::fraction_bits;
  std::vector<std::array<double, 2> > value(nw);
  std::vector<char> done(nw, 0);
  // the integer translation of every cut edge
  auto translation = [&](int f, int i) {
    const int g = m.neighbor[f][i], j = m.neighbor_edge[f][i];
    const int wf = cm.wedge[3 * f + i], wg = cm.wedge[3 * g + (j + 1) % 3];
    const std::array<double, 2> xf = {x(2 * wf), x(2 * wf + 1)};
    const auto rx = Seamless_parametrization::rotate(xf, -cm.matching[f][i]);
    return std::array<double, 2>{std::nearbyint(x(2 * wg) - rx[0]), std::nearbyint(x(2 * wg + 1) - rx[1])};
  };
  // wedges around a vertex, joined across its cut edges: breadth first from one copy
  std::vector<std::vector<std::array<int, 3> > > wedge_links(nw); // (other wedge, face, edge)
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || !cm.cut[f][i]) continue;
      const int j = m.neighbor_edge[f][i];
      for(const auto& [cf, cg] : {std::make_pair(3 * f + i, 3 * g + (j + 1) % 3),
                                  std::make_pair(3 * f + (i + 1) % 3, 3 * g + j)})
        wedge_links[cm.wedge[cf]].push_back({cm.wedge[cg], f, i});
    }
  for(int w0 = 0; w0 < nw; ++w0) {
    if(done[w0]) continue;
    value[w0] = {internal::snap_to_dyadic(x(2 * w0), bits), internal::snap_to_dyadic(x(2 * w0 + 1), bits)};
    done[w0] = 1;
    std::vector<int> stack(1, w0);
    while(!stack.empty()) {
      const int w = stack.back();
      stack.pop_back();
      for(const auto& [w2, f, i] : wedge_links[w]) {
        if(done[w2]) continue;
        // link (f, i) maps the copy in f to the copy in g
        const auto t = translation(f, i);
        const auto rx = Seamless_parametrization::rotate(value[w], -cm.matching[f][i]);
        value[w2] = {rx[0] + t[0], rx[1] + t[1]};
        done[w2] = 1;
        stack.push_back(w2);
      }
    }
  }
  // every transition must now hold exactly, around regular and singular vertices alike
  for(int w = 0; w < nw; ++w)
    for(const auto& [w2, f, i] : wedge_links[w]) {
      const auto t = translation(f, i);
      const auto rx = Seamless_parametrization::rotate(value[w], -cm.matching[f][i]);
      if(value[w2][0] != rx[0] + t[0] || value[w2][1] != rx[1] + t[1]) ++report.seam_mismatches;
    }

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
    bool coincident = false;
    for(int i = 0; i < 3; ++i) coincident = coincident || p.uv[f][i] == p.uv[f][(i + 1) % 3];
    if(coincident) ++report.degenerate_triangles;
    else ++report.flipped_triangles;
  }
  lap("exact values");
  return p;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
