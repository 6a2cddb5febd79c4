// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A quad mesh that a mirror carries onto itself. Two independent roundings of the two sides
// of a symmetric field make independent choices, so the quads of `quad_mesh()` are only as
// symmetric as the field is. Here the symmetry is built in: the mesh is cut along the mirror
// plane, the half on one side gets its cross field (aligned with the cut, which is a line of
// curvature of a symmetric surface) and its quad mesh, with the cut as a boundary made of
// quad edges, and the quads of the other side are the mirror images of those, glued along
// the plane and put onto the input surface by closest point.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_MIRROR_SYMMETRIC_QUAD_MESH_H
#define CGAL_CONSISTENT_CROSS_FIELDS_MIRROR_SYMMETRIC_QUAD_MESH_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/internal/Mirror_halves.h>
#include <CGAL/Consistent_cross_fields/internal/Mirror_paired_relaxation.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_mesh_relaxation.h>
#include <CGAL/Consistent_cross_fields/quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of `mirror_symmetric_quad_mesh()`.
struct Mirror_quad_mesh_options
{
  /// the design of the half's cross field: smoothness and curvature alignment
  /// (`Design_options::alpha_alignment`), and the simplification at the scale of the quads
  /// (`Design_options::cancellation_distance`); the consistency weight and the edge length
  /// are ignored (the half has no map, and its scale is that of `quads`)
  Design_options design;
  /// the quads of the half: the edge length (0 for the default fraction of the diagonal of
  /// the whole mesh's bounding box), the sizing, the relaxation and the repairs; its
  /// progress callback is also told of the stages of the mirrored layout itself (the cut,
  /// the half's field, the gluing, the relaxation in pairs)
  Quad_mesh_options quads;
  /// the half that is quadrangulated: +1 the side the plane's normal points to, -1 the
  /// other, 0 the side with more input vertices (its triangulation is the finer)
  int side = 0;
  /// input vertices closer to the plane than this fraction of the mean edge length are moved
  /// onto it before the cut, so that the cut leaves no sliver next to them
  double snap = 0.05;
  /// the largest distance, in edge lengths, of a mirrored quad vertex to the input surface
  /// for which the mesh counts as symmetric at the scale of the quads; beyond it the result
  /// is not `Mirror_quad_mesh_report::valid()` (the plane is not a symmetry of the mesh)
  double max_mirror_gap = 1.;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The options of `mirror_symmetric_quad_mesh()` of a chain of named parameters: the design's
/// (`design_options()`), the quads' (`quad_mesh_options()`), and `mirror_side`,
/// `mirror_snap_distance` and `max_mirror_gap` (\ref PkgConsistentCrossFieldsNamedParameters);
/// the others as in `defaults`.
template <class NamedParameters>
Mirror_quad_mesh_options mirror_quad_mesh_options(const NamedParameters& np,
                                                  Mirror_quad_mesh_options defaults = Mirror_quad_mesh_options())
{
  namespace np_ = Consistent_cross_fields::internal_np;
  Mirror_quad_mesh_options& o = defaults;
  o.design = design_options(np, o.design);
  o.quads = quad_mesh_options(np, o.quads);
  internal::read_parameter(np, np_::mirror_side, o.side);
  internal::read_parameter(np, np_::mirror_snap_distance, o.snap);
  internal::read_parameter(np, np_::max_mirror_gap, o.max_mirror_gap);
  return o;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// What `mirror_symmetric_quad_mesh()` did.
struct Mirror_quad_mesh_report
{
  int side = 0;                ///< the half that was quadrangulated (+1 or -1, see `Mirror_quad_mesh_options::side`)
  int half_vertices = 0;       ///< vertices of the half triangle mesh
  int half_faces = 0;          ///< faces of the half triangle mesh
  int cut_points = 0;          ///< points where an edge crosses the plane (new vertices of the half)
  int snapped_vertices = 0;    ///< input vertices moved onto the plane before the cut
  int faces_in_plane = 0;      ///< input faces lying in the plane (neither half has them: not valid)
  Design_report design;        ///< the design of the half's field
  Quad_mesh_report half;       ///< the quad mesh of the half
  int plane_vertices = 0;      ///< quad vertices on the plane, shared by the two halves
  /// quad vertices on the plane whose valence in the whole mesh is not 4: the corners of
  /// the half's layout on the cut (a valence-2 corner becomes a +1/2 vertex)
  int irregular_plane_vertices = 0;
  /// the largest distance of a mirrored quad vertex to the input surface, before it was put
  /// onto it, relative to the edge length: how far the input is from the symmetry
  double largest_mirror_gap = 0.;
  /// the same over the vertices of the input: if it exceeds `max_mirror_gap`, nothing else is
  /// computed and `quads` is left empty
  double largest_vertex_mirror_gap = 0.;
  double max_mirror_gap = 1.; ///< the bound `largest_mirror_gap` was held to (`Mirror_quad_mesh_options::max_mirror_gap`)
  /// quad vertices on the plane where the quads of the two halves do not close up (the half's
  /// mesh has a hole that reaches the plane): duplicated, so that the result is a manifold mesh
  int unglued_plane_vertices = 0;
  /// pairs of mirror-image vertices of the glued mesh (and vertices on the plane) moved by
  /// its relaxation in pairs: each pair moves together, so that the mesh stays its own
  /// mirror image, where the quads of the two halves meet and where the mirrored copy lies on
  /// a differently triangulated side of the input
  int relaxed_pairs = 0;
  /// regions of corners of the glued mesh below 0.5 (where the two halves meet, mostly)
  /// untangled as in `quad_mesh()`'s relaxation
  int untangled_regions = 0;
  /// those of `untangled_regions` kept, because their corners got better and the quad mesh
  /// became valid; only their vertices moved, so that elsewhere the mesh stays the exact
  /// mirror image of itself
  int untangled_regions_kept = 0;
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran

  /// the quality of the whole quad mesh against the input (`quad_mesh_quality()`, without
  /// the singularities: the half's report has matched them)
  Quad_mesh_quality quality;
  int sides_tried = 0; ///< halves quadrangulated: 2 when the first one's quads were not valid
  /// why a half could not be cut off or quadrangulated (the plane cuts the mesh into a half that
  /// is not a manifold surface, or leaves nothing on that side); empty if both could
  std::string half_error;

  /// the half's quad mesh is valid (`Quad_mesh_report::valid()`), the whole is valid
  /// (`Quad_mesh_quality::valid()`), the mesh is symmetric at the scale of the quads, no face
  /// of the input lies in the plane and the halves close up along it
  bool valid() const
  {
    return half.valid() && quality.valid() && faces_in_plane == 0 && unglued_plane_vertices == 0 &&
           largest_mirror_gap <= max_mirror_gap && largest_vertex_mirror_gap <= max_mirror_gap;
  }
  /// what went wrong, in one line (empty if `valid()`)
  std::string message() const
  {
    std::ostringstream s;
    const char* sep = "";
    if(largest_vertex_mirror_gap > max_mirror_gap) {
      s << "the mesh is not symmetric across the plane at the scale of the quads (the mirror image of a vertex "
        << "lies " << largest_vertex_mirror_gap << " edge lengths off the surface)";
      return s.str();
    }
    if(largest_mirror_gap > max_mirror_gap) {
      s << "the mesh is not symmetric across the plane at the scale of the quads (a mirrored quad vertex lies "
        << largest_mirror_gap << " edge lengths off the surface)";
      sep = "; ";
    }
    if(faces_in_plane > 0) {
      s << sep << faces_in_plane << " input face(s) lie in the mirror plane";
      sep = "; ";
    }
    if(unglued_plane_vertices > 0) {
      s << sep << unglued_plane_vertices << " quad vertex(es) on the plane where the halves do not close up";
      sep = "; ";
    }
    if(!half.valid()) {
      s << sep << "the half: " << half.message();
      sep = "; ";
    }
    if(!half_error.empty()) {
      s << sep << half_error;
      sep = "; ";
    }
    if(!quality.valid()) s << sep << quality.message();
    return s.str();
  }
};

namespace internal {

/// The half of `points` and `triangles` on `side` of `plane`, as a triangle mesh; throws
/// `std::runtime_error` if it is not a manifold surface.
template <class Mesh>
void half_mesh(const Mirror_soup& soup, Mesh& half)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
      Point;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const Eigen::Vector3d& p : soup.points) points.emplace_back(p.x(), p.y(), p.z());
  if(soup.polygons.empty()) throw std::runtime_error("the mirror plane leaves nothing on the side to quadrangulate");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(soup.polygons))
    throw std::runtime_error("the mirror plane cuts the mesh into a half that is not a manifold surface");
  clear(half);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, soup.polygons, half);
}

