// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SINGULARITY_SIMPLIFICATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SINGULARITY_SIMPLIFICATION_H

#include <CGAL/Consistent_cross_fields/exceptions.h>
#include <CGAL/Consistent_cross_fields/named_parameters.h>

#include <CGAL/Consistent_cross_fields/Cross_field.h>
#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/internal/Combed_cross_field.h>

#include <CGAL/Real_timer.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of `simplify_singularities()`: the scale of the quads the field is for.
struct Singularity_simplification_options
{
  /// the target edge length h of the quads, in the units of the input mesh (positive)
  double edge_length = 0.;
  /// opposite singularities closer than this many edge lengths (geodesic distance along
  /// the edges of the mesh) are cancelled
  double cancellation_distance = 3.;
  /// the field is re-solved on the faces within this many edge lengths of the path between
  /// a cancelled pair (or a split singularity), and kept elsewhere
  double relaxation_radius = 1.;
  /// split every singularity of index beyond \f$ \pm 1/4 \f$ into quarter singularities one
  /// edge length apart
  bool split_high_indices = true;
  /// empty, or a map of the vertices onto themselves that the field respects (a mirror
  /// symmetry, see `symmetry_vertex_map()`): the cancellations are then chosen in mirror
  /// couples, a pair together with its image
  std::vector<int> vertex_symmetry;
  /// at most this many rounds of pairing and re-solving
  int rounds = 8;
  /// empty, or vertices where a quad layout failed (`Parametrization_report::defect_vertices`):
  /// a singularity within one edge length of one of them is also cancelled with an opposite
  /// singularity up to `focus_distance` edge lengths away
  std::vector<int> focus_vertices;
  /// see `focus_vertices`
  double focus_distance = 6.;
  /// a singularity near a focus vertex and one of the same sign closer than this many edge
  /// lengths merge into one singularity (two quarter cones on one grid point: a vertex of
  /// valence 6, or 2 for positive ones, which `quad_mesh()` turns into two of valence 3);
  /// where neither vertex can carry the sum, the one near the focus moves instead to the
  /// regular vertex within that distance farthest from the singularities of its sign
  /// (`Singularity_simplification_report::spread_singularities`); a singularity near a
  /// focus vertex that none of this changes moves onto the nearest regular focus vertex
  /// within that distance (`Singularity_simplification_report::moved_onto_defects`)
  double merge_distance = 1.5;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The options that a chain of named parameters asks for: those it names
/// (`edge_length`, `cancellation_distance`, `relaxation_radius`, `split_high_indices`,
/// `vertex_symmetry`, `simplification_rounds`, `focus_vertices`, `focus_distance`,
/// `merge_distance`; see \ref PkgConsistentCrossFieldsNamedParameters), the others as in `defaults`.
template <class NamedParameters>
Singularity_simplification_options
singularity_simplification_options(const NamedParameters& np,
                                   Singularity_simplification_options defaults = Singularity_simplification_options())
{
  namespace np_ = Consistent_cross_fields::internal_np;
  Singularity_simplification_options& o = defaults;
  internal::read_parameter(np, np_::edge_length, o.edge_length);
  internal::read_parameter(np, np_::cancellation_distance, o.cancellation_distance);
  internal::read_parameter(np, np_::relaxation_radius, o.relaxation_radius);
  internal::read_parameter(np, np_::split_high_indices, o.split_high_indices);
  internal::read_parameter(np, np_::vertex_symmetry, o.vertex_symmetry);
  internal::read_parameter(np, np_::simplification_rounds, o.rounds);
  internal::read_parameter(np, np_::focus_vertices, o.focus_vertices);
  internal::read_parameter(np, np_::focus_distance, o.focus_distance);
  internal::read_parameter(np, np_::merge_distance, o.merge_distance);
  return o;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// What `simplify_singularities()` did.
struct Singularity_simplification_report
{
  int singularities_before = 0;      ///< singular vertices of the input field
  int singularities_after = 0;       ///< singular vertices of the result
  int cancelled_pairs = 0;           ///< opposite pairs cancelled
  int asymmetric_cancellations = 0;  ///< cancelled pairs whose mirror image could not be cancelled with them
  /// singularities of the input field without a singularity of the same index at their
  /// mirror image (with `vertex_symmetry`): where the field itself is not symmetric
  int singularities_without_mirror = 0;
  /// the same count on the result
  int singularities_without_mirror_after = 0;
  int split_singularities = 0;       ///< quarter singularities split off an index beyond 1/4
  int merged_singularities = 0;      ///< pairs of the same sign merged near the focus vertices (`merge_distance`)
  /// singularities near the focus vertices moved away from one of the same sign closer than
  /// `merge_distance` where the two could not merge
  int spread_singularities = 0;
  /// singularities near the focus vertices moved onto a regular focus vertex within
  /// `merge_distance` (whose one-ring the layout wound around the singularity) where none
  /// of the above applied
  int moved_onto_defects = 0;
  /// quarter singularities split off an index of +3/4 or more without their mirror image,
  /// where the split that keeps the symmetry was not possible (on a feature thinner than
  /// the quads, across the plane): a quad vertex of valence 1 or 0 is never made
  int asymmetric_splits = 0;
  int relaxed_faces = 0;             ///< faces whose cross was re-solved
  int index_mismatches = 0;          ///< vertices whose index differs from the planned one (0 if all went well)
  /// opposite pairs closer than the cancellation distance in the input field
  int close_pairs_before = 0;
  /// the same in the result: pairs the mesh cannot cancel (a cancellation whose re-solved
  /// field would not have the planned indices, for instance at the tip of a feature thinner
  /// than the mesh resolves, is not made)
  int close_pairs_after = 0;
  int rounds = 0;                    ///< rounds that changed the field
  double seconds = 0.;               ///< the time it took
};

namespace internal {

/// the indices, in quarters, of the field of unit crosses `z` (one per face, in the face
/// frames of `shape`)
inline std::vector<int> indices_of_crosses(const Cross_field_shape& shape, const std::vector<Complex>& z)
{
  std::vector<Complex> u(z.size());
  for(std::size_t f = 0; f < u.size(); ++f) u[f] = power_vector(z[f]);
  return singularity_indices(shape.mesh(), shape.transports(), u);
}

/// The vertex graph of a triangle mesh: outgoing half-edges with their left face.
class Vertex_graph
{
public:
  struct Half_edge
  {
    int target;
    int face;   // the face on the left: edge `edge` of `face` goes from the source to `target`
    int edge;
    double length;
  };

  explicit Vertex_graph(const Triangle_mesh_arrays& m) : m_out(m.number_of_vertices())
  {
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i)
        m_out[m.faces[f][i]].push_back({m.faces[f][(i + 1) % 3], f, i, m.edge(f, i).norm()});
    // an edge only on the right of v (boundary) is also a way out of v
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i)
        if(m.neighbor[f][i] < 0)
          m_out[m.faces[f][(i + 1) % 3]].push_back({m.faces[f][i], -1, -1, m.edge(f, i).norm()});
  }
  const std::vector<Half_edge>& out(int v) const { return m_out[v]; }
  int number_of_vertices() const { return static_cast<int>(m_out.size()); }

private:
  std::vector<std::vector<Half_edge> > m_out;
};

/// Dijkstra's shortest paths from one vertex, within a radius, that pass only through the
/// vertices `passable` allows (the source and the vertices reached may be any). The arrays
/// are reused from one search to the next: only the vertices reached are reset.
class Bounded_dijkstra
{
public:
  explicit Bounded_dijkstra(const Vertex_graph& g)
      : m_graph(g), m_distance(g.number_of_vertices(), std::numeric_limits<double>::infinity()),
        m_parent(g.number_of_vertices(), -1)
  {}

