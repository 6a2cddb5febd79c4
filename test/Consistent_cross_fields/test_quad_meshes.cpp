// Tests of the quad meshes of designed cross fields (SPEC 5), on real meshes of
// libcgal-demo's data:
//   quads_closed      genus 0, 1 and 2: all quads, manifold, closed, Euler characteristic of
//                     the input, on the input surface, irregular vertices exactly at the
//                     singularities, about area / h^2 quads
//   quads_organic     the cow (thin ears, horns, hooves) at the default edge length: closed,
//                     manifold, all quads, Euler characteristic 2, whatever the folds
//   quads_boundary    meshes with boundary: the same, and the boundary of the quad mesh lies
//                     on the input's boundary
//   quads_symmetric   a mirror-symmetric shape with its symmetry map: the quad mesh is close
//                     to its own mirror image (measured against the design without consistency)
//   quads_pair        a shape and a remeshed, moved and scaled copy with its maps: the
//                     singularities (irregular vertices) of the two quad meshes correspond
//   quads_invariance  rigid motion and scaling of the input (and the edge length) change
//                     nothing but the coordinates
//   quads_bad_input   errors are reported, not crashes
//   quads_mirror_parts the cut along a mirror plane, the gluing to the mirror image, the
//                     consistency measure and the relaxation in mirror pairs, each alone, on
//                     meshes with known answers
//   quads_mirror      mirror-symmetric quad meshes (`mirror_symmetric_quad_mesh()`) of
//                     symmetric shapes, one with a non-symmetric triangulation: valid, and
//                     carried onto themselves by the mirror (SPEC 6), unlike the independent
//                     layout of the symmetric field; a plane that is no symmetry is refused
//   quads_transfer    a shape and a remeshed copy under a known deformation (a similarity, a
//                     bend): the quad mesh carried by the map is valid and consistent with the
//                     deformation (SPEC 6), far more than the quads of the consistent fields
//   quads_rerounding  the cones moved at the winding defects of the elephant's map: fewer
//                     defects, exact seams
//   quads_refinement  smaller quads where the corners stay poor: the sizes alone, then the
//                     rotor at 4%, valid only with the refinement
//   quads_small_handles the handles that fit in a ball (small_handles()): known answers on a
//                     torus, invariance under motion and scaling, none on a sphere, the femur's two
//   quads_features    the fandisk with feature lines: valid, its creases on quad edges (not
//                     so without them), a better 1st percentile of the scaled Jacobian

#include "test_support.h"

#include <CGAL/Consistent_cross_fields/mirror_symmetric_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quad_mesh.h>
#include <CGAL/Consistent_cross_fields/transferred_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Random.h>
#include <CGAL/Consistent_cross_fields/small_handles.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>
#include <vector>

namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

static double diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

static double median(std::vector<double> v)
{
  if(v.empty()) return 0.;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

static double percentile(std::vector<double> v, double q)
{
  if(v.empty()) return 0.;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

struct Quad_result
{
  Mesh quads;
  std::vector<int> source;
  CCF::Quad_mesh_report report;
  CCF::Cross_field field;
};

/// the symmetric design across the plane normal to `axis` (or none), then the quad mesh;
/// with `at_quad_scale`, the field is designed at the scale of the quads as the program does
/// (`Design_options::edge_length`)
static Quad_result quads_of(const Mesh& m, double alpha_c, double edge_length = 0., int axis = 0,
                            bool at_quad_scale = false, int repair_rounds = -1, double feature_angle = 0.,
                            double curvature_sizing = 0., int refinement_rounds = -1)
{
  const CCF::Cross_field_shape shape(m);
  CCF::Design_options o;
  o.alpha_consistency = alpha_c;
  if(at_quad_scale)
    o.edge_length = edge_length > 0. ? edge_length : CCF::Quad_mesh_options::default_edge_length_fraction * diagonal(m);
  CCF::Design_report r;
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, axis));
  Quad_result q;
  q.field = CCF::design_symmetric_cross_field(shape, phi, o, r);
  CCF::Quad_mesh_options qo;
  qo.edge_length = edge_length;
  if(repair_rounds >= 0) qo.repair_rounds = repair_rounds;
  qo.feature_angle = feature_angle;
  qo.curvature_sizing = curvature_sizing;
  if(refinement_rounds >= 0) qo.refinement_rounds = refinement_rounds;
  q.report = CCF::quad_mesh(shape, q.field, q.quads, qo, &q.source);
  return q;
}

/// the properties every valid quad mesh of `m` has
static void check_quad_mesh(const Mesh& m, const Quad_result& q, const std::string& name)
{
  const CCF::Quad_mesh_report& r = q.report;
  std::cout << name << ": " << num_faces(q.quads) << " quads, " << r.extraction.irregular_vertices
            << " irregular vertices, " << r.parametrization.singularities << " singularities, "
            << r.parametrization.flipped_triangles << " flipped triangles, edge length " << r.edge_length
            << ", parametrization + extraction " << (r.seconds("cut graph") + r.seconds("constraints") +
                                                    r.seconds("rounding") + r.seconds("stiffening") +
                                                    r.seconds("exact values") + r.seconds("extraction"))
            << " s" << (r.valid() ? "" : "; " + r.message()) << std::endl;
  VERIFY(r.valid(), name + ": the quad mesh is valid (" + r.message() + ")");
  VERIFY(num_faces(q.quads) > 0 && CGAL::is_quad_mesh(q.quads), name + ": all faces are quads");
  VERIFY(CGAL::is_valid_polygon_mesh(q.quads), name + ": a valid polygon mesh");
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(q.quads, std::back_inserter(nm));
  VERIFY(nm.empty(), name + ": manifold");
  VERIFY(CGAL::is_closed(q.quads) == CGAL::is_closed(m), name + ": closed exactly where the input is");
  VERIFY(euler_characteristic(q.quads) == euler_characteristic(m),
        name + ": Euler characteristic " + std::to_string(euler_characteristic(m)));
  // the expected number of quads: area / h^2, and where the map made its quads smaller (the
  // curvature sizing, the refinement of poor quads) at most the resized share of the area
  // over (smallest size h)^2
  const double expected = PMP::area(m) / (r.edge_length * r.edge_length);
  const double resized = r.parametrization.resized_area, smallest = r.parametrization.smallest_size;
  const double sized = expected * ((1. - resized) + resized / (smallest * smallest));
  VERIFY(num_faces(q.quads) > 0.6 * expected && num_faces(q.quads) < 1.6 * sized,
        name + ": about area / h^2 = " + std::to_string(int(expected)) + " quads (at most " + std::to_string(int(sized)) +
            " with the sizes of the map)");
  // on the surface: vertices on it, edge midpoints and quad centres within a small fraction of h
  Tree tree(faces(m).first, faces(m).second, m);
  tree.accelerate_distance_queries();
  double vertex_distance = 0., mid_distance = 0.;
  for(auto v : vertices(q.quads))
    vertex_distance = std::max(vertex_distance, std::sqrt(tree.squared_distance(q.quads.point(v))));
  for(auto e : edges(q.quads)) {
    const K::Point_3 c = CGAL::midpoint(q.quads.point(source(e, q.quads)), q.quads.point(target(e, q.quads)));
    mid_distance = std::max(mid_distance, std::sqrt(tree.squared_distance(c)));
  }
  VERIFY(vertex_distance < 1e-9 * diagonal(m), name + ": the quad vertices lie on the input surface");
  VERIFY(mid_distance < 0.5 * r.edge_length, name + ": edge midpoints within h/2 of the input (" +
                                                 std::to_string(mid_distance / r.edge_length) + " h)");
  // irregular vertices: exactly the singular input vertices, with valence 4 - index
  int wrong_valence = 0, irregular = 0, singular = 0;
  std::size_t i = 0;
  for(auto v : vertices(q.quads)) {
    const int s = q.source[i++];
    if(CGAL::is_border(v, q.quads)) continue;
    const int valence = int(degree(v, q.quads));
    if(valence != 4) ++irregular;
    if(s >= 0 && q.field.indices[s] != 0 && valence != 4 - q.field.indices[s]) ++wrong_valence;
  }
  for(int x : q.field.indices) singular += (x != 0);
  if(CGAL::is_closed(m)) {
    VERIFY(irregular == singular, name + ": as many irregular vertices as singularities");
    VERIFY(wrong_valence == 0, name + ": the valence of every irregular vertex is 4 - its index");
  }
}

static void test_quads_closed()
{
  // sphere966 is mirror-symmetric across x, the others are not: no consistency there
  check_quad_mesh(load("sphere966.off"), quads_of(load("sphere966.off"), 0.9), "sphere966.off");
  for(const char* name : {"knot1.off", "eight.off", "joint.off"}) {
    const Mesh m = load(name);
    check_quad_mesh(m, quads_of(m, 0.), name);
  }
}

