// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 6b of `integer_grid_parametrization()`: the local re-rounding of the cones at the
// winding defects that the untangling leaves.
//
// A winding defect (`winding_defects()`) is a vertex whose one-ring, every face of it
// positive, turns by a wrong multiple of a quarter: typically a -1/4 cone whose ring covers
// one quadrant instead of five, and a regular vertex beside it whose ring covers eight. The
// map is locally a branched cover. No continuous motion of the map that keeps the faces
// positive changes a winding, so neither the stiffening nor the untangling can repair it.
// The defect was made by the greedy rounding: the grid point a cone was rounded to, next to
// the grid points of the cones of its cluster, leaves the map no unfolded way around them.
// This stage moves such a cone to a neighboring grid point (one unit in u, v or both), solves
// the continuous unknowns around it again and untangles, and keeps the move if the defects
// (folds and windings, `layout_defects()`) go down.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_CONE_REROUNDING_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_CONE_REROUNDING_H

#include <CGAL/Consistent_cross_fields/internal/Integer_grid_stages.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_grid_system.h>
#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// A move of the cone at a vertex on the grid: two free integer unknowns \f$ y_{k_0}, y_{k_1}
/// \f$ whose coefficients B in the two variables of a wedge of the cone form a unimodular
/// 2x2 matrix, so that \f$ \Delta y = B^{-1} (\Delta u, \Delta v) \f$ is integral and moves
/// the wedge by \f$ (\Delta u, \Delta v) \f$ (its other copies by integer steps of their
/// own, as the seams' translations change, and whatever else the constraints tie to these
/// unknowns with it).
struct Cone_move
{
  std::array<int, 2> unknown{{-1, -1}};
  std::array<std::array<double, 2>, 2> inverse{{{{0., 0.}}, {{0., 0.}}}}; ///< \f$ B^{-1} \f$
  int touched = 0; ///< variables the two unknowns enter (the smaller, the more local the move)

  /// adds \f$ B^{-1} (du, dv) \f$ to the two unknowns of y
  void apply(Eigen::VectorXd& y, int du, int dv) const
  {
    for(int r = 0; r < 2; ++r) y(unknown[r]) += inverse[r][0] * du + inverse[r][1] * dv;
  }
};

/// The moves of the cone at vertex s, the most local first (fewest variables touched), at
/// most `max_moves`, each pair of unknowns once (the copies of the cone across its seams
/// give the same pair, rotated): empty if its wedges are pinned or tied to the integers by
/// other than unimodular combinations. A pair is a move only if B is integral and the two
/// unknowns enter every integer variable with integral coefficients, so that every integer
/// stays integral (not so where the eliminator left fractional coefficients,
/// `Grid_constraints::non_unimodular_constraints`).
inline std::vector<Cone_move> cone_moves(const Grid_unknowns& u, const Grid_constraints& c, int s,
                                         std::size_t max_moves = 2)
{
  typedef Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator Row;
  auto integral = [](double a) { return std::abs(a - std::nearbyint(a)) < 1e-12; };
  // the unknown enters every integer variable with an integral coefficient
  auto keeps_integers = [&](int k) {
    for(Sparse_matrix::InnerIterator it(c.N, k); it; ++it)
      if(u.is_integer[it.row()] && !integral(it.value())) return false;
    return true;
  };
  auto coefficient = [&](int row, int k) {
    for(Row it(c.Nr, row); it; ++it)
      if(it.col() == k) return it.value();
    return 0.;
  };
  std::vector<Cone_move> moves;
  for(int w = 0; w < u.number_of_wedges; ++w) {
    if(u.wedge_vertex[w] != s) continue;
    std::vector<int> columns;
    for(int a = 0; a < 2; ++a)
      for(Row it(c.Nr, 2 * w + a); it; ++it)
        if(c.is_integer[it.col()] && it.value() != 0.) columns.push_back(static_cast<int>(it.col()));
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    for(std::size_t i = 0; i < columns.size(); ++i)
      for(std::size_t j = i + 1; j < columns.size(); ++j) {
        const int k0 = columns[i], k1 = columns[j];
        const double b00 = coefficient(2 * w, k0), b01 = coefficient(2 * w, k1);
        const double b10 = coefficient(2 * w + 1, k0), b11 = coefficient(2 * w + 1, k1);
        const double det = b00 * b11 - b01 * b10;
        if(std::abs(std::abs(det) - 1.) > 1e-12) continue;
        if(!integral(b00) || !integral(b01) || !integral(b10) || !integral(b11)) continue;
        if(!keeps_integers(k0) || !keeps_integers(k1)) continue;
        bool seen = false;
        for(const Cone_move& other : moves) seen = seen || (other.unknown[0] == k0 && other.unknown[1] == k1);
        if(seen) continue;
        Cone_move m;
        m.unknown = {{k0, k1}};
        m.inverse = {{{{b11 / det, -b01 / det}}, {{-b10 / det, b00 / det}}}};
        m.touched = static_cast<int>(c.N.col(k0).nonZeros() + c.N.col(k1).nonZeros());
        moves.push_back(m);
      }
  }
  std::stable_sort(moves.begin(), moves.end(),
                   [](const Cone_move& a, const Cone_move& b) { return a.touched < b.touched; });
  if(moves.size() > max_moves) moves.resize(max_moves);
  return moves;
}