  template <class Passable>
  const std::vector<int>& run(int source, double radius, const Passable& passable)
  {
    for(int v : m_reached) {
      m_distance[v] = std::numeric_limits<double>::infinity();
      m_parent[v] = -1;
    }
    m_reached.clear();
    typedef std::pair<double, int> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
    m_distance[source] = 0.;
    m_reached.push_back(source);
    queue.emplace(0., source);
    while(!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if(d > m_distance[v]) continue;
      if(v != source && !passable(v)) continue;
      for(const Vertex_graph::Half_edge& h : m_graph.out(v)) {
        const double dn = d + h.length;
        if(dn > radius || !(dn < m_distance[h.target])) continue;
        if(!std::isfinite(m_distance[h.target])) m_reached.push_back(h.target);
        m_distance[h.target] = dn;
        m_parent[h.target] = v;
        queue.emplace(dn, h.target);
      }
    }
    return m_reached;
  }
  double distance(int v) const { return m_distance[v]; }
  /// the vertices of the path from the source to v, source first (empty if v was not reached)
  std::vector<int> path_to(int v) const
  {
    std::vector<int> p;
    if(!std::isfinite(m_distance[v])) return p;
    for(int x = v; x >= 0; x = m_parent[x]) p.push_back(x);
    std::reverse(p.begin(), p.end());
    return p;
  }

private:
  const Vertex_graph& m_graph;
  std::vector<double> m_distance;
  std::vector<int> m_parent;
  std::vector<int> m_reached;
};

/// A cross field as one angle per face with fixed period jumps: the energy of a field
/// \f$ \theta \f$ is \f$ \sum_e w_e (\theta_g - \theta_f - c_{fg})^2 \f$, and its index at v
/// is \f$ (K_v - \sum_{\text{ccw}} c)/2\pi \f$ whatever \f$ \theta \f$ (as long as every
/// turn \f$ \theta_g - \theta_f - c_{fg} \f$ stays below 45 degrees). Moving a quarter of
/// index along a path of edges is adding \f$ \pm\pi/2 \f$ to the c of the edges it crosses.
class Period_jump_field
{
public:
  /// `geometry` is `index_geometry()` of `m` (not copied: it must outlive the field)
  Period_jump_field(const Triangle_mesh_arrays& m, const Index_geometry& geometry,
                    const std::vector<Edge_transport>& transports, const Combed_cross_field& combed)
      : m_mesh(m), m_geometry(geometry), m_theta(m.number_of_faces()), m_c(m.number_of_faces(), {{0., 0., 0.}}),
        m_weight(m.number_of_faces(), {{0., 0., 0.}})
  {
    const int nf = m.number_of_faces();
    const std::vector<std::array<double, 3> >& frame_change = geometry.frame_change;
    for(int f = 0; f < nf; ++f) m_theta[f] = std::arg(combed.combed[f]);
    for(int f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const int g = m.neighbor[f][i];
        if(g < 0 || g < f || (g == f && m.neighbor_edge[f][i] < i)) continue;
        const double target = m_theta[f] + frame_change[f][i] + 0.5 * M_PI * combed.matching[f][i];
        const double turn = std::remainder(m_theta[g] - target, 2. * M_PI);
        m_c[f][i] = m_theta[g] - m_theta[f] - turn;
        m_c[g][m.neighbor_edge[f][i]] = -m_c[f][i];
      }
    for(const Edge_transport& e : transports) {
      const double w = std::isfinite(e.weight) ? e.weight : 0.;
      m_weight[e.face][e.edge_in_face] = w;
      m_weight[e.other_face][m.neighbor_edge[e.face][e.edge_in_face]] = w;
    }
  }

  /// moves \f$ \Delta \f$ quarters of index from the last vertex of `path` to its first:
  /// the index of the first vertex grows by \f$ \Delta \f$, that of the last one shrinks by
  /// \f$ \Delta \f$ (consecutive vertices must be joined by interior edges)
  void move_index_along(const Vertex_graph& graph, const std::vector<int>& path, int delta)
  {
    for(std::size_t j = 0; j + 1 < path.size(); ++j) {
      int f = -1, i = -1;
      for(const Vertex_graph::Half_edge& h : graph.out(path[j]))
        if(h.target == path[j + 1] && h.face >= 0) {
          f = h.face;
          i = h.edge;
        }
      if(f < 0 || m_mesh.neighbor[f][i] < 0)
        throw std::logic_error("move_index_along(): the path leaves the interior edges");
      // crossing from the right face to the left one is counterclockwise around path[j]
      m_c[f][i] += 0.5 * M_PI * delta;
      m_c[m_mesh.neighbor[f][i]][m_mesh.neighbor_edge[f][i]] -= 0.5 * M_PI * delta;
    }
  }