// An organic shape with thin features (ears, horns, hooves, tail) at the default edge
// length: whatever the parametrization leaves (folds, degenerate regions), the quad mesh is
// closed like the input, all quads, manifold, with the input's Euler characteristic; and the
// report does not call it valid if the parametrization folds.
static void test_quads_organic()
{
  const Mesh m = load("cow.off");
  // without the refinement, which computes the quads again from a parametrization of its own
  // (quads_refinement): what is checked here is what the repair makes of the first one
  const Quad_result q = quads_of(m, 0., 0., 0, true, -1, 0., 0., 0);
  const CCF::Quad_mesh_report& r = q.report;
  std::cout << "cow.off: " << q.quads.number_of_faces() << " quads; " << r.parametrization.flipped_triangles
            << " flipped and " << r.parametrization.degenerate_triangles << " degenerate triangles, "
            << r.merged_vertices << " merged vertices, " << r.extraction.filled_holes << " holes closed with "
            << r.extraction.hole_quads << " quads, " << r.extraction.open_holes << " left open" << std::endl;
  VERIFY(CGAL::is_quad_mesh(q.quads) && CGAL::is_valid_polygon_mesh(q.quads), "cow: a valid quad mesh");
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(q.quads, std::back_inserter(nm));
  VERIFY(nm.empty(), "cow: manifold");
  VERIFY(CGAL::is_closed(q.quads) && r.extraction.open_holes == 0, "cow: closed, no hole left");
  VERIFY(int(q.quads.number_of_vertices() + q.quads.number_of_faces()) - int(q.quads.number_of_edges()) == 2,
        "cow: Euler characteristic 2");
  if(r.parametrization.flipped_triangles > 0) VERIFY(!r.valid(), "cow: a folded parametrization is not valid");
  // two singularities rounded onto one grid point are merged, not left as a fold
  VERIFY(r.parametrization.degenerate_triangles == 0 || r.merged_vertices > 0, "cow: degenerate regions merged");
  // the defect vertices: sorted, those of the folds and of the winding defects
  const std::vector<int>& defects = r.parametrization.defect_vertices;
  VERIFY(std::is_sorted(defects.begin(), defects.end()) &&
             std::adjacent_find(defects.begin(), defects.end()) == defects.end() &&
             int(defects.size()) >= r.parametrization.winding_defects &&
             (r.parametrization.flipped_triangles == 0 || int(defects.size()) >= 3),
         "cow: " + std::to_string(defects.size()) + " defect vertices, with the folds (" +
             std::to_string(r.parametrization.flipped_triangles) + ") and the winding defects (" +
             std::to_string(r.parametrization.winding_defects) + ")");
  // the repair keeps the parametrization with the fewest defects, starting from the one
  // computed without it
  const Quad_result q0 = quads_of(m, 0., 0., 0, true, 0, 0., 0., 0);
  VERIFY(q0.report.repair_rounds == 0 &&
             int(q0.report.parametrization.defect_vertices.size()) == r.defects_before_repair &&
             int(defects.size()) <= r.defects_before_repair && (r.defects_before_repair == 0 || r.repair_rounds > 0),
         "cow: the repair (" + std::to_string(r.repair_rounds) + " round(s), " +
             std::to_string(r.repair_cancelled_pairs) + " pair(s) cancelled, " +
             std::to_string(r.repair_merged_pairs) + " merged) takes the defect vertices from " +
             std::to_string(r.defects_before_repair) + " to " + std::to_string(defects.size()));
}

static void test_quads_boundary()
{
  for(const char* name : {"mesh_with_border.off", "mushroom.off", "cylinder.off"}) {
    const Mesh m = load(name);
    const Quad_result q = quads_of(m, 0.);
    check_quad_mesh(m, q, name);
    // the boundary of the quads on the boundary of the input
    std::vector<K::Segment_3> border;
    for(auto h : halfedges(m))
      if(CGAL::is_border(h, m)) border.emplace_back(m.point(source(h, m)), m.point(target(h, m)));
    double worst = 0.;
    int boundary_vertices = 0;
    for(auto v : vertices(q.quads)) {
      if(!CGAL::is_border(v, q.quads)) continue;
      ++boundary_vertices;
      double d = 1e300;
      for(const auto& s : border) d = std::min(d, CGAL::squared_distance(q.quads.point(v), s));
      worst = std::max(worst, std::sqrt(d));
    }
    VERIFY(boundary_vertices > 0 && worst < 1e-9 * diagonal(m),
          std::string(name) + ": the boundary vertices of the quads lie on the input's boundary");
  }
}

/// distances from the mirror image of every quad vertex to the nearest quad vertex, in h
static std::vector<double> mirror_distances(const Mesh& m, const Quad_result& q, int axis)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, axis);
  Search::Tree tree(q.quads.points().begin(), q.quads.points().end());
  std::vector<double> d;
  for(auto v : vertices(q.quads)) {
    const K::Point_3& p = q.quads.point(v);
    const Eigen::Vector3d r = plane.reflect_point(Eigen::Vector3d(p.x(), p.y(), p.z()));
    Search s(tree, K::Point_3(r.x(), r.y(), r.z()), 1);
    d.push_back(std::sqrt(s.begin()->second) / q.report.edge_length);
  }
  return d;
}


/// the vertices of `m` as Eigen points and its faces as index triples
static void mesh_arrays(const Mesh& m, std::vector<Eigen::Vector3d>& points, std::vector<std::array<int, 3> >& triangles)
{
  points.clear();
  triangles.clear();
  for(auto v : vertices(m)) points.emplace_back(m.point(v).x(), m.point(v).y(), m.point(v).z());
  for(auto f : faces(m)) {
    std::array<int, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) t[i++] = int(v.idx());
    triangles.push_back(t);
  }
}

/// an nx x ny grid of unit quads in the plane z = 0, from x = 0 (where `on_plane` is set) to
/// x = nx, facing +z
static void plane_grid(int nx, int ny, std::vector<Eigen::Vector3d>& points, std::vector<char>& on_plane,
                       std::vector<std::vector<std::size_t> >& quads)
{
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      points.emplace_back(double(i), double(j), 0.);
      on_plane.push_back(i == 0);
    }
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const std::size_t a = std::size_t((nx + 1) * j + i);
      quads.push_back({a, a + 1, a + std::size_t(nx) + 2, a + std::size_t(nx) + 1});
    }
}