/// the side of `plane` with more vertices of `points` (+1 on a tie)
inline int fuller_side(const std::vector<Eigen::Vector3d>& points, const Reflection_plane& plane)
{
  long balance = 0;
  for(const Eigen::Vector3d& p : points) {
    const double d = (p - plane.point).dot(plane.normal);
    balance += d > 0. ? 1 : d < 0. ? -1 : 0;
  }
  return balance >= 0 ? 1 : -1;
}

/// The triangles of a mesh as arrays, with its mean edge length and bounding box.
struct Mirror_input
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3> > triangles;
  double mean_edge = 0.;
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();

  /// the corners of triangle `t`
  std::array<Eigen::Vector3d, 3> corners(const std::array<int, 3>& t) const
  {
    return {{points[std::size_t(t[0])], points[std::size_t(t[1])], points[std::size_t(t[2])]}};
  }

  template <class TriangleMesh>
  explicit Mirror_input(const TriangleMesh& tm)
      : points(vertex_positions(tm, CGAL::parameters::default_values()))
  {
    const auto vim = CGAL::get_initialized_vertex_index_map(tm);
    lo = hi = points.front();
    for(const Eigen::Vector3d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    triangles.reserve(num_faces(tm));
    double edge_sum = 0.;
    for(auto f : faces(tm)) {
      std::array<int, 3> t;
      int i = 0;
      for(auto v : vertices_around_face(halfedge(f, tm), tm)) {
        if(i < 3) t[i] = static_cast<int>(get(vim, v));
        ++i;
      }
      if(i != 3) throw Invalid_input("mirror_symmetric_quad_mesh: the mesh has a face that is not a triangle");
      for(int k = 0; k < 3; ++k) edge_sum += (points[t[k]] - points[t[(k + 1) % 3]]).norm();
      triangles.push_back(t);
    }
    mean_edge = edge_sum / (3. * triangles.size());
  }
  double diagonal() const { return (hi - lo).norm(); }
};