/// The faces around every vertex a wedge of which the move changes (through the columns of N
/// of its two unknowns).
inline std::vector<char> faces_moved_by(const Triangle_mesh_arrays& m, const Grid_unknowns& u,
                                        const Grid_constraints& c, const Cone_move& move)
{
  std::vector<char> vertex(m.number_of_vertices(), 0);
  for(int k : move.unknown)
    for(Sparse_matrix::InnerIterator it(c.N, k); it; ++it)
      if(it.row() < 2 * u.number_of_wedges) vertex[u.wedge_vertex[it.row() / 2]] = 1;
  std::vector<char> faces(m.number_of_faces(), 0);
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int v : m.faces[f])
      if(vertex[v]) faces[f] = 1;
  return faces;
}

/// The interior singular vertices within `rings` rings (through edges) of the vertices in
/// `defects`, the defects themselves included, in increasing order. `vertex_faces` gives
/// the faces around each vertex (`Grid_regions::vertex_faces()`); the rings grow from the
/// vertices added last.
inline std::vector<int> cones_near(const Triangle_mesh_arrays& m, const Cut_mesh& cm,
                                   const std::vector<std::vector<int> >& vertex_faces, const std::vector<int>& defects,
                                   int rings)
{
  const int nv = m.number_of_vertices();
  std::vector<char> in(nv, 0);
  std::vector<int> front;
  for(int v : defects)
    if(!in[v]) {
      in[v] = 1;
      front.push_back(v);
    }
  for(int r = 0; r < rings && !front.empty(); ++r) {
    std::vector<int> next;
    for(int v : front)
      for(int f : vertex_faces[v])
        for(int w : m.faces[f])
          if(!in[w]) {
            in[w] = 1;
            next.push_back(w);
          }
    front.swap(next);
  }
  std::vector<int> out;
  for(int v = 0; v < nv; ++v)
    if(in[v] && cm.index[v] != 0 && !m.vertex_on_boundary[v]) out.push_back(v);
  return out;
}

/// What the re-rounding did.
struct Cone_rerounding_report
{
  int cones_tried = 0; ///< cones near the winding defects that could be moved
  int trials = 0;      ///< moves tried (a cone to one of its 8 neighboring grid points)
  int moves_kept = 0;  ///< moves kept
  int defects_before = 0, defects_after = 0; ///< `layout_defects()` before and after
};

/// A map of the re-rounding: its free unknowns, its degenerate faces (`degenerate_faces()`,
/// which a move of the integers changes) and its defects (`layout_defects()`).
struct Rerounded_map
{
  Eigen::VectorXd y;
  std::vector<char> degenerate;
  int defects = 0;
};