static void test_quads_mirror_parts()
{
  // 1. the cut: the ellipsoid across its x plane is two disks of half the area each, whose
  // boundaries lie in the plane (without snapping, which moves vertices, they add up exactly)
  const Mesh m = load("ellipsoid.off");
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 0);
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3> > triangles;
  mesh_arrays(m, points, triangles);
  double areas[2];
  for(int side : {1, -1}) {
    const CCF::internal::Mirror_soup soup = CCF::internal::split_along_plane(points, triangles, plane, side, 0.);
    Mesh half;
    CCF::internal::half_mesh(soup, half);
    areas[side > 0] = PMP::area(half);
    const std::string tag = "ellipsoid, half " + std::to_string(side) + ": ";
    VERIFY(CGAL::is_valid_polygon_mesh(half) && CGAL::is_triangle_mesh(half), tag + "a triangle mesh");
    VERIFY(euler_characteristic(half) == 1, tag + "a disk (Euler characteristic 1)");
    VERIFY(soup.faces_in_plane == 0, tag + "no face in the plane");
    double off_side = 0., off_plane = 0.;
    for(auto v : vertices(half)) {
      const Eigen::Vector3d p(half.point(v).x(), half.point(v).y(), half.point(v).z());
      const double d = (p - plane.point).dot(plane.normal);
      off_side = (std::max)(off_side, -side * d);
      if(CGAL::is_border(v, half)) off_plane = (std::max)(off_plane, std::abs(d));
    }
    VERIFY(off_side <= 1e-12, tag + "every vertex on its side of the plane");
    VERIFY(off_plane <= 1e-12, tag + "its boundary in the plane");
  }
  // snapping within 0.6 mean edge of the plane moves whole triangles near it: none of them
  // is flattened into the plane (a hole in the half); each half is still a disk
  {
    double mean_edge = 0.;
    for(const auto& t : triangles)
      for(int i = 0; i < 3; ++i) mean_edge += (points[t[i]] - points[t[(i + 1) % 3]]).norm();
    mean_edge /= 3. * double(triangles.size());
    int flattened_before = 0; // what snapping every vertex of the band would flatten
    for(const auto& t : triangles) {
      bool all = true;
      for(int v : t) all = all && std::abs((points[v] - plane.point).dot(plane.normal)) <= 0.6 * mean_edge;
      flattened_before += all;
    }
    for(int side : {1, -1}) {
      const CCF::internal::Mirror_soup soup = CCF::internal::split_along_plane(points, triangles, plane, side, 0.6 * mean_edge);
      Mesh half;
      CCF::internal::half_mesh(soup, half);
      const std::string tag = "ellipsoid snapped within 0.6 edge (" + std::to_string(flattened_before) +
                              " triangles in the band), half " + std::to_string(side) + ": ";
      VERIFY(flattened_before > 0, tag + "the band holds whole triangles");
      VERIFY(soup.faces_in_plane == 0, tag + "no face flattened into the plane");
      VERIFY(CGAL::is_valid_polygon_mesh(half) && euler_characteristic(half) == 1, tag + "a disk");
      double off_plane = 0.;
      for(auto v : vertices(half))
        if(CGAL::is_border(v, half)) {
          const Eigen::Vector3d x(half.point(v).x(), half.point(v).y(), half.point(v).z());
          off_plane = (std::max)(off_plane, std::abs((x - plane.point).dot(plane.normal)));
        }
      VERIFY(off_plane <= 1e-12, tag + "its boundary in the plane");
    }
  }
  const double total = PMP::area(m);
  VERIFY(std::abs(areas[0] + areas[1] - total) <= 1e-9 * total, "ellipsoid: the halves add up to the area of the mesh");
  VERIFY(std::abs(areas[0] - areas[1]) <= 0.02 * total, "ellipsoid: the halves have the same area (2%)");

  // 2. the gluing: a 3 x 2 grid of quads with one side on the plane x = 0, glued to its image,
  // is a 6 x 2 grid: shared vertices on the plane, reversed faces, consistent orientation
  std::vector<Eigen::Vector3d> grid;
  std::vector<char> on_plane;
  std::vector<std::vector<std::size_t> > quads;
  plane_grid(3, 2, grid, on_plane, quads);
  CCF::Reflection_plane yz;
  yz.normal = Eigen::Vector3d::UnitX();
  std::vector<char> mirrored;
  const CCF::internal::Mirror_soup glued = CCF::internal::glue_mirror_image(grid, quads, on_plane, yz, &mirrored);
  VERIFY(glued.points.size() == 12 + 9 && glued.polygons.size() == 12, "grid: 21 vertices (3 shared) and 12 quads");
  VERIFY(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(glued.polygons), "grid: glued into a polygon mesh");
  std::vector<K::Point_3> gp;
  for(const Eigen::Vector3d& p : glued.points) gp.emplace_back(p.x(), p.y(), p.z());
  Mesh gm;
  PMP::polygon_soup_to_polygon_mesh(gp, glued.polygons, gm);
  VERIFY(euler_characteristic(gm) == 1 && CGAL::is_quad_mesh(gm), "grid: one disk of quads");
  bool upward = true;
  for(auto f : faces(gm)) upward = upward && PMP::compute_face_normal(f, gm).z() > 0.;
  VERIFY(upward, "grid: every quad of both copies faces the same way");
  bool images = true;
  for(std::size_t v = 12; v < glued.points.size(); ++v) images = images && mirrored[v] && glued.points[v].x() < 0.;
  VERIFY(images, "grid: the new vertices are the mirror images");

  // 3. the consistency measure: the identity carries a mesh onto itself; a shift by half an
  // edge lands no vertex; a shift by one edge lands the interior of the grid
  const Quad_result q = quads_of(load("eight.off"), 0.);
  auto same = [](const Eigen::Vector3d& x) { return x; };
  const CCF::Quad_mesh_consistency c0 = CCF::quad_mesh_consistency(q.quads, q.quads, same);
  VERIFY(c0.median_distance == 0. && c0.landed_share == 1. && c0.matched_irregular_share == 1. &&
             c0.irregular_vertices > 0,
         "consistency: the identity lands every vertex, every irregular one matched");
  Mesh regular = gm;
  const CCF::Quad_mesh_consistency half_shift =
      CCF::quad_mesh_consistency(regular, regular, [](const Eigen::Vector3d& x) { return Eigen::Vector3d(x + Eigen::Vector3d(0.5, 0., 0.)); });
  VERIFY(std::abs(half_shift.median_distance - 0.5) < 1e-9 && half_shift.landed_share == 0.,
         "consistency: a shift by half an edge is 0.5 edge away, nothing landed (" +
             std::to_string(half_shift.median_distance) + ")");
  const CCF::Quad_mesh_consistency one_shift =
      CCF::quad_mesh_consistency(regular, regular, [](const Eigen::Vector3d& x) { return Eigen::Vector3d(x + Eigen::Vector3d(1., 0., 0.)); });
  VERIFY(std::abs(one_shift.landed_share - 18. / 21.) < 1e-12, "consistency: a shift by one edge lands 18 of the 21 vertices");

  // 4. the relaxation in pairs: a 4 x 4 grid of the plane z = 0 beside the mirror x = 0, glued
  // to its image and shaken (every vertex of the half and its image by mirror-image offsets, the
  // vertices on the plane along it), so that corners are inverted. Relaxed in pairs, the
  // corners come back while every vertex stays the exact image of its partner; relaxed one
  // vertex at a time, as quad_mesh() does, the mesh is no longer its own mirror image.
  std::vector<Eigen::Vector3d> half_grid;
  std::vector<char> half_on_plane;
  std::vector<std::vector<std::size_t> > half_quads;
  plane_grid(4, 4, half_grid, half_on_plane, half_quads);
  CGAL::Random random(17);
  for(std::size_t v = 0; v < half_grid.size(); ++v) {
    const bool interior = v % 5 != 4 && v / 5 != 0 && v / 5 != 4;
    if(!interior) continue;
    half_grid[v].y() += random.get_double(-0.75, 0.75);
    if(!half_on_plane[v]) half_grid[v].x() += random.get_double(-0.75, 0.75);
  }
  const CCF::internal::Mirror_soup shaken = CCF::internal::glue_mirror_image(half_grid, half_quads, half_on_plane, yz);
  CCF::internal::Mirror_pairing pairing;
  pairing.normal = yz.normal;
  pairing.partner = CCF::internal::mirror_image_partners(half_on_plane);
  VERIFY(pairing.partner.size() == shaken.points.size(), "pairs: one partner per point of the glued grid");
  bool images_paired = true;
  for(std::size_t v = 0; v < shaken.points.size(); ++v)
    images_paired = images_paired && pairing.partner[pairing.partner[v]] == int(v) &&
                    (pairing.reflect(shaken.points[v]) - shaken.points[pairing.partner[v]]).norm() < 1e-12;
  VERIFY(images_paired, "pairs: every point's partner is its mirror image, and its partner's partner itself");
  std::vector<K::Point_3> sp;
  for(const Eigen::Vector3d& p : shaken.points) sp.emplace_back(p.x(), p.y(), p.z());
  Mesh sm;
  PMP::polygon_soup_to_polygon_mesh(sp, shaken.polygons, sm);
  const CCF::internal::Surface_projector flat(std::vector<std::array<Eigen::Vector3d, 3> >{
      {{Eigen::Vector3d(-9., -5., 0.), Eigen::Vector3d(9., -5., 0.), Eigen::Vector3d(9., 9., 0.)}},
      {{Eigen::Vector3d(-9., -5., 0.), Eigen::Vector3d(9., 9., 0.), Eigen::Vector3d(-9., 9., 0.)}}});
  auto relaxed = [&](bool paired, int& inverted_before, int& inverted_after, double& worst_before, double& worst_after) {
    CCF::internal::Relaxed_quads r = CCF::internal::relaxed_quads_from_mesh(
        sm, CGAL::get_initialized_vertex_index_map(sm), std::vector<char>(num_vertices(sm), 0), 1.);
    CCF::internal::attach_to_surface(r, flat);
    r.corner_summary(inverted_before, worst_before);
    std::vector<char> moved(r.x.size(), 0);
    if(paired)
      CCF::internal::relax_mirror_pairs(r, flat, pairing, 50, moved);
    else {
      CCF::Quad_relaxation_report report;
      CCF::internal::relax_vertices(r, flat, 50, std::vector<char>(r.x.size(), 0), moved, report);
    }
    r.corner_summary(inverted_after, worst_after);
    double asymmetry = 0.;
    for(std::size_t v = 0; v < r.x.size(); ++v)
      asymmetry = (std::max)(asymmetry, (pairing.reflect(r.x[v]) - r.x[pairing.partner[v]]).norm());
    return asymmetry;
  };
  int inverted_before = 0, inverted_after = 0;
  double worst_before = 0., worst_after = 0.;
  const double paired_asymmetry = relaxed(true, inverted_before, inverted_after, worst_before, worst_after);
  std::cout << "shaken grid: " << inverted_before << " inverted corners, worst " << worst_before << "; relaxed in pairs "
            << inverted_after << ", worst " << worst_after << ", asymmetry " << paired_asymmetry << std::endl;
  VERIFY(inverted_before > 0, "shaken grid: corners inverted before the relaxation");
  VERIFY(inverted_after == 0 && worst_after >= 0.5, "shaken grid: relaxed in pairs, no corner below 0.5");
  VERIFY(paired_asymmetry < 1e-12, "shaken grid: relaxed in pairs, every vertex the mirror image of its partner");
  const double single_asymmetry = relaxed(false, inverted_before, inverted_after, worst_before, worst_after);
  std::cout << "shaken grid relaxed vertex by vertex: " << inverted_after << " inverted, asymmetry " << single_asymmetry
            << std::endl;
  VERIFY(single_asymmetry > 0.01, "shaken grid: relaxed vertex by vertex, no longer its own mirror image");
}

/// the mirror-symmetric quad mesh of `m` across `plane`, checked as every quad mesh, with its
/// consistency under the mirror: at least `min_landed` of the mirrored quad vertices within 0.1
/// edge of a quad vertex
static CCF::Quad_mesh_consistency check_mirror_quads(const Mesh& m, const CCF::Reflection_plane& plane, const std::string& name,
                                                     double min_landed)
{
  CCF::Mirror_quad_mesh_options o;
  CCF::Mirror_quad_mesh_report r;
  Mesh quads;
  CCF::mirror_symmetric_quad_mesh(m, plane, quads, o, r);
  const CCF::Quad_mesh_quality q = CCF::quad_mesh_quality(quads, m);
  const CCF::Quad_mesh_consistency c =
      CCF::quad_mesh_consistency(quads, quads, [&](const Eigen::Vector3d& x) { return plane.reflect_point(x); });
  std::cout << name << ": " << num_faces(quads) << " quads, " << q.irregular_interior_vertices << " irregular, half "
            << r.half_faces << " faces, " << r.plane_vertices << " quad vertices on the plane, mirror gap "
            << r.largest_mirror_gap << " h; consistency median " << c.median_distance << ", landed " << c.landed_share
            << ", irregular matched " << c.matched_irregular_share << " of " << c.irregular_vertices << std::endl;
  VERIFY(r.valid(), name + ": the half's quad mesh is valid (" + r.message() + ")");
  VERIFY(q.valid(), name + ": the quad mesh is valid (" + q.message() + ")");
  VERIFY(CGAL::is_closed(quads) == CGAL::is_closed(m) && euler_characteristic(quads) == euler_characteristic(m),
         name + ": the topology of the input");
  VERIFY(c.landed_share >= min_landed, name + ": " + std::to_string(int(100. * min_landed)) +
                                            "% of the mirrored quad vertices within 0.1 edge of a quad vertex");
  VERIFY(c.median_distance <= 0.1, name + ": the median mirrored quad vertex within 0.1 edge of a quad vertex");
  VERIFY(c.matched_irregular_share >= 0.95, name + ": 95% of the irregular vertices matched by valence");
  return c;
}