/// The input faces with a vertex on `side` of `plane` or closer to it than `tolerance`, in
/// world coordinates: where the mirror image of a quad vertex goes, so that it lands on its
/// own side and not on the other sheet of a thin part that the plane cuts lengthwise (a tail,
/// a finger).
inline std::vector<std::array<Eigen::Vector3d, 3> > faces_reaching_side(const Mirror_input& in, const Reflection_plane& plane,
                                                                         int side, double tolerance)
{
  std::vector<std::array<Eigen::Vector3d, 3> > out;
  for(const std::array<int, 3>& t : in.triangles) {
    bool reaches = false;
    for(int v : t) reaches = reaches || side * (in.points[std::size_t(v)] - plane.point).dot(plane.normal) >= -tolerance;
    if(reaches) out.push_back(in.corners(t));
  }
  return out;
}

/// tells `options.quads.progress`, if any, that the mirrored layout starts `stage`
inline void tell_stage(const Mirror_quad_mesh_options& options, const char* stage)
{
  if(options.quads.progress) options.quads.progress(stage, 0.);
}

/// Steps 1 to 3 of `mirror_symmetric_quad_mesh()` on `side`: the half, its field, its quads
/// (into `half_quads`); the counts and times go to `report`.
template <class Mesh>
void quads_of_half(const Mirror_input& in, const Reflection_plane& plane, int side, double edge_length,
                   const Mirror_quad_mesh_options& options, Mesh& half_quads, Mirror_quad_mesh_report& report)
{
  CGAL::Real_timer timer;
  timer.start();
  report.side = side;
  tell_stage(options, "cutting the mesh along the mirror plane");
  const Mirror_soup soup = split_along_plane(in.points, in.triangles, plane, side, options.snap * in.mean_edge);
  report.faces_in_plane = soup.faces_in_plane;
  for(std::size_t v = 0; v < soup.points.size(); ++v) {
    if(soup.source_vertex[v] < 0) ++report.cut_points;
    else report.snapped_vertices += soup.points[v] != in.points[std::size_t(soup.source_vertex[v])];
  }
  Mesh half;
  half_mesh(soup, half);
  report.half_vertices = static_cast<int>(num_vertices(half));
  report.half_faces = static_cast<int>(num_faces(half));
  report.stage_seconds.emplace_back("mirror cut", timer.time());
  timer.reset();

  // its field, at the scale of the quads of the whole mesh
  tell_stage(options, "designing the field of the half");
  Quad_mesh_options qo = options.quads;
  qo.edge_length = edge_length;
  qo.vertex_symmetry.clear();
  const Cross_field_shape shape(half);
  Design_options design = options.design;
  design.alpha_consistency = 0.;
  design.edge_length = design.cancellation_distance > 0. ? edge_length : 0.;
  const Cross_field field = design_symmetric_cross_field(shape, Pointwise_map(), design, report.design);
  report.stage_seconds.emplace_back("half field", timer.time());

  report.half = quad_mesh(shape, field, half_quads, qo);
  for(const auto& s : report.half.stage_seconds) report.stage_seconds.push_back(s);
}

