// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measures of quality of SPEC 6, used by the tests, the benchmark and `--stats`.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_QUALITY_MEASURES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_QUALITY_MEASURES_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/internal/Border_cycles.h>
#include <CGAL/Consistent_cross_fields/internal/Normal_under_point.h>
#include <CGAL/Consistent_cross_fields/internal/Parallel_for.h>
#include <CGAL/Consistent_cross_fields/internal/Point_grid.h>
#include <CGAL/Consistent_cross_fields/internal/Scaled_jacobian.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// An area-weighted distribution of per-face angle errors, in degrees.
struct Angle_error_summary
{
  double median = 0.;          ///< area-weighted median
  double mean = 0.;            ///< area-weighted mean
  double area_above_10 = 0.;   ///< share of the surface area with an error above 10 degrees
  std::vector<double> per_face; ///< the error of every face, in degrees
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The angle between two crosses given by representatives `a` and `b` of the same tangent
/// plane, modulo 90 degrees: in [0, 45] degrees (45 if one of them is zero).
///
/// \param a a representative of the first cross, a complex number in the frame of the face
/// \param b a representative of the second cross, in the same frame
inline double cross_angle_degrees(const Complex& a, const Complex& b)
{
  if(std::abs(a) == 0. || std::abs(b) == 0.) return 45.;
  const Complex pa = power_vector(a / std::abs(a)), pb = power_vector(b / std::abs(b));
  return std::abs(std::arg(pa / pb)) / 4. * 180. / M_PI;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Area-weighted median, mean and share above 10 degrees of per-face errors.
///
/// \param error the error of every face, in degrees
/// \param area the area of every face (any unit)
inline Angle_error_summary summarize_angle_errors(const std::vector<double>& error,
                                                  const std::vector<double>& area)
{
  Angle_error_summary s;
  s.per_face = error;
  std::vector<int> order(error.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return error[a] < error[b]; });
  double total = 0.;
  for(std::size_t i = 0; i < error.size(); ++i) {
    total += area[i];
    s.mean += area[i] * error[i];
    if(error[i] > 10.) s.area_above_10 += area[i];
  }
  if(!(total > 0.)) return s;
  s.mean /= total;
  s.area_above_10 /= total;
  double acc = 0.;
  for(int i : order) {
    acc += area[i];
    if(acc >= 0.5 * total) {
      s.median = error[i];
      break;
    }
  }
  return s;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The symmetry angle error of SPEC 6 for a mirror symmetry: the cross of every face is
/// reflected by the differential of the reflection (the reflection itself), carried to the
/// face closest to the mirror image of the face's centroid, projected on that face's plane
/// and compared with the cross there, modulo 90 degrees.
///
/// `crosses` holds one representative per face in the frames of `shape`; `plane` is in the
/// world coordinates of the input mesh.
///
/// \param shape the shape the field was designed on
/// \param crosses one representative per face (`Cross_field::crosses`)
/// \param plane the mirror plane of the symmetry (e.g. `best_reflection_plane()`)
inline Angle_error_summary symmetry_angle_error(const Cross_field_shape& shape,
                                                const std::vector<Complex>& crosses,
                                                const Reflection_plane& plane)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  const Triangle_mesh_arrays& m = shape.mesh();
  const Face_frames& frames = shape.frames();
  const int nf = m.number_of_faces();
  auto P = [](const Eigen::Vector3d& p) { return K::Point_3(p.x(), p.y(), p.z()); };
  std::vector<K::Triangle_3> tri(nf);
  for(int f = 0; f < nf; ++f) tri[f] = K::Triangle_3(P(m.corner(f, 0)), P(m.corner(f, 1)), P(m.corner(f, 2)));
  Tree tree(tri.begin(), tri.end());
  tree.accelerate_distance_queries();
  // the plane in normalized coordinates
  Reflection_plane np = plane;
  np.point = (plane.point - m.center) * m.scale;
  std::vector<double> error(nf);
  tree.closest_point(P(Eigen::Vector3d::Zero())); // the tree and its search tree built before the threads query it
  // every face on its own, on the hardware's threads
  internal::parallel_for(nf, internal::thread_count(0), 1024, [&](int begin, int end) {
    for(int f = begin; f < end; ++f) {
      const Eigen::Vector3d c = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.;
      const Eigen::Vector3d rc = np.reflect_point(c);
      const auto hit = tree.closest_point_and_primitive(P(rc));
      const int g = int(hit.second - tri.begin());
      const Eigen::Vector3d d = np.reflect_vector(frames.to_vector(f, crosses[f]));
      error[f] = cross_angle_degrees(frames.to_complex(g, d), crosses[g]);
    }
  });
  return summarize_angle_errors(error, frames.areas());
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The push-forward error of SPEC 6 (paper Fig. 16) for a pair with a known map and
/// differential: `pushed(g)` is, for face g of the target, the cross of the source at the
/// preimage of g pushed forward by the map's differential (a world vector, any length);
/// the error of g is its angle, modulo 90 degrees, to the target's cross `crosses[g]`
/// after projection on g's plane, and the summary is weighted by the target's face areas.
///
/// \tparam PushedCross a callable `Eigen::Vector3d(int g)`
/// \param target the target shape
/// \param crosses the crosses of the target, one representative per face
/// \param pushed the pushed-forward cross of the source at every face of the target
template <class PushedCross>
Angle_error_summary pushforward_angle_error(const Cross_field_shape& target, const std::vector<Complex>& crosses,
                                           PushedCross pushed)
{
  const Face_frames& frames = target.frames();
  std::vector<double> error(crosses.size());
  for(std::size_t g = 0; g < crosses.size(); ++g) {
    const Eigen::Vector3d v = pushed(int(g));
    error[g] = cross_angle_degrees(frames.to_complex(int(g), v), crosses[g]);
  }
  return summarize_angle_errors(error, frames.areas());
}

/// \ingroup PkgConsistentCrossFieldsRef
/// A distance to the input surface over a set of points: in the units of the meshes and
/// divided by the diagonal of the input's bounding box.
struct Quad_mesh_distance
{
  double max = 0.;           ///< the largest distance
  double mean = 0.;          ///< the mean distance
  double relative_max = 0.;  ///< `max` divided by the diagonal of the input's bounding box
  double relative_mean = 0.; ///< `mean` divided by the diagonal of the input's bounding box
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The measures of a quad mesh against the triangle mesh it was made from (SPEC 6, "Quads"),
/// and its validity (SPEC 5), as computed by `quad_mesh_quality()`.
///
/// The valence of a vertex is its number of incident edges. A vertex is on the boundary when
/// a border halfedge points to it. Lengths are in the units of the meshes.
struct Quad_mesh_quality
{
  /// the default tolerance: the largest distance, as a fraction of the diagonal of the
  /// input's bounding box, at which a point still counts as on the input surface or on the
  /// input boundary
  static constexpr double default_tolerance = 1e-6;
  /// the smallest 1st percentile of the corners' scaled Jacobian of a valid quad mesh
  static constexpr double min_jacobian_percentile = 0.5;

  double tolerance = default_tolerance; ///< the tolerance used, as a fraction of `input_diagonal`
  double input_diagonal = 0.;            ///< the diagonal of the bounding box of the input

  /// \name Faces and topology
  /// @{
  int quads = 0;                 ///< faces with four vertices
  int non_quad_faces = 0;        ///< faces with another number of vertices
  int vertices = 0;              ///< vertices of the quad mesh
  int edges = 0;                 ///< edges of the quad mesh
  /// vertices whose incident faces do not form a single fan (more than one border halfedge
  /// points to them, or circulating around them misses some of their halfedges), and
  /// vertices without any incident edge
  int non_manifold_vertices = 0;
  int boundary_loops = 0;             ///< cycles of border halfedges of the quad mesh
  int euler_characteristic = 0;       ///< V - E + F of the quad mesh
  int input_boundary_loops = 0;       ///< cycles of border halfedges of the input
  int input_euler_characteristic = 0; ///< V - E + F of the input
  /// the quad mesh has the input's number of boundary loops and Euler characteristic
  /// (totals over all components)
  bool topology_matches = false;
  /// boundary vertices of the quad mesh farther than the tolerance from the input's boundary
  int boundary_vertices_off_input_boundary = 0;
  /// @}

  /// \name Irregular vertices
  /// @{
  int irregular_interior_vertices = 0; ///< interior vertices of valence other than 4
  int irregular_boundary_vertices = 0; ///< boundary vertices of valence other than 3
  std::map<int, int> irregular_interior_valences; ///< valence -> number of irregular interior vertices
  /// whether the two following counts were computed (the singularities were given)
  bool singularities_checked = false;
  /// irregular interior vertices that do not sit on a singular input vertex
  int irregular_vertices_off_singularities = 0;
  /// singular input vertices with no irregular interior quad vertex on them
  int singularities_without_irregular_vertex = 0;
  /// @}

  /// \name Distance to the input surface
  /// @{
  Quad_mesh_distance vertex_distance;   ///< over the vertices of the quad mesh
  Quad_mesh_distance centroid_distance; ///< over the centroids (vertex averages) of its faces
  /// @}

  /// \name Scaled Jacobian of the quad corners against the input normal
  /// @{
  int corners = 0;                      ///< corners of the quads (4 per quad)
  int inverted_corners = 0;             ///< corners of scaled Jacobian at most 0
  double min_scaled_jacobian = 0.;      ///< the smallest scaled Jacobian
  double scaled_jacobian_percentile_1 = 0.; ///< the 1st percentile of the scaled Jacobians
  double mean_scaled_jacobian = 0.;     ///< the mean scaled Jacobian
  /// @}

  /// \name Edge lengths
  /// @{
  double min_edge_length = 0.;       ///< the shortest edge
  double max_edge_length = 0.;       ///< the longest edge
  double mean_edge_length = 0.;      ///< the mean edge length
  double edge_length_variation = 0.; ///< the coefficient of variation: standard deviation / mean
  double edge_length_ratio = 0.;     ///< longest / shortest (infinite if an edge has length 0)
  /// edges shorter than `collapsed_edge_fraction` times the mean edge: two quad vertices on
  /// (nearly) one point, a quad that is a triangle in space. Its two corners there can keep a
  /// scaled Jacobian near 1, so `valid()` refuses them on their own.
  int collapsed_edges = 0;
  /// see `collapsed_edges`
  static constexpr double collapsed_edge_fraction = 1e-3;
  /// @}

  /// the share of the corners that are inverted, in [0, 1]
  double inverted_corner_share() const { return corners > 0 ? double(inverted_corners) / corners : 0.; }

  /// SPEC 5: at least one face and all of them quads; manifold; the input's topology, with
  /// the boundary vertices on the input's boundary; every vertex on the input surface (within
  /// the tolerance); when the singularities were given, the irregular interior vertices
  /// exactly on them; no inverted corner and a 1st percentile of the scaled Jacobian of at
  /// least `min_jacobian_percentile`; and, stricter than SPEC 5, no collapsed edge
  /// (`collapsed_edges`)
  bool valid() const { return message().empty(); }

  /// what makes the quad mesh not `valid()`, in one line (empty if it is valid)
  std::string message() const
  {
    std::ostringstream s;
    const char* sep = "";
    auto add = [&](bool fails, auto&&... what) {
      if(!fails) return;
      s << sep;
      (s << ... << what);
      sep = "; ";
    };
    add(quads == 0, "no quad");
    add(non_quad_faces > 0, non_quad_faces, " face(s) not quads");
    add(non_manifold_vertices > 0, non_manifold_vertices, " non-manifold vertex(es)");
    add(!topology_matches, "topology differs from the input: Euler characteristic ", euler_characteristic,
        " (input ", input_euler_characteristic, "), ", boundary_loops, " boundary loop(s) (input ",
        input_boundary_loops, ")");
    add(boundary_vertices_off_input_boundary > 0, boundary_vertices_off_input_boundary,
        " boundary vertex(es) off the input boundary");
    add(!(vertex_distance.relative_max <= tolerance), "vertices up to ", vertex_distance.relative_max,
        " of the bounding-box diagonal off the input surface");
    add(singularities_checked && irregular_vertices_off_singularities > 0, irregular_vertices_off_singularities,
        " irregular vertex(es) away from the singularities");
    add(singularities_checked && singularities_without_irregular_vertex > 0, singularities_without_irregular_vertex,
        " singularity(ies) without an irregular vertex");
    add(inverted_corners > 0, inverted_corners, " inverted corner(s)");
    add(collapsed_edges > 0, collapsed_edges, " edge(s) collapsed to a point");
    add(!(scaled_jacobian_percentile_1 >= min_jacobian_percentile), "1st percentile of the scaled Jacobian ",
        scaled_jacobian_percentile_1, " below ", min_jacobian_percentile);
    return s.str();
  }
};

namespace internal {

template <class Point>
Eigen::Vector3d quality_vector(const Point& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

/// `d` divided by `length` (infinite if `length` is 0 and `d` is not)
inline double relative_length(double d, double length)
{
  if(length > 0.) return d / length;
  return d > 0. ? std::numeric_limits<double>::infinity() : 0.;
}

/// The coordinates of the vertices of a mesh, by vertex index.
template <class PolygonMesh, class VertexIndexMap>
std::vector<Eigen::Vector3d> quality_points(const PolygonMesh& m, VertexIndexMap vim)
{
  const auto vpm = get(CGAL::vertex_point, m);
  std::vector<Eigen::Vector3d> out(num_vertices(m));
  for(auto v : vertices(m)) {
    const std::size_t i = get(vim, v);
    if(i >= out.size())
      throw Invalid_input("quad_mesh_quality: vertex indices are not contiguous (call collect_garbage())");
    out[i] = quality_vector(get(vpm, v));
  }
  return out;
}

/// Per vertex (by index): the halfedges pointing to it, the border ones among them, and those
/// met by circulating around it from `halfedge(v)`.
struct Quality_vertex_incidences
{
  std::vector<int> in, border_in, fan;

  bool on_boundary(std::size_t v) const { return border_in[v] > 0; }
  bool manifold(std::size_t v) const { return in[v] > 0 && border_in[v] <= 1 && fan[v] == in[v]; }
};

template <class PolygonMesh, class VertexIndexMap>
Quality_vertex_incidences quality_vertex_incidences(const PolygonMesh& m, VertexIndexMap vim)
{
  Quality_vertex_incidences r;
  const std::size_t n = num_vertices(m);
  r.in.assign(n, 0);
  r.border_in.assign(n, 0);
  r.fan.assign(n, 0);
  for(auto h : halfedges(m)) {
    const std::size_t v = get(vim, target(h, m));
    ++r.in[v];
    if(CGAL::is_border(h, m)) ++r.border_in[v];
  }
  for(auto v : vertices(m)) {
    const auto h = halfedge(v, m);
    if(h == boost::graph_traits<PolygonMesh>::null_halfedge()) continue;
    int& k = r.fan[get(vim, v)];
    for(auto g : halfedges_around_target(h, m)) {
      (void)g;
      ++k;
    }
  }
  return r;
}

/// the number of cycles of border halfedges
template <class PolygonMesh>
int count_boundary_loops(const PolygonMesh& m)
{
  return static_cast<int>(border_cycles(m, "quad_mesh_quality").size());
}

template <class PolygonMesh>
int quality_euler_characteristic(const PolygonMesh& m)
{
  return int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
}

/// The input triangle mesh of `quad_mesh_quality()`: closest points and normals of its
/// surface, distances to its boundary, its bounding box.
template <class TriangleMesh>
class Quality_input_surface
{
  typedef typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel K;
  typedef CGAL::AABB_face_graph_triangle_primitive<TriangleMesh, Vertex_point_map> Face_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Face_primitive> > Face_tree;
  typedef std::vector<typename K::Segment_3> Segments;
  typedef CGAL::AABB_segment_primitive<K, typename Segments::const_iterator> Segment_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Segment_primitive> > Segment_tree;

public:
  explicit Quality_input_surface(const TriangleMesh& tm)
      : m_tm(tm), m_vpm(get(CGAL::vertex_point, tm)), m_faces(faces(tm).first, faces(tm).second, tm, m_vpm)
  {
    m_faces.accelerate_distance_queries();
    for(auto h : halfedges(tm))
      if(CGAL::is_border(h, tm)) m_segments.emplace_back(get(m_vpm, source(h, tm)), get(m_vpm, target(h, tm)));
    if(!m_segments.empty()) {
      m_boundary.insert(m_segments.begin(), m_segments.end());
      m_boundary.accelerate_distance_queries();
    }
    set_diagonal();
  }
  Quality_input_surface(const Quality_input_surface&) = delete;
  Quality_input_surface& operator=(const Quality_input_surface&) = delete;

  double diagonal() const { return m_diagonal; }

  double distance(const Eigen::Vector3d& p) const { return std::sqrt(CGAL::to_double(m_faces.squared_distance(point(p)))); }

  /// the distance to the boundary, infinite if the input is closed
  double boundary_distance(const Eigen::Vector3d& p) const
  {
    if(m_segments.empty()) return std::numeric_limits<double>::infinity();
    return std::sqrt(CGAL::to_double(m_boundary.squared_distance(point(p))));
  }

  /// the closest point of the surface to `p`
  Eigen::Vector3d closest_point(const Eigen::Vector3d& p) const { return quality_vector(m_faces.closest_point(point(p))); }

  /// the closest point of the boundary to `p`; the closest point of the surface if the input is closed
  Eigen::Vector3d closest_boundary_point(const Eigen::Vector3d& p) const
  {
    if(m_segments.empty()) return closest_point(p);
    return quality_vector(m_boundary.closest_point(point(p)));
  }

  /// the unit normal of the input surface under `p`: of the face that holds the closest
  /// point, or the mean of the faces through it where it lies on an edge or a vertex
  /// (`internal::normal_under_point()`); zero on a degenerate face
  Eigen::Vector3d normal_near(const Eigen::Vector3d& p) const
  {
    const auto hit = m_faces.closest_point_and_primitive(point(p));
    auto corners = [this](typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
      std::array<Eigen::Vector3d, 3> c;
      int i = 0;
      for(auto v : vertices_around_face(halfedge(f, m_tm), m_tm)) {
        c[i] = quality_vector(get(m_vpm, v));
        if(++i == 3) break;
      }
      return c;
    };
    return normal_under_point(m_faces, quality_vector(hit.first), hit.second, corners);
  }

private:
  static Point point(const Eigen::Vector3d& p) { return Point(p.x(), p.y(), p.z()); }

  void set_diagonal()
  {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
    for(auto v : vertices(m_tm)) {
      const Eigen::Vector3d x = quality_vector(get(m_vpm, v));
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    m_diagonal = (hi - lo).norm();
  }

  const TriangleMesh& m_tm;
  Vertex_point_map m_vpm;
  Face_tree m_faces;
  Segments m_segments;
  Segment_tree m_boundary;
  double m_diagonal = 0.;
};

/// the vertices of face `f`, by vertex index
template <class PolygonMesh, class VertexIndexMap>
std::vector<std::size_t> quality_face_vertices(typename boost::graph_traits<PolygonMesh>::face_descriptor f,
                                               const PolygonMesh& m, VertexIndexMap vim)
{
  std::vector<std::size_t> out;
  for(auto v : vertices_around_face(halfedge(f, m), m)) out.push_back(get(vim, v));
  return out;
}

template <class QuadMesh, class VertexIndexMap>
void measure_quad_faces(const QuadMesh& quads, VertexIndexMap vim, Quad_mesh_quality& q)
{
  for(auto f : faces(quads)) {
    if(quality_face_vertices(f, quads, vim).size() == 4) ++q.quads;
    else ++q.non_quad_faces;
  }
}

template <class QuadMesh, class TriangleMesh>
void measure_quad_topology(const QuadMesh& quads, const TriangleMesh& input, const Quality_vertex_incidences& inc,
                           Quad_mesh_quality& q)
{
  q.vertices = int(num_vertices(quads));
  q.edges = int(num_edges(quads));
  for(int v = 0; v < q.vertices; ++v) q.non_manifold_vertices += !inc.manifold(v);
  q.boundary_loops = count_boundary_loops(quads);
  q.euler_characteristic = quality_euler_characteristic(quads);
  q.input_boundary_loops = count_boundary_loops(input);
  q.input_euler_characteristic = quality_euler_characteristic(input);
  q.topology_matches = q.boundary_loops == q.input_boundary_loops &&
                       q.euler_characteristic == q.input_euler_characteristic;
}

template <class TriangleMesh>
void measure_quad_boundary(const std::vector<Eigen::Vector3d>& points, const Quality_vertex_incidences& inc,
                           const Quality_input_surface<TriangleMesh>& surface, Quad_mesh_quality& q)
{
  const double tolerance = q.tolerance * surface.diagonal();
  for(std::size_t v = 0; v < points.size(); ++v)
    if(inc.on_boundary(v) && !(surface.boundary_distance(points[v]) <= tolerance))
      ++q.boundary_vertices_off_input_boundary;
}

/// whether vertex `v` is irregular: valence (incident edges) other than 4 inside, other
/// than 3 on the boundary
inline bool quality_irregular(std::size_t v, const Quality_vertex_incidences& inc)
{
  return inc.in[v] != (inc.on_boundary(v) ? 3 : 4);
}

inline void measure_quad_valences(const Quality_vertex_incidences& inc, Quad_mesh_quality& q)
{
  for(std::size_t v = 0; v < inc.in.size(); ++v) {
    if(!quality_irregular(v, inc)) continue;
    if(inc.on_boundary(v)) {
      ++q.irregular_boundary_vertices;
    } else {
      ++q.irregular_interior_vertices;
      ++q.irregular_interior_valences[inc.in[v]];
    }
  }
}

inline void measure_quad_singularities(const Quality_vertex_incidences& inc, const std::vector<int>& source_vertex,
                                       const std::vector<char>& singular, Quad_mesh_quality& q)
{
  std::vector<char> matched(singular.size(), 0);
  for(std::size_t v = 0; v < inc.in.size(); ++v) {
    if(inc.on_boundary(v) || !quality_irregular(v, inc)) continue;
    const int s = source_vertex[v];
    if(s >= 0 && singular[s]) matched[s] = 1;
    else ++q.irregular_vertices_off_singularities;
  }
  for(std::size_t s = 0; s < singular.size(); ++s)
    q.singularities_without_irregular_vertex += singular[s] && !matched[s];
  q.singularities_checked = true;
}

template <class TriangleMesh>
Quad_mesh_distance quality_distance(const std::vector<Eigen::Vector3d>& points,
                                    const Quality_input_surface<TriangleMesh>& surface)
{
  Quad_mesh_distance d;
  for(const Eigen::Vector3d& p : points) {
    const double x = surface.distance(p);
    d.max = std::max(d.max, x);
    d.mean += x;
  }
  if(!points.empty()) d.mean /= double(points.size());
  d.relative_max = relative_length(d.max, surface.diagonal());
  d.relative_mean = relative_length(d.mean, surface.diagonal());
  return d;
}

template <class QuadMesh, class VertexIndexMap, class TriangleMesh>
void measure_quad_distances(const QuadMesh& quads, VertexIndexMap vim, const std::vector<Eigen::Vector3d>& points,
                            const Quality_input_surface<TriangleMesh>& surface, Quad_mesh_quality& q)
{
  std::vector<Eigen::Vector3d> centroids;
  for(auto f : faces(quads)) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    const std::vector<std::size_t> fv = quality_face_vertices(f, quads, vim);
    for(std::size_t v : fv) c += points[v];
    centroids.push_back(c / double(std::max<std::size_t>(fv.size(), 1)));
  }
  q.vertex_distance = quality_distance(points, surface);
  q.centroid_distance = quality_distance(centroids, surface);
}

/// the scaled Jacobians of the corners of one quad. The normal is that of the input face
/// closest to `corner_probe_point()`, just inside the corner.
template <class TriangleMesh>
void quad_scaled_jacobians(const std::vector<Eigen::Vector3d>& c, const Quality_input_surface<TriangleMesh>& surface,
                           std::vector<double>& out)
{
  for(int i = 0; i < 4; ++i) {
    const Eigen::Vector3d &p = c[i], &a = c[(i + 1) % 4], &b = c[(i + 3) % 4];
    const Eigen::Vector3d n = surface.normal_near(corner_probe_point(p, a, b));
    out.push_back(scaled_jacobian(p, a, b, n));
  }
}

inline void summarize_scaled_jacobians(std::vector<double> j, Quad_mesh_quality& q)
{
  q.corners = int(j.size());
  if(j.empty()) return;
  std::sort(j.begin(), j.end());
  q.min_scaled_jacobian = j.front();
  q.scaled_jacobian_percentile_1 = j[std::size_t(std::floor(0.01 * double(j.size() - 1)))];
  double sum = 0.;
  for(double x : j) {
    sum += x;
    q.inverted_corners += x <= 0.;
  }
  q.mean_scaled_jacobian = sum / double(j.size());
}

template <class QuadMesh, class VertexIndexMap, class TriangleMesh>
void measure_quad_jacobians(const QuadMesh& quads, VertexIndexMap vim, const std::vector<Eigen::Vector3d>& points,
                            const Quality_input_surface<TriangleMesh>& surface, Quad_mesh_quality& q)
{
  std::vector<double> j;
  std::vector<Eigen::Vector3d> c;
  for(auto f : faces(quads)) {
    const std::vector<std::size_t> fv = quality_face_vertices(f, quads, vim);
    if(fv.size() != 4) continue;
    c.clear();
    for(std::size_t v : fv) c.push_back(points[v]);
    quad_scaled_jacobians(c, surface, j);
  }
  summarize_scaled_jacobians(j, q);
}

template <class QuadMesh, class VertexIndexMap>
void measure_quad_edge_lengths(const QuadMesh& quads, VertexIndexMap vim, const std::vector<Eigen::Vector3d>& points,
                               Quad_mesh_quality& q)
{
  std::vector<double> l;
  for(auto e : edges(quads)) {
    const auto h = halfedge(e, quads);
    l.push_back((points[get(vim, target(h, quads))] - points[get(vim, source(h, quads))]).norm());
  }
  if(l.empty()) return;
  const double n = double(l.size());
  double sum = 0.;
  for(double x : l) sum += x;
  q.mean_edge_length = sum / n;
  double variance = 0.;
  for(double x : l) variance += (x - q.mean_edge_length) * (x - q.mean_edge_length) / n;
  q.min_edge_length = *std::min_element(l.begin(), l.end());
  q.max_edge_length = *std::max_element(l.begin(), l.end());
  q.edge_length_variation = q.mean_edge_length > 0. ? std::sqrt(variance) / q.mean_edge_length : 0.;
  q.edge_length_ratio = relative_length(q.max_edge_length, q.min_edge_length);
  q.collapsed_edges = static_cast<int>(std::count_if(
      l.begin(), l.end(), [&](double x) { return x < Quad_mesh_quality::collapsed_edge_fraction * q.mean_edge_length; }));
}

/// checks the sizes of the singularity arguments of `quad_mesh_quality()`
template <class QuadMesh, class TriangleMesh>
void check_quality_singularity_arguments(const QuadMesh& quads, const TriangleMesh& input,
                                         const std::vector<int>& source_vertex, const std::vector<char>& singular)
{
  if(source_vertex.size() != num_vertices(quads))
    throw Invalid_input("quad_mesh_quality: source_vertex needs one entry per quad vertex");
  if(singular.size() != num_vertices(input))
    throw Invalid_input("quad_mesh_quality: input_vertex_is_singular needs one entry per input vertex");
  for(int s : source_vertex)
    if(s < -1 || s >= int(singular.size()))
      throw Invalid_input("quad_mesh_quality: source_vertex holds an index that is not an input vertex");
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The measures of quality of the quad mesh `quads` made from the triangle mesh `input`
/// (SPEC 6, "Quads"): faces, manifoldness and topology against the input's, boundary
/// vertices off the input's boundary, irregular vertices (and whether they sit at the
/// singularities), distances of the vertices and face centroids to the input surface (AABB
/// tree), scaled Jacobians of the quad corners against the input normal, edge lengths; and
/// the validity of SPEC 5 (`Quad_mesh_quality::valid()`, `Quad_mesh_quality::message()`).
///
/// The scaled Jacobian of the corner p of a quad whose next and previous vertices are a and
/// b is `n . ((a - p) x (b - p)) / (|a - p| |b - p|)`, where n is the unit normal of the
/// input under p, probed at a point 1% inside the corner (which picks the right side at a
/// crease of the input): the normal of the input triangle that holds the closest point to the
/// probe, or, where that point lies on an edge or a vertex of the input, the mean of the unit
/// normals of the triangles through it (the same whatever the order of the triangles); 1 for
/// a right angle on the side of the normal, at most 0
/// for an inverted corner, 0 for a corner with an edge of length 0. Its 1st percentile is the
/// value of rank floor(0.01 (c - 1)) among the c corners in increasing order.
///
/// The irregular vertices are matched with the singularities only when both
/// `source_vertex` and `input_vertex_is_singular` are given (not empty), e.g. the
/// `source_vertex` filled by `quad_mesh()` and `Seamless_parametrization::vertex_is_singular`.
///
/// \tparam QuadMesh a model of `FaceGraph` with points in its internal vertex point map,
///         e.g. `CGAL::Surface_mesh`
/// \tparam TriangleMesh a model of `FaceGraph` with points in its internal vertex point map,
///         whose faces are triangles
/// Both meshes must have contiguous indices (for a `CGAL::Surface_mesh`, no removed element
/// waiting for `collect_garbage()`).
///
/// \param quads the quad mesh
/// \param input the triangle mesh `quads` was made from; not empty
/// \param source_vertex for every vertex of `quads`, by vertex index (for a
///        `CGAL::Surface_mesh` without removed elements, the order of `vertices(quads)`),
///        the index of the input vertex it sits on, or -1; empty if unknown
/// \param input_vertex_is_singular for every vertex of `input`, by vertex index, whether it
///        is a singularity of the field (non-zero); empty if unknown
/// \param tolerance how far from the input surface and boundary a point of `quads` may lie, as a
///        fraction of the diagonal of the input's bounding box
/// \throws Invalid_input if `input` has no face, if the indices of a mesh are not
///         contiguous, or if the singularity arguments are given with the wrong sizes or hold
///         indices that are not input vertices
template <class QuadMesh, class TriangleMesh>
Quad_mesh_quality quad_mesh_quality(const QuadMesh& quads, const TriangleMesh& input,
                                    const std::vector<int>& source_vertex = std::vector<int>(),
                                    const std::vector<char>& input_vertex_is_singular = std::vector<char>(),
                                    double tolerance = Quad_mesh_quality::default_tolerance)
{
  if(num_faces(input) == 0) throw Invalid_input("quad_mesh_quality: the input mesh has no face");
  const bool with_singularities = !source_vertex.empty() && !input_vertex_is_singular.empty();
  if(with_singularities)
    internal::check_quality_singularity_arguments(quads, input, source_vertex, input_vertex_is_singular);
  Quad_mesh_quality q;
  q.tolerance = tolerance;
  const internal::Quality_input_surface<TriangleMesh> surface(input);
  q.input_diagonal = surface.diagonal();
  const auto vim = CGAL::get_initialized_vertex_index_map(quads);
  const std::vector<Eigen::Vector3d> points = internal::quality_points(quads, vim);
  const internal::Quality_vertex_incidences inc = internal::quality_vertex_incidences(quads, vim);
  internal::measure_quad_faces(quads, vim, q);
  internal::measure_quad_topology(quads, input, inc, q);
  internal::measure_quad_boundary(points, inc, surface, q);
  internal::measure_quad_valences(inc, q);
  if(with_singularities) internal::measure_quad_singularities(inc, source_vertex, input_vertex_is_singular, q);
  internal::measure_quad_distances(quads, vim, points, surface, q);
  internal::measure_quad_jacobians(quads, vim, points, surface, q);
  internal::measure_quad_edge_lengths(quads, vim, points, q);
  return q;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// How consistent a quad mesh A is with a quad mesh B under a map (SPEC 6, "Quad
/// consistency"), as computed by `quad_mesh_consistency()`. The distance of a point to B is
/// its distance to the nearest vertex of B, divided by B's mean edge length at that vertex.
struct Quad_mesh_consistency
{
  /// the relative distance under which a mapped vertex counts as landing on a vertex of B
  static constexpr double landing_distance = 0.1;
  /// the relative distance under which a mapped irregular vertex counts as matched by a
  /// vertex of B of the same valence
  static constexpr double matching_distance = 0.5;

  int vertices = 0;              ///< vertices of A
  double median_distance = 0.;   ///< the median over the vertices of A of the relative distance of their images to B
  double max_distance = 0.;      ///< the largest of these distances
  /// the share of the vertices of A whose image lies within `landing_distance` of a vertex of B
  double landed_share = 0.;
  int irregular_vertices = 0;         ///< irregular vertices of A (valence other than 4 inside, 3 on the boundary)
  int matched_irregular_vertices = 0; ///< those whose image lies within `matching_distance` of a B vertex of the same valence
  /// `matched_irregular_vertices / irregular_vertices` (1 if A has no irregular vertex)
  double matched_irregular_share = 1.;
};

namespace internal {

/// the mean length of the edges at every vertex of `m`, by vertex index (0 for an isolated vertex)
template <class PolygonMesh, class VertexIndexMap>
std::vector<double> mean_edge_length_at_vertices(const PolygonMesh& m, VertexIndexMap vim,
                                                 const std::vector<Eigen::Vector3d>& points)
{
  std::vector<double> sum(points.size(), 0.);
  std::vector<int> count(points.size(), 0);
  for(auto e : edges(m)) {
    const std::size_t a = get(vim, source(e, m)), b = get(vim, target(e, m));
    const double l = (points[a] - points[b]).norm();
    sum[a] += l;
    sum[b] += l;
    ++count[a];
    ++count[b];
  }
  for(std::size_t v = 0; v < sum.size(); ++v) sum[v] = count[v] > 0 ? sum[v] / count[v] : 0.;
  return sum;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// How consistent the quad mesh `a` is with the quad mesh `b` under the map `f` (SPEC 6):
/// every vertex p of `a` is carried to f(p), and its distance to the nearest vertex of `b`
/// is divided by `b`'s mean edge length at that vertex. Reports the median and the largest
/// of these distances, the share below `Quad_mesh_consistency::landing_distance`, and the
/// share of the irregular vertices of `a` whose image lies within
/// `Quad_mesh_consistency::matching_distance` of a vertex of `b` of the same valence. For a
/// symmetry, `b` is `a` and `f` the symmetry, e.g. `Reflection_plane::reflect_point()`.
///
/// \tparam QuadMeshA a model of `FaceGraph` with points in its internal vertex point map
/// \tparam QuadMeshB the same
/// \tparam PointMap a callable taking an `Eigen::Vector3d` (a point of `a`) and returning an
///         `Eigen::Vector3d` (its image, in the coordinates of `b`)
/// \throws Invalid_input if `a` or `b` has no vertex
template <class QuadMeshA, class QuadMeshB, class PointMap>
Quad_mesh_consistency quad_mesh_consistency(const QuadMeshA& a, const QuadMeshB& b, const PointMap& f)
{
  if(num_vertices(a) == 0 || num_vertices(b) == 0)
    throw Invalid_input("quad_mesh_consistency: a quad mesh has no vertex");
  const auto avim = CGAL::get_initialized_vertex_index_map(a);
  const auto bvim = CGAL::get_initialized_vertex_index_map(b);
  const std::vector<Eigen::Vector3d> pa = internal::quality_points(a, avim), pb = internal::quality_points(b, bvim);
  const std::vector<double> local = internal::mean_edge_length_at_vertices(b, bvim, pb);
  const internal::Quality_vertex_incidences ia = internal::quality_vertex_incidences(a, avim),
                                            ib = internal::quality_vertex_incidences(b, bvim);
  double mean_edge = 0.;
  for(double l : local) mean_edge += l;
  mean_edge /= double(local.size());
  const internal::Point_grid grid(pb, mean_edge > 0. ? mean_edge : 1.);
  auto relative = [&](std::size_t w, const Eigen::Vector3d& x) {
    return internal::relative_length((pb[w] - x).norm(), local[w]);
  };
  Quad_mesh_consistency c;
  c.vertices = static_cast<int>(pa.size());
  std::vector<double> distance(pa.size());
  int landed = 0;
  for(std::size_t v = 0; v < pa.size(); ++v) {
    const Eigen::Vector3d x = f(pa[v]);
    const long w = grid.nearest(x);
    distance[v] = relative(std::size_t(w), x);
    landed += distance[v] <= Quad_mesh_consistency::landing_distance;
    c.max_distance = (std::max)(c.max_distance, distance[v]);
    if(!internal::quality_irregular(v, ia)) continue;
    ++c.irregular_vertices;
    // any vertex of b of the same valence and boundary status within the matching distance
    const double radius = Quad_mesh_consistency::matching_distance * 4. * mean_edge + local[std::size_t(w)];
    for(std::size_t u : grid.within(x, radius))
      if(ib.in[u] == ia.in[v] && ib.on_boundary(u) == ia.on_boundary(v) &&
         relative(u, x) <= Quad_mesh_consistency::matching_distance) {
        ++c.matched_irregular_vertices;
        break;
      }
  }
  std::vector<double> sorted = distance;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  c.median_distance = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  c.landed_share = double(landed) / double(n);
  c.matched_irregular_share = c.irregular_vertices > 0 ? double(c.matched_irregular_vertices) / c.irregular_vertices : 1.;
  return c;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
