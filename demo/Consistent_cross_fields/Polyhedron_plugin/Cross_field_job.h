// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The computations of the Polyhedron demo plugin, without Qt: what runs in the worker
// thread. The plugin copies the meshes of the scene items, fills a request, runs it in a
// worker thread and applies the result to the scene on the GUI thread; nothing here touches
// the scene. Every function throws on failure (`std::invalid_argument` for input the user
// can fix, with a message that says what and where; `Job_cancelled` when the progress
// callback was told to stop).
//
// This header names the package's types but does not include the package: the plugin's
// Qt code compiles without it, and Cross_field_job.cpp alone instantiates the design and
// the quadrangulation.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_DEMO_CROSS_FIELD_JOB_H
#define CGAL_CONSISTENT_CROSS_FIELDS_DEMO_CROSS_FIELD_JOB_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

class Cross_field_shape;
struct Cross_field;
struct Reflection_plane;

namespace demo {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
/// the mesh type of the demo's Surface_mesh items (`SMesh` of the demo)
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

/// Told of the progress: a stage name and the fraction of it done (0 if unknown).
typedef std::function<void(const std::string&, double)> Progress_callback;

/// Thrown through the computation by a progress callback that was asked to stop.
struct Job_cancelled : std::runtime_error
{
  Job_cancelled() : std::runtime_error("cancelled") {}
};

/// Where the consistency comes from.
enum class Map_source
{
  none,           ///< no map: \f$ \alpha_c \f$ is 0, an independent design
  symmetry_x,     ///< the mirror plane normal to x through the area centroid
  symmetry_y,     ///< ... normal to y
  symmetry_z,     ///< ... normal to z
  symmetry_auto,  ///< the best mirror plane (`best_reflection_plane()`)
  self_map_file,  ///< a self-map file (SPEC 8: pointwise or functional)
  pair_map_files  ///< a second mesh and the map files between the two
};

/// The parameters of the design the dock offers (those of `Design_options`).
struct Design_parameters
{
  double alpha_consistency = 0.;
  double alpha_alignment = 0.;
  int basis_size = 0;       ///< 0: the full basis
  bool unit_length = false; ///< the nonlinear variant (needs Ceres)
};

/// The defaults of the package (`Design_options`).
Design_parameters default_design_parameters();

/// Whether the package was built with the unit-length variant (Ceres).
bool unit_length_available();

/// What to design. The meshes are the caller's copies, with contiguous indices (no
/// garbage): vertices and faces are numbered as in their files.
struct Design_request
{
  std::shared_ptr<const Mesh> mesh, mesh2; ///< mesh2 only for `pair_map_files`
  std::string name, name2;                 ///< names for messages (the scene items' names)
  Map_source map = Map_source::symmetry_auto;
  std::string self_map_file;               ///< for `self_map_file`
  std::string map12_file, map21_file;      ///< for `pair_map_files`; one may be empty (derived)
  Design_parameters parameters = default_design_parameters();
};

/// A singular vertex of a field, for display.
struct Singular_point
{
  std::array<double, 3> position;
  int index_quarters; ///< the index times 4 (+1: index 1/4)
};

/// The designed field of one mesh, with what the display and the quadrangulation need.
struct Designed_field
{
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<const Cross_field_shape> shape;
  std::shared_ptr<const Cross_field> field;
  /// two segments per face through its centroid (the four arms of the cross), slightly
  /// off the surface: 4 points, 12 floats per face, world coordinates
  std::vector<float> cross_segments;
  std::vector<Singular_point> singularities;
  double arm_length = 0.;     ///< mean half-length of the segments, world units
  int index_sum_quarters = 0; ///< 4 times the sum of the indices
  int euler_characteristic = 0;
  int boundary_vertices = 0;
  /// the mirror plane of a symmetric design (with consistency), empty otherwise: its quads
  /// are laid out by `mirror_symmetric_quad_mesh()`
  std::shared_ptr<const Reflection_plane> mirror_plane;
};

/// The result of a design: one field per mesh, and a summary of `Design_report`.
struct Design_result
{
  std::vector<std::shared_ptr<const Designed_field> > fields;
  std::string map_description; ///< e.g. "mirror plane normal to (1, 0, 0)"
  double solver_residual = 0.;
  int solver_iterations = 0;
  double seconds = 0.;
};

/// The result of a quadrangulation, and a summary of `Quad_mesh_report`.
struct Quad_result
{
  std::shared_ptr<Mesh> quads;
  double edge_length = 0.; ///< the target edge length used, mesh units
  int irregular_vertices = 0;
  bool valid = false;
  std::string message;     ///< what is not valid (empty if valid)
  std::string layout = "independent"; ///< "mirror" or "independent"
  double seconds = 0.;
};

/// The copy of a mesh the computations use: triangles only, with contiguous indices.
/// Throws `std::invalid_argument` naming `name` if the mesh is empty or not triangulated.
std::shared_ptr<const Mesh> prepared_copy(const Mesh& m, const std::string& name);

/// The default target edge length of `quad_mesh()` for this mesh, in mesh units.
double default_edge_length(const Mesh& m);

/// Designs the cross field(s) of the request. `progress` is called on the calling thread;
/// it may throw `Job_cancelled` to stop.
Design_result run_design(const Design_request& request, const Progress_callback& progress);

/// The quad mesh of a designed field, with target edge length `edge_length` in mesh units
/// (0: the default of `Quad_mesh_options`). A symmetric design gets the mirror layout
/// (`mirror_symmetric_quad_mesh()`), unless it is not valid and the independent one is, as in
/// the program.
Quad_result run_quad_mesh(const Designed_field& field, double edge_length, const Progress_callback& progress);

} // namespace demo
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