/// The defects (`layout_defects()`) of maps that differ from a reference map only in a few
/// free unknowns, judged where they change: the faces whose corners move and the vertices
/// around them. A step of the re-rounding then costs what it changes, not the whole map (the
/// map's parameters, degenerate faces, folds and windings are O(faces) each). The answer is
/// the reference's count minus what the changed faces and vertices had, plus what they have
/// in the new map; the degenerate faces are judged by `degenerate_faces()`'s rule, with the
/// wedges that depend on the integers alone found once.
class Local_defects
{
public:
  /// `regions` gives the faces around each vertex (`Grid_regions::vertex_faces()`)
  Local_defects(const Triangle_mesh_arrays& m, const Grid_energy& energy, const Cut_mesh& cm, const Grid_unknowns& u,
                const Grid_constraints& c, const Grid_regions& regions)
      : m_mesh(m), m_energy(energy), m_cm(cm), m_c(c), m_nw(u.number_of_wedges),
        m_wedge_faces(u.number_of_wedges), m_vertex_faces(regions.vertex_faces()),
        m_pinned(pinned_coordinates(c, u.number_of_wedges)), m_wedge_seen(u.number_of_wedges, 0),
        m_face_seen(m.number_of_faces(), 0), m_vertex_seen(m.number_of_vertices(), 0)
  {
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i) m_wedge_faces[cm.wedge[3 * f + i]].push_back(f);
  }

  /// The reference map: its free unknowns, their parameters and its defects.
  void set_reference(const Eigen::VectorXd& y, int defects)
  {
    m_y = y;
    m_x = m_c.parameters(y);
    m_defects = defects;
  }
  /// the parameters \f$ N y + d \f$ of the reference map
  const Eigen::VectorXd& reference_parameters() const { return m_x; }

  /// The defects of the map `z`, which differs from the reference only in the free unknowns
  /// `unknowns` (others may be listed too).
  int defects(const Eigen::VectorXd& z, const std::vector<int>& unknowns)
  {
    // the wedges whose parameters change
    for(int j : unknowns) {
      if(z(j) == m_y(j)) continue;
      for(Sparse_matrix::InnerIterator it(m_c.N, j); it; ++it) {
        const int w = static_cast<int>(it.row()) / 2;
        if(w < m_nw && !m_wedge_seen[w]) {
          m_wedge_seen[w] = 1;
          m_wedges.push_back(w);
        }
      }
    }
    // the faces whose corners change, and their vertices
    std::vector<int> faces, vertices;
    for(int w : m_wedges)
      for(int f : m_wedge_faces[w])
        if(!m_face_seen[f]) {
          m_face_seen[f] = 1;
          faces.push_back(f);
        }
    for(int f : faces)
      for(int v : m_mesh.faces[f])
        if(!m_vertex_seen[v]) {
          m_vertex_seen[v] = 1;
          vertices.push_back(v);
        }
    const int before = local_count(faces, vertices);
    // the new values of the rows that change in place, counted, then the reference restored
    std::vector<double> saved;
    saved.reserve(2 * m_wedges.size());
    for(int w : m_wedges)
      for(int r = 2 * w; r < 2 * w + 2; ++r) {
        saved.push_back(m_x(r));
        double v = m_c.d(r);
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(m_c.Nr, r); it; ++it)
          v += it.value() * z(it.col());
        m_x(r) = v;
      }
    const int after = local_count(faces, vertices);
    std::size_t k = 0;
    for(int w : m_wedges)
      for(int r = 2 * w; r < 2 * w + 2; ++r) m_x(r) = saved[k++];
    for(int w : m_wedges) m_wedge_seen[w] = 0;
    for(int f : faces) m_face_seen[f] = 0;
    for(int v : vertices) m_vertex_seen[v] = 0;
    m_wedges.clear();
    return m_defects - before + after;
  }