static void test_quads_mirror()
{
  // the ellipsoid, the eight (genus 2) and the mushroom (boundary), and the ellipsoid with
  // the faces on one side remeshed: a symmetric surface with a non-symmetric triangulation
  Mesh lopsided = load("ellipsoid.off");
  {
    double mean = 0.;
    for(auto e : edges(lopsided))
      mean += std::sqrt(CGAL::squared_distance(lopsided.point(source(e, lopsided)), lopsided.point(target(e, lopsided))));
    mean /= num_edges(lopsided);
    const double c = CCF::axis_reflection_plane(lopsided, 0).point.x();
    std::vector<Mesh::Face_index> side;
    for(auto f : faces(lopsided)) {
      double x = 0.;
      for(auto v : vertices_around_face(halfedge(f, lopsided), lopsided)) x += lopsided.point(v).x();
      if(x / 3. > c) side.push_back(f);
    }
    PMP::isotropic_remeshing(side, 0.6 * mean, lopsided, CGAL::parameters::number_of_iterations(3));
    lopsided.collect_garbage();
  }
  // the eight's triangles are larger than the quads and not symmetric: its surface is up to
  // 0.31 edge from its mirror image, and that much of the quads' consistency is lost to it
  struct Case
  {
    std::string name;
    Mesh mesh;
    int axis;
    double min_landed;
  };
  const std::vector<Case> cases = {{"ellipsoid", load("ellipsoid.off"), 0, 0.95},
                                   {"eight", load("eight.off"), -1, 0.6},
                                   {"mushroom", load("mushroom.off"), 1, 0.95},
                                   {"ellipsoid remeshed on one side", lopsided, 0, 0.95}};
  for(const Case& k : cases) {
    const CCF::Reflection_plane plane =
        k.axis >= 0 ? CCF::axis_reflection_plane(k.mesh, k.axis) : CCF::best_reflection_plane(k.mesh);
    const CCF::Quad_mesh_consistency mirrored = check_mirror_quads(k.mesh, plane, k.name + " (mirror layout)", k.min_landed);
    // the independent layout of the symmetric design, for comparison
    if(k.axis >= 0) {
      const Quad_result independent = quads_of(k.mesh, 0.9, 0., k.axis);
      const CCF::Quad_mesh_consistency c = CCF::quad_mesh_consistency(
          independent.quads, independent.quads, [&](const Eigen::Vector3d& x) { return plane.reflect_point(x); });
      std::cout << k.name << " (independent layout): consistency median " << c.median_distance << ", landed "
                << c.landed_share << ", irregular matched " << c.matched_irregular_share << std::endl;
      VERIFY(mirrored.landed_share > c.landed_share + 0.3,
             k.name + ": the mirror layout lands far more vertices than the independent one");
    }
  }
  // two components, each the mirror image of the other: the plane cuts nothing, one side holds
  // a whole closed component, and the glue adds its image
  {
    const Mesh e = load("ellipsoid.off");
    const CGAL::Bbox_3 box = PMP::bbox(e);
    const double gap = box.xmax() + 0.5 * (box.xmax() - box.xmin()); // a plane x = gap beyond the ellipsoid
    Mesh twins = e;
    std::vector<K::Point_3> points;
    std::vector<std::vector<std::size_t> > faces_of;
    for(auto v : vertices(e)) points.emplace_back(2. * gap - e.point(v).x(), e.point(v).y(), e.point(v).z());
    for(auto f : faces(e)) {
      std::vector<std::size_t> t;
      for(auto v : vertices_around_face(halfedge(f, e), e)) t.insert(t.begin(), std::size_t(v.idx())); // reversed
      faces_of.push_back(t);
    }
    Mesh image;
    PMP::polygon_soup_to_polygon_mesh(points, faces_of, image);
    CGAL::copy_face_graph(image, twins);
    CCF::Reflection_plane between;
    between.point = Eigen::Vector3d(gap, 0., 0.);
    CCF::Mirror_quad_mesh_options o;
    o.quads.edge_length = CCF::Quad_mesh_options::default_edge_length_fraction * diagonal(e);
    CCF::Mirror_quad_mesh_report r;
    Mesh quads;
    CCF::mirror_symmetric_quad_mesh(twins, between, quads, o, r);
    const CCF::Quad_mesh_consistency c =
        CCF::quad_mesh_consistency(quads, quads, [&](const Eigen::Vector3d& x) { return between.reflect_point(x); });
    VERIFY(r.valid() && r.plane_vertices == 0 && euler_characteristic(quads) == 4,
           "twin ellipsoids: valid, nothing on the plane, two spheres (" + r.message() + ")");
    VERIFY(c.landed_share == 1. && c.matched_irregular_share == 1., "twin ellipsoids: every vertex lands on its image");
  }
  // a plane that is not a symmetry: the cow across x (its plane is z)
  const Mesh cow = load("cow.off");
  CCF::Mirror_quad_mesh_report r;
  Mesh quads;
  CCF::mirror_symmetric_quad_mesh(cow, CCF::axis_reflection_plane(cow, 0), quads, CCF::Mirror_quad_mesh_options(), r);
  VERIFY(!r.valid() && num_faces(quads) == 0 && r.message().find("not symmetric") != std::string::npos,
         "cow across x: refused as not symmetric (" + r.message() + ")");
}


static void test_quads_transfer()
{
  const Mesh m1 = load("ellipsoid.off");
  double mean = 0.;
  for(auto e : edges(m1)) mean += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  mean /= num_edges(m1);
  Mesh remeshed = m1;
  PMP::isotropic_remeshing(faces(remeshed), 0.8 * mean, remeshed, CGAL::parameters::number_of_iterations(3));
  remeshed.collect_garbage();
  // the long axis of the ellipsoid and the bend around it
  const CGAL::Bbox_3 box = PMP::bbox(m1);
  const double length = box.xmax() - box.xmin();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
  const std::vector<std::pair<std::string, std::function<Eigen::Vector3d(const Eigen::Vector3d&)> > > deformations = {
      {"similarity", [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(2. * (R * p) + Eigen::Vector3d(0.3, -1., 2.)); }},
      {"bend", [&](const Eigen::Vector3d& p) {
         const double radius = length; // a quarter turn over the length
         const double a = p.x() / radius, r = radius + p.y();
         return Eigen::Vector3d(r * std::sin(a), r * std::cos(a) - radius, p.z());
       }}};
  const Quad_result q1 = quads_of(m1, 0.);
  check_quad_mesh(m1, q1, "ellipsoid (source of the transfers)");
  const CCF::Pointwise_map map12 = closest_point_map(m1, remeshed);
  {
    CCF::Pointwise_map wrong = map12;
    wrong.images[3].weights = {{1.5, -0.5, 0.}};
    bool refused = false;
    try {
      CCF::Extended_pointwise_map<Mesh, Mesh>(m1, remeshed, wrong);
    } catch(const CCF::Invalid_input& e) {
      refused = std::string(e.what()).find("vertex 3") != std::string::npos;
    }
    VERIFY(refused, "Extended_pointwise_map refuses a negative weight and names the vertex");
  }
  for(const auto& [name, deform] : deformations) {
    Mesh m2 = remeshed;
    for(auto v : vertices(m2)) {
      const Eigen::Vector3d y = deform(Eigen::Vector3d(remeshed.point(v).x(), remeshed.point(v).y(), remeshed.point(v).z()));
      m2.point(v) = K::Point_3(y.x(), y.y(), y.z());
    }
    const std::string tag = "ellipsoid, remeshed, " + name;
    Mesh q2;
    CCF::Quad_transfer_report tr;
    CCF::transfer_quad_mesh(q1.quads, m1, m2, map12, q2, CCF::Quad_transfer_options(), tr);
    VERIFY(tr.valid(), tag + ": the transferred quad mesh is valid (" + tr.message() + ")");
    VERIFY(num_faces(q2) == num_faces(q1.quads) && euler_characteristic(q2) == euler_characteristic(m2),
           tag + ": the same quads, the topology of the target");
    const CCF::Quad_mesh_consistency c = CCF::quad_mesh_consistency(q1.quads, q2, deform);
    const CCF::Quad_mesh_consistency by_map =
        CCF::quad_mesh_consistency(q1.quads, q2, CCF::Extended_pointwise_map<Mesh, Mesh>(m1, m2, map12));
    // the quads of the consistent fields, for comparison
    const CCF::Cross_field_shape s1(m1), s2(m2);
    CCF::Design_options o;
    CCF::Design_report dr;
    const auto fields = CCF::design_consistent_cross_fields(s1, s2, map12, closest_point_map(remeshed, m1), o, dr);
    Mesh independent;
    CCF::Quad_mesh_options qo;
    qo.edge_length = q1.report.edge_length * (name == "similarity" ? 2. : 1.);
    CCF::quad_mesh(s2, fields[1], independent, qo);
    const CCF::Quad_mesh_consistency ci = CCF::quad_mesh_consistency(q1.quads, independent, deform);
    std::cout << tag << ": transferred median " << c.median_distance << ", landed " << c.landed_share
              << ", irregular matched " << c.matched_irregular_share << " of " << c.irregular_vertices
              << "; under the map itself landed " << by_map.landed_share << "; quads of the consistent fields median "
              << ci.median_distance << ", landed " << ci.landed_share << ", matched " << ci.matched_irregular_share << std::endl;
    VERIFY(c.median_distance <= 0.15, tag + ": median distance at most 0.15 edge under the deformation");
    VERIFY(c.matched_irregular_share >= 0.8, tag + ": 80% of the irregular vertices matched under the deformation");
    VERIFY(by_map.landed_share == 1., tag + ": under the map itself every vertex lands");
    VERIFY(c.median_distance < 0.5 * ci.median_distance, tag + ": closer than the quads of the consistent fields");
  }
  // a map that tears: the vertices of one half sent to their mirror images
  {
    const CCF::Pointwise_map mirror = CCF::reflection_symmetry_map(m1, CCF::axis_reflection_plane(m1, 0));
    const double c = CCF::axis_reflection_plane(m1, 0).point.x();
    CCF::Pointwise_map torn = CCF::reflection_symmetry_map(m1, CCF::axis_reflection_plane(m1, 1));
    for(auto v : vertices(m1))
      if(m1.point(v).x() > c) torn.images[v.idx()] = mirror.images[v.idx()];
    Mesh q2;
    CCF::Quad_transfer_report tr;
    CCF::transfer_quad_mesh(q1.quads, m1, m1, torn, q2, CCF::Quad_transfer_options(), tr);
    VERIFY(tr.torn_vertices > 0 && !tr.valid(), "a map that tears: torn vertices, not valid (" + tr.message() + ")");
  }
  // a map that does not fit
  CCF::Pointwise_map bad = map12;
  bad.images.pop_back();
  Mesh q2;
  CCF::Quad_transfer_report tr;
  bool refused = false;
  try {
    CCF::transfer_quad_mesh(q1.quads, m1, remeshed, bad, q2, CCF::Quad_transfer_options(), tr);
  } catch(const std::invalid_argument&) {
    refused = true;
  }
  VERIFY(refused, "a map with too few images is refused");
}