/// Step 4 of `mirror_symmetric_quad_mesh()`: `half_quads` glued to its mirror image along
/// the plane, every vertex put onto `input` (onto its boundary if it is on the half's part of
/// it), into `quads`.
template <class Mesh, class TriangleMesh, class PolygonMesh>
void glue_half_quads(const Mesh& half_quads, const Reflection_plane& plane, const Quality_input_surface<TriangleMesh>& input,
                     const Mirror_input& in, double edge_length, PolygonMesh& quads, Mirror_pairing& pairing,
                     Mirror_quad_mesh_report& report)
{
  CGAL::Real_timer timer;
  timer.start();
  const auto qvim = CGAL::get_initialized_vertex_index_map(half_quads);
  const std::size_t n = num_vertices(half_quads);
  std::vector<Eigen::Vector3d> qpoints(n);
  std::vector<char> on_plane(n, 0), on_border(n, 0);
  std::vector<int> half_degree(n, 0);
  const double plane_tolerance = 1e-9 * input.diagonal();
  for(auto v : vertices(half_quads)) {
    const std::size_t i = get(qvim, v);
    qpoints[i] = quality_vector(get(CGAL::vertex_point, half_quads, v));
    half_degree[i] = static_cast<int>(degree(v, half_quads));
    on_border[i] = CGAL::is_border(v, half_quads) != boost::none;
    on_plane[i] = on_border[i] && std::abs((qpoints[i] - plane.point).dot(plane.normal)) <= plane_tolerance;
  }
  std::vector<std::vector<std::size_t> > polygons;
  polygons.reserve(num_faces(half_quads));
  for(auto f : faces(half_quads)) {
    std::vector<std::size_t> polygon;
    for(auto v : vertices_around_face(halfedge(f, half_quads), half_quads)) polygon.push_back(get(qvim, v));
    polygons.push_back(polygon);
  }
  std::vector<char> mirrored;
  Mirror_soup glued = glue_mirror_image(qpoints, polygons, on_plane, plane, &mirrored);
  for(std::size_t v = 0; v < n; ++v)
    if(on_plane[v]) {
      ++report.plane_vertices;
      report.irregular_plane_vertices += 2 * half_degree[v] - 2 != 4;
    }
  // the vertices on the input's boundary (not on the plane), in both copies, and the pairs
  std::vector<char> on_input_boundary(glued.points.size(), 0);
  pairing.point = plane.point;
  pairing.normal = plane.normal;
  pairing.partner = mirror_image_partners(on_plane);
  for(std::size_t w = 0; w < n; ++w) on_input_boundary[w] = on_input_boundary[pairing.partner[w]] = on_border[w] && !on_plane[w];
  // each copy onto the faces that reach its side
  const double tolerance = 0.05 * in.mean_edge;
  const std::vector<std::array<Eigen::Vector3d, 3> > kept_faces = faces_reaching_side(in, plane, report.side, tolerance),
                                                     mirrored_faces = faces_reaching_side(in, plane, -report.side, tolerance);
  std::unique_ptr<Surface_projector> kept_side, mirrored_side;
  if(!kept_faces.empty()) kept_side = std::make_unique<Surface_projector>(kept_faces);
  if(!mirrored_faces.empty()) mirrored_side = std::make_unique<Surface_projector>(mirrored_faces);
  for(std::size_t v = 0; v < glued.points.size(); ++v) {
    const Surface_projector* side = mirrored[v] ? mirrored_side.get() : kept_side.get();
    const Eigen::Vector3d x = on_input_boundary[v] ? input.closest_boundary_point(glued.points[v])
                              : side == nullptr    ? input.closest_point(glued.points[v])
                                                   : side->project(glued.points[v]).first;
    if(mirrored[v]) report.largest_mirror_gap = (std::max)(report.largest_mirror_gap, (x - glued.points[v]).norm() / edge_length);
    glued.points[v] = x;
  }
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type
      Out_point;
  std::vector<Out_point> out_points;
  out_points.reserve(glued.points.size());
  for(const Eigen::Vector3d& p : glued.points) out_points.emplace_back(p.x(), p.y(), p.z());
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(glued.polygons)) {
    // where a hole of the half's quads reaches the plane, the two copies meet at a vertex only
    const std::size_t before = out_points.size();
    CGAL::Polygon_mesh_processing::orient_polygon_soup(out_points, glued.polygons);
    report.unglued_plane_vertices = static_cast<int>(out_points.size() - before);
  }
  pairing.partner.resize(out_points.size(), -1); // the duplicates have no image
  clear(quads);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(out_points, glued.polygons, quads);
  // the pairs are by index of the soup: the mesh's vertices must be in that order
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  bool in_order = num_vertices(quads) == out_points.size();
  for(auto v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    in_order = in_order && i < out_points.size() && get(CGAL::vertex_point, quads, v) == out_points[i];
  }
  if(!in_order) pairing.partner.assign(num_vertices(quads), -1);
  report.stage_seconds.emplace_back("mirror glue", timer.time());
}

