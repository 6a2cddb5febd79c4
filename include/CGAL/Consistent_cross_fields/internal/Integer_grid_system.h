// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the integer-grid parametrization solves: the cut-open mesh, the unknowns, the
// constraints (seams, boundary iso-lines, one pin per component) eliminated to x = N y + d,
// and the energy. Stages 1 to 3 of `integer_grid_parametrization()`; the stages that solve
// are in Integer_grid_stages.h.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_GRID_SYSTEM_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_INTEGER_GRID_SYSTEM_H

#include <CGAL/Consistent_cross_fields/Face_frames.h>
#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>
#include <CGAL/Consistent_cross_fields/connection.h>
#include <CGAL/Consistent_cross_fields/internal/Combed_cross_field.h>
#include <CGAL/Consistent_cross_fields/internal/Linear_constraint_eliminator.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// The matrix of \f$ R^r \f$, with \f$ R(u, v) = (-v, u) \f$ the rotation by 90 degrees.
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

/// Stages 1 and 2: combs the crosses (with their period jumps, if given), cuts the mesh
/// along the edges the dual forest does not cross (pruned of the branches that end at
/// regular vertices, boundary edges included) and numbers the wedges. Throws
/// `std::runtime_error` if a period jump is left off the cut.
inline Cut_mesh cut_mesh(const Triangle_mesh_arrays& m, const Face_frames& frames,
                         const std::vector<Edge_transport>& transports, const std::vector<Complex>& crosses,
                         const std::vector<std::array<int, 3> >& period_jumps = {})
{
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  Cut_mesh c;
  Combed_cross_field combing = comb_cross_field(m, frames, transports, crosses, period_jumps);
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

/// The unknowns of the parametrization: \f$ (u, v) \f$ of every wedge (variables \f$ 2w \f$
/// and \f$ 2w+1 \f$), then two integer translations per interior cut edge and one integer
/// line per boundary edge, then one integer line per feature edge.
struct Grid_unknowns
{
  int number_of_wedges = 0;
  int number_of_variables = 0;
  /// per face edge: the first variable of its translation (interior cut edge, on the side
  /// of the smaller face) or its line (boundary edge), -1 otherwise
  std::vector<std::array<int, 3> > edge_variable;
  /// per face edge: the line of a feature edge (on the side of the smaller face), -1 otherwise
  std::vector<std::array<int, 3> > feature_variable;
  /// per variable: the translations, the lines and the wedges of singular vertices
  std::vector<char> is_integer;
  /// per wedge: the vertex it is a copy of
  std::vector<int> wedge_vertex;
};

/// Lays out the unknowns of the cut-open mesh `cm` of `m` (see `Grid_unknowns`); `feature`,
/// if not empty, marks the feature edges per face edge (on both sides, `feature_edges()`).
inline Grid_unknowns grid_unknowns(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                   const std::vector<std::array<char, 3> >& feature = {})
{
  const int nf = m.number_of_faces();
  Grid_unknowns u;
  const int nw = u.number_of_wedges = cm.number_of_wedges;
  u.edge_variable.assign(nf, {{-1, -1, -1}});
  int n = 2 * nw;
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(!cm.cut[f][i]) continue;
      if(g < 0) {
        u.edge_variable[f][i] = n++;
      } else if(f < g || (f == g && i < m.neighbor_edge[f][i])) {
        u.edge_variable[f][i] = n;
        n += 2;
      }
    }
  u.feature_variable.assign(nf, {{-1, -1, -1}});
  if(!feature.empty())
    for(int f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(feature[f][i] && g >= 0 && (f < g || (f == g && i < m.neighbor_edge[f][i])))
          u.feature_variable[f][i] = n++;
      }
  u.number_of_variables = n;
  u.is_integer.assign(n, 0);
  for(int j = 2 * nw; j < n; ++j) u.is_integer[j] = 1;
  u.wedge_vertex.assign(nw, -1);
  for(int x = 0; x < 3 * nf; ++x) u.wedge_vertex[cm.wedge[x]] = m.faces[x / 3][x % 3];
  for(int w = 0; w < nw; ++w)
    if(cm.index[u.wedge_vertex[w]] != 0) u.is_integer[2 * w] = u.is_integer[2 * w + 1] = 1;
  return u;
}