static void test_quads_symmetric()
{
  // The ellipsoid (mirror across x), quadrangulated by quad_mesh() alone: no layout is
  // imposed, the symmetry comes from the field. The mushroom was here too, until the solve
  // of the design was made exact enough: its field of residual 1e-6 under the former
  // preconditioner had crosses up to 12 degrees off the converged field, and on that field
  // the quads came within h/4 of their mirror image; on the converged field (any tolerance
  // from 1e-6 to 1e-12 now) they do not (median 0.26 h, 0.39 h without consistency). The
  // mushroom's mirror-symmetric quads are the mirror layout's, tested in quads_mirror.
  for(const auto& [name, axis] : {std::make_pair("ellipsoid.off", 0)}) {
    const Mesh m = load(name);
    const Quad_result on = quads_of(m, 0.9, 0., axis), off = quads_of(m, 0., 0., axis);
    check_quad_mesh(m, on, std::string(name) + " (symmetric design)");
    const std::vector<double> d_on = mirror_distances(m, on, axis), d_off = mirror_distances(m, off, axis);
    std::cout << name << ": mirror image of the quad vertices to the nearest quad vertex, median "
              << median(d_on) << " h, 90% " << percentile(d_on, 0.9) << " h; without consistency median "
              << median(d_off) << " h, 90% " << percentile(d_off, 0.9) << " h" << std::endl;
    VERIFY(median(d_on) < 0.25, std::string(name) + ": the quad mesh is close to its mirror image (median < h/4)");
    VERIFY(median(d_on) < 0.5 * median(d_off), std::string(name) + ": twice as symmetric as without consistency");
  }
}

struct Pair_matching
{
  double matched = 0.;  // share of the irregular vertices of mesh 1 with a counterpart within 1.5 h
  double mean = 0., worst = 0.; // distance to the nearest counterpart of the same valence, in h
  bool valid = false;   // both quad meshes valid
};

/// mesh 2: mesh 1 remeshed, rotated, moved and scaled by 2, with closest-point maps both
/// ways (good maps); the irregular vertices of quad mesh 1, mapped, against those of quad mesh 2
static Pair_matching pair_matching(const std::string& name, double alpha_c, bool check)
{
  const Mesh m1 = load(name);
  Mesh r = m1;
  double mean = 0.;
  for(auto e : edges(m1)) mean += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  mean /= num_edges(m1);
  PMP::isotropic_remeshing(faces(r), 0.8 * mean, r, CGAL::parameters::number_of_iterations(3));
  r.collect_garbage();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -1., 2.);
  const double scale = 2.;
  Mesh m2 = r;
  for(auto v : vertices(m2)) {
    const K::Point_3& p = r.point(v);
    const Eigen::Vector3d y = scale * (R * Eigen::Vector3d(p.x(), p.y(), p.z())) + t;
    m2.point(v) = K::Point_3(y.x(), y.y(), y.z());
  }
  const CCF::Pointwise_map map12 = closest_point_map(m1, r), map21 = closest_point_map(r, m1);
  const CCF::Cross_field_shape s1(m1), s2(m2);
  CCF::Design_options o;
  o.alpha_consistency = alpha_c;
  CCF::Design_report dr;
  const auto f = CCF::design_consistent_cross_fields(s1, s2, map12, map21, o, dr);
  Quad_result q1, q2;
  CCF::Quad_mesh_options qo;
  q1.field = f[0];
  q2.field = f[1];
  q1.report = CCF::quad_mesh(s1, f[0], q1.quads, qo, &q1.source);
  qo.edge_length = scale * q1.report.edge_length;
  q2.report = CCF::quad_mesh(s2, f[1], q2.quads, qo, &q2.source);
  const std::string tag = name + (alpha_c > 0. ? " pair (consistent)" : " pair (independent)");
  if(check) {
    check_quad_mesh(m1, q1, tag + ", mesh 1");
    check_quad_mesh(m2, q2, tag + ", mesh 2");
  }
  std::vector<std::pair<Eigen::Vector3d, int> > irregular2;
  for(auto v : vertices(q2.quads))
    if(!CGAL::is_border(v, q2.quads) && degree(v, q2.quads) != 4) {
      const K::Point_3& p = q2.quads.point(v);
      irregular2.emplace_back(Eigen::Vector3d(p.x(), p.y(), p.z()), int(degree(v, q2.quads)));
    }
  Pair_matching res;
  res.valid = q1.report.valid() && q2.report.valid();
  int total = 0, matched = 0;
  for(auto v : vertices(q1.quads)) {
    if(CGAL::is_border(v, q1.quads) || degree(v, q1.quads) == 4) continue;
    ++total;
    const K::Point_3& p = q1.quads.point(v);
    const Eigen::Vector3d image = scale * (R * Eigen::Vector3d(p.x(), p.y(), p.z())) + t;
    double nearest = 1e300;
    for(const auto& [x, valence] : irregular2)
      if(valence == int(degree(v, q1.quads))) nearest = std::min(nearest, (x - image).norm() / qo.edge_length);
    res.mean += nearest;
    res.worst = std::max(res.worst, nearest);
    if(nearest < 1.5) ++matched;
  }
  res.matched = total ? double(matched) / total : 0.;
  res.mean = total ? res.mean / total : 0.;
  std::cout << tag << ": " << matched << " of " << total << " irregular vertices of quad mesh 1 have a counterpart of "
            << "the same valence within 1.5 h on quad mesh 2 (which has " << irregular2.size()
            << "); distance to the counterpart mean " << res.mean << " h, worst " << res.worst << " h" << std::endl;
  return res;
}

static void test_quads_pair()
{
  // the ellipsoid: singularities in shallow basins, placed by the consistency
  const Pair_matching e_on = pair_matching("ellipsoid.off", 0.9, true), e_off = pair_matching("ellipsoid.off", 0., false);
  VERIFY(e_on.valid && e_on.worst < 2., "ellipsoid pair: every singularity within 2 h of its counterpart");
  VERIFY(e_on.mean < e_off.mean, "ellipsoid pair: singularities closer to their counterparts than without consistency");
  // the fandisk: 30 singularities placed by sharp features and corners
  const Pair_matching f_on = pair_matching("fandisk.off", 0.9, false), f_off = pair_matching("fandisk.off", 0., false);
  VERIFY(f_on.matched >= 0.9 && f_on.matched >= f_off.matched,
        "fandisk pair: 90% of the singularities have their counterpart, at least as many as without consistency");
}

static void test_quads_invariance()
{
  const Mesh m = load("knot1.off");
  const Quad_result a = quads_of(m, 0.);
  Mesh moved = m;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1., 0.5, 2.).normalized()).toRotationMatrix();
  const double scale = 3.5;
  for(auto v : vertices(moved)) {
    const K::Point_3& p = m.point(v);
    const Eigen::Vector3d y = scale * (R * Eigen::Vector3d(p.x(), p.y(), p.z())) + Eigen::Vector3d(5., -2., 1.);
    moved.point(v) = K::Point_3(y.x(), y.y(), y.z());
  }
  const Quad_result b = quads_of(moved, 0., scale * a.report.edge_length);
  check_quad_mesh(moved, b, "knot1 moved and scaled");
  VERIFY(std::abs(a.report.edge_length * scale - b.report.edge_length) < 1e-9 * b.report.edge_length,
        "the default edge length scales with the mesh");
  const double ratio = double(num_faces(b.quads)) / double(num_faces(a.quads));
  std::cout << "quads: " << num_faces(a.quads) << " and " << num_faces(b.quads) << " after the motion" << std::endl;
  VERIFY(std::abs(ratio - 1.) < 0.01, "the number of quads does not change under rigid motion and scaling");
  VERIFY(a.report.extraction.irregular_vertices == b.report.extraction.irregular_vertices,
        "the irregular vertices do not change under rigid motion and scaling");
}

/// the share of sample points on the sharp edges of `m` (faces turning by at least `angle`
/// degrees; three per edge) within 1% of the edge length from an edge of the quads
static double creases_on_quad_edges(const Mesh& m, const Quad_result& q, double angle)
{
  std::vector<K::Segment_3> quad_edges;
  for(auto e : edges(q.quads)) quad_edges.emplace_back(q.quads.point(source(e, q.quads)), q.quads.point(target(e, q.quads)));
  int samples = 0, on = 0;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    if(CGAL::is_border_edge(h, m)) continue;
    const K::Vector_3 a = PMP::compute_face_normal(face(h, m), m);
    const K::Vector_3 b = PMP::compute_face_normal(face(opposite(h, m), m), m);
    if(std::acos(std::max(-1., std::min(1., a * b))) < angle * M_PI / 180.) continue;
    const K::Point_3 p = m.point(source(h, m)), r = m.point(target(h, m));
    for(const double t : {0.25, 0.5, 0.75}) {
      const K::Point_3 x = p + t * (r - p);
      double d = 1e300;
      for(const auto& s : quad_edges) d = std::min(d, CGAL::squared_distance(x, s));
      ++samples;
      on += std::sqrt(d) < 0.01 * q.report.edge_length;
    }
  }
  return samples > 0 ? double(on) / samples : 0.;
}