private:
  // the folds among `faces` and the winding defects among `vertices` in the current m_x, by
  // the rules of `folded_faces()` (with `degenerate_faces()`'s) and `winding_defects()`
  int local_count(const std::vector<int>& faces, const std::vector<int>& vertices) const
  {
    int count = 0;
    for(int f : faces)
      count += face_is_folded(m_energy, m_cm.wedge, face_is_degenerate(m_cm.wedge, m_pinned, m_x, f), m_x, f);
    for(int v : vertices) {
      if(m_mesh.vertex_on_boundary[v]) continue;
      double angle = 0.;
      bool skip = false;
      for(int f : m_vertex_faces[v]) {
        const int i = m_mesh.faces[f][0] == v ? 0 : m_mesh.faces[f][1] == v ? 1 : 2;
        add_corner_angle(corner_parameters(m_cm.wedge, m_x, f), i, angle, skip);
      }
      count += !skip && winds_wrongly(angle, m_cm.index[v]);
    }
    return count;
  }

  const Triangle_mesh_arrays& m_mesh;
  const Grid_energy& m_energy;
  const Cut_mesh& m_cm;
  const Grid_constraints& m_c;
  int m_nw;
  std::vector<std::vector<int> > m_wedge_faces;
  const std::vector<std::vector<int> >& m_vertex_faces;
  std::vector<char> m_pinned, m_wedge_seen, m_face_seen, m_vertex_seen;
  std::vector<int> m_wedges;
  Eigen::VectorXd m_y, m_x;
  int m_defects = 0;
};

/// the map y with its degenerate faces and defects
inline Rerounded_map rerounded_map(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Grid_unknowns& u,
                                   const Grid_constraints& c, const Grid_energy& energy, Eigen::VectorXd y)
{
  Rerounded_map r;
  r.y = std::move(y);
  const Eigen::VectorXd x = c.parameters(r.y);
  r.degenerate = degenerate_faces(cm.wedge, u.number_of_wedges, c, x);
  std::vector<char> marked;
  r.defects = layout_defects(m, energy, cm, r.degenerate, x, marked);
  return r;
}