/// Adds the seam constraints: across every interior cut edge, at both endpoints, the copy in
/// the neighbor g is \f$ x_g = R^{-k} x_f + t \f$, k the matching and t the translation of the edge.
inline void add_seam_constraints(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Grid_unknowns& u,
                                 Linear_constraint_eliminator& elim)
{
  const int nf = m.number_of_faces();
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0 || u.edge_variable[f][i] < 0) continue;
      const int j = m.neighbor_edge[f][i];
      const auto R = rotation_matrix(-cm.matching[f][i]);
      const int t = u.edge_variable[f][i];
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
}

/// The coordinate (0 for u, 1 for v) that is constant along edge i of f: the one across the
/// axis of the combed cross nearest to the edge direction.
inline int boundary_constant_coordinate(const Triangle_mesh_arrays& m, const Face_frames& frames, const Cut_mesh& cm,
                                        int f, int i)
{
  const double a = std::arg(frames.to_complex(f, m.edge(f, i)) / cm.combed[f]);
  const int k = ((static_cast<int>(std::lround(a / (0.5 * M_PI))) % 4) + 4) % 4;
  return (k % 2 == 0) ? 1 : 0; // along u: v is constant
}

/// Adds the boundary constraints: on every boundary edge, the coordinate of
/// `boundary_constant_coordinate()` of both endpoints equals the integer line of the edge.
inline void add_boundary_constraints(const Triangle_mesh_arrays& m, const Face_frames& frames, const Cut_mesh& cm,
                                     const Grid_unknowns& u, Linear_constraint_eliminator& elim)
{
  const int nf = m.number_of_faces();
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      if(m.neighbor[f][i] >= 0) continue;
      const int coordinate = boundary_constant_coordinate(m, frames, cm, f, i);
      for(int c : {3 * f + i, 3 * f + (i + 1) % 3})
        elim.add({{2 * cm.wedge[c] + coordinate, 1.}, {u.edge_variable[f][i], -1.}}, 0.);
    }
}

/// Adds the feature constraints: on every feature edge, the coordinate of
/// `boundary_constant_coordinate()` of both endpoints (in the face that holds the line)
/// equals the integer line of the edge.
inline void add_feature_constraints(const Triangle_mesh_arrays& m, const Face_frames& frames, const Cut_mesh& cm,
                                    const Grid_unknowns& u, Linear_constraint_eliminator& elim)
{
  const int nf = m.number_of_faces();
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int line = u.feature_variable[f][i];
      if(line < 0) continue;
      const int coordinate = boundary_constant_coordinate(m, frames, cm, f, i);
      for(int c : {3 * f + i, 3 * f + (i + 1) % 3}) elim.add({{2 * cm.wedge[c] + coordinate, 1.}, {line, -1.}}, 0.);
    }
}