// The fandisk (a CAD part: creases, chamfers, corners) without and with feature lines at 80
// degrees, with the program's curvature sizing (0.5): both valid; with them the creases lie
// on quad edges and the corners are better
static void test_quads_features()
{
  const Mesh m = load("fandisk.off");
  const Quad_result plain = quads_of(m, 0., 0., 0, true, -1, 0., 0.5);
  const Quad_result lined = quads_of(m, 0., 0., 0, true, -1, 80., 0.5);
  check_quad_mesh(m, plain, "fandisk.off");
  check_quad_mesh(m, lined, "fandisk.off with feature lines");
  const double share[2] = {creases_on_quad_edges(m, plain, 80.), creases_on_quad_edges(m, lined, 80.)};
  const CCF::Quad_mesh_quality qp = CCF::quad_mesh_quality(plain.quads, m);
  const CCF::Quad_mesh_quality ql = CCF::quad_mesh_quality(lined.quads, m);
  std::cout << "fandisk: " << lined.report.parametrization.feature_edges << " feature edges ("
            << lined.report.released_feature_edges << " released); crease samples on quad edges " << share[0]
            << " -> " << share[1] << ", scaled Jacobian 1st percentile " << qp.scaled_jacobian_percentile_1 << " -> "
            << ql.scaled_jacobian_percentile_1 << std::endl;
  VERIFY(plain.report.parametrization.feature_edges == 0 && lined.report.parametrization.feature_edges > 300,
         "feature edges with the feature angle only");
  VERIFY(share[0] < 0.25 && share[1] > 0.75, "the creases on quad edges with the feature lines only");
  VERIFY(ql.scaled_jacobian_percentile_1 > qp.scaled_jacobian_percentile_1 + 0.05, "better corners along the creases");
}

// Noisy input: a crumpled sphere (vertices moved along their normals by up to 40% of the
// mean edge) and libcgal-demo's femur (a scan with spikes and two small handles; angle
// defects beyond 45 degrees at one vertex in eight). The field at the scale of the quads
// keeps its period jumps, the parametrization sees exactly its indices, and there are few: the sphere's quad mesh is valid with its eight quarters, the femur's layout has far
// fewer singularities than its field as solved.
static void test_quads_noisy()
{
  const Mesh sphere = crumpled(load("sphere966.off"), 0.4, 7);
  const Quad_result q = quads_of(sphere, 0., 0.1 * diagonal(sphere), 0, true);
  check_quad_mesh(sphere, q, "crumpled sphere");
  VERIFY(q.report.parametrization.index_mismatches == 0 && q.report.extraction.irregular_vertices <= 12,
         "crumpled sphere: " + std::to_string(q.report.extraction.irregular_vertices) + " irregular vertices");
  // quads finer than the triangles of a noisy surface: the sweeps of the relaxation keep
  // finding tiny improvements of corners judged against noisy normals. Its trial moves and the
  // untangling's steps stay within their budgets, which the smooth sphere does not reach.
  const Mesh smooth = load("sphere966.off");
  for(int noisy = 0; noisy < 2; ++noisy) {
    const Mesh& s = noisy ? sphere : smooth;
    const Quad_result r = quads_of(s, 0., 0.02 * diagonal(s), 0, true);
    const CCF::Quad_relaxation_report& x = r.report.relaxation;
    const long long n = static_cast<long long>(num_vertices(r.quads));
    const std::string what = noisy ? "crumpled sphere at 2%" : "sphere at 2%";
    std::cout << what << ": " << n << " quad vertices, " << x.trial_moves << " trial moves, " << x.untangling_steps
              << " untangling steps in " << x.untangled_regions << " regions, budgets exhausted " << x.budgets_exhausted
              << " and " << x.untangling_budgets_exhausted << std::endl;
    // two relaxations (everywhere, then the polish after the untangling), each stopping
    // within one vertex's trials (27) of its budget
    VERIFY(x.trial_moves <= 2 * (CCF::internal::relaxation_trials_per_vertex * n + 27),
           what + ": the relaxation's trial moves within their budget");
    VERIFY(x.untangling_steps <= CCF::internal::untangling_steps_per_vertex * n * std::max(1, x.untangled_regions),
           what + ": the untangling's steps within their budget");
    if(!noisy)
      VERIFY(x.budgets_exhausted == 0 && x.untangling_budgets_exhausted == 0, what + ": no budget reached");
  }
  const Mesh femur = load("femur.off");
  const Quad_result f = quads_of(femur, 0., 0., 0, true);
  const int singular = static_cast<int>(f.field.indices.size() - std::count(f.field.indices.begin(), f.field.indices.end(), 0));
  std::cout << "femur: " << singular << " singularities at the scale of the quads, "
            << f.report.extraction.irregular_vertices << " irregular vertices; " << f.report.message() << std::endl;
  VERIFY(f.report.parametrization.index_mismatches == 0, "femur: the parametrization has the indices of its field");
  VERIFY(singular <= 60, "femur: " + std::to_string(singular) + " singularities at the scale of the quads");
  // its two handles are a few triangles each: the report names them
  int handle_genus = 0;
  for(const CCF::Small_handle& hd : f.report.small_handles) {
    handle_genus += hd.genus;
    VERIFY(hd.radius <= 1.5 * f.report.edge_length, "femur: a handle within 1.5 edge lengths");
  }
  VERIFY(f.report.small_handles.size() == 2 && handle_genus == 2,
         "femur: the report names its two small handles (" + std::to_string(f.report.small_handles.size()) + ")");
}

/// a torus of revolution about z, ring radius R and tube radius a, on an n x k grid
static Mesh torus(double R, double a, int n, int k)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v(n * k);
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < k; ++j) {
      const double t = 2. * CGAL_PI * i / n, p = 2. * CGAL_PI * j / k;
      v[i * k + j] = m.add_vertex(K::Point_3((R + a * std::cos(p)) * std::cos(t), (R + a * std::cos(p)) * std::sin(t),
                                             a * std::sin(p)));
    }
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < k; ++j) {
      const int i1 = (i + 1) % n, j1 = (j + 1) % k;
      m.add_face(v[i * k + j], v[i1 * k + j], v[i1 * k + j1]);
      m.add_face(v[i * k + j], v[i1 * k + j1], v[i * k + j1]);
    }
  return m;
}

// Small handles (`small_handles()`), with known answers. The genus of a set of faces: the
// whole torus 1, a band around it (an annulus) 0, two faces touching at one vertex 0 (a pinch
// is no handle). On a torus of tube radius a no ball of radius below half the meridian holds
// a handle (it would hold a non-contractible loop through its center of length at most twice
// its radius plus an edge), and a ball holding the whole torus does; the answer moves and
// scales with the mesh. The sphere has none at any radius; the femur exactly its two.
static void test_quads_small_handles()
{
  const double R = 1., a = 0.3;
  const Mesh t = torus(R, a, 60, 20);
  const CCF::Triangle_mesh_arrays arrays = CCF::internal::make_triangle_mesh_arrays(t, CGAL::parameters::default_values());
  CCF::internal::Region_genus genus(arrays);
  std::vector<int> all(arrays.number_of_faces()), band, pinch;
  std::iota(all.begin(), all.end(), 0);
  for(int f = 0; f < 2 * 20 * 5; ++f) band.push_back(f); // rows 0..4 of the grid: all around the tube
  pinch = {0, 2 * (21) + 1};  // faces (0, 0) lower and (1, 1) upper: they share vertex (1, 1) only
  VERIFY(genus(all) == 1, "the torus has genus 1");
  VERIFY(genus(band) == 0, "a band of the torus has genus 0");
  VERIFY(genus(pinch) == 0, "two triangles touching at a vertex have genus 0");
  double max_edge = 0.;
  for(auto e : edges(t)) max_edge = std::max(max_edge, std::sqrt(CGAL::squared_distance(t.point(source(e.halfedge(), t)), t.point(target(e.halfedge(), t)))));
  const double meridian = 20. * 2. * a * std::sin(CGAL_PI / 20.);
  const double small = (meridian - max_edge) / 2. / 1.5 * 0.95; // even 1.5 times it is too small
  VERIFY(CCF::small_handles(t, small).empty(), "no handle of the torus in a ball of radius " + std::to_string(small));
  const std::vector<CCF::Small_handle> whole = CCF::small_handles(t, 2. * CGAL_PI * (R + a));
  VERIFY(whole.size() == 1 && whole[0].genus == 1, "the whole torus fits in a large ball: one handle");
  VERIFY(!whole.empty() && whole[0].radius >= (meridian - max_edge) / 2., "no smaller ball than the bound");

  Mesh moved = t;
  const double scale = 3.;
  for(auto v : vertices(moved)) {
    const K::Point_3& p = moved.point(v);
    // a rotation about (1, 1, 1) / sqrt(3) by 120 degrees permutes the axes
    moved.point(v) = K::Point_3(scale * p.z() + 5., scale * p.x() - 2., scale * p.y() + 1.);
  }
  const std::vector<CCF::Small_handle> whole_moved = CCF::small_handles(moved, scale * 2. * CGAL_PI * (R + a));
  VERIFY(whole_moved.size() == 1 && !whole.empty() && whole_moved[0].genus == 1 &&
             std::abs(whole_moved[0].radius - scale * whole[0].radius) <= 1e-6 * scale * whole[0].radius,
         "the same handle and ball after a rigid motion and a scaling");
  VERIFY(CCF::small_handles(moved, scale * small).empty(), "and none in the small balls");

  const Mesh sphere = load("sphere966.off");
  VERIFY(CCF::small_handles(sphere, 10. * diagonal(sphere)).empty(), "the sphere has no handle");
  const Mesh femur = load("femur.off");
  const double h = 0.02 * diagonal(femur);
  const std::vector<CCF::Small_handle> f = CCF::small_handles(femur, h);
  VERIFY(f.size() == 2, "the femur's two handles, found in balls of radius 2% of its diagonal (" + std::to_string(f.size()) + ")");
  if(f.size() == 2) {
    const double d = std::sqrt(CGAL::squared_distance(femur.point(Mesh::Vertex_index(Mesh::size_type(f[0].vertex))),
                                                      femur.point(Mesh::Vertex_index(Mesh::size_type(f[1].vertex)))));
    std::cout << "femur: handles of radius " << f[0].radius / h << " and " << f[1].radius / h << " h, " << d / h << " h apart"
              << std::endl;
    VERIFY(f[0].genus == 1 && f[1].genus == 1 && d > f[0].radius + f[1].radius, "two distinct handles of genus 1");
    VERIFY(f[0].radius < 0.5 * h && f[1].radius < 0.5 * h, "each a few triangles: well within half the radius");
  }
  // the quads go around the femur's handles when they are smaller there (handle_sizing), and
  // lose them when they are not
  if(f.size() == 2) {
    const CCF::Cross_field_shape shape(femur);
    CCF::Design_report dr;
    const CCF::Pointwise_map none = CCF::reflection_symmetry_map(femur, CCF::axis_reflection_plane(femur, 0));
    const CCF::Cross_field field = CCF::design_symmetric_cross_field(
        shape, none, CCF::parameters::alpha_consistency(0.).edge_length(h), dr);
    auto euler = [](const Mesh& q) { return int(num_vertices(q)) - int(num_edges(q)) + int(num_faces(q)); };
    Mesh kept, lost;
    const CCF::Quad_mesh_report rk = CCF::quad_mesh(shape, field, kept, CCF::parameters::edge_length(h));
    const CCF::Quad_mesh_report rl = CCF::quad_mesh(shape, field, lost, CCF::parameters::edge_length(h).handle_sizing(0.));
    std::cout << "femur at 2%: Euler characteristic " << euler(kept) << " with the handle sizing (" << rk.refined_handles
              << " handles refined), " << euler(lost) << " without; input " << euler(femur) << std::endl;
    VERIFY(rk.refined_handles == 2 && rl.refined_handles == 0, "both handles refined, none with handle_sizing(0)");
    VERIFY(euler(kept) == euler(femur) && CGAL::is_closed(kept), "with the handle sizing the quads keep the femur's genus");
    VERIFY(euler(lost) != euler(femur), "without it they lose it (the check can fail)");
  }
  bool thrown = false;
  try {
    CCF::small_handles(t, -1.);
  } catch(const std::invalid_argument&) {
    thrown = true;
  }
  VERIFY(thrown, "a negative radius is refused");
}

