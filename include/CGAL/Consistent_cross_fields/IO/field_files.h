// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_IO_FIELD_FILES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_IO_FIELD_FILES_H

#include <CGAL/Consistent_cross_fields/Cross_field.h>
#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/IO/Read_error.h>
#include <CGAL/Consistent_cross_fields/IO/internal/text_fields.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace IO {

namespace internal {

/// the cross of face `f` as a unit vector in world coordinates (zero for a zero cross)
inline Eigen::Vector3d world_cross(const Cross_field_shape& shape, const Cross_field& field, int f, const Complex& turn)
{
  Eigen::Vector3d d = shape.frames().to_vector(f, field.crosses[std::size_t(f)] * turn);
  if(d.norm() > 0.) d.normalize();
  return d;
}

inline void write_vector(std::ostream& out, const Eigen::Vector3d& d, const char* end)
{
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.9g %.9g %.9g%s", d.x(), d.y(), d.z(), end);
  out << buf;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsIO
/// Writes a cross field in the `.field` format of the program (SPEC 8): one line per face,
/// in face order, `x y z`, a unit vector of the face's cross in world coordinates (9
/// significant digits); the other three vectors of the cross are its rotations by 90 degrees
/// about the face normal. A zero cross (a degenerate face) is written `0 0 0`.
///
/// \param out the stream to write to
/// \param shape the shape the field was designed on (its frames give the world vectors)
/// \param field the field, with one cross per face of `shape`
inline void write_field(std::ostream& out, const Cross_field_shape& shape, const Cross_field& field)
{
  for(int f = 0; f < shape.number_of_faces(); ++f)
    internal::write_vector(out, internal::world_cross(shape, field, f, Complex(1., 0.)), "\n");
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Reads a `.field` file as `write_field()` writes it: one vector per face, in world
/// coordinates. `Face_frames::to_complex()` of the shape's frames turns them into the
/// crosses of `Cross_field::crosses`. Trailing blank lines are ignored.
///
/// The file is refused, with a `Read_error` naming its line, when it has not one line per
/// face, when a line has not 3 fields, when a coordinate is not a finite number, or when a
/// vector is neither of unit length (within \f$ 10^{-6} \f$) nor zero.
///
/// \param in the stream to read
/// \param file_name the name of the file, for the messages
/// \param number_of_faces the number of faces of the mesh, the number of lines of the file
/// \return one vector per face
/// \throws Read_error on a file that cannot be used
inline std::vector<Eigen::Vector3d> read_field(std::istream& in, const std::string& file_name,
                                               std::size_t number_of_faces)
{
  using internal::quote;
  const std::vector<std::string> lines = internal::read_lines(in, file_name);
  if(lines.size() != number_of_faces)
    throw Read_error(file_name, 0,
                     "expected " + std::to_string(number_of_faces) + " lines (one per face), found " +
                         std::to_string(lines.size()));
  std::vector<Eigen::Vector3d> field(number_of_faces);
  std::vector<std::string> t;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t line = i + 1;
    internal::split_fields(lines[i], t);
    if(t.size() != 3)
      throw Read_error(file_name, line, std::to_string(t.size()) + " fields, expected 3 ('x y z': a vector of the cross)");
    for(int k = 0; k < 3; ++k) {
      const std::string name = std::string(1, "xyz"[k]);
      if(!internal::parse_double(t[k], field[i][k]))
        throw Read_error(file_name, line, name + " = " + quote(t[k]) + " is not a number");
      if(!std::isfinite(field[i][k])) throw Read_error(file_name, line, name + " = " + t[k] + " is not finite");
    }
    const double length = field[i].norm();
    if(length != 0. && !(std::abs(length - 1.) <= 1e-6))
      throw Read_error(file_name, line,
                       "the vector has length " + internal::format_double(length, "%.9g") +
                           ", not 1 (tolerance 1e-6) nor 0");
  }
  return field;
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Writes a cross field in the `.rawfield` format of the Directional library, so that its
/// tools open it: a first line `4 F` (the number of directions, the number of faces), then
/// one line per face with the four unit vectors of its cross, counterclockwise about the
/// face normal, as twelve numbers `x0 y0 z0 x1 y1 z1 x2 y2 z2 x3 y3 z3` in world coordinates
/// (9 significant digits).
///
/// \param out the stream to write to
/// \param shape the shape the field was designed on
/// \param field the field, with one cross per face of `shape`
inline void write_raw_field(std::ostream& out, const Cross_field_shape& shape, const Cross_field& field)
{
  out << 4 << ' ' << shape.number_of_faces() << '\n';
  const Complex turns[4] = {Complex(1., 0.), Complex(0., 1.), Complex(-1., 0.), Complex(0., -1.)};
  for(int f = 0; f < shape.number_of_faces(); ++f)
    for(int k = 0; k < 4; ++k) internal::write_vector(out, internal::world_cross(shape, field, f, turns[k]), k < 3 ? " " : "\n");
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Writes the singularities in the `.sing` format of the program (SPEC 8): one line per
/// vertex of non-zero index, in vertex order, `vertex_index index`, the index as a decimal
/// (`0.25`, `-0.5`, ...).
///
/// \param out the stream to write to
/// \param quarter_indices the index of every vertex in quarters (`Cross_field::indices`)
inline void write_singularities(std::ostream& out, const std::vector<int>& quarter_indices)
{
  for(std::size_t v = 0; v < quarter_indices.size(); ++v)
    if(quarter_indices[v] != 0) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "%zu %g\n", v, quarter_indices[v] / 4.);
      out << buf;
    }
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Reads a `.sing` file as `write_singularities()` writes it. Blank lines are ignored.
///
/// The file is refused, with a `Read_error` naming its line, when a line has not 2 fields,
/// when the vertex index is not an integer or out of range, when a vertex is listed twice,
/// or when the index is not a non-zero multiple of 1/4 (within \f$ 10^{-9} \f$).
///
/// \param in the stream to read
/// \param file_name the name of the file, for the messages
/// \param number_of_vertices the number of vertices of the mesh
/// \param mesh_name the name of the mesh, for the messages
/// \return the index of every vertex in quarters (as `Cross_field::indices`), 0 for the
///         vertices the file does not list
/// \throws Read_error on a file that cannot be used
inline std::vector<int> read_singularities(std::istream& in, const std::string& file_name,
                                           std::size_t number_of_vertices, const std::string& mesh_name)
{
  using internal::quote;
  const std::vector<std::string> lines = internal::read_lines(in, file_name);
  std::vector<int> quarters(number_of_vertices, 0);
  std::vector<std::size_t> listed_on(number_of_vertices, 0);
  std::vector<std::string> t;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    const std::size_t line = i + 1;
    internal::split_fields(lines[i], t);
    if(t.empty()) continue;
    if(t.size() != 2)
      throw Read_error(file_name, line, std::to_string(t.size()) + " fields, expected 2 ('vertex_index index')");
    const std::size_t v = internal::index_field(t[0], number_of_vertices, file_name, line, "vertex", mesh_name);
    if(listed_on[v] != 0)
      throw Read_error(file_name, line, "vertex " + t[0] + " is listed twice (first on line " +
                                            std::to_string(listed_on[v]) + ")");
    double index = 0.;
    if(!internal::parse_double(t[1], index))
      throw Read_error(file_name, line, "the index " + quote(t[1]) + " is not a number");
    if(!std::isfinite(index)) throw Read_error(file_name, line, "the index " + t[1] + " is not finite");
    const double q = std::round(4. * index);
    if(!(std::abs(4. * index - q) <= 4e-9) || std::abs(q) > 1e9)
      throw Read_error(file_name, line, "the index " + t[1] + " is not a multiple of 1/4");
    if(q == 0.) throw Read_error(file_name, line, "the index is 0: a singular vertex has a non-zero index");
    quarters[v] = static_cast<int>(q);
    listed_on[v] = line;
  }
  return quarters;
}

} // namespace IO
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