/// per vertex index of `quads`, whether its valence is not 4: the vertices the relaxations
/// keep within an edge of where they are
template <class PolygonMesh>
std::vector<char> irregular_quad_vertices(const PolygonMesh& quads)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  std::vector<char> irregular(num_vertices(quads), 0);
  for(auto v : vertices(quads)) irregular[get(vim, v)] = degree(v, quads) != 4;
  return irregular;
}

/// The input's faces as a `Surface_projector`.
inline std::unique_ptr<Surface_projector> input_projector(const Mirror_input& in)
{
  std::vector<std::array<Eigen::Vector3d, 3> > triangles;
  triangles.reserve(in.triangles.size());
  for(const std::array<int, 3>& t : in.triangles) triangles.push_back(in.corners(t));
  return std::make_unique<Surface_projector>(triangles);
}

/// Step 5 of `mirror_symmetric_quad_mesh()`, where the glued quads have corners below 0.5:
/// the relaxation in pairs (`relax_mirror_pairs()`), every vertex with its mirror image, the
/// irregular vertices within an edge of where they are; `report.quality` is measured again.
template <class PolygonMesh, class TriangleMesh>
void relax_glued_quads(PolygonMesh& quads, const TriangleMesh& tm, const Surface_projector& surface,
                       const Mirror_pairing& pairing, int sweeps, Mirror_quad_mesh_report& report)
{
  if(sweeps <= 0 || (report.quality.inverted_corners == 0 &&
                     report.quality.scaled_jacobian_percentile_1 >= Quad_mesh_quality::min_jacobian_percentile))
    return;
  CGAL::Real_timer timer;
  timer.start();
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  Relaxed_quads r = relaxed_quads_from_mesh(quads, vim, irregular_quad_vertices(quads), 1.);
  attach_to_surface(r, surface);
  std::vector<char> moved;
  report.relaxed_pairs = relax_mirror_pairs(r, surface, pairing, sweeps, moved).moved_pairs;
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type
      Out_point;
  for(auto v : vertices(quads)) {
    const std::size_t i = get(vim, v);
    if(moved[i]) put(get(CGAL::vertex_point, quads), v, Out_point(r.x[i].x(), r.x[i].y(), r.x[i].z()));
  }
  if(report.relaxed_pairs > 0) report.quality = quad_mesh_quality(quads, tm);
  report.stage_seconds.emplace_back("mirror relaxation", timer.time());
}