static void test_quads_bad_input()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape shape(m);
  CCF::Design_options o;
  o.alpha_consistency = 0.;
  CCF::Design_report r;
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 0));
  const CCF::Cross_field f = CCF::design_symmetric_cross_field(shape, phi, o, r);
  Mesh q;
  auto refused = [&](const CCF::Quad_mesh_options& qo) {
    try {
      CCF::quad_mesh(shape, f, q, qo);
    } catch(const std::invalid_argument&) {
      return true;
    }
    return false;
  };
  for(double h : {-1., std::nan(""), std::numeric_limits<double>::infinity()}) {
    CCF::Quad_mesh_options qo;
    qo.edge_length = h;
    VERIFY(refused(qo), "edge length " + std::to_string(h) + " is refused");
  }
  for(double a : {-1., 180., std::nan("")}) {
    CCF::Quad_mesh_options qo;
    qo.feature_angle = a;
    VERIFY(refused(qo), "feature angle " + std::to_string(a) + " is refused");
  }
  CCF::Cross_field wrong = f;
  wrong.crosses.pop_back();
  bool thrown = false;
  try {
    CCF::quad_mesh(shape, wrong, q);
  } catch(const std::invalid_argument&) {
    thrown = true;
  }
  VERIFY(thrown, "a field of the wrong size is refused");
  // a coarse grid on a small sphere: singularities closer than h must be reported, not crash
  CCF::Quad_mesh_options coarse;
  coarse.edge_length = 0.5 * diagonal(m);
  const CCF::Quad_mesh_report rc = CCF::quad_mesh(shape, f, q, coarse);
  std::vector<Mesh::Halfedge_index> nm;
  PMP::non_manifold_vertices(q, std::back_inserter(nm));
  VERIFY(CGAL::is_valid_polygon_mesh(q) && nm.empty(), "a far too coarse grid still gives a valid manifold mesh");
  std::cout << "coarse grid: " << num_faces(q) << " quads, " << (rc.valid() ? "valid" : rc.message()) << std::endl;
}

// The re-rounding of the cones at the winding defects (Parametrization_options::reround_cones,
// internal/Cone_rerounding.h): on the elephant, designed without consistency at the scale of
// quads of 2% of the diagonal and sized by curvature as the program does, the untangled map
// keeps rings that wind wrongly (a -1/4 cone opened on one quadrant); moving cones to
// neighboring grid points leaves fewer defects (folds and windings), with exact seams.
static void test_quads_rerounding()
{
  const Mesh m = load("elephant.off");
  const CCF::Cross_field_shape shape(m);
  CCF::Design_options o;
  o.alpha_consistency = 0.;
  o.edge_length = 0.02 * diagonal(m);
  CCF::Design_report dr;
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  const CCF::Cross_field field = CCF::design_symmetric_cross_field(shape, phi, o, dr);
  CCF::Parametrization_options po;
  po.edge_length = o.edge_length;
  po.curvature_sizing = 0.5;
  po.feature_angle = 80.;
  std::array<CCF::Parametrization_report, 2> r;
  for(int k = 0; k < 2; ++k) {
    po.reround_cones = k == 1;
    CCF::integer_grid_parametrization(shape, field, po, r[std::size_t(k)]);
    std::cout << "elephant, re-rounding " << (k ? "on" : "off") << ": " << r[k].flipped_triangles << " folds, "
              << r[k].winding_defects << " winding defects, " << r[k].rerounded_cones << " cones moved of "
              << r[k].rerounding_trials << " moves tried, " << r[k].seam_mismatches << " seam mismatches" << std::endl;
    VERIFY(r[k].seam_mismatches == 0 && r[k].inconsistent_constraints == 0, "exact seams");
  }
  VERIFY(r[0].winding_defects > 0 && r[0].rerounded_cones == 0 && r[0].rerounding_trials == 0,
         "without the re-rounding the map winds wrongly (the case exercises the stage)");
  VERIFY(r[1].rerounded_cones > 0, "cones moved");
  VERIFY(r[1].rerounding_trials <= po.max_rerounding_trials, "within the budget of trials");
  VERIFY(r[1].winding_defects + r[1].flipped_triangles < r[0].winding_defects + r[0].flipped_triangles,
         "fewer defects with the re-rounding");
  // a budget of no trial is no re-rounding
  po.max_rerounding_trials = 0;
  CCF::Parametrization_report none;
  CCF::integer_grid_parametrization(shape, field, po, none);
  VERIFY(none.rerounding_trials == 0 && none.rerounded_cones == 0 && none.winding_defects == r[0].winding_defects,
         "no trial, no move");
}

