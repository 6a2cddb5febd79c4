// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The computations of the Polyhedron demo plugin (see Cross_field_job.h): the package's
// design and quadrangulation on copies of the scene's meshes, the reading of map files, and
// the geometry that displays the result (cross segments, singular points).

#include "Cross_field_job.h"

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/mirror_symmetric_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quad_mesh.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>
#include <CGAL/Consistent_cross_fields/unit_length_refinement.h>
#include <CGAL/Consistent_cross_fields/IO/map_files.h>

#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace CGAL {
namespace Consistent_cross_fields {
namespace demo {

namespace {

std::string in_quotes(const std::string& s) { return "'" + s + "'"; }

/// the message of a map file that cannot be used: "'file', line N: reason" ("'file': reason"
/// when the fault is the whole file), the style of the program's messages
std::string message_of(const IO::Read_error& e)
{
  return in_quotes(e.file_name()) + (e.line_number() > 0 ? ", line " + std::to_string(e.line_number()) : std::string()) +
         ": " + e.reason();
}

std::ifstream open_map_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw std::invalid_argument("cannot open the map file " + in_quotes(path));
  return in;
}

/// whether a map file holds a functional map (its first word is 'functional_map')
bool is_functional_map_file(const std::string& path)
{
  std::ifstream in = open_map_file(path);
  return IO::is_functional_map_file(in);
}

/// A pointwise map file (SPEC 8, IO::read_pointwise_map()) from `source` into `target`.
Pointwise_map read_pointwise_map_file(const std::string& path, const Mesh& source, const Mesh& target,
                                      const std::string& source_name, const std::string& target_name)
{
  std::ifstream in = open_map_file(path);
  try {
    return IO::read_pointwise_map(in, path, source, target, source_name, target_name);
  } catch(const IO::Read_error& e) {
    throw std::invalid_argument(message_of(e));
  }
}

/// A functional map file (the format of `IO::write_functional_map()`): the pull-back from
/// `source` to `target`.
Functional_map read_functional_map_file(const std::string& path, const Cross_field_shape& source,
                                        const Cross_field_shape& target)
{
  std::ifstream in = open_map_file(path);
  try {
    return IO::read_functional_map(in, path, source.vertex_mass(), target.vertex_mass());
  } catch(const IO::Read_error& e) {
    throw std::invalid_argument(message_of(e));
  }
}

int euler_characteristic(const Mesh& m)
{
  return static_cast<int>(num_vertices(m)) - static_cast<int>(num_edges(m)) + static_cast<int>(num_faces(m));
}

/// The display geometry of a designed field: the cross segments and the singular points.
void add_display_geometry(Designed_field& d)
{
  const Cross_field_shape& s = *d.shape;
  const Triangle_mesh_arrays& m = s.mesh();
  const int nf = s.number_of_faces();
  d.cross_segments.clear();
  d.cross_segments.reserve(std::size_t(12) * nf);
  double sum_arm = 0.;
  for(int f = 0; f < nf; ++f) {
    const Eigen::Vector3d c = m.to_world((m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.);
    const Eigen::Vector3d& n = s.frames().normal(f);
    Eigen::Vector3d u = s.frames().to_vector(f, d.field->crosses[f]);
    if(u.norm() > 0.) u.normalize();
    const Eigen::Vector3d w = n.cross(u);
    // half-length 0.4 sqrt(area): the cross stays inside the incircle of a regular
    // triangle; lifted off the face by a tenth of that, so that it does not fight with it
    const double h = 0.4 * std::sqrt((std::max)(0., s.frames().area(f))) / m.scale;
    sum_arm += h;
    const Eigen::Vector3d lifted = c + 0.1 * h * n;
    for(const Eigen::Vector3d& p : {Eigen::Vector3d(lifted - h * u), Eigen::Vector3d(lifted + h * u),
                                    Eigen::Vector3d(lifted - h * w), Eigen::Vector3d(lifted + h * w)})
      for(int i = 0; i < 3; ++i) d.cross_segments.push_back(static_cast<float>(p[i]));
  }
  d.arm_length = nf > 0 ? sum_arm / nf : 0.;
  d.singularities.clear();
  d.index_sum_quarters = 0;
  for(int v = 0; v < s.number_of_vertices(); ++v) {
    const int i = d.field->indices[v];
    d.index_sum_quarters += i;
    if(i == 0) continue;
    const Eigen::Vector3d p = m.to_world(m.points[v]);
    d.singularities.push_back(Singular_point{{{p.x(), p.y(), p.z()}}, i});
  }
  d.euler_characteristic = euler_characteristic(*d.mesh);
  d.boundary_vertices = 0;
  for(char b : m.vertex_on_boundary) d.boundary_vertices += (b != 0);
}

} // namespace

Design_parameters default_design_parameters()
{
  const Design_options o;
  Design_parameters p;
  p.alpha_consistency = o.alpha_consistency;
  p.alpha_alignment = o.alpha_alignment;
  p.basis_size = o.basis_size;
  p.unit_length = o.unit_length;
  return p;
}

bool unit_length_available() { return has_unit_length_variant(); }

std::shared_ptr<const Mesh> prepared_copy(const Mesh& m, const std::string& name)
{
  if(num_faces(m) == 0) throw std::invalid_argument(in_quotes(name) + " has no faces");
  if(!CGAL::is_triangle_mesh(m))
    throw std::invalid_argument(in_quotes(name) + " is not a triangle mesh (triangulate it first: "
                                "Operations > Triangulated Surface Mesh ... or its context menu)");
  auto copy = std::make_shared<Mesh>(m);
  if(copy->has_garbage()) copy->collect_garbage();
  return copy;
}

double default_edge_length(const Mesh& m)
{
  if(num_vertices(m) == 0) return 0.;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;
  for(Mesh::Vertex_index v : vertices(m)) {
    const Kernel::Point_3& p = m.point(v);
    const Eigen::Vector3d x(p.x(), p.y(), p.z());
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  return Quad_mesh_options::default_edge_length_fraction * (hi - lo).norm();
}

Design_result run_design(const Design_request& r, const Progress_callback& progress)
{
  CGAL::Real_timer timer;
  timer.start();
  const bool pair = r.map == Map_source::pair_map_files;
  if(!r.mesh || (pair && !r.mesh2)) throw std::invalid_argument("no mesh to design a cross field on");
  Design_options options;
  options.alpha_consistency = r.parameters.alpha_consistency;
  options.alpha_alignment = r.parameters.alpha_alignment;
  options.basis_size = r.parameters.basis_size;
  options.unit_length = r.parameters.unit_length;
  options.progress = progress;
  if(r.map == Map_source::none) options.alpha_consistency = 0.;
  const bool consistency = options.alpha_consistency > 0.;

  progress("preparing " + in_quotes(r.name) + " (frames, connection, curvatures)", 0.);
  auto shape = std::make_shared<const Cross_field_shape>(*r.mesh);
  std::shared_ptr<const Cross_field_shape> shape2;
  if(pair) {
    progress("preparing " + in_quotes(r.name2) + " (frames, connection, curvatures)", 0.);
    shape2 = std::make_shared<const Cross_field_shape>(*r.mesh2);
  }
  if(options.basis_size > 0)
    for(const Cross_field_shape* s : {shape.get(), shape2.get()})
      if(s && options.basis_size > s->number_of_vertices() - 1)
        throw std::invalid_argument("the basis size K = " + std::to_string(options.basis_size) +
                                    " is too large: a mesh has " + std::to_string(s->number_of_vertices()) +
                                    " vertices, so K must be at most " + std::to_string(s->number_of_vertices() - 1));

  Design_result result;
  Design_report report;
  std::vector<Cross_field> fields;
  std::shared_ptr<const Reflection_plane> mirror_plane; // of a symmetric design
  if(!pair) {
    Pointwise_map self_map;
    Functional_map functional;
    bool is_functional = false;
    switch(r.map) {
    case Map_source::symmetry_x:
    case Map_source::symmetry_y:
    case Map_source::symmetry_z:
    case Map_source::symmetry_auto: {
      if(!consistency) break;
      progress("computing the mirror symmetry map", 0.);
      const Reflection_plane plane =
          r.map == Map_source::symmetry_auto
              ? best_reflection_plane(*r.mesh)
              : axis_reflection_plane(*r.mesh, r.map == Map_source::symmetry_x ? 0 : r.map == Map_source::symmetry_y ? 1 : 2);
      self_map = reflection_symmetry_map(*r.mesh, plane);
      mirror_plane = std::make_shared<const Reflection_plane>(plane);
      std::ostringstream s;
      s.precision(3);
      s << "mirror plane normal to (" << plane.normal.x() << ", " << plane.normal.y() << ", " << plane.normal.z() << ")";
      result.map_description = s.str();
      break;
    }
    case Map_source::self_map_file:
      if(!consistency) break;
      if(r.self_map_file.empty()) throw std::invalid_argument("choose a self-map file");
      progress("reading the self-map " + in_quotes(r.self_map_file), 0.);
      is_functional = is_functional_map_file(r.self_map_file);
      if(is_functional) functional = read_functional_map_file(r.self_map_file, *shape, *shape);
      else self_map = read_pointwise_map_file(r.self_map_file, *r.mesh, *r.mesh, r.name, r.name);
      result.map_description = std::string(is_functional ? "functional" : "pointwise") + " self-map " +
                               in_quotes(r.self_map_file);
      break;
    default:
      break;
    }
    if(!consistency && result.map_description.empty()) result.map_description = "none (independent design)";
    fields.push_back(is_functional ? design_symmetric_cross_field(*shape, functional, options, report)
                                   : design_symmetric_cross_field(*shape, self_map, options, report));
  } else {
    Pointwise_map map12, map21;
    Functional_map c12, c21; // C_12: functions on mesh 1 -> functions on mesh 2
    bool is_functional = false;
    if(consistency) {
      if(r.map12_file.empty() && r.map21_file.empty())
        throw std::invalid_argument("choose a map file from " + in_quotes(r.name) + " to " + in_quotes(r.name2) +
                                    " or back (a missing direction is derived)");
      const bool f12 = !r.map12_file.empty() && is_functional_map_file(r.map12_file);
      const bool f21 = !r.map21_file.empty() && is_functional_map_file(r.map21_file);
      if(!r.map12_file.empty() && !r.map21_file.empty() && f12 != f21)
        throw std::invalid_argument("one map file is a functional map and the other a pointwise map: give two of a kind");
      is_functional = f12 || f21;
      if(!r.map12_file.empty()) {
        progress("reading the map " + in_quotes(r.map12_file), 0.);
        if(f12) c21 = read_functional_map_file(r.map12_file, *shape2, *shape); // pull-back of 1 -> 2
        else map12 = read_pointwise_map_file(r.map12_file, *r.mesh, *r.mesh2, r.name, r.name2);
      }
      if(!r.map21_file.empty()) {
        progress("reading the map " + in_quotes(r.map21_file), 0.);
        if(f21) c12 = read_functional_map_file(r.map21_file, *shape, *shape2);
        else map21 = read_pointwise_map_file(r.map21_file, *r.mesh2, *r.mesh, r.name2, r.name);
      }
      std::string derived;
      if(r.map12_file.empty()) {
        progress("deriving the map from " + in_quotes(r.name) + " to " + in_quotes(r.name2), 0.);
        if(is_functional) c21 = inverse_functional_map(c12);
        else map12 = inverse_pointwise_map(shape2->mesh(), shape->mesh(), map21);
        derived = ", the map from mesh 1 to mesh 2 derived";
      } else if(r.map21_file.empty()) {
        progress("deriving the map from " + in_quotes(r.name2) + " to " + in_quotes(r.name), 0.);
        if(is_functional) c12 = inverse_functional_map(c21);
        else map21 = inverse_pointwise_map(shape->mesh(), shape2->mesh(), map12);
        derived = ", the map from mesh 2 to mesh 1 derived";
      }
      result.map_description = std::string(is_functional ? "functional" : "pointwise") + " maps" + derived;
    } else {
      result.map_description = "none (independent designs)";
    }
    const std::array<Cross_field, 2> f =
        is_functional ? design_consistent_cross_fields(*shape, *shape2, c12, c21, options, report)
                      : design_consistent_cross_fields(*shape, *shape2, map12, map21, options, report);
    fields.assign(f.begin(), f.end());
  }

  progress("preparing the display", 0.);
  const std::shared_ptr<const Mesh> meshes[2] = {r.mesh, r.mesh2};
  const std::shared_ptr<const Cross_field_shape> shapes[2] = {shape, shape2};
  for(std::size_t k = 0; k < fields.size(); ++k) {
    auto d = std::make_shared<Designed_field>();
    d->mesh = meshes[k];
    d->shape = shapes[k];
    d->field = std::make_shared<const Cross_field>(std::move(fields[k]));
    if(k == 0) d->mirror_plane = mirror_plane;
    add_display_geometry(*d);
    result.fields.push_back(d);
  }
  result.solver_residual = report.solve.residual;
  result.solver_iterations = report.solve.iterations;
  result.seconds = timer.time();
  return result;
}

Quad_result run_quad_mesh(const Designed_field& field, double edge_length, const Progress_callback& progress)
{
  CGAL::Real_timer timer;
  timer.start();
  Quad_mesh_options options;
  options.edge_length = edge_length;
  options.progress = progress;
  Quad_result result;
  result.quads = std::make_shared<Mesh>();
  if(field.mirror_plane) {
    Mirror_quad_mesh_options mo;
    mo.quads = options;
    mo.design.progress = progress;
    Mirror_quad_mesh_report mirror;
    mirror_symmetric_quad_mesh(*field.mesh, *field.mirror_plane, *result.quads, mo, mirror);
    result.edge_length = mirror.half.edge_length;
    result.irregular_vertices = mirror.quality.irregular_interior_vertices + mirror.quality.irregular_boundary_vertices;
    result.valid = mirror.valid();
    result.message = mirror.message();
    result.layout = "mirror";
    if(result.valid) {
      result.seconds = timer.time();
      return result;
    }
  }
  auto quads = std::make_shared<Mesh>();
  const Quad_mesh_report report = quad_mesh(*field.shape, *field.field, *quads, options);
  if(field.mirror_plane && !(report.valid() && num_faces(*quads) > 0) && num_faces(*result.quads) > 0) {
    result.seconds = timer.time(); // the mirror layout, not valid, but neither is the independent one
    return result;
  }
  result.quads = quads;
  result.edge_length = report.edge_length;
  result.irregular_vertices = report.extraction.irregular_vertices;
  result.valid = report.valid();
  result.message = report.message();
  result.layout = "independent";
  result.seconds = timer.time();
  return result;
}

} // namespace demo
} // namespace Consistent_cross_fields
} // namespace CGAL
