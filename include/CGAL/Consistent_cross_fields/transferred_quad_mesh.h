// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Corresponding quad meshes on two shapes. A pointwise map given at the vertices of the
// source is extended to its whole surface (barycentrically in every source face, then onto
// the target by closest point), and the quad mesh of the source is carried by it: the quad
// mesh of the target has the same connectivity, its vertices are the images of the source's.
// Where the map is continuous and does not fold at the scale of the quads, the two layouts
// correspond exactly, singularities included, whatever the two triangulations.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_TRANSFERRED_QUAD_MESH_H
#define CGAL_CONSISTENT_CROSS_FIELDS_TRANSFERRED_QUAD_MESH_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/named_parameters.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// A pointwise map from the vertices of a source triangle mesh to a target triangle mesh,
/// extended to every point of the source surface: a point is located in its closest source
/// face, the images of that face's three vertices are combined with its barycentric
/// coordinates, and the result is put onto the target by closest point. It is a callable
/// from `Eigen::Vector3d` to `Eigen::Vector3d`, as `quad_mesh_consistency()` takes.
///
/// \tparam SourceMesh a model of `FaceListGraph`, triangles only, with points in its internal
///         vertex point map
/// \tparam TargetMesh the same
template <class SourceMesh, class TargetMesh>
class Extended_pointwise_map
{
  typedef typename boost::property_map<SourceMesh, CGAL::vertex_point_t>::const_type Source_points;

public:
  /// the extension of `map` (one image per vertex of `source`, into `target`); both meshes
  /// are referenced, not copied. Throws `Invalid_input` if the map does not fit them.
  Extended_pointwise_map(const SourceMesh& source_mesh, const TargetMesh& target_mesh, const Pointwise_map& map)
      : m_source(source_mesh, get(CGAL::vertex_point, source_mesh)), m_target(target_mesh),
        m_source_vim(CGAL::get_initialized_vertex_index_map(source_mesh))
  {
    check_pointwise_map(map, static_cast<int>(num_vertices(source_mesh)), static_cast<int>(num_vertices(target_mesh)),
                        "Extended_pointwise_map: the map");
    const std::vector<Eigen::Vector3d> t = internal::vertex_positions(target_mesh, CGAL::parameters::default_values());
    m_images.reserve(map.images.size());
    for(const Surface_point& s : map.images) m_images.push_back(surface_point_position(s, t));
    m_source_points = internal::vertex_positions(source_mesh, CGAL::parameters::default_values());
    std::vector<double> stretch;
    for(auto f : faces(source_mesh)) {
      std::array<std::size_t, 3> c;
      int i = 0;
      for(auto v : vertices_around_face(halfedge(f, source_mesh), source_mesh))
        if(i < 3) c[i++] = get(m_source_vim, v);
      double image = 0., face = 0.;
      for(int k = 0; k < 3; ++k) {
        image = (std::max)(image, (m_images[c[k]] - m_images[c[(k + 1) % 3]]).norm());
        face = (std::max)(face, (m_source_points[c[k]] - m_source_points[c[(k + 1) % 3]]).norm());
      }
      if(face > 0.) stretch.push_back(image / face);
    }
    if(!stretch.empty()) {
      std::nth_element(stretch.begin(), stretch.begin() + long(stretch.size() / 2), stretch.end());
      m_median_stretch = stretch[stretch.size() / 2];
    }
  }

  /// the image of `p`, a point on (or near) the source surface, on the target surface
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return m_target.closest_point(blend(p)); }

  /// the closest point of the target surface to `x`
  Eigen::Vector3d onto_target(const Eigen::Vector3d& x) const { return m_target.closest_point(x); }

  /// the barycentric combination of the images of the vertices of the source face closest
  /// to `p`, before it is put onto the target; `stretch`, if given, receives how much longer
  /// the longest edge of the triangle of these images is than the longest edge of that face
  Eigen::Vector3d blend(const Eigen::Vector3d& p, double* stretch = nullptr) const
  {
    const Surface_point s = m_source.query(p, m_source_vim);
    const Eigen::Vector3d x = surface_point_position(s, m_images);
    if(stretch) {
      double image = 0., face = 0.;
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = std::size_t(s.vertices[k]), b = std::size_t(s.vertices[(k + 1) % 3]);
        image = (std::max)(image, (m_images[a] - m_images[b]).norm());
        face = (std::max)(face, (m_source_points[a] - m_source_points[b]).norm());
      }
      *stretch = face > 0. ? image / face : 0.;
    }
    return x;
  }

  /// the median over the source faces of `blend()`'s stretch: the scale of the map
  double median_stretch() const { return m_median_stretch; }

private:
  internal::Closest_surface_point<SourceMesh, Source_points> m_source;
  internal::Quality_input_surface<TargetMesh> m_target;
  decltype(CGAL::get_initialized_vertex_index_map(std::declval<const SourceMesh&>())) m_source_vim;
  std::vector<Eigen::Vector3d> m_images, m_source_points;
  double m_median_stretch = 1.;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// What `transfer_quad_mesh()` did.
struct Quad_transfer_report
{
  int vertices = 0; ///< quad vertices carried
  /// quad vertices in a source face whose image is stretched more than
  /// `Quad_transfer_options::max_stretch` times the map's median stretch
  /// (`Extended_pointwise_map::median_stretch()`): where the map tears
  int torn_vertices = 0;
  double median_stretch = 0.; ///< the map's median stretch (1 for an isometry, 2 for a scaling by 2)
  /// the quality of the target's quad mesh against the target (`quad_mesh_quality()`)
  Quad_mesh_quality quality;
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran

  /// no torn vertex and a valid quad mesh of the target
  bool valid() const { return torn_vertices == 0 && quality.valid(); }
  /// what went wrong, in one line (empty if `valid()`)
  std::string message() const
  {
    std::ostringstream s;
    if(torn_vertices > 0) s << torn_vertices << " quad vertex(es) where the map tears";
    if(!quality.valid()) s << (torn_vertices > 0 ? "; " : "") << quality.message();
    return s.str();
  }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of `transfer_quad_mesh()`.
struct Quad_transfer_options
{
  /// the largest stretch of a source face under the map, in multiples of the map's median
  /// stretch, for which the map counts as continuous there
  double max_stretch = 4.;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The options of `transfer_quad_mesh()` of a chain of named parameters (`max_stretch`, see
/// \ref PkgConsistentCrossFieldsNamedParameters), the others as in `defaults`.
template <class NamedParameters>
Quad_transfer_options quad_transfer_options(const NamedParameters& np,
                                            Quad_transfer_options defaults = Quad_transfer_options())
{
  internal::read_parameter(np, Consistent_cross_fields::internal_np::max_stretch, defaults.max_stretch);
  return defaults;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The quad mesh `target_quads` of `target_mesh` that corresponds to the quad mesh
/// `source_quads` of `source_mesh` under the map `map` (`Extended_pointwise_map`): the same connectivity, every
/// vertex the image of the source's. The quad meshes are then consistent with the map by
/// construction (`quad_mesh_consistency()` under `Extended_pointwise_map` lands every vertex);
/// where the map tears (`Quad_transfer_report::torn_vertices`) or folds at the scale of the
/// quads, the target's quad mesh is not valid, which the report's quality says. The quads of
/// the target are as large as the map makes them: the source's edge length times the map's
/// stretch.
///
/// \tparam QuadMesh a model of `FaceListGraph` with points in its internal vertex point map
/// \tparam SourceMesh a model of `FaceListGraph`, triangles only, with points in its internal vertex point map
/// \tparam TargetMesh the same
/// \tparam OutputMesh a model of `MutableFaceGraph`, e.g. `CGAL::Surface_mesh`
/// \param source_quads the quad mesh of `source_mesh` (`quad_mesh()`)
/// \param source_mesh the mesh `source_quads` was made from
/// \param target_mesh the other mesh
/// \param map one image per vertex of `source_mesh`, on `target_mesh`
/// \param target_quads receives the quad mesh of `target_mesh` (cleared first)
/// \param options the tolerance for tears
/// \param report receives the counts, the quality of `target_quads` and the times
/// \throws Invalid_input if the map does not fit the meshes or a mesh is empty
template <class QuadMesh, class SourceMesh, class TargetMesh, class OutputMesh>
void transfer_quad_mesh(const QuadMesh& source_quads, const SourceMesh& source_mesh, const TargetMesh& target_mesh,
                        const Pointwise_map& map, OutputMesh& target_quads, const Quad_transfer_options& options,
                        Quad_transfer_report& report)
{
  report = Quad_transfer_report();
  if(num_faces(source_mesh) == 0 || num_faces(target_mesh) == 0 || num_vertices(source_quads) == 0)
    throw Invalid_input("transfer_quad_mesh: a mesh is empty");
  CGAL::Real_timer timer;
  timer.start();
  const Extended_pointwise_map<SourceMesh, TargetMesh> phi(source_mesh, target_mesh, map);
  report.median_stretch = phi.median_stretch();
  clear(target_quads);
  CGAL::copy_face_graph(source_quads, target_quads);
  typedef typename boost::property_traits<typename boost::property_map<OutputMesh, CGAL::vertex_point_t>::type>::value_type
      Point;
  for(auto v : vertices(target_quads)) {
    const Eigen::Vector3d p = internal::quality_vector(get(CGAL::vertex_point, target_quads, v));
    double stretch = 0.;
    const Eigen::Vector3d x = phi.onto_target(phi.blend(p, &stretch));
    report.torn_vertices += stretch > options.max_stretch * report.median_stretch;
    put(CGAL::vertex_point, target_quads, v, Point(x.x(), x.y(), x.z()));
    ++report.vertices;
  }
  report.stage_seconds.emplace_back("quad transfer", timer.time());
  timer.reset();
  report.quality = quad_mesh_quality(target_quads, target_mesh);
  report.stage_seconds.emplace_back("quad transfer quality", timer.time());
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `transfer_quad_mesh()` with a chain of named parameters in place of the options
/// (`quad_transfer_options(np)`).
template <class QuadMesh, class SourceMesh, class TargetMesh, class OutputMesh, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
void transfer_quad_mesh(const QuadMesh& source_quads, const SourceMesh& source_mesh, const TargetMesh& target_mesh,
                        const Pointwise_map& map, OutputMesh& target_quads, const NamedParameters& np,
                        Quad_transfer_report& report)
{
  transfer_quad_mesh(source_quads, source_mesh, target_mesh, map, target_quads, quad_transfer_options(np), report);
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_TRANSFERRED_QUAD_MESH_H