/// Pins one wedge per connected component at the origin: the first one, in breadth-first
/// order from the component's smallest face, of a singular vertex if there is one, else of a
/// boundary vertex if there is one.
inline void pin_one_wedge_per_component(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                        Linear_constraint_eliminator& elim)
{
  const int nf = m.number_of_faces();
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

/// The unknowns once the constraints are eliminated: \f$ x = N y + d \f$, y the free unknowns.
struct Grid_constraints
{
  Sparse_matrix N;                                 ///< variables x free unknowns
  Eigen::SparseMatrix<double, Eigen::RowMajor> Nr; ///< N, row major
  Eigen::VectorXd d;
  std::vector<int> integers;   ///< the free unknowns that are integers, increasing
  std::vector<char> is_integer; ///< per free unknown
  int inconsistent_constraints = 0;
  int non_unimodular_constraints = 0;

  int number_of_free_unknowns() const { return static_cast<int>(N.cols()); }
  /// the variables \f$ x = N y + d \f$ for the free unknowns y
  Eigen::VectorXd parameters(const Eigen::VectorXd& y) const { return N * y + d; }
};

/// Stage 3: the seam, boundary, feature and pin constraints on the unknowns `u`, eliminated in that
/// order by `Linear_constraint_eliminator`.
inline Grid_constraints eliminate_grid_constraints(const Triangle_mesh_arrays& m, const Face_frames& frames,
                                                   const Cut_mesh& cm, const Grid_unknowns& u)
{
  Linear_constraint_eliminator elim(u.is_integer);
  add_seam_constraints(m, cm, u, elim);
  add_boundary_constraints(m, frames, cm, u, elim);
  add_feature_constraints(m, frames, cm, u, elim);
  pin_one_wedge_per_component(m, cm, elim);
  Grid_constraints c;
  c.inconsistent_constraints = elim.inconsistent_constraints();
  c.non_unimodular_constraints = elim.non_unimodular_constraints();
  std::vector<int> free_index, free_variables;
  elim.finish(c.N, c.d, free_index, free_variables);
  c.Nr = c.N;
  const int nfree = static_cast<int>(free_variables.size());
  c.is_integer.assign(nfree, 0);
  for(int j = 0; j < nfree; ++j)
    if(elim.is_integer(free_variables[j])) {
      c.integers.push_back(j);
      c.is_integer[j] = 1;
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

/// The energy \f$ \sum_f w_f A_f (|\nabla u - X_f/h|^2 + |\nabla v - Y_f/h|^2) \f$ in the
/// variables, \f$ X_f \f$ the combed cross of f and \f$ Y_f \f$ its rotation by 90 degrees.
/// Faces of area at most \f$ 10^{-14} / \#F \f$, or with a gradient that is not finite, are
/// degenerate: their area is 0 and they carry no energy. The weights \f$ w_f \f$ start at 1
/// (the stiffening raises them). Refers to the cut mesh it is built on.
class Grid_energy
{
public:
  /// the energy on the cut-open mesh `cm` of `m`, with `number_of_variables` variables
  /// (`Grid_unknowns::number_of_variables`) and the edge length h
  Grid_energy(const Triangle_mesh_arrays& m, const Face_frames& frames, const Cut_mesh& cm, int number_of_variables,
              double h)
      : m_cm(cm), m_n(number_of_variables), m_h(h)
  {
    const int nf = m.number_of_faces();
    m_gradient.resize(nf);
    m_area.resize(nf);
    for(int f = 0; f < nf; ++f) {
      m_area[f] = frames.area(f);
      // degenerate faces carry no energy: their gradients are meaningless
      if(m_area[f] > 1e-14 / double(nf)) {
        m_gradient[f] = hat_gradients(m, frames, f);
        for(const auto& g : m_gradient[f])
          if(!std::isfinite(g[0]) || !std::isfinite(g[1])) m_area[f] = 0.;
      } else {
        m_area[f] = 0.;
      }
      if(m_area[f] == 0.) m_gradient[f] = {{{0., 0.}, {0., 0.}, {0., 0.}}};
    }
    m_weight.assign(nf, 1.);
    m_size.assign(nf, 1.);
  }

  /// the quads over face f get the edge length `size[f]` h (all 1 at first)
  void set_sizes(const std::vector<double>& size) { m_size = size; }
  double size(int f) const { return m_size[f]; }

  int number_of_faces() const { return static_cast<int>(m_area.size()); }
  /// the gradients of the hat functions of f in its frame (0 on a degenerate face)
  const std::array<std::array<double, 2>, 3>& gradients(int f) const { return m_gradient[f]; }
  /// the area of f on the unit-area mesh, 0 on a degenerate face
  double area(int f) const { return m_area[f]; }
  double weight(int f) const { return m_weight[f]; }
  /// multiplies the weight of every face f by \f$ 1 + \text{growth}_f \f$
  void stiffen(const std::vector<double>& growth)
  {
    for(int f = 0; f < number_of_faces(); ++f) m_weight[f] *= 1. + growth[f];
  }

  /// The weighted energy as \f$ x^T L x - 2 b^T x + c \f$, over the faces marked in
  /// `faces_in` (all if null).
  void assemble(Sparse_matrix& L, Eigen::VectorXd& b, const std::vector<char>* faces_in = nullptr) const
  {
    const int nf = number_of_faces();
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(faces_in ? 18 * std::count(faces_in->begin(), faces_in->end(), char(1)) : 18 * nf);
    b = Eigen::VectorXd::Zero(m_n);
    for(int f = 0; f < nf; ++f) {
      if(faces_in && !(*faces_in)[f]) continue;
      const double wa = m_weight[f] * m_area[f];
      if(wa == 0.) continue;
      const auto target = targets(f);
      const auto& grads = m_gradient[f];
      for(int i = 0; i < 3; ++i) {
        const int wi = m_cm.wedge[3 * f + i];
        for(int j = 0; j < 3; ++j) {
          const int wj = m_cm.wedge[3 * f + j];
          const double k = wa * (grads[i][0] * grads[j][0] + grads[i][1] * grads[j][1]);
          t.emplace_back(2 * wi, 2 * wj, k);
          t.emplace_back(2 * wi + 1, 2 * wj + 1, k);
        }
        for(int a = 0; a < 2; ++a)
          b(2 * wi + a) += wa * (grads[i][0] * target[a][0] + grads[i][1] * target[a][1]);
      }
    }
    L.resize(m_n, m_n);
    L.setFromTriplets(t.begin(), t.end());
  }

  /// The energy of the variables x with every weight 1 (the report's energy).
  double energy(const Eigen::VectorXd& x) const
  {
    const int nf = number_of_faces();
    double e = 0.;
    for(int f = 0; f < nf; ++f) {
      if(m_area[f] == 0.) continue;
      const auto target = targets(f);
      for(int a = 0; a < 2; ++a) {
        double gx = -target[a][0], gy = -target[a][1];
        for(int i = 0; i < 3; ++i) {
          const double xi = x(2 * m_cm.wedge[3 * f + i] + a);
          gx += xi * m_gradient[f][i][0];
          gy += xi * m_gradient[f][i][1];
        }
        e += m_area[f] * (gx * gx + gy * gy);
      }
    }
    return e;
  }

  /// The weighted energy in the free unknowns of \f$ x = N y + d \f$: \f$ K y = \text{rhs} \f$
  /// at its minimizer, over the faces marked in `faces_in` (all if null). A Tikhonov term
  /// \f$ 10^{-12} |y|^2 \f$ keeps the unknowns that carry no energy (isolated degenerate
  /// faces) at 0.
  void reduced_system(const Sparse_matrix& N, const Eigen::VectorXd& d, Sparse_matrix& K, Eigen::VectorXd& rhs,
                      const std::vector<char>* faces_in = nullptr) const
  {
    const int nfree = static_cast<int>(N.cols());
    Sparse_matrix L;
    Eigen::VectorXd b;
    assemble(L, b, faces_in);
    const Sparse_matrix Nt = N.transpose();
    K = Nt * L * N;
    rhs = Nt * (b - L * d);
    Sparse_matrix I(nfree, nfree);
    I.setIdentity();
    K += 1e-12 * I;
  }

private:
  // the targets of the gradients of u and v: the combed cross and its rotation, over h
  std::array<std::array<double, 2>, 2> targets(int f) const
  {
    const Complex z = m_cm.combed[f] / (m_h * m_size[f]);
    return {{{z.real(), z.imag()}, {-z.imag(), z.real()}}};
  }

  const Cut_mesh& m_cm;
  int m_n;
  double m_h;
  std::vector<std::array<std::array<double, 2>, 3> > m_gradient;
  std::vector<double> m_area;
  std::vector<double> m_weight;
  std::vector<double> m_size;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