/// Re-rounds the cones near the winding defects of y (see the top of this file), on the
/// energy of the map (`energy`, with the weights of its stiffening). Each movable cone
/// within `rings` rings (`Grid_regions::scaled_rings()` of them) of a winding defect is tried
/// once, in turn: the eight neighboring grid points for each of its most local moves
/// (`cone_moves()`), the integer unknowns moved
/// and the continuous unknowns within `solve_rings` rings of what they move solved again (one
/// factorization per move, `Local_solver`). The `untangled_per_cone` steps with the fewest
/// defects then have the folds among the faces that changed untangled (`untangle_folds()`,
/// the cost of the stage), and the best of them is kept if it leaves fewer defects
/// (`layout_defects()`, with the degenerate faces of each map) than there are, and if the
/// energy of the map stays within `1 + max_energy_growth` times what it was before the stage.
/// (On the sweep's meshes the moves kept change it by -5% to +5%; where the grid is as
/// coarse as the mesh, a unit step stretches the whole map, 100 times its energy.) The stage stops
/// when no winding defect is left, when every cone near the defects has been tried, or before
/// a cone whose steps would take the trials beyond `max_trials` (a map wound wrongly all
/// over, which this stage does not repair, then costs a bounded time). The integers stay
/// exactly integral. Returns the defects left; `degenerate` becomes the degenerate faces of
/// the map returned.
template <class EigenSolver>
int reround_cones(const Triangle_mesh_arrays& m, const Cut_mesh& cm, const Grid_unknowns& u,
                  const Grid_constraints& c, const Grid_regions& regions, std::vector<char>& degenerate, double h,
                  const Grid_energy& energy, Eigen::VectorXd& y, Cone_rerounding_report& report, int max_trials,
                  std::size_t untangled_per_cone = 2, int rings = 2, int solve_rings = 8,
                  double max_energy_growth = 0.25)
{
  const int nf = m.number_of_faces();
  Rerounded_map current = rerounded_map(m, cm, u, c, energy, y);
  Local_defects local_defects(m, energy, cm, u, c, regions);
  local_defects.set_reference(current.y, current.defects);
  const double max_energy = (1. + max_energy_growth) * energy.energy(c.parameters(y));
  report.defects_before = current.defects;
  std::vector<char> tried(m.number_of_vertices(), 0);
  bool budget_left = true;
  for(bool moved = true; moved && budget_left;) {
    moved = false;
    const std::vector<int> windings = winding_defects(m, cm, c.parameters(current.y));
    if(windings.empty()) break;
    for(int s : cones_near(m, cm, regions.vertex_faces(), windings, regions.scaled_rings(rings))) {
      if(tried[s]) continue;
      tried[s] = 1;
      const std::vector<Cone_move> moves = cone_moves(u, c, s);
      if(moves.empty()) continue;
      if(report.trials + 8 * static_cast<int>(moves.size()) > max_trials) {
        budget_left = false;
        break;
      }
      ++report.cones_tried;
      // every step solved and ranked by its defects before any untangling (judged where it
      // changes the map, `Local_defects`); the best few kept
      std::vector<std::pair<int, Eigen::VectorXd> > ranked;
      for(const Cone_move& move : moves) {
        const Grid_region region = regions.region(faces_moved_by(m, u, c, move), solve_rings);
        Local_solver<EigenSolver> local(energy, c, region);
        std::vector<int> changed_unknowns = region.unknowns;
        changed_unknowns.insert(changed_unknowns.end(), move.unknown.begin(), move.unknown.end());
        for(int du = -1; du <= 1; ++du)
          for(int dv = -1; dv <= 1; ++dv) {
            if(du == 0 && dv == 0) continue;
            ++report.trials;
            Eigen::VectorXd z = current.y;
            move.apply(z, du, dv);
            local.solve(z);
            const int d = local_defects.defects(z, changed_unknowns);
            auto at = std::upper_bound(ranked.begin(), ranked.end(), d,
                                       [](int dd, const std::pair<int, Eigen::VectorXd>& b) { return dd < b.first; });
            if(std::size_t(at - ranked.begin()) < untangled_per_cone) ranked.insert(at, std::make_pair(d, std::move(z)));
            if(ranked.size() > untangled_per_cone) ranked.pop_back();
          }
      }
      std::vector<Rerounded_map> best;
      for(auto& r : ranked) best.push_back(rerounded_map(m, cm, u, c, energy, std::move(r.second)));
      const Eigen::VectorXd& x0 = local_defects.reference_parameters();
      Rerounded_map kept;
      kept.defects = current.defects;
      for(Rerounded_map& r : best) {
        // the folds among the faces whose parameters the step changed
        const Eigen::VectorXd x1 = c.parameters(r.y);
        std::vector<char> changed(nf, 0);
        for(int f = 0; f < nf; ++f)
          for(int i = 0; i < 3; ++i) {
            const int w = cm.wedge[3 * f + i];
            if(x0(2 * w) != x1(2 * w) || x0(2 * w + 1) != x1(2 * w + 1)) changed[f] = 1;
          }
        untangle_folds(energy, cm, c, regions, r.degenerate, h, r.y, 32, &changed);
        Rerounded_map untangled = rerounded_map(m, cm, u, c, energy, std::move(r.y));
        if(untangled.defects < kept.defects && energy.energy(c.parameters(untangled.y)) <= max_energy)
          kept = std::move(untangled);
      }
      if(kept.defects < current.defects) {
        current = std::move(kept);
        local_defects.set_reference(current.y, current.defects);
        ++report.moves_kept;
        moved = true;
        break; // the windings changed: look again
      }
    }
  }
  y = current.y;
  degenerate = current.degenerate;
  report.defects_after = current.defects;
  return current.defects;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_CONE_REROUNDING_H