/// Step 6 of `mirror_symmetric_quad_mesh()`, where the glued quads have corners below 0.5:
/// their regions untangled on the whole input (`improve_quad_mesh()` without the sweeps
/// everywhere), the irregular vertices within an edge of where they are. The result is kept
/// only if it makes the quad mesh valid (the moved vertices are no longer exact mirror
/// images: the symmetry is given up only for validity).
template <class PolygonMesh, class TriangleMesh>
void untangle_glued_quads(PolygonMesh& quads, const TriangleMesh& tm, const Surface_projector& surface, int sweeps,
                          Mirror_quad_mesh_report& report)
{
  if(report.quality.inverted_corners == 0 &&
     report.quality.scaled_jacobian_percentile_1 >= Quad_mesh_quality::min_jacobian_percentile)
    return;
  CGAL::Real_timer timer;
  timer.start();
  const std::vector<char> anchored = irregular_quad_vertices(quads);
  PolygonMesh untangled = quads;
  const Quad_relaxation_report r = improve_quad_mesh(untangled, surface, anchored, sweeps, false, true);
  report.untangled_regions = r.untangled_regions;
  if(r.untangled_regions_kept > 0) {
    const Quad_mesh_quality quality = quad_mesh_quality(untangled, tm);
    if(quality.valid()) {
      report.untangled_regions_kept = r.untangled_regions_kept;
      report.quality = quality;
      quads = std::move(untangled);
    }
  }
  report.stage_seconds.emplace_back("mirror untangling", timer.time());
}

