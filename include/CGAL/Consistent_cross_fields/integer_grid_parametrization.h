// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTEGER_GRID_PARAMETRIZATION_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTEGER_GRID_PARAMETRIZATION_H

#include <CGAL/Consistent_cross_fields/exceptions.h>
#include <CGAL/Consistent_cross_fields/named_parameters.h>

#include <CGAL/Consistent_cross_fields/Cross_field.h>
#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Seamless_parametrization.h>
#include <CGAL/Consistent_cross_fields/Sparse_solver_traits.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/internal/Cone_rerounding.h>
#include <CGAL/Consistent_cross_fields/internal/Feature_lines.h>
#include <CGAL/Consistent_cross_fields/internal/Grid_sizing.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_grid_stages.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_grid_system.h>

#include <CGAL/Real_timer.h>

#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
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
  /// where the surface bends fast, the quads get the edge length at most
  /// `curvature_sizing` times the radius of curvature, down to `min_size_ratio` times the
  /// edge length (0: the same edge length everywhere). 1 (about six quads around a tube)
  /// removes most folds on thin features (see the manual, Curvature sizing)
  double curvature_sizing = 0.;
  /// the smallest edge length the curvature sizing asks for, as a fraction of `edge_length`
  double min_size_ratio = 0.25;
  /// empty, or one factor in (0, 1] per face of the mesh: the quads over face f get at most
  /// that fraction of the edge length (times the curvature sizing's, if any). `quad_mesh()`
  /// gives it where the quads of a first extraction stay poor (see
  /// `Quad_mesh_options::refinement_rounds`)
  std::vector<double> face_sizes;
  /// empty, or a map of the vertices onto themselves (a mirror symmetry,
  /// `symmetry_vertex_map()`): the sizes of the curvature sizing are then made symmetric
  /// under it, so that a symmetric design is sized the same on both sides
  std::vector<int> vertex_symmetry;
  /// sharp edges become integer iso-lines (feature lines, as in MIQ), so that a row of quad
  /// edges follows them: interior edges whose faces turn by at least this many degrees,
  /// where the crosses of both faces have an axis within `feature_alignment` degrees of the
  /// edge, in chains at least one edge length long (0: none)
  double feature_angle = 0.;
  /// how far, in degrees, the crosses may turn away from a sharp edge that becomes a
  /// feature line (see `feature_angle`)
  double feature_alignment = 20.;
  /// vertices near which no edge is a feature line: within `feature_release_radius` edge
  /// lengths of them (`quad_mesh()` releases the feature lines near the defects of a first
  /// parametrization)
  std::vector<int> feature_release_vertices;
  /// see `feature_release_vertices`
  double feature_release_radius = 2.;
  /// remove the fold-overs that the stiffening leaves with a barrier energy (the integers and
  /// the seams held exactly)
  bool untangle = true;
  /// with `untangle`, move the cones next to the winding defects that the untangling leaves
  /// to a neighboring grid point where that leaves fewer defects (the end of stage 6 of
  /// `integer_grid_parametrization()`)
  bool reround_cones = true;
  /// the moves of cones the re-rounding tries at most (8 neighboring grid points per move;
  /// see `reround_cones`): a bound on its time where the map winds wrongly all over. Each
  /// move still costs a few passes over the whole map, so the bound is lowered to 2 million
  /// over the number of faces where that is smaller (at least 8)
  int max_rerounding_trials = 96;
  /// told of the progress of long stages
  std::function<void(const std::string&, double)> progress;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The options that a chain of named parameters asks for: those it names
