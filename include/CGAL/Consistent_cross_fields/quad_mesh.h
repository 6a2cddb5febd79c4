// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUAD_MESH_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUAD_MESH_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/integer_grid_parametrization.h>
#include <CGAL/Consistent_cross_fields/internal/Coincident_vertex_collapse.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_doublets.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_mesh_relaxation.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_refinement.h>
#include <CGAL/Consistent_cross_fields/quad_extraction.h>
#include <CGAL/Consistent_cross_fields/small_handles.h>

#include <CGAL/Real_timer.h>

#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {


/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of `quad_mesh()`.
struct Quad_mesh_options
{
  /// the target edge length used when `edge_length` is 0, as a fraction of the diagonal of
  /// the bounding box of the mesh
  static constexpr double default_edge_length_fraction = 0.02;
  /// target edge length of the quads in the units of the mesh; 0 for the default
  double edge_length = 0.;
  /// see `Parametrization_options`
  int stiffening_iterations = 8;
  /// where the surface bends fast, quads of edge at most `curvature_sizing` times the radius
  /// of curvature (see `Parametrization_options::curvature_sizing`; 0: one edge length). At
  /// 2% of the diagonal, 0.5 leaves a fifth of the folds and a third of the winding defects
  /// of no sizing on the sweep of libcgal-demo's meshes (benchmark/Consistent_cross_fields)
  double curvature_sizing = 0.5;
  /// the smallest edge length the curvature sizing asks for, as a fraction of the edge length
  double min_size_ratio = 0.25;
  /// sharp edges that become feature lines of the quads, by the angle their faces turn, in
  /// degrees (see `Parametrization_options::feature_angle`; 0: none)
  double feature_angle = 80.;
  /// sweeps of the relaxation of the quad vertices after the extraction (0: none). The
  /// interior vertices move along the input surface towards the position a regular grid
  /// would give them, a move being kept only if it inverts no corner and the worst corner of
  /// the quads around the vertex does not get worse; the vertices that carry a singularity
  /// move at most one edge length, boundary vertices stay where the extraction put them,
  /// and the connectivity does not change. Where corners stay below 0.5, their regions are
  /// then untangled as a whole on a barrier energy of the corners, and kept where their
  /// corners get better (`Quad_relaxation_report::untangled_regions_kept`).
  int relaxation_sweeps = 20;
  /// rounds of repair of the layout: where the integer-grid map still folds or winds wrongly
  /// (`Parametrization_report::defect_vertices`), the singularities within an edge length of
  /// the failures are cancelled with opposite singularities up to `repair_distance` edge
  /// lengths away, or merged with one of the same sign closer than 1.5 edge lengths, or
  /// where the mesh cannot carry the sum moved away from it
  /// (`simplify_singularities()` with `focus_vertices`: cones the grid cannot place apart at
  /// this scale), and the parametrization is computed again. The first round tries the most
  /// local repair first: without the cancellations, a singularity next to a regular defect
  /// vertex moves onto it (`Quad_mesh_report::repair_moved_singularities`), kept if that
  /// leaves fewer defect vertices.
  /// The round with the fewest defect vertices is kept; 0: no repair
  int repair_rounds = 1;
  /// see `repair_rounds`
  double repair_distance = 6.;
  /// rounds of refinement where the quads stay poor: if the quads are valid (`Quad_mesh_report::valid()`)
  /// but, after the relaxation, a corner is inverted or more than 1% of the corners have a
  /// scaled Jacobian below 0.5, the size is
  /// halved within one edge length of the input faces under those corners
  /// (`Parametrization_options::face_sizes`) and the quads are computed again from the
  /// parametrization on. A round is kept if its quads are better: valid before not, then
  /// fewer inverted corners, then a smaller share of corners below 0.5. 0: no refinement
  int refinement_rounds = 1;
  /// the handles of the input that fit in a ball of radius r smaller than the edge length
  /// (`small_handles()`: the tunnels and bridges of a few triangles that scans leave) get quads
  /// of edge `handle_sizing` times r (at least 0.05, at most 0.5 edge lengths) within one edge
  /// length of the ball's center, so that the quad mesh can go around them and keep the genus
  /// of the input (`Quad_mesh_report::refined_handles`). 0: none
  double handle_sizing = 1. / 3.;
  /// empty, or the map of the vertices onto themselves that the field respects (a mirror
  /// symmetry, `symmetry_vertex_map()`): the repairs are then made in mirror couples, and
  /// the sizes of the curvature sizing are made symmetric
  std::vector<int> vertex_symmetry;
  /// told of the progress of long stages
  std::function<void(const std::string&, double)> progress;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The options of `quad_mesh()` of a chain of named parameters: the parameters `np` names
/// (`edge_length`, `stiffening_iterations`, `curvature_sizing`, `min_size_ratio`,
/// `feature_angle`, `relaxation_sweeps`, `repair_rounds`, `repair_distance`,
/// `refinement_rounds`, `handle_sizing`, `vertex_symmetry`, `progress_callback`; see
/// \ref PkgConsistentCrossFieldsNamedParameters), the others as in `defaults`.
template <class NamedParameters>
Quad_mesh_options quad_mesh_options(const NamedParameters& np, Quad_mesh_options defaults = Quad_mesh_options())
{
  namespace np_ = Consistent_cross_fields::internal_np;
  Quad_mesh_options& o = defaults;
  internal::read_parameter(np, np_::edge_length, o.edge_length);
  internal::read_parameter(np, np_::stiffening_iterations, o.stiffening_iterations);
  internal::read_parameter(np, np_::curvature_sizing, o.curvature_sizing);
  internal::read_parameter(np, np_::min_size_ratio, o.min_size_ratio);
  internal::read_parameter(np, np_::feature_angle, o.feature_angle);
  internal::read_parameter(np, np_::relaxation_sweeps, o.relaxation_sweeps);
  internal::read_parameter(np, np_::repair_rounds, o.repair_rounds);
  internal::read_parameter(np, np_::repair_distance, o.repair_distance);
  internal::read_parameter(np, np_::refinement_rounds, o.refinement_rounds);
  internal::read_parameter(np, np_::handle_sizing, o.handle_sizing);
  internal::read_parameter(np, np_::vertex_symmetry, o.vertex_symmetry);
  internal::read_parameter(np, np_::progress_callback, o.progress);
  return o;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// What `quad_mesh()` did: the parametrization's and the extraction's reports, and how the
/// irregular vertices of the quad mesh match the singularities of the field.
struct Quad_mesh_report
{
  double edge_length = 0.;                 ///< the target edge length used, in mesh units
  Parametrization_report parametrization; ///< the report of `integer_grid_parametrization()`
  Quad_extraction_report extraction;      ///< the report of `extract_quad_mesh()`
  Quad_relaxation_report relaxation;      ///< the relaxation of the quad vertices
  /// irregular interior vertices of the quad mesh that do not sit on a singular vertex
  int irregular_vertices_off_singularities = 0;
  /// singular vertices of the final layout with no irregular quad vertex on them
  int singularities_without_irregular_vertex = 0;
  /// input vertices merged into another one because the rounding put them on the same grid
  /// point (a degenerate region of the map: its faces are removed before the extraction and
  /// the merged vertex carries the sum of the indices)
  int merged_vertices = 0;
  int removed_faces = 0;   ///< faces of zero parameter area removed with the merged vertices
  int rejected_groups = 0; ///< groups of coincident vertices not merged: the merge would change the topology
  /// interior quad vertices of valence 2 removed, each merging its two quads into one: the
  /// +1/2 singularity it was becomes two +1/4 (valence 3) vertices one edge apart, which
  /// both carry it
  int removed_doublets = 0;
  int repair_rounds = 0;           ///< rounds of repair that ran (see `Quad_mesh_options::repair_rounds`)
  /// rounds of refinement that ran (see `Quad_mesh_options::refinement_rounds`), and of
  /// those the ones whose quads were kept
  int refinement_rounds = 0;
  int refinement_rounds_kept = 0; ///< see `refinement_rounds`
  int repair_cancelled_pairs = 0;  ///< opposite singularities the kept round of repair cancelled
  int repair_merged_pairs = 0;     ///< singularities of the same sign it merged into one
  int repair_spread_singularities = 0; ///< singularities it moved away from one of the same sign
  /// singularities it moved onto a regular defect vertex next to them
  /// (`Singularity_simplification_report::moved_onto_defects`)
  int repair_moved_singularities = 0;
  /// feature edges released near the defects of the first parametrization (see
  /// `Quad_mesh_options::feature_angle`)
  int released_feature_edges = 0;
  int defects_before_repair = 0;   ///< defect vertices of the first parametrization
  /// per input vertex: singular in the final layout (after the merges), where the quad mesh
  /// must have its irregular vertices
  std::vector<char> singular_vertices;
  /// the handles of the input that fit in a ball of radius one edge length (`small_handles()`):
  /// quads of this size cannot keep them without the refinement around them
  /// (`Quad_mesh_options::handle_sizing`), and where the quad mesh has lost the input's genus
  /// these are the handles it lost. Empty on a mesh of genus 0.
  std::vector<Small_handle> small_handles;
  /// the small handles around which the size of the quads was reduced
  /// (`Quad_mesh_options::handle_sizing`)
  int refined_handles = 0;
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran

  /// an all-quad mesh of the whole surface, with irregular vertices at the singularities
  bool valid() const
  {
    return extraction.valid() && parametrization.flipped_triangles == 0 && parametrization.seam_mismatches == 0 &&
           irregular_vertices_off_singularities == 0 && singularities_without_irregular_vertex == 0;
  }
  /// what went wrong, in one line (empty if `valid()`)
  std::string message() const
  {
    std::ostringstream s;
    const char* sep = "";
    if(parametrization.flipped_triangles > 0) {
      s << sep << parametrization.flipped_triangles << " triangle(s) fold over in the parametrization";
      sep = "; ";
    }
    if(parametrization.seam_mismatches > 0) {
      s << sep << parametrization.seam_mismatches << " seam transition(s) inexact";
      sep = "; ";
    }
    if(!extraction.valid() && !extraction.message().empty()) {
      s << sep << "extraction: " << extraction.message();
      sep = "; ";
    }
    if(irregular_vertices_off_singularities > 0) {
      s << sep << irregular_vertices_off_singularities << " irregular vertex(es) away from the singularities";
      sep = "; ";
    }
    if(singularities_without_irregular_vertex > 0)
      s << sep << singularities_without_irregular_vertex << " singularity(ies) without an irregular vertex";
    return s.str();
  }
  /// the time of one stage, 0 if it did not run
  double seconds(const std::string& stage) const
  {
    for(const auto& x : stage_seconds)
      if(x.first == stage) return x.second;
    return 0.;
  }
};

namespace internal {

/// The parametrization of `quad_mesh()` with its rounds of repair: while the map has defect
/// vertices, the singularities near them are cancelled with farther opposite ones (or merged
/// with close ones of the same sign, or moved away from them where no vertex can carry the
/// sum) and the parametrization is computed again; the result with the fewest defect
/// vertices is kept.
template <class EigenSolver>
Seamless_parametrization repaired_parametrization(const Cross_field_shape& shape, const Cross_field& field,
                                                  const Parametrization_options& po,
                                                  const Quad_mesh_options& options, Quad_mesh_report& report)
{
  Seamless_parametrization best =
      integer_grid_parametrization<EigenSolver>(shape, field, po, report.parametrization);
  report.stage_seconds = report.parametrization.stage_seconds;
  report.defects_before_repair = static_cast<int>(report.parametrization.defect_vertices.size());
  int cancelled = 0, merged = 0, spread = 0, moved = 0;
  auto add_stage = [&](const std::string& stage, double seconds) {
    for(auto& st : report.stage_seconds)
      if(st.first == stage) {
        st.second += seconds;
        return;
      }
    report.stage_seconds.emplace_back(stage, seconds);
  };
  Cross_field repaired = field;
  std::vector<int> focus = report.parametrization.defect_vertices;
  // feature lines give way first: those near the defects (and near their mirror images) are
  // released, the field unchanged; the later rounds keep them released
  const int first_feature_edges = report.parametrization.feature_edges;
  Parametrization_options released = po;
  auto with_released = [&](Parametrization_options o, const std::vector<int>& vertices) {
    for(int v : vertices) {
      o.feature_release_vertices.push_back(v);
      if(v < int(options.vertex_symmetry.size()) && options.vertex_symmetry[v] >= 0)
        o.feature_release_vertices.push_back(options.vertex_symmetry[v]);
    }
    return o;
  };
  // computes the map with options `o` and keeps it (and `o`) if it has fewer defect vertices
  auto keep_if_better = [&](const Parametrization_options& o, const std::string& stage) {
    Parametrization_report pr;
    Seamless_parametrization p = integer_grid_parametrization<EigenSolver>(shape, field, o, pr);
    for(const auto& st : pr.stage_seconds) add_stage(stage + " " + st.first, st.second);
    if(pr.defect_vertices.size() >= report.parametrization.defect_vertices.size()) return;
    report.parametrization = pr;
    best = std::move(p);
    focus = report.parametrization.defect_vertices;
    released = o;
  };
  // the lines within the release radius of the defects, then within twice that radius; if
  // the map still fails, none at all (feature lines never leave more defects than the map
  // without them)
  if(first_feature_edges > 0) {
    for(double factor : {1., 2.}) {
      if(focus.empty()) break;
      Parametrization_options o = with_released(released, focus);
      o.feature_release_radius = po.feature_release_radius * factor;
      keep_if_better(o, "feature release");
    }
    if(!focus.empty()) {
      Parametrization_options o = released;
      o.feature_angle = 0.;
      keep_if_better(o, "feature release");
    }
  }
  for(int round = 0; round < options.repair_rounds && !focus.empty(); ++round) {
    if(po.progress) po.progress("repairing the layout", double(round) / options.repair_rounds);
    // the first round tries the most local repair first: no cancellation with a farther
    // singularity, only the merges, spreads and moves onto the defects (a cone that the
    // rounding wound a neighbor's ring around moves onto that neighbor), kept only if it
    // leaves fewer defect vertices; then the repair with the cancellations
    std::vector<double> reaches;
    if(round == 0) reaches.push_back(0.);
    reaches.push_back(options.repair_distance);
    bool changed = false;
    for(const double reach : reaches) {
      if(focus.empty()) break;
      CGAL::Real_timer timer;
      timer.start();
      Singularity_simplification_options so;
      so.edge_length = po.edge_length;
      so.cancellation_distance = 0.; // only the pairs at the defects
      so.split_high_indices = false;
      so.vertex_symmetry = options.vertex_symmetry;
      so.focus_vertices = focus;
      so.focus_distance = reach;
      Singularity_simplification_report sr;
      Cross_field candidate = simplify_singularities(shape, repaired, so, sr);
      add_stage("layout repair", timer.time());
      if(sr.cancelled_pairs + sr.merged_singularities + sr.spread_singularities + sr.moved_onto_defects == 0) continue;
      changed = true;
      const Parametrization_options o = first_feature_edges > 0 ? with_released(released, focus) : released;
      Parametrization_report pr;
      Seamless_parametrization p = integer_grid_parametrization<EigenSolver>(shape, candidate, o, pr);
      for(const auto& st : pr.stage_seconds) add_stage("repair " + st.first, st.second);
      const bool fewer = pr.defect_vertices.size() < report.parametrization.defect_vertices.size();
      if(reach == 0. && !fewer) continue; // the local repair did not help: the full one instead
      repaired = std::move(candidate);
      released = o;
      focus = pr.defect_vertices;
      cancelled += sr.cancelled_pairs;
      merged += sr.merged_singularities;
      spread += sr.spread_singularities;
      moved += sr.moved_onto_defects;
      if(fewer) {
        report.parametrization = pr;
        report.repair_cancelled_pairs = cancelled;
        report.repair_merged_pairs = merged;
        report.repair_spread_singularities = spread;
        report.repair_moved_singularities = moved;
        best = std::move(p);
      }
    }
    ++report.repair_rounds;
    if(!changed) break;
  }
  report.released_feature_edges = first_feature_edges - report.parametrization.feature_edges;
  return best;
}

/// The quads of `field` with the parametrization options `po` (`repaired_parametrization()`),
/// written to `quads`: the coincident vertices of the map merged, the integer iso-lines
/// extracted, the doublets removed, the vertices relaxed along the input surface, and the
/// irregular vertices compared with the singularities. `source` receives the input vertex
/// under every quad vertex, or -1.
template <class EigenSolver, class PolygonMesh>
void quads_of_parametrization(const Cross_field_shape& shape, const Cross_field& field,
                              const Parametrization_options& po, const Quad_mesh_options& options,
                              PolygonMesh& quads, Quad_mesh_report& report, std::vector<int>& source)
{
  const Triangle_mesh_arrays& m = shape.mesh();
  CGAL::Real_timer timer;
  timer.start();
  const Seamless_parametrization p = repaired_parametrization<EigenSolver>(shape, field, po, options, report);
  timer.reset();

  // degenerate regions: singular vertices rounded onto one grid point become one vertex
  Coincident_vertex_collapse collapse;
  const bool collapsed = collapse_coincident_vertices(m, p, collapse);
  const Triangle_mesh_arrays& mx = collapsed ? collapse.mesh : m;
  const Seamless_parametrization& px = collapsed ? collapse.parametrization : p;
  if(collapsed) {
    report.merged_vertices = collapse.merged_vertices;
    report.removed_faces = collapse.removed_faces;
    report.rejected_groups = collapse.rejected_groups;
  }
  report.stage_seconds.emplace_back("degenerate regions", timer.time());
  timer.reset();

  if(options.progress) options.progress("extracting the quads", 0.);
  source.clear();
  report.extraction = extract_quad_mesh(mx, px, quads, &source);
  report.singular_vertices = px.vertex_is_singular;
  report.removed_doublets = remove_quad_mesh_doublets(quads, source, px.vertex_is_singular);
  if(report.removed_doublets > 0) report.extraction.irregular_vertices = count_irregular_vertices(quads);
  report.stage_seconds.emplace_back("extraction", timer.time());

  // the shape of the quads: the vertices move along the surface, those that carry a
  // singularity (irregular, or on a singular vertex) within an edge of where they are
  timer.reset();
  if(options.relaxation_sweeps > 0) {
    if(options.progress) options.progress("relaxing the quads", 0.);
    const auto qvim = CGAL::get_initialized_vertex_index_map(quads);
    std::vector<char> anchored(source.size(), 0);
    for(auto v : vertices(quads)) {
      const std::size_t i = get(qvim, v);
      anchored[i] = degree(v, quads) != 4 || (source[i] >= 0 && px.vertex_is_singular[source[i]]);
    }
    std::vector<char> moved;
    // projected onto the whole input surface, with the faces the merges removed
    report.relaxation = relax_quad_mesh(quads, m, anchored, options.relaxation_sweeps, &moved);
    for(std::size_t v = 0; v < moved.size(); ++v)
      if(moved[v] && !anchored[v]) source[v] = -1; // no longer on that input vertex
  }
  report.stage_seconds.emplace_back("relaxation", timer.time());

  // irregular vertices against singularities
  std::vector<char> singular_seen(m.number_of_vertices(), 0);
  std::size_t i = 0;
  for(auto v : vertices(quads)) {
    const int s = source[i++];
    if(is_border(v, quads)) continue;
    const bool irregular = degree(v, quads) != 4;
    const bool singular = s >= 0 && px.vertex_is_singular[s];
    if(irregular && !singular) ++report.irregular_vertices_off_singularities;
    if(irregular && singular) singular_seen[s] = 1;
  }
  for(int v = 0; v < m.number_of_vertices(); ++v)
    if(px.vertex_is_singular[v] && !singular_seen[v]) ++report.singularities_without_irregular_vertex;
}

/// whether the quads of `r` are valid but their relaxed corners poor: an inverted corner or
/// more than 1% of them below 0.5 (`Quad_mesh_options::refinement_rounds`). Where the map
/// itself fails (folds, windings, loops the extraction drops) the repairs have had their
/// turn, and a second quad stage costs more than it gives.
inline bool quads_are_poor(const Quad_mesh_report& r)
{
  return r.valid() &&
         (r.relaxation.inverted_corners_after > 0 || 100 * r.relaxation.poor_corners > 4 * r.extraction.quads);
}

/// whether the quads of `a` are better than those of `b` (`Quad_mesh_options::refinement_rounds`)
inline bool better_quads(const Quad_mesh_report& a, const Quad_mesh_report& b)
{
  if(a.valid() != b.valid()) return a.valid();
  if(a.relaxation.inverted_corners_after != b.relaxation.inverted_corners_after)
    return a.relaxation.inverted_corners_after < b.relaxation.inverted_corners_after;
  // shares of poor corners, compared without division
  return double(a.relaxation.poor_corners) * double(std::max(1, b.extraction.quads)) <
         double(b.relaxation.poor_corners) * double(std::max(1, a.extraction.quads));
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The quad mesh of a cross field (SPEC 5): the seamless integer-grid parametrization of
/// `integer_grid_parametrization()` (computed again with the singularities near its defects
/// cancelled or merged, see `Quad_mesh_options::repair_rounds`), then the extraction of its
/// integer iso-lines by `extract_quad_mesh()` and the relaxation of the quad vertices along
/// the surface; where corners stay inverted or poor, all of it again with smaller quads there
/// (`Quad_mesh_options::refinement_rounds`). The quads are written to `quads` (cleared
/// first) in the coordinates of the input mesh; `source_vertex`, if given, receives for every quad
/// vertex the input vertex it sits on, or -1.
///
/// Nothing fails silently: flipped triangles, inexact seams, traces that do not close and
/// irregular vertices off the singularities are counted in the report (`valid()`,
/// `message()`), and the mesh written is a valid manifold polygon mesh of the quads that
/// could be built.
///
/// \tparam PolygonMesh a model of `MutableFaceGraph` with points in its vertex point map,
///         e.g. `CGAL::Surface_mesh`
/// \tparam EigenSolver the sparse Cholesky factorization of the parametrization (see
///         `Default_parametrization_solver`)
/// \param shape the shape the field was designed on
/// \param field the cross field of `shape` (`design_symmetric_cross_field()`,
///        `design_consistent_cross_fields()`)
/// \param quads receives the quad mesh
/// \param options the target edge length and the stiffening rounds
/// \param source_vertex if not null, receives the input vertex under every quad vertex, or -1
/// \throws Invalid_input on a non-positive edge length or a feature angle out of [0, 180)
/// \throws std::runtime_error if a factorization fails
template <class PolygonMesh, class EigenSolver = Default_parametrization_solver>
Quad_mesh_report quad_mesh(const Cross_field_shape& shape, const Cross_field& field, PolygonMesh& quads,
                           const Quad_mesh_options& options = Quad_mesh_options(),
                           std::vector<int>* source_vertex = nullptr)
{
  Quad_mesh_report report;
  CGAL::Real_timer timer;
  timer.start();
  const Triangle_mesh_arrays& m = shape.mesh();
  double edge_length = options.edge_length;
  if(edge_length == 0.) {
    Eigen::Vector3d lo = m.points.front(), hi = m.points.front();
    for(const Eigen::Vector3d& p : m.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    edge_length = Quad_mesh_options::default_edge_length_fraction * (hi - lo).norm() / m.scale;
  }
  if(!(edge_length > 0.) || !std::isfinite(edge_length))
    throw Invalid_input("the edge length must be positive");
  report.edge_length = edge_length;
  std::vector<Small_handle> handles = internal::small_handles_of_arrays(m, edge_length);
  const double handle_seconds = timer.time();

  Parametrization_options po;
  po.edge_length = edge_length;
  po.stiffening_iterations = options.stiffening_iterations;
  po.curvature_sizing = options.curvature_sizing;
  po.min_size_ratio = options.min_size_ratio;
  po.vertex_symmetry = options.vertex_symmetry;
  po.feature_angle = options.feature_angle;
  po.progress = options.progress;
  if(!(options.handle_sizing >= 0.) || !std::isfinite(options.handle_sizing))
    throw Invalid_input("handle_sizing must be 0 (none) or positive");
  std::vector<internal::Handle_ball> balls;
  for(const Small_handle& hd : handles) balls.push_back({int(hd.vertex), hd.radius * m.scale});
  const int refined_handles = internal::refine_face_sizes_at_handles(
      m, shape.frames(), balls, edge_length * m.scale, options.handle_sizing, options.vertex_symmetry, po.face_sizes);
  std::vector<int> source;
  internal::quads_of_parametrization<EigenSolver>(shape, field, po, options, quads, report, source);
  for(int round = 0; round < options.refinement_rounds && internal::quads_are_poor(report); ++round) {
    if(options.progress) options.progress("refining the poor quads", double(round) / options.refinement_rounds);
    internal::refine_face_sizes(m, shape.frames(), report.relaxation.poor_corner_faces, edge_length * m.scale, 0.5,
                                options.vertex_symmetry, po.face_sizes);
    Quad_mesh_report refined;
    refined.edge_length = edge_length;
    PolygonMesh refined_quads;
    std::vector<int> refined_source;
    internal::quads_of_parametrization<EigenSolver>(shape, field, po, options, refined_quads, refined, refined_source);
    ++report.refinement_rounds;
    const int rounds = report.refinement_rounds, kept = report.refinement_rounds_kept;
    std::vector<std::pair<std::string, double> > seconds = report.stage_seconds;
    for(const auto& st : refined.stage_seconds) seconds.emplace_back("refinement " + st.first, st.second);
    if(internal::better_quads(refined, report)) {
      report = refined;
      report.refinement_rounds_kept = kept + 1;
      quads = std::move(refined_quads);
      source.swap(refined_source);
    }
    report.refinement_rounds = rounds;
    report.stage_seconds = seconds;
  }
  if(source_vertex) source_vertex->swap(source);
  report.small_handles.swap(handles);
  report.refined_handles = refined_handles;
  report.stage_seconds.insert(report.stage_seconds.begin(), std::make_pair(std::string("small handles"), handle_seconds));
  return report;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `quad_mesh()` with a chain of named parameters in place of the options
/// (`quad_mesh_options(np)`), e.g. `parameters::edge_length(h).refinement_rounds(2)`.
template <class PolygonMesh, class EigenSolver = Default_parametrization_solver, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
Quad_mesh_report quad_mesh(const Cross_field_shape& shape, const Cross_field& field, PolygonMesh& quads,
                           const NamedParameters& np, std::vector<int>* source_vertex = nullptr)
{
  return quad_mesh<PolygonMesh, EigenSolver>(shape, field, quads, quad_mesh_options(np), source_vertex);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