// one chain of named parameters in place of the options structures (issue 15)
static void test_quads_named_parameters()
{
  const std::vector<int> symmetry = {2, 1, 0};
  const CCF::Quad_mesh_options q = CCF::quad_mesh_options(
      CCF::parameters::refinement_rounds(3).edge_length(0.5).stiffening_iterations(2).curvature_sizing(0.7)
          .vertex_point_map(0).min_size_ratio(0.3).feature_angle(60.).relaxation_sweeps(5).repair_rounds(2)
          .repair_distance(4.).vertex_symmetry(symmetry).handle_sizing(0.25)
          .progress_callback([](const std::string&, double) {}));
  VERIFY(q.refinement_rounds == 3 && q.edge_length == 0.5 && q.stiffening_iterations == 2 && q.curvature_sizing == 0.7 &&
             q.min_size_ratio == 0.3 && q.feature_angle == 60. && q.relaxation_sweeps == 5 && q.repair_rounds == 2 &&
             q.repair_distance == 4. && q.vertex_symmetry == symmetry && q.handle_sizing == 0.25 && bool(q.progress),
         "quad_mesh_options() reads every parameter of the chain");
  const CCF::Mirror_quad_mesh_options mo = CCF::mirror_quad_mesh_options(
      CCF::parameters::mirror_side(-1).alpha_alignment(0.05).mirror_snap_distance(0.1).edge_length(0.3)
          .max_mirror_gap(0.5));
  VERIFY(mo.side == -1 && mo.snap == 0.1 && mo.max_mirror_gap == 0.5 && mo.design.alpha_alignment == 0.05 &&
             mo.quads.edge_length == 0.3 && mo.quads.curvature_sizing == CCF::Quad_mesh_options().curvature_sizing,
         "mirror_quad_mesh_options() reads the design's, the quads' and its own parameters");
  VERIFY(CCF::quad_transfer_options(CCF::parameters::max_stretch(2.5)).max_stretch == 2.5,
         "quad_transfer_options() reads max_stretch");
  const std::vector<double> sizes = {0.5, 1., 1.};
  const std::vector<int> release = {1};
  const CCF::Parametrization_options po = CCF::parametrization_options(
      CCF::parameters::edge_length(0.4).stiffening_iterations(3).curvature_sizing(0.8).min_size_ratio(0.2)
          .face_sizes(sizes).vertex_symmetry(symmetry).feature_angle(70.).feature_alignment(15.)
          .feature_release_vertices(release).feature_release_radius(3.).untangle(false).reround_cones(false)
          .max_rerounding_trials(7).progress_callback([](const std::string&, double) {}));
  VERIFY(po.edge_length == 0.4 && po.stiffening_iterations == 3 && po.curvature_sizing == 0.8 &&
             po.min_size_ratio == 0.2 && po.face_sizes == sizes && po.vertex_symmetry == symmetry &&
             po.feature_angle == 70. && po.feature_alignment == 15. && po.feature_release_vertices == release &&
             po.feature_release_radius == 3. && !po.untangle && !po.reround_cones && po.max_rerounding_trials == 7 &&
             bool(po.progress),
         "parametrization_options() reads every parameter of the chain");
  const CCF::Singularity_simplification_options so = CCF::singularity_simplification_options(
      CCF::parameters::edge_length(0.2).cancellation_distance(2.5).relaxation_radius(1.5).split_high_indices(false)
          .vertex_symmetry(symmetry).simplification_rounds(3).focus_vertices(release).focus_distance(4.)
          .merge_distance(1.));
  VERIFY(so.edge_length == 0.2 && so.cancellation_distance == 2.5 && so.relaxation_radius == 1.5 &&
             !so.split_high_indices && so.vertex_symmetry == symmetry && so.rounds == 3 &&
             so.focus_vertices == release && so.focus_distance == 4. && so.merge_distance == 1.,
         "singularity_simplification_options() reads every parameter of the chain");

  // the same quads from the chain as from the structure
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape shape(m);
  CCF::Design_report r;
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 0));
  const CCF::Cross_field f =
      CCF::design_symmetric_cross_field(shape, phi, CCF::parameters::alpha_consistency(0.).number_of_threads(1), r);
  const double h = 0.08 * diagonal(m);
  CCF::Quad_mesh_options qo;
  qo.edge_length = h;
  qo.relaxation_sweeps = 5;
  Mesh a, b;
  std::vector<int> sa, sb;
  const CCF::Quad_mesh_report ra = CCF::quad_mesh(shape, f, a, qo, &sa);
  const CCF::Quad_mesh_report rb =
      CCF::quad_mesh(shape, f, b, CCF::parameters::relaxation_sweeps(5).edge_length(h), &sb);
  bool same = num_vertices(a) == num_vertices(b) && num_faces(a) == num_faces(b) && sa == sb;
  for(auto v : vertices(a)) same = same && a.point(v) == b.point(v);
  VERIFY(ra.valid() && same && num_faces(a) > 0, "quad_mesh() with a chain gives the quads of the options structure");
  CCF::Parametrization_options pso;
  pso.edge_length = h;
  pso.stiffening_iterations = 2;
  CCF::Parametrization_report pr1, pr2;
  const CCF::Seamless_parametrization p1 = CCF::integer_grid_parametrization(shape, f, pso, pr1);
  const CCF::Seamless_parametrization p2 =
      CCF::integer_grid_parametrization(shape, f, CCF::parameters::stiffening_iterations(2).edge_length(h), pr2);
  VERIFY(p1.uv == p2.uv && !p1.uv.empty() && pr1.flipped_triangles == pr2.flipped_triangles,
         "integer_grid_parametrization() with a chain gives the map of the options structure");
  CCF::Singularity_simplification_options sso;
  sso.edge_length = 2. * h;
  sso.vertex_symmetry = CCF::symmetry_vertex_map(phi);
  CCF::Singularity_simplification_report sr1, sr2;
  const CCF::Cross_field s1 = CCF::simplify_singularities(shape, f, sso, sr1);
  const CCF::Cross_field s2 = CCF::simplify_singularities(
      shape, f, CCF::parameters::vertex_symmetry(sso.vertex_symmetry).edge_length(2. * h), sr2);
  VERIFY(s1.crosses == s2.crosses && s1.indices == s2.indices && sr1.singularities_after == sr2.singularities_after,
         "simplify_singularities() with a chain gives the field of the options structure");
  CCF::Mirror_quad_mesh_options mso;
  mso.quads.edge_length = h;
  CCF::Mirror_quad_mesh_report mr1, mr2;
  CCF::mirror_symmetric_quad_mesh(m, CCF::axis_reflection_plane(m, 0), a, mso, mr1);
  CCF::mirror_symmetric_quad_mesh(m, CCF::axis_reflection_plane(m, 0), b, CCF::parameters::edge_length(h), mr2);
  same = num_vertices(a) == num_vertices(b) && num_faces(a) == num_faces(b);
  for(auto v : vertices(a)) same = same && a.point(v) == b.point(v);
  VERIFY(mr1.valid() && same, "mirror_symmetric_quad_mesh() with a chain gives the quads of the options structure");
}

// The refinement where the quads stay poor (Quad_mesh_options::refinement_rounds,
// internal/Quad_refinement.h). Alone: the sizes it asks for are halved at the poor faces,
// untouched far from them, within (0, 1], and the parametrization refuses sizes out of that
// range. On the rotor at 4% of the diagonal, whose flanges are thinner than the quads: without
// the refinement corners stay inverted; with it the round is kept and the quad mesh is valid
// with no inverted corner and a 1st percentile of the scaled Jacobian of at least 0.5.
static void test_quads_refinement()
{
  const Mesh m = load("rotor.off");
  const CCF::Cross_field_shape shape(m);
  const CCF::Triangle_mesh_arrays& a = shape.mesh();
  const double h = 0.04 * diagonal(m) * a.scale;
  std::vector<double> sizes;
  CCF::internal::refine_face_sizes(a, shape.frames(), {0}, h, 0.5, {}, sizes);
  const Eigen::Vector3d c0 = (a.corner(0, 0) + a.corner(0, 1) + a.corner(0, 2)) / 3.;
  int far = 0, far_changed = 0;
  for(int f = 0; f < a.number_of_faces(); ++f) {
    VERIFY(sizes[f] > 0. && sizes[f] <= 1., "sizes within (0, 1]");
    const Eigen::Vector3d c = (a.corner(f, 0) + a.corner(f, 1) + a.corner(f, 2)) / 3.;
    if((c - c0).norm() > 3. * h) {
      ++far;
      far_changed += sizes[f] < 0.999;
    }
  }
  VERIFY(sizes[0] < 0.75 && far > 0 && far_changed == 0,
         "smaller at the poor face (" + std::to_string(sizes[0]) + "), unchanged 3 h away");
  const double edge = 0.04 * diagonal(m);
  const Quad_result plain = quads_of(m, 0., edge, 0, true, -1, 80., 0.5, 0);
  for(double bad : {0., 1.5, std::nan("")}) {
    CCF::Parametrization_options po;
    po.edge_length = 0.04 * diagonal(m);
    po.face_sizes.assign(std::size_t(a.number_of_faces()), 1.);
    po.face_sizes[0] = bad;
    CCF::Parametrization_report pr;
    bool refused = false;
    try {
      CCF::integer_grid_parametrization(shape, plain.field, po, pr);
    } catch(const std::invalid_argument&) {
      refused = true;
    }
    VERIFY(refused, "a face size of " + std::to_string(bad) + " is refused");
  }
  const Quad_result refined = quads_of(m, 0., edge, 0, true, -1, 80., 0.5, 1);
  const CCF::Quad_mesh_quality qp = CCF::quad_mesh_quality(plain.quads, m);
  const CCF::Quad_mesh_quality qr = CCF::quad_mesh_quality(refined.quads, m);
  std::cout << "rotor at 4%: " << num_faces(plain.quads) << " -> " << num_faces(refined.quads) << " quads, "
            << qp.inverted_corners << " -> " << qr.inverted_corners << " inverted corners, 1st percentile "
            << qp.scaled_jacobian_percentile_1 << " -> " << qr.scaled_jacobian_percentile_1 << ", rounds "
            << refined.report.refinement_rounds << " (kept " << refined.report.refinement_rounds_kept << ")"
            << std::endl;
  VERIFY(plain.report.refinement_rounds == 0 && qp.inverted_corners > 0,
         "without the refinement corners stay inverted (the case exercises the stage)");
  VERIFY(refined.report.refinement_rounds == 1 && refined.report.refinement_rounds_kept == 1, "the round is kept");
  VERIFY(refined.report.parametrization.smallest_size < plain.report.parametrization.smallest_size ||
             refined.report.parametrization.resized_area > plain.report.parametrization.resized_area,
         "the refined map has smaller quads");
  check_quad_mesh(m, refined, "rotor.off refined");
  VERIFY(qr.inverted_corners == 0 && qr.scaled_jacobian_percentile_1 >= 0.5 && qr.valid(),
         "refined: valid by SPEC 5 (" + qr.message() + ")");
}

int main(int argc, char** argv)
{
  return run_test_case(argc, argv,
                       {{"quads_closed", test_quads_closed},
                        {"quads_organic", test_quads_organic},
                        {"quads_boundary", test_quads_boundary},
                        {"quads_symmetric", test_quads_symmetric},
                        {"quads_pair", test_quads_pair},
                        {"quads_invariance", test_quads_invariance},
                        {"quads_bad_input", test_quads_bad_input},
                        {"quads_features", test_quads_features},
                        {"quads_noisy", test_quads_noisy},
                        {"quads_mirror_parts", test_quads_mirror_parts},
                        {"quads_mirror", test_quads_mirror},
                        {"quads_transfer", test_quads_transfer},
                        {"quads_rerounding", test_quads_rerounding},
                        {"quads_refinement", test_quads_refinement}, {"quads_named_parameters", test_quads_named_parameters},
                        {"quads_small_handles", test_quads_small_handles}});
}