/// whether the result `a` is better than `b`: valid, else the input's topology, else fewer
/// inverted corners
inline bool better_mirror_result(const Mirror_quad_mesh_report& a, const Mirror_quad_mesh_report& b)
{
  if(a.valid() != b.valid()) return a.valid();
  if(a.quality.topology_matches != b.quality.topology_matches) return a.quality.topology_matches;
  return a.quality.inverted_corners < b.quality.inverted_corners;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// A quad mesh of `tm` that the reflection across `plane` carries onto itself: the half of
/// `tm` on one side of the plane is cut off (its boundary along the plane lies in the plane),
/// its cross field is designed with smoothness and curvature alignment and aligned with the
/// cut (`Cross_field_shape` aligns the faces of a boundary with it), simplified at the scale
/// of the quads, and quadrangulated by `quad_mesh()` with the cut as a boundary of quad
/// edges. The mirror images of these quads, reversed, are glued to them along the plane, and
/// every quad vertex is put onto `tm` by closest point (onto its boundary where the half's
/// quads have theirs). Where the glued mesh has corners below a scaled Jacobian of 0.5
/// (where the halves meet, the quads of both sides judged together, and where the mirrored
/// copy lies on a differently triangulated side of `tm`), it is relaxed in pairs: every vertex
/// moves with its mirror image, a vertex on the plane along the plane, as `quad_mesh()`'s
/// relaxation moves one vertex (`Mirror_quad_mesh_report::relaxed_pairs`), so that the mesh
/// stays its own mirror image. Where corners stay below 0.5, their regions are then
/// untangled as in `quad_mesh()`'s relaxation, and the result kept if that makes the quad
/// mesh valid (`Mirror_quad_mesh_report::untangled_regions_kept`); the other vertices stay
/// mirror images. With `Mirror_quad_mesh_options::side` 0, the fuller half is
/// quadrangulated first and, if the result is not `Mirror_quad_mesh_report::valid()`, the
/// other one: the better of the two is kept.
///
/// By construction the mirror image of every quad vertex is a quad vertex of the same
/// valence, up to how far `tm` itself is from the symmetry (`largest_mirror_gap`). The quad
/// vertices on the plane have twice their valence in the half less 2: where the half's
/// layout turns a corner on the cut they are irregular (`irregular_plane_vertices`). The
/// field of the half, not a field of the whole mesh, decides the layout: a symmetric design
/// of the whole (`design_symmetric_cross_field()`) is that field up to the alignment with the
/// plane, which a symmetric field satisfies or misses by exactly 45 degrees.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, triangles only, with points in its internal
///         vertex point map
/// \tparam PolygonMesh a model of `MutableFaceGraph`, e.g. `CGAL::Surface_mesh`
/// \param tm the mesh, closed or with boundary, with a mirror symmetry across `plane`
/// \param plane the mirror plane (`best_reflection_plane()`, `axis_reflection_plane()`)
/// \param quads receives the quad mesh (cleared first), the half's vertices first
/// \param options the design and the quads of the half, the side and the snapping
/// \param report receives what was done, the half's quad mesh report and the times
/// \throws Invalid_input if `tm` is empty, or if `plane` has no unit normal
/// \throws std::runtime_error if a stage fails other than for the half (a half that is empty
///         or not a manifold surface is reported in `Mirror_quad_mesh_report::half_error`,
///         and the other half is tried)
template <class TriangleMesh, class PolygonMesh>
void mirror_symmetric_quad_mesh(const TriangleMesh& tm, const Reflection_plane& plane, PolygonMesh& quads,
                                const Mirror_quad_mesh_options& options, Mirror_quad_mesh_report& report)
{
  typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Half;
  report = Mirror_quad_mesh_report();
  if(num_faces(tm) == 0) throw Invalid_input("mirror_symmetric_quad_mesh: the mesh has no face");
  if(!(std::abs(plane.normal.norm() - 1.) < 1e-6))
    throw Invalid_input("mirror_symmetric_quad_mesh: the plane's normal must be a unit vector");
  CGAL::Real_timer timer;
  timer.start();
  const internal::Mirror_input in(tm);
  const double edge_length = options.quads.edge_length > 0.
                                 ? options.quads.edge_length
                                 : Quad_mesh_options::default_edge_length_fraction * in.diagonal();
  if(!(edge_length > 0.) || !std::isfinite(edge_length))
    throw Invalid_input("mirror_symmetric_quad_mesh: the edge length must be positive");
  const internal::Quality_input_surface<TriangleMesh> input(tm);
  clear(quads);
  // is the plane a symmetry at this scale?
  report.max_mirror_gap = options.max_mirror_gap;
  for(const Eigen::Vector3d& p : in.points)
    report.largest_vertex_mirror_gap =
        (std::max)(report.largest_vertex_mirror_gap, input.distance(plane.reflect_point(p)) / edge_length);
  report.stage_seconds.emplace_back("mirror check", timer.time());
  if(report.largest_vertex_mirror_gap > options.max_mirror_gap) return;

  // the given side, or the fuller one and, if its quads are not valid, the other one
  const int first = options.side != 0 ? (options.side > 0 ? 1 : -1) : internal::fuller_side(in.points, plane);
  std::unique_ptr<internal::Surface_projector> surface; // the input's faces, built when first needed
  for(int side : {first, -first}) {
    if(side != first && (options.side != 0 || report.valid())) break;
    Mirror_quad_mesh_report r;
    r.max_mirror_gap = report.max_mirror_gap;
    r.largest_vertex_mirror_gap = report.largest_vertex_mirror_gap;
    r.sides_tried = report.sides_tried + 1;
    r.stage_seconds = report.stage_seconds;
    const std::size_t times_before = r.stage_seconds.size();
    // the stages of the second side are told apart from the first's
    auto name_second_side = [&]() {
      if(side == first) return;
      for(std::size_t i = times_before; i < r.stage_seconds.size(); ++i)
        r.stage_seconds[i].first = "other side " + r.stage_seconds[i].first;
    };
    Half half_quads;
    PolygonMesh glued;
    try {
      internal::quads_of_half(in, plane, side, edge_length, options, half_quads, r);
    } catch(const std::runtime_error& e) {
      // this side cannot be cut off as a surface: the other one may
      report.half_error = "side " + std::to_string(side) + ": " + e.what();
      report.sides_tried = r.sides_tried;
      name_second_side();
      report.stage_seconds = r.stage_seconds;
      continue;
    }
    internal::Mirror_pairing pairing;
    internal::tell_stage(options, "gluing the half's quads to their mirror image");
    internal::glue_half_quads(half_quads, plane, input, in, edge_length, glued, pairing, r);
    timer.reset();
    if(num_faces(glued) > 0) r.quality = quad_mesh_quality(glued, tm);
    r.stage_seconds.emplace_back("mirror quality", timer.time());
    if(num_faces(glued) > 0) {
      if(!surface) surface = internal::input_projector(in);
      internal::tell_stage(options, "relaxing the glued quads in mirror pairs");
      internal::relax_glued_quads(glued, tm, *surface, pairing, options.quads.relaxation_sweeps, r);
      internal::untangle_glued_quads(glued, tm, *surface, options.quads.relaxation_sweeps, r);
    }
    name_second_side();
    if(side == first || report.sides_tried == 0 || num_faces(quads) == 0 || internal::better_mirror_result(r, report)) {
      report = std::move(r);
      quads = std::move(glued);
    } else {
      report.stage_seconds = r.stage_seconds; // the times of both
      report.sides_tried = r.sides_tried;
    }
  }
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `mirror_symmetric_quad_mesh()` with a chain of named parameters in place of the options
/// (`mirror_quad_mesh_options(np)`), e.g. `parameters::edge_length(h).mirror_side(1)`.
template <class TriangleMesh, class PolygonMesh, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
void mirror_symmetric_quad_mesh(const TriangleMesh& tm, const Reflection_plane& plane, PolygonMesh& quads,
                                const NamedParameters& np, Mirror_quad_mesh_report& report)
{
  mirror_symmetric_quad_mesh(tm, plane, quads, mirror_quad_mesh_options(np), report);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_MIRROR_SYMMETRIC_QUAD_MESH_H