  /// four times the index of every vertex, from the period jumps alone
  std::vector<int> planned_quarter_indices() const
  {
    return quarter_indices_from_turns(
        m_mesh, [&](int f, int e, int) { return -4. * m_c[f][e]; }, &m_geometry.fans);
  }

  /// Minimizes the energy over the angles of the faces in `free_faces`, the others held:
  /// the harmonic fill-in of the field with the current period jumps.
  void relax(const std::vector<int>& free_faces)
  {
    const int nf = m_mesh.number_of_faces();
    std::vector<int> local(nf, -1);
    for(std::size_t a = 0; a < free_faces.size(); ++a) local[free_faces[a]] = static_cast<int>(a);
    const int n = static_cast<int>(free_faces.size());
    if(n == 0) return;
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(4 * n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for(int a = 0; a < n; ++a) {
      const int f = free_faces[a];
      double diagonal = 0.;
      for(int i = 0; i < 3; ++i) {
        const int g = m_mesh.neighbor[f][i];
        const double w = m_weight[f][i];
        if(g < 0 || w == 0.) continue;
        diagonal += w;
        b(a) -= w * m_c[f][i];
        if(local[g] >= 0)
          t.emplace_back(a, local[g], -w);
        else
          b(a) += w * m_theta[g];
      }
      // a tiny pull to the old angle keeps a region without fixed neighbors well posed
      const double eps = 1e-10 * (1. + diagonal);
      t.emplace_back(a, a, diagonal + eps);
      b(a) += eps * m_theta[f];
    }
    Eigen::SparseMatrix<double> A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > solver(A);
    if(solver.info() != Eigen::Success) throw std::runtime_error("the relaxation of the cross field failed");
    const Eigen::VectorXd x = solver.solve(b);
    for(int a = 0; a < n; ++a) m_theta[free_faces[a]] = x(a);
  }

  /// the period jump of every face edge between the crosses of `crosses()`
  /// (`Cross_field::period_jumps`): \f$ c_{fg} \f$ is the frame change plus k quarter turns
  std::vector<std::array<int, 3> > period_jumps() const
  {
    std::vector<std::array<int, 3> > k(m_c.size(), {{0, 0, 0}});
    for(std::size_t f = 0; f < m_c.size(); ++f)
      for(int i = 0; i < 3; ++i)
        if(m_mesh.neighbor[f][i] >= 0) {
          const long q = std::lround((m_c[f][i] - m_geometry.frame_change[f][i]) / (0.5 * M_PI));
          k[f][i] = static_cast<int>(((q % 4) + 4) % 4);
        }
    return k;
  }

  /// the unit cross of every face, in the face frames
  std::vector<Complex> crosses() const
  {
    std::vector<Complex> z(m_theta.size());
    for(std::size_t f = 0; f < z.size(); ++f) z[f] = std::polar(1., m_theta[f]);
    return z;
  }

private:
  const Triangle_mesh_arrays& m_mesh;
  const Index_geometry& m_geometry;
  std::vector<double> m_theta;
  std::vector<std::array<double, 3> > m_c;
  std::vector<std::array<double, 3> > m_weight;
};

/// One change of the singularities: `delta` quarters of index move from the last vertex of
/// `path` to its first. A `required` move splits an index of +3/4 or more, a quad vertex of
/// valence 1 or 0 that no quad mesh has: it is made even where the re-solved field does not
/// reach every planned index nearby.
struct Index_move
{
  std::vector<int> path;
  int delta = 0;
  bool required = false;
};

/// Which indices the mesh can carry at each vertex: around an interior vertex of angle
/// defect \f$ K_v \f$ and n faces, a field of index q/4 turns in all by
/// \f$ 2\pi q/4 - K_v \f$ against parallel transport, and the index is only what was
/// planned if every turn across an edge stays below 45 degrees. A vertex admits q when the
/// turn, spread evenly, is below half of that: at the tip of a thin feature (a defect near
/// \f$ \pi \f$) a half singularity cannot be split, and at a flat vertex any quarter is fine.
class Admissible_indices
{
public:
  explicit Admissible_indices(const Triangle_mesh_arrays& m)
      : m_mesh(m), m_defect(m.number_of_vertices(), 2. * M_PI), m_fan(m.number_of_vertices(), 0)
  {
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int c = 0; c < 3; ++c) {
        const Eigen::Vector3d a = m.corner(f, (c + 1) % 3) - m.corner(f, c);
        const Eigen::Vector3d b = m.corner(f, (c + 2) % 3) - m.corner(f, c);
        m_defect[m.faces[f][c]] -= std::atan2(a.cross(b).norm(), a.dot(b));
        ++m_fan[m.faces[f][c]];
      }
  }
  /// true if v can carry the index q/4
  bool operator()(int v, int q) const
  {
    if(m_mesh.vertex_on_boundary[v]) return true;
    const double turn = 0.5 * M_PI * q - m_defect[v];
    return std::abs(turn) <= 0.5 * (0.25 * M_PI) * m_fan[v];
  }

private:
  const Triangle_mesh_arrays& m_mesh;
  std::vector<double> m_defect;
  std::vector<int> m_fan;
};

/// The mirror image of every singularity under the vertex map `symmetry`: the nearest
/// singularity of the same index within `radius` of the image, if that choice is mutual;
/// -1 where there is none (and for regular vertices).
inline std::vector<int> mirror_singularities(const Triangle_mesh_arrays& m, const Vertex_graph& graph,
                                             const std::vector<int>& quarters, const std::vector<int>& symmetry,
                                             double radius)
{
  const int nv = m.number_of_vertices();
  Bounded_dijkstra search(graph);
  std::vector<int> mirror(nv, -1);
  for(int s = 0; s < nv; ++s) {
    if(quarters[s] == 0) continue;
    double best_d = std::numeric_limits<double>::infinity();
    for(int v : search.run(symmetry[s], radius, [](int) { return true; }))
      if(quarters[v] == quarters[s] && search.distance(v) < best_d) {
        best_d = search.distance(v);
        mirror[s] = v;
      }
  }
  std::vector<int> mutual(nv, -1);
  for(int s = 0; s < nv; ++s)
    if(mirror[s] >= 0 && mirror[mirror[s]] == s) mutual[s] = mirror[s];
  return mutual;
}

/// the number of singularities without a mirror image (0 without a symmetry)
inline int singularities_without_mirror(const Triangle_mesh_arrays& m, const Vertex_graph& graph,
                                        const std::vector<int>& quarters, const std::vector<int>& symmetry,
                                        double radius)
{
  if(symmetry.empty()) return 0;
  const std::vector<int> mirror = mirror_singularities(m, graph, quarters, symmetry, radius);
  int count = 0;
  for(std::size_t v = 0; v < quarters.size(); ++v) count += quarters[v] != 0 && mirror[v] < 0;
  return count;
}

/// The moves that cancel opposite singularities closer than `radius` (greedily, closest
/// first; with a symmetry, each pair together with its mirror image) and split indices
/// beyond a quarter. A singularity marked in `focus` is cancelled with an opposite one up to
/// `focus_radius` away. `quarters` are four times the indices; paths run through interior
/// vertices. With `exact_jumps` (the period jumps are kept, not read from the turns) a pair
/// cancels whatever the angle defects of its vertices; otherwise only where both can carry
/// their new index (`Admissible_indices`).
inline std::vector<Index_move> plan_index_moves(const Triangle_mesh_arrays& m, const Vertex_graph& graph,
                                                const std::vector<int>& quarters, double radius,
                                                double split_distance, const std::vector<int>& symmetry,
                                                double mirror_radius, const std::vector<char>& frozen,
                                                const std::vector<char>& focus, double focus_radius,
                                                double merge_radius, bool exact_jumps,
                                                Singularity_simplification_report& report)
{
  const int nv = m.number_of_vertices();
  Bounded_dijkstra search(graph);
  auto interior = [&](int v) { return !m.vertex_on_boundary[v]; };
  std::vector<int> singular;
  for(int v = 0; v < nv; ++v)
    if(quarters[v] != 0) singular.push_back(v);

  const std::vector<int> mirror =
      symmetry.empty() ? std::vector<int>(nv, -1) : mirror_singularities(m, graph, quarters, symmetry, mirror_radius);

  // the candidate pairs, closest first
  std::vector<std::tuple<double, int, int> > candidates;
  auto focused = [&](int v) { return !focus.empty() && (focus[v] & 1) != 0; };
  for(int s : singular) {
    const double reach = focused(s) ? (std::max)(radius, focus_radius) : radius;
    for(int v : search.run(s, reach, interior))
      if(quarters[v] * quarters[s] < 0 && interior(v))
        candidates.emplace_back(search.distance(v), (std::min)(s, v), (std::max)(s, v));
  }
  // a pair found from both ends comes twice: the second is skipped as used
  std::sort(candidates.begin(), candidates.end());

  std::vector<Index_move> moves;
  std::vector<char> used(frozen);
  std::vector<char> cancelled(nv, 0); // took part in a cancellation of this round
  const Admissible_indices admissible(m);
  // `delta` quarters from y to x along a shortest path
  auto move = [&](int x, int y, int delta, double reach) {
    search.run(x, reach, interior);
    Index_move mv;
    mv.path = search.path_to(y);
    if(mv.path.size() < 2) return false;
    mv.delta = delta;
    moves.push_back(mv);
    return true;
  };
  auto cancel = [&](int a, int b, double d) {
    const int delta = quarters[a] > 0 ? -1 : 1;
    if(!exact_jumps && (!admissible(a, quarters[a] + delta) || !admissible(b, quarters[b] - delta))) return false;
    if(!move(a, b, delta, 2. * (std::max)(radius, d))) return false;
    used[a] = used[b] = 1;
    cancelled[a] = cancelled[b] = 1;
    ++report.cancelled_pairs;
    return true;
  };
  // a pair on the mirror plane and off it: its mirror image `c` moves to the one on the
  // plane `p`, so that one singularity of the index of c stays there, on the plane
  auto merge_on_plane = [&](int p, int c, double d) {
    if(c < 0 || used[c] || !admissible(p, quarters[c]) || !admissible(c, 0)) return false;
    if(!move(p, c, quarters[c], 2. * (std::max)(radius, d))) return false;
    used[c] = cancelled[c] = 1;
    return true;
  };
  for(const auto& [d, a, b] : candidates) {
    if(used[a] || used[b]) continue;
    if(!cancel(a, b, d)) continue;
    if(symmetry.empty()) continue;
    const int ma = mirror[a], mb = mirror[b];
    if((ma == a && mb == b) || (ma == b && mb == a)) continue; // a symmetric pair
    if(ma == a && merge_on_plane(a, mb, d)) continue;
    if(mb == b && merge_on_plane(b, ma, d)) continue;
    if(ma < 0 || mb < 0 || ma == mb || used[ma] || used[mb] || !cancel(ma, mb, d)) ++report.asymmetric_cancellations;
  }

  // merges: a focused singularity with one of the same sign closer than `merge_radius`
  // (quarter cones the grid cannot place apart) becomes one singularity of their sum at
  // one of them, the degenerate region the rounding did not find; with a symmetry, the mirror
  // couple merges too (a pair that is its own image merges once, onto one side)
  if(merge_radius > 0. && !focus.empty()) {
    std::vector<std::tuple<double, int, int> > close;
    for(int s : singular) {
      if(!focused(s) || used[s] || !interior(s)) continue;
      for(int v : search.run(s, merge_radius, interior))
        if(v != s && quarters[v] * quarters[s] > 0 && interior(v) && !used[v])
          close.emplace_back(search.distance(v), (std::min)(s, v), (std::max)(s, v));
    }
    std::sort(close.begin(), close.end());
    // onto a, or onto b if only b admits the sum
    auto merge = [&](int a, int b) {
      if(used[a] || used[b]) return false;
      if(!admissible(a, quarters[a] + quarters[b]) || !admissible(b, 0)) std::swap(a, b);
      if(!admissible(a, quarters[a] + quarters[b]) || !admissible(b, 0)) return false;
      if(!move(a, b, quarters[b], 2. * merge_radius)) return false;
      used[a] = used[b] = 1;
      ++report.merged_singularities;
      return true;
    };
    for(const auto& [d, a, b] : close) {
      if(!merge(a, b) || symmetry.empty()) continue;
      const int ma = mirror[a], mb = mirror[b];
      if(ma == b || (ma == a && mb == b)) continue; // the pair is its own image
      if(ma >= 0 && mb >= 0 && ma != mb) merge(ma, mb);
    }

    // spreads: where the mesh cannot carry the sum, the focused singularity moves to the
    // regular vertex within `merge_radius` that is farthest from the other singularities of
    // its sign, if that is at least a quarter of `merge_radius` farther than where it is
    // (`quad_mesh()` keeps the parametrization only if it has fewer defects); with a
    // symmetry, its mirror image moves to the mirror vertex; one on the plane stays
    auto clearance = [&](int v, int sign, int except) {
      double c = std::numeric_limits<double>::infinity();
      for(int t : singular)
        if(t != except && t != v && quarters[t] * sign > 0) c = (std::min)(c, (m.points[t] - m.points[v]).norm());
      return c;
    };
    // a regular interior vertex not used yet that admits the index q/4
    auto can_take = [&](int v, int q) {
      return v >= 0 && !used[v] && quarters[v] == 0 && interior(v) && admissible(v, q);
    };
    auto spread_target = [&](int s) {
      const double now = clearance(s, quarters[s], s);
      int best = -1;
      double best_clearance = now + 0.25 * merge_radius;
      for(int v : search.run(s, merge_radius, interior)) {
        if(!can_take(v, quarters[s])) continue;
        const double c = clearance(v, quarters[s], s);
        if(c > best_clearance) {
          best_clearance = c;
          best = v;
        }
      }
      return best;
    };
    // the focused singularity s moves, whole, onto the vertex v (and, with a symmetry, its
    // mirror image onto the image of v; one on the plane stays); `count` counts the moves
    auto relocate = [&](int s, int v, int& count) {
      auto one = [&](int from, int to) {
        if(to < 0 || used[from] || used[to] || !admissible(from, 0) ||
           !move(to, from, quarters[from], 2. * merge_radius))
          return false;
        used[from] = used[to] = 1;
        ++count;
        return true;
      };
      const int ms = symmetry.empty() ? -1 : mirror[s];
      if(ms == s || v < 0) return;
      if(ms < 0) {
        one(s, v);
        return;
      }
      const int mv = symmetry[v];
      if(used[ms] || mv == v || !can_take(mv, quarters[ms]) || !admissible(ms, 0)) return;
      if(one(s, v)) one(ms, mv);
    };
    for(const auto& [d, a, b] : close)
      for(int s : {a, b})
        if(!used[s] && focused(s)) relocate(s, spread_target(s), report.spread_singularities);

    // moves onto a defect: a focused singularity that none of the above changed moves onto
    // the regular defect vertex (`focus_vertices`) nearest to it within `merge_radius`: the
    // rounding wound the one-ring of that neighbor around the cone (twice around it, the
    // cone's own ring a full turn short), so the neighbor carries the cone instead. With a
    // symmetry, the mirror image moves to the mirror vertex; one on the plane stays
    auto defect = [&](int v) { return (focus[v] & 2) != 0; };
    auto defect_target = [&](int s) {
      int best = -1;
      double best_distance = std::numeric_limits<double>::infinity();
      for(int v : search.run(s, merge_radius, interior))
        if(v != s && defect(v) && can_take(v, quarters[s]) && search.distance(v) < best_distance) {
          best_distance = search.distance(v);
          best = v;
        }
      return best;
    };
    for(int s : singular)
      if(!used[s] && focused(s) && interior(s)) relocate(s, defect_target(s), report.moved_onto_defects);
  }

  std::vector<int> left(quarters);
  // splits: a quarter at a time moves to the interior regular vertex nearest to
  // `split_distance` away (`aim`); an index of +3/4 or more, which no quad vertex can carry,
  // goes to one nearest to twice, four or eight times that distance where the mesh has no
  // free vertex that close (a coarse mesh at the tip of a thin feature). With a symmetry, a
  // singularity and its mirror image split in mirror directions, and one on the plane
  // splits into a mirror couple
  auto split_target = [&](int s, bool symmetric, double& aim) {
    if(!(split_distance > 0.)) return -1;
    const double farthest = (left[s] >= 3 ? 8. : 1.) * split_distance;
    for(aim = split_distance; aim <= farthest; aim *= 2.) {
      int best = -1;
      double best_gap = std::numeric_limits<double>::infinity();
      for(int v : search.run(s, 2. * aim, interior)) {
        if(v == s || !interior(v) || quarters[v] != 0 || used[v]) continue;
        if(symmetric && !symmetry.empty() && mirror[s] == s &&
           (symmetry[v] == v || used[symmetry[v]] || quarters[symmetry[v]] != 0 || !interior(symmetry[v])))
          continue;
        const double gap = std::abs(search.distance(v) - aim);
        if(gap < best_gap) {
          best_gap = gap;
          best = v;
        }
      }
      if(best >= 0) return best;
    }
    return -1;
  };
  auto split_one = [&](int s, int target, int& q, double aim) {
    const int delta = q > 0 ? -1 : 1;
    if(target < 0 || used[target] || !admissible(s, q + delta) || !admissible(target, -delta) ||
       !move(s, target, delta, 3. * aim))
      return false;
    moves.back().required = q >= 3;
    q += delta;
    used[target] = 1;
    ++report.split_singularities;
    return true;
  };
  auto can_split = [&](int s, int target, int q, double aim) {
    const int delta = q > 0 ? -1 : 1;
    if(target < 0 || used[target] || !admissible(s, q + delta) || !admissible(target, -delta)) return false;
    search.run(s, 3. * aim, interior);
    return std::isfinite(search.distance(target));
  };
  // +3/4 and more (valence 1 or 0) is split even where an earlier attempt froze it
  auto must_split = [&](int v) { return left[v] >= 3 && !cancelled[v]; };
  for(int s : singular) {
    if((used[s] && !must_split(s)) || std::abs(left[s]) < 2 || !interior(s)) continue;
    const int ms = symmetry.empty() ? -1 : mirror[s];
    double aim = split_distance;
    while(std::abs(left[s]) >= 2) {
      const int t = split_target(s, true, aim);
      if(!can_split(s, t, left[s], aim)) break;
      if(ms == s) {
        // on the plane: both quarters at once, to t and to its mirror image
        const int q = left[s];
        const int delta = q > 0 ? -1 : 1;
        if(std::abs(q) < 2 || !can_split(s, symmetry[t], q + delta, aim) || symmetry[t] == t) break;
        split_one(s, t, left[s], aim);
        split_one(s, symmetry[t], left[s], aim);
      } else if(ms >= 0) {
        // with its mirror image, in the mirror direction
        const bool ms_free = !used[ms] || must_split(ms);
        if(!ms_free || left[ms] != left[s] || !can_split(ms, symmetry[t], left[ms], aim)) break;
        split_one(s, t, left[s], aim);
        split_one(ms, symmetry[t], left[ms], aim);
      } else {
        split_one(s, t, left[s], aim);
      }
    }
    // +3/4 or more is a quad vertex of valence 1 or 0: split without the mirror image
    while(ms >= 0 && left[s] >= 3) {
      const int t = split_target(s, false, aim);
      if(!can_split(s, t, left[s], aim) || !split_one(s, t, left[s], aim)) break;
      ++report.asymmetric_splits;
    }
    used[s] = 1;
    if(ms >= 0) used[ms] = 1;
  }
  return moves;
}

/// marks the faces with a vertex within `radius` of one of `seeds`
inline void mark_faces_near(const Triangle_mesh_arrays& m, const Vertex_graph& graph, const std::vector<int>& seeds,
                            double radius, std::vector<char>& marked)
{
  std::vector<char> near(m.number_of_vertices(), 0);
  Bounded_dijkstra search(graph);
  for(int v : seeds)
    for(int w : search.run(v, radius, [](int) { return true; })) near[w] = 1;
  for(int f = 0; f < m.number_of_faces(); ++f)
    if(near[m.faces[f][0]] || near[m.faces[f][1]] || near[m.faces[f][2]]) marked[f] = 1;
}

/// the vertices of the `marked` faces and the vertices `more`, each once, in increasing order
inline std::vector<int> vertices_of_faces(const Triangle_mesh_arrays& m, const std::vector<char>& marked,
                                          const std::vector<int>& more)
{
  std::vector<char> in(m.number_of_vertices(), 0);
  for(int f = 0; f < m.number_of_faces(); ++f)
    if(marked[f])
      for(int v : m.faces[f]) in[v] = 1;
  for(int v : more) in[v] = 1;
  std::vector<int> vertices;
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(in[v]) vertices.push_back(v);
  return vertices;
}

inline std::vector<int> marked_faces(const std::vector<char>& marked)
{
  std::vector<int> faces;
  for(std::size_t f = 0; f < marked.size(); ++f)
    if(marked[f]) faces.push_back(static_cast<int>(f));
  return faces;
}

/// the number of opposite singularities closer than `radius` (along interior vertices)
inline int count_close_opposite_pairs(const Triangle_mesh_arrays& m, const Vertex_graph& graph,
                                      const std::vector<int>& quarters, double radius)
{
  Bounded_dijkstra search(graph);
  int pairs = 0;
  for(int v = 0; v < m.number_of_vertices(); ++v) {
    if(quarters[v] == 0 || m.vertex_on_boundary[v]) continue;
    for(int w : search.run(v, radius, [&](int x) { return !m.vertex_on_boundary[x]; }))
      if(w > v && quarters[w] * quarters[v] < 0 && !m.vertex_on_boundary[w]) ++pairs;
  }
  return pairs;
}

/// Applies `moves` to the period jumps of the combed field and re-solves the angles on the
/// faces within `radius` of their paths. Returns the crosses; `region` receives the faces
/// re-solved and `mismatched` the vertices whose index is not the planned one.
///
/// With `jumps` null the result is read with the nearest rotations: where a turn exceeds 45
/// degrees the index differs from the planned one, and the region grows around it, a few
/// times. Otherwise `jumps` receives the period jumps of the result, and its indices are
/// those planned. `base`, if given with `jumps`, holds the indices of the field of `combed`
/// before the moves (as `Period_jump_field` reads it): only the vertices of the re-solved
/// faces and of the paths are computed again, the indices elsewhere cannot change.
inline std::vector<Complex> apply_index_moves(const Cross_field_shape& shape, const Index_geometry& geometry,
                                              const Vertex_graph& graph, const Combed_cross_field& combed,
                                              const std::vector<Index_move>& moves, double radius,
                                              std::vector<char>& region, std::vector<int>& mismatched,
                                              std::vector<std::array<int, 3> >* jumps = nullptr,
                                              const std::vector<int>* base = nullptr)
{
  const Triangle_mesh_arrays& m = shape.mesh();
  const int nv = m.number_of_vertices(), nf = m.number_of_faces();
  Period_jump_field field(m, geometry, shape.transports(), combed);
  for(const Index_move& move : moves) field.move_index_along(graph, move.path, move.delta);
  const std::vector<int> planned = field.planned_quarter_indices();
  region.assign(nf, 0);
  std::vector<int> seeds;
  for(const Index_move& move : moves) seeds.insert(seeds.end(), move.path.begin(), move.path.end());
  const std::vector<int> path_vertices = seeds;
  std::vector<Complex> z;
  for(int attempt = 0; attempt < 3 && !seeds.empty(); ++attempt) {
    mark_faces_near(m, graph, seeds, radius, region);
    field.relax(marked_faces(region));
    z = field.crosses();
    if(jumps) *jumps = field.period_jumps();
    std::vector<int> now;
    if(jumps && base) { // only the vertices of the re-solved faces and of the paths can differ
      now = *base;
      update_quarter_indices_with_jumps(m, shape.frames(), z, *jumps, vertices_of_faces(m, region, path_vertices),
                                        geometry, now);
    } else
      now = jumps ? quarter_indices_with_jumps(m, shape.frames(), z, *jumps, &geometry) : indices_of_crosses(shape, z);
    seeds.clear();
    for(int v = 0; v < nv; ++v)
      if(now[v] != planned[v]) seeds.push_back(v);
    radius *= 1.5;
  }
  mismatched = seeds;
  return z;
}

/// freezes the vertices within `radius` of the mirror image of a frozen vertex, so that a
/// change that is not made on one side is not made on the other either
inline void freeze_mirror_images(const Vertex_graph& graph, const std::vector<int>& symmetry, double radius,
                                 std::vector<char>& frozen)
{
  Bounded_dijkstra search(graph);
  std::vector<int> images;
  for(std::size_t v = 0; v < frozen.size(); ++v)
    if(frozen[v]) images.push_back(symmetry[v]);
  for(int v : images)
    for(int w : search.run(v, radius, [](int) { return true; })) frozen[w] = 1;
}

/// freezes the endpoints of the moves whose paths come within `radius` of a mismatched
/// vertex, except those of the required moves
inline void freeze_moves_near(const Triangle_mesh_arrays& m, const Vertex_graph& graph,
                              const std::vector<Index_move>& moves, const std::vector<int>& mismatched,
                              double radius, std::vector<char>& frozen)
{
  std::vector<char> near(m.number_of_vertices(), 0);
  Bounded_dijkstra search(graph);
  for(int v : mismatched)
    for(int w : search.run(v, radius, [](int) { return true; })) near[w] = 1;
  for(const Index_move& move : moves) {
    if(move.required) continue;
    bool close = false;
    for(int v : move.path) close = close || near[v];
    if(close) frozen[move.path.front()] = frozen[move.path.back()] = 1;
  }
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The vertex map of a pointwise self-map: every vertex goes to the vertex of largest
/// weight of its image (for `Singularity_simplification_options::vertex_symmetry`).
inline std::vector<int> symmetry_vertex_map(const Pointwise_map& self_map)
{
  std::vector<int> s(self_map.images.size());
  for(std::size_t v = 0; v < s.size(); ++v) {
    const Surface_point& p = self_map.images[v];
    const int j = static_cast<int>(std::max_element(p.weights.begin(), p.weights.end()) - p.weights.begin());
    s[v] = p.vertices[j];
  }
  return s;
}

namespace internal {

/// `simplify_singularities()`: with `jumps` null the field is read with its nearest
/// rotations (the crosses alone); otherwise `*jumps` holds the period jumps of `crosses`
/// (or is empty: the nearest rotations) and receives those of the result.
inline std::vector<Complex> simplify_singularities(const Cross_field_shape& shape, const std::vector<Complex>& crosses,
                                                   const Singularity_simplification_options& options,
                                                   Singularity_simplification_report& report,
                                                   std::vector<std::array<int, 3> >* jumps,
                                                   const Index_geometry* known_geometry = nullptr)
{
  const Triangle_mesh_arrays& m = shape.mesh();
  const int nv = m.number_of_vertices(), nf = m.number_of_faces();
  if(!(options.edge_length > 0.) || !std::isfinite(options.edge_length))
    throw Invalid_input("simplify_singularities(): the edge length must be positive");
  if(int(crosses.size()) != nf) throw Invalid_input("simplify_singularities(): one cross per face is needed");
  if(!options.vertex_symmetry.empty()) {
    if(int(options.vertex_symmetry.size()) != nv)
      throw Invalid_input("simplify_singularities(): the symmetry needs one image per vertex");
    for(int v : options.vertex_symmetry)
      if(v < 0 || v >= nv) throw Invalid_input("simplify_singularities(): a symmetry image is out of range");
  }
  for(int v : options.focus_vertices)
    if(v < 0 || v >= nv) throw Invalid_input("simplify_singularities(): a focus vertex is out of range");
  report = Singularity_simplification_report();
  CGAL::Real_timer timer;
  timer.start();
  const double h = options.edge_length * m.scale; // on the unit-area mesh
  const Vertex_graph graph(m);
  Index_geometry own_geometry;
  if(!known_geometry) own_geometry = index_geometry(m, shape.frames());
  const Index_geometry& geometry = known_geometry ? *known_geometry : own_geometry; // shared by every index below
  std::vector<Complex> z = crosses;
  std::vector<char> relaxed(nf, 0);
  std::vector<char> frozen(nv, 0);
  for(int round = 0; round < options.rounds; ++round) {
    const Combed_cross_field combed = comb_cross_field(
        m, shape.frames(), shape.transports(), z, jumps ? *jumps : std::vector<std::array<int, 3> >(), &geometry);
    if(round == 0) {
      report.singularities_before = static_cast<int>(nv - std::count(combed.index.begin(), combed.index.end(), 0));
      report.close_pairs_before =
          count_close_opposite_pairs(m, graph, combed.index, options.cancellation_distance * h);
      report.singularities_without_mirror = singularities_without_mirror(m, graph, combed.index,
                                                                                  options.vertex_symmetry, h);
    }
    // the singularities near the focus vertices reach farther
    std::vector<char> focus;
    if(!options.focus_vertices.empty()) {
      focus.assign(nv, 0);
      Bounded_dijkstra search(graph);
      for(int v : options.focus_vertices) {
        for(int w : search.run(v, h, [](int) { return true; }))
          if(combed.index[w] != 0) focus[w] |= 1; // a singularity near a defect
        // a regular defect vertex, until a singularity moved onto one (once: the next round
        // would move it back where the defect it left is)
        if(combed.index[v] == 0 && report.moved_onto_defects == 0) focus[v] |= 2;
      }
    }
    // a round whose result does not have the planned indices is made again without the
    // moves near the vertices that differ: their singularities are frozen where they are
    // the indices of the combed field as the attempts read it before their moves, computed
    // at the first attempt that has moves
    std::vector<int> base;
    Singularity_simplification_report attempt_report;
    std::vector<Complex> result;
    std::vector<std::array<int, 3> > result_jumps;
    std::vector<char> region;
    bool changed = false;
    for(int attempt = 0; attempt < 4; ++attempt) {
      attempt_report = report;
      const std::vector<Index_move> moves = plan_index_moves(
          m, graph, combed.index, options.cancellation_distance * h, options.split_high_indices ? h : 0.,
          options.vertex_symmetry, h, frozen, focus, options.focus_distance * h, options.merge_distance * h,
          jumps != nullptr, attempt_report);
      if(moves.empty()) break;
      if(jumps && base.empty()) {
        const Period_jump_field start(m, geometry, shape.transports(), combed);
        base = quarter_indices_with_jumps(m, shape.frames(), start.crosses(), start.period_jumps(), &geometry);
      }
      std::vector<int> mismatched;
      result = apply_index_moves(shape, geometry, graph, combed, moves, options.relaxation_radius * h, region,
                                 mismatched, jumps ? &result_jumps : nullptr, jumps ? &base : nullptr);
      changed = true;
      if(mismatched.empty()) break;
      freeze_moves_near(m, graph, moves, mismatched, options.cancellation_distance * h, frozen);
      if(!options.vertex_symmetry.empty()) freeze_mirror_images(graph, options.vertex_symmetry, h, frozen);
      attempt_report.index_mismatches = static_cast<int>(mismatched.size());
      changed = attempt == 3; // the last attempt is kept as it is
    }
    if(!changed) break;
    report = attempt_report;
    z.swap(result);
    if(jumps) jumps->swap(result_jumps);
    for(int f = 0; f < nf; ++f) relaxed[f] = relaxed[f] || region[f];
    ++report.rounds;
  }
  report.relaxed_faces = static_cast<int>(std::count(relaxed.begin(), relaxed.end(), char(1)));
  const std::vector<int> final_indices =
      jumps && !jumps->empty() ? quarter_indices_with_jumps(m, shape.frames(), z, *jumps, &geometry)
                               : indices_of_crosses(shape, z);
  report.singularities_after = static_cast<int>(nv - std::count(final_indices.begin(), final_indices.end(), 0));
  report.close_pairs_after =
      count_close_opposite_pairs(m, graph, final_indices, options.cancellation_distance * h);
  report.singularities_without_mirror_after =
      singularities_without_mirror(m, graph, final_indices, options.vertex_symmetry, h);
  if(report.rounds == 0) report.singularities_after = report.singularities_before;
  report.seconds = timer.time();
  return z;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Removes the structure of a cross field that is finer than the quads it is for (edge
/// length h): opposite singularities closer than `cancellation_distance` h are cancelled,
/// closest first, and indices beyond a quarter split into quarter singularities h apart.
///
/// The field is written as one angle per face with fixed period jumps (MIQ's form, Bommes
/// et al. 2009). Cancelling a pair is changing the period jumps by a quarter turn across
/// the edges of a shortest path between the two singularities: the indices are then those
/// planned, exactly, whatever the angles. The angles are re-solved (harmonic fill-in with
/// the new period jumps) on the faces within `relaxation_radius` h of the paths, and kept
/// elsewhere, so that what the field was designed for (alignment, consistency) is kept away
/// from the changes. With `vertex_symmetry`, every cancellation is made together with its
/// mirror image, so that a symmetric field stays symmetric. Up to `rounds` rounds, as long
/// as a round changes something.
///
/// The result keeps the period jumps it was given (`Cross_field::period_jumps`): on a noisy
/// or coarse mesh the re-solved field may turn by more than 45 degrees across an edge (at a
/// vertex of large angle defect whose singularity was cancelled), and its nearest rotations
/// would bring back a pair of singularities there that the period jumps do not have.
///
/// \param shape the shape the field was designed on
/// \param field the field (crosses, and period jumps if it has them)
/// \param options the edge length and the thresholds
/// \param report receives the counts before and after
/// \return the simplified field: unit crosses in the face frames, their period jumps and
///         indices, and power vectors of the lengths of `field.power` (if it has one per face)
/// \throws Invalid_input on a non-positive edge length, a wrong number of crosses
///         or period jumps, or a symmetry map of the wrong size or range
inline Cross_field simplify_singularities(const Cross_field_shape& shape, const Cross_field& field,
                                          const Singularity_simplification_options& options,
                                          Singularity_simplification_report& report)
{
  const Triangle_mesh_arrays& m = shape.mesh();
  Cross_field result;
  result.period_jumps = field.period_jumps;
  const internal::Index_geometry geometry = internal::index_geometry(m, shape.frames());
  result.crosses =
      internal::simplify_singularities(shape, field.crosses, options, report, &result.period_jumps, &geometry);
  if(result.period_jumps.empty()) // nothing changed: the nearest rotations
    result.period_jumps = internal::nearest_period_jumps(m, shape.frames(), field.crosses, &geometry);
  result.indices =
      internal::quarter_indices_with_jumps(m, shape.frames(), result.crosses, result.period_jumps, &geometry);
  const std::size_t nf = result.crosses.size();
  const bool lengths = std::size_t(field.power.size()) == 2 * nf;
  result.power.resize(2 * nf);
  for(std::size_t f = 0; f < nf; ++f) {
    const double length = lengths ? std::hypot(field.power(2 * f), field.power(2 * f + 1)) : 1.;
    const Complex p = length * power_vector(result.crosses[f]);
    result.power(2 * f) = p.real();
    result.power(2 * f + 1) = p.imag();
  }
  return result;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The same for crosses alone, read with their nearest rotations, before and after: a
/// cancellation whose re-solved field would turn by more than 45 degrees across an edge
/// (and so would not have the planned indices) is not made.
///
/// \return the unit crosses of the simplified field, in the face frames
inline std::vector<Complex> simplify_singularities(const Cross_field_shape& shape, const std::vector<Complex>& crosses,
                                                   const Singularity_simplification_options& options,
                                                   Singularity_simplification_report& report)
{
  return internal::simplify_singularities(shape, crosses, options, report, nullptr);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `simplify_singularities()` of a field with a chain of named parameters in place of the
/// options (`singularity_simplification_options(np)`), e.g.
/// `parameters::edge_length(h).vertex_symmetry(s)`.
template <class NamedParameters, class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
Cross_field simplify_singularities(const Cross_field_shape& shape, const Cross_field& field, const NamedParameters& np,
                                   Singularity_simplification_report& report)
{
  return simplify_singularities(shape, field, singularity_simplification_options(np), report);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