/// (`edge_length`, `stiffening_iterations`, `curvature_sizing`, `min_size_ratio`,
/// `face_sizes`, `vertex_symmetry`, `feature_angle`, `feature_alignment`,
/// `feature_release_vertices`, `feature_release_radius`, `untangle`, `reround_cones`,
/// `max_rerounding_trials`, `progress_callback`; see \ref PkgConsistentCrossFieldsNamedParameters),
/// the others as in `defaults`.
template <class NamedParameters>
Parametrization_options parametrization_options(const NamedParameters& np,
                                                Parametrization_options defaults = Parametrization_options())
{
  namespace np_ = Consistent_cross_fields::internal_np;
  Parametrization_options& o = defaults;
  internal::read_parameter(np, np_::edge_length, o.edge_length);
  internal::read_parameter(np, np_::stiffening_iterations, o.stiffening_iterations);
  internal::read_parameter(np, np_::curvature_sizing, o.curvature_sizing);
  internal::read_parameter(np, np_::min_size_ratio, o.min_size_ratio);
  internal::read_parameter(np, np_::face_sizes, o.face_sizes);
  internal::read_parameter(np, np_::vertex_symmetry, o.vertex_symmetry);
  internal::read_parameter(np, np_::feature_angle, o.feature_angle);
  internal::read_parameter(np, np_::feature_alignment, o.feature_alignment);
  internal::read_parameter(np, np_::feature_release_vertices, o.feature_release_vertices);
  internal::read_parameter(np, np_::feature_release_radius, o.feature_release_radius);
  internal::read_parameter(np, np_::untangle, o.untangle);
  internal::read_parameter(np, np_::reround_cones, o.reround_cones);
  internal::read_parameter(np, np_::max_rerounding_trials, o.max_rerounding_trials);
  internal::read_parameter(np, np_::progress_callback, o.progress);
  return o;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// What the parametrization computed, and how long each stage took.
struct Parametrization_report
{
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran
  int singularities = 0;         ///< vertices of nonzero index, from the combed field
  int index_mismatches = 0;      ///< vertices whose index differs from the field's `indices`
  int cut_edges = 0;             ///< interior edges of the cut graph
  int feature_edges = 0;         ///< edges held on an integer iso-line (`Parametrization_options::feature_angle`)
  int wedges = 0;                ///< vertex copies of the cut-open mesh
  int integer_variables = 0;     ///< free integer unknowns that were rounded
  int rounding_steps = 0;        ///< factorizations of the greedy rounding
  int inconsistent_constraints = 0; ///< constraints that contradict the others (0 if valid)
  int seam_mismatches = 0;       ///< copies of a vertex whose values break an exact transition (0 if valid)
  int non_unimodular_constraints = 0; ///< integer constraints without a unit coefficient (may stay fractional)
  int flipped_triangles = 0;     ///< faces of non-positive parameter area at the end, other than the degenerate ones
  /// faces with two corners on the same point of the parameter domain (two singularities
  /// rounded onto one grid point): a degenerate region, not a fold; `quad_mesh()` merges
  /// those corners before the extraction. Also the ears (faces with two boundary edges)
  /// whose boundary edges lie on one integer line, laid flat on it with their tip between
  /// their other two corners: `extract_quad_mesh()` puts the quad vertices of their third
  /// edge on their boundary edges
  int degenerate_triangles = 0;
  int stiffening_steps = 0;      ///< re-solves of the local stiffening
  int flipped_before_untangling = 0; ///< faces still folded after the stiffening, before the untangling
  /// interior vertices whose one-ring winds around them a wrong number of times (a cone of
  /// another angle than the index gives, with or without a fold around it; 0 if valid)
  int winding_defects = 0;
  /// cones moved to a neighboring grid point at the winding defects that the untangling
  /// leaves (a branched cover that no motion of the map with positive faces repairs; see
  /// `Parametrization_options::reround_cones`), of `rerounding_trials` moves tried
  int rerounded_cones = 0;
  int rerounding_trials = 0; ///< see `rerounded_cones`
  /// the vertices where the map fails, sorted: those of the flipped triangles and the
  /// winding defects (empty if valid). `quad_mesh()` cancels the singularities near them.
  std::vector<int> defect_vertices;
  double curvature_sizing = 0.;  ///< `Parametrization_options::curvature_sizing` used (0: none)
  double smallest_size = 1.;     ///< the smallest size factor of a face (its edge length over h)
  double resized_area = 0.;      ///< the share of the area whose size factor is below 0.99
  double energy = 0.;            ///< \f$ \sum_f A_f |\nabla x_f - X_f/h|^2 \f$, A_f on the unit-area mesh
  double max_rounding_distance = 0.; ///< how far the rounded variables moved, at most
};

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
///    round with the fewest folds, stop when two rounds in a row do not reduce them. Here and
///    below, on a triangulation finer than a quarter of the edge length h (mean edge e), the
///    rings are multiplied by h / 4e (and rounded), so that a region covers as much of the
///    surface, in quads, whatever the resolution of the input.
/// 6. Untangling (`Parametrization_options::untangle`): what the stiffening leaves folded is
///    unfolded by L-BFGS on a regularized barrier energy (Garanzha et al. 2021) over the
///    continuous unknowns within 3, 6 and 12 rings of the folds, as long as a larger region
///    helps; the integers, seams and boundary lines stay exact.
///    Where a ring still turns by a wrong multiple of a quarter (a winding defect: a -1/4
///    cone opened on one quadrant, its missing turn on a regular vertex beside it, every
///    face positive), no motion of the continuous unknowns can repair it: the cones near it
///    are moved to each of their eight neighboring grid points in turn, the map around solved
///    and untangled again, and the move that leaves the fewest folds and winding defects is
///    kept if it leaves fewer than before (`Parametrization_options::reround_cones`,
///    `Parametrization_report::rerounded_cones`).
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
/// \param period_jumps empty, or the period jumps of `crosses` (`Cross_field::period_jumps`),
///        kept instead of the nearest rotations of step 1
/// \return the parametrization, one chart per face
///
/// Throws `Invalid_input` on a non-positive edge length, a feature angle out of
/// [0, 180), a feature alignment out of [0, 45], a negative feature release radius or a
/// negative `max_rerounding_trials`,
/// `std::runtime_error` if a factorization fails.
template <class EigenSolver = Default_parametrization_solver>
Seamless_parametrization integer_grid_parametrization(const Cross_field_shape& shape,
                                                      const std::vector<Complex>& crosses,
                                                      const std::vector<int>& field_indices,
                                                      const Parametrization_options& options,
                                                      Parametrization_report& report,
                                                      const std::vector<std::array<int, 3> >& period_jumps = {})
{
  const Triangle_mesh_arrays& m = shape.mesh();
  const Face_frames& frames = shape.frames();
  const int nf = m.number_of_faces(), nv = m.number_of_vertices();
  if(!(options.edge_length > 0.) || !std::isfinite(options.edge_length))
    throw Invalid_input("the edge length must be positive");
  if(int(crosses.size()) != nf) throw Invalid_input("one cross per face is needed");
  if(!period_jumps.empty() && int(period_jumps.size()) != nf)
    throw Invalid_input("the period jumps need one entry per face");
  if(!(options.feature_angle >= 0. && options.feature_angle < 180.))
    throw Invalid_input("the feature angle must be in [0, 180) degrees");
  if(!(options.feature_alignment >= 0. && options.feature_alignment <= 45.))
    throw Invalid_input("the feature alignment must be in [0, 45] degrees");
  if(!options.face_sizes.empty()) {
    if(int(options.face_sizes.size()) != nf) throw Invalid_input("the face sizes must have one entry per face");
    for(double factor : options.face_sizes)
      if(!(factor > 0. && factor <= 1.)) throw Invalid_input("the face sizes must lie in (0, 1]");
  }
  if(!(options.feature_release_radius >= 0.) || !std::isfinite(options.feature_release_radius))
    throw Invalid_input("the feature release radius must be finite and at least 0");
  if(options.max_rerounding_trials < 0) throw Invalid_input("the re-rounding trials must be non-negative");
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
  const internal::Cut_mesh cm = internal::cut_mesh(m, frames, shape.transports(), crosses, period_jumps);
  for(int v = 0; v < nv; ++v) {
    if(cm.index[v] != 0) ++report.singularities;
    if(v < int(field_indices.size()) && field_indices[v] != cm.index[v]) ++report.index_mismatches;
  }
  report.cut_edges = cm.interior_cut_edges;
  report.wedges = cm.number_of_wedges;
  lap("cut graph");

  // 3. sizes, feature lines, unknowns and constraints: x = N y + d
  std::vector<double> size; // empty: the edge length everywhere
  report.curvature_sizing = std::max(0., options.curvature_sizing);
  if(options.curvature_sizing > 0.) {
    size = internal::curvature_sizing(m, frames, h, options.curvature_sizing, options.min_size_ratio);
    if(!options.vertex_symmetry.empty()) {
      if(int(options.vertex_symmetry.size()) != nv)
        throw Invalid_input("the vertex symmetry must have one entry per vertex");
      internal::symmetrize_face_sizes(m, frames, options.vertex_symmetry, size);
    }
  }
  if(!options.face_sizes.empty()) {
    if(size.empty()) size.assign(nf, 1.);
    for(int f = 0; f < nf; ++f) size[f] *= options.face_sizes[f];
  }
  if(!size.empty()) {
    double area = 0., resized = 0.;
    for(int f = 0; f < nf; ++f) {
      report.smallest_size = std::min(report.smallest_size, size[f]);
      area += frames.area(f);
      if(size[f] < 0.99) resized += frames.area(f);
    }
    report.resized_area = area > 0. ? resized / area : 0.;
  }
  std::vector<std::array<char, 3> > feature;
  if(options.feature_angle > 0.) {
    std::vector<char> singular(nv, 0);
    for(int v = 0; v < nv; ++v) singular[v] = cm.index[v] != 0;
    feature = internal::feature_edges(
        m, frames, cm.combed, options.feature_angle * M_PI / 180., options.feature_alignment * M_PI / 180., h, size,
        internal::vertices_near(m, options.feature_release_vertices, options.feature_release_radius * h), singular);
    for(const auto& e : feature) report.feature_edges += e[0] + e[1] + e[2];
    report.feature_edges /= 2;
  }
  const internal::Grid_unknowns unknowns = internal::grid_unknowns(m, cm, feature);
  const internal::Grid_constraints constraints = internal::eliminate_grid_constraints(m, frames, cm, unknowns);
  report.inconsistent_constraints = constraints.inconsistent_constraints;
  report.non_unimodular_constraints = constraints.non_unimodular_constraints;
  lap("constraints");
  internal::Grid_energy energy(m, frames, cm, unknowns.number_of_variables, h);
  if(!size.empty()) energy.set_sizes(size);
  report.integer_variables = static_cast<int>(constraints.integers.size());

  // 4. greedy rounding
  Eigen::VectorXd y = Eigen::VectorXd::Zero(constraints.number_of_free_unknowns());
  if(y.size() > 0) {
    progress("solving the parametrization", 0.);
    Sparse_matrix K;
    Eigen::VectorXd rhs;
    energy.reduced_system(constraints.N, constraints.d, K, rhs);
    internal::Greedy_rounding_report rounding;
    y = internal::greedy_rounding<EigenSolver>(K, rhs, constraints.integers, rounding,
                                               [&](double t) { progress("rounding the parametrization", t); });
    report.rounding_steps = rounding.steps;
    report.max_rounding_distance = rounding.max_rounding_distance;
  }
  lap("rounding");

  // 5. local stiffening, the degenerate faces aside
  const internal::Grid_regions regions(m, cm, unknowns, constraints, internal::ring_scale(m, h));
  std::vector<char> degenerate =
      internal::degenerate_faces(cm.wedge, unknowns.number_of_wedges, constraints, constraints.parameters(y));
  report.flipped_before_untangling = internal::stiffen_folds<EigenSolver>(
      m, cm, constraints, regions, degenerate, h, options.stiffening_iterations, energy, y, report.stiffening_steps,
      [&](double t) { progress("stiffening fold-overs", t); });
  lap("stiffening");

  // 6. untangling: what the stiffening left folded is unfolded with a barrier energy, the
  // integers and the seams held exactly
  if(report.flipped_before_untangling > 0 && options.untangle) {
    progress("untangling fold-overs", 0.);
    internal::untangle_folds(energy, cm, constraints, regions, degenerate, h, y);
    lap("untangling");
  }

  // 6b. re-rounding: a cone next to a winding defect moved to a neighboring grid point
  if(options.untangle && options.reround_cones &&
     !internal::winding_defects(m, cm, constraints.parameters(y)).empty()) {
    progress("re-rounding the cones at winding defects", 0.);
    internal::Cone_rerounding_report rerounding;
    // each move costs a few passes over the map: at most about 2 million face visits in all
    const int trials = (std::min)(options.max_rerounding_trials, (std::max)(8, 2000000 / (std::max)(nf, 1)));
    internal::reround_cones<EigenSolver>(m, cm, unknowns, constraints, regions, degenerate, h, energy, y, rerounding,
                                         trials);
    report.rerounded_cones = rerounding.moves_kept;
    report.rerounding_trials = rerounding.trials;
    lap("cone re-rounding");
  }

  // 7. exact values: one copy per vertex snapped, the others through the exact transitions
  const Eigen::VectorXd x = constraints.parameters(y);
  report.energy = energy.energy(x);
  report.defect_vertices = internal::winding_defects(m, cm, x);
  report.winding_defects = static_cast<int>(report.defect_vertices.size());
  internal::Exact_parametrization_report exact;
  Seamless_parametrization p = internal::exact_parametrization(m, cm, x, exact);
  report.seam_mismatches = exact.seam_mismatches;
  report.flipped_triangles = exact.flipped_triangles;
  report.degenerate_triangles = exact.degenerate_triangles;
  for(int f = 0; f < nf; ++f)
    if(internal::is_inverted_face(m, p, f))
      for(int v : m.faces[f]) report.defect_vertices.push_back(v);
  std::sort(report.defect_vertices.begin(), report.defect_vertices.end());
  report.defect_vertices.erase(std::unique(report.defect_vertices.begin(), report.defect_vertices.end()),
                               report.defect_vertices.end());
  lap("exact values");
  return p;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The same for a designed field: its crosses, indices and period jumps
/// (`Cross_field::period_jumps`, if it has them).
template <class EigenSolver = Default_parametrization_solver>
Seamless_parametrization integer_grid_parametrization(const Cross_field_shape& shape, const Cross_field& field,
                                                      const Parametrization_options& options,
                                                      Parametrization_report& report)
{
  return integer_grid_parametrization<EigenSolver>(shape, field.crosses, field.indices, options, report,
                                                   field.period_jumps);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The same with a chain of named parameters in place of the options
/// (`parametrization_options(np)`), e.g. `parameters::edge_length(h).feature_angle(60.)`.
template <class EigenSolver = Default_parametrization_solver, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
Seamless_parametrization integer_grid_parametrization(const Cross_field_shape& shape, const Cross_field& field,
                                                      const NamedParameters& np,
                                                      Parametrization_report& report)
{
  return integer_grid_parametrization<EigenSolver>(shape, field, parametrization_options(np), report);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
