// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_IO_MAP_FILES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_IO_MAP_FILES_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/IO/Read_error.h>
#include <CGAL/Consistent_cross_fields/IO/internal/text_fields.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <istream>
#include <iterator>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace IO {

namespace internal {

/// the faces of `tm` as triples of vertex indices (its vertex index map), in the order of
/// its face index map
template <typename TriangleMesh>
std::vector<std::array<std::size_t, 3> > face_triples(const TriangleMesh& tm)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto fim = CGAL::get_initialized_face_index_map(tm);
  std::vector<std::array<std::size_t, 3> > faces(num_faces(tm));
  for(auto f : CGAL::faces(tm)) {
    std::array<std::size_t, 3>& t = faces[std::size_t(get(fim, f))];
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      if(k == 3) throw Invalid_input("the target mesh has a face that is not a triangle");
      t[k++] = std::size_t(get(vim, v));
    }
    if(k != 3) throw Invalid_input("the target mesh has a face that is not a triangle");
  }
  return faces;
}

// one line of exactly n finite numbers (the functional map format)
inline void read_numbers(std::istream& in, int n, std::size_t& line, double* x, const std::string& file_name)
{
  std::string s;
  ++line;
  if(!std::getline(in, s))
    throw Read_error(file_name, line, "unexpected end of file (" + std::to_string(n) + " numbers expected)");
  std::istringstream is(s);
  for(int j = 0; j < n; ++j)
    if(!(is >> x[j]) || !std::isfinite(x[j]))
      throw Read_error(file_name, line, std::to_string(n) + " finite numbers expected");
  std::string rest;
  if(is >> rest) throw Read_error(file_name, line, "more than " + std::to_string(n) + " numbers");
}

inline void write_basis(std::ostream& out, const Laplace_beltrami_basis& b)
{
  for(int j = 0; j < b.size(); ++j) out << (j ? " " : "") << b.eigenvalues()(j);
  out << '\n';
  const Eigen::MatrixXd& B = b.eigenfunctions();
  for(Eigen::Index v = 0; v < B.rows(); ++v) {
    for(Eigen::Index j = 0; j < B.cols(); ++j) out << (j ? " " : "") << B(v, j);
    out << '\n';
  }
}

inline std::shared_ptr<const Laplace_beltrami_basis> read_basis(std::istream& in, int nv, int k,
                                                                 const Eigen::VectorXd& mass, std::size_t& line,
                                                                 const std::string& file_name)
{
  Eigen::VectorXd values(k);
  Eigen::MatrixXd B(nv, k);
  read_numbers(in, k, line, values.data(), file_name);
  std::vector<double> row(k);
  for(int v = 0; v < nv; ++v) {
    read_numbers(in, k, line, row.data(), file_name);
    for(int j = 0; j < k; ++j) B(v, j) = row[j];
  }
  // the basis must be orthonormal for the mass of the mesh it is read with
  const Eigen::MatrixXd G = B.transpose() * mass.asDiagonal() * B;
  const double dev = (G - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff();
  if(!(dev < 1e-3))
    throw Read_error(file_name, line, "the basis is not orthonormal for the mass of this mesh (deviation " +
                                          std::to_string(dev) + "): it belongs to another mesh");
  return std::make_shared<const Laplace_beltrami_basis>(values, B, mass);
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsIO
/// Reads a pointwise map file (the `MAP` of the program, SPEC 8): one line per source
/// vertex, in order, either `t` (the image is target vertex `t`) or `t b0 b1 b2` (the image
/// lies in target face `t`, with the barycentric weights of the face's three vertices in
/// the order the face lists them). Indices are 0-based. Trailing blank lines are ignored,
/// and so is a carriage return at the end of a line.
///
/// The file is refused, with a `Read_error` naming its line, when it has not one line per
/// source vertex, when a line has neither 1 nor 4 fields, when an index is not an integer or
/// out of the range of the target's vertices or faces, when a weight is not a number, NaN,
/// infinite or negative (below \f$ -10^{-6} \f$), or when the weights do not sum to 1 within
/// \f$ 10^{-6} \f$.
///
/// \tparam PolygonRange a random access range of the target's faces, each a range of three
///         vertex indices (as the polygon soups of `CGAL::IO::read_polygon_soup()`)
///
/// \param in the stream to read
/// \param file_name the name of the file, for the messages
/// \param number_of_source_vertices the number of lines the file must have
/// \param number_of_target_vertices the number of vertices of the target mesh
/// \param target_faces the faces of the target mesh, which face lines refer to
/// \param source_mesh_name, target_mesh_name the names of the two meshes, for the messages
/// \return the map, its images in the target's vertex indices
/// \throws Read_error on a line that cannot be used, or on a wrong number of lines
template <typename PolygonRange>
Pointwise_map read_pointwise_map(std::istream& in, const std::string& file_name,
                                 std::size_t number_of_source_vertices, std::size_t number_of_target_vertices,
                                 const PolygonRange& target_faces, const std::string& source_mesh_name,
                                 const std::string& target_mesh_name)
{
  using internal::quote;
  const std::vector<std::string> lines = internal::read_lines(in, file_name);
  const std::size_t nv = number_of_target_vertices;
  const std::size_t nf = static_cast<std::size_t>(std::distance(std::begin(target_faces), std::end(target_faces)));
  if(lines.size() != number_of_source_vertices)
    throw Read_error(file_name, 0,
                     "expected " + std::to_string(number_of_source_vertices) + " lines (one per vertex of " +
                         quote(source_mesh_name) + "), found " + std::to_string(lines.size()));
  Pointwise_map phi;
  phi.number_of_target_vertices = static_cast<int>(nv);
  phi.images.resize(number_of_source_vertices);
  std::vector<std::string> t;
  for(std::size_t i = 0; i < number_of_source_vertices; ++i) {
    const std::size_t line = i + 1;
    internal::split_fields(lines[i], t);
    if(t.size() != 1 && t.size() != 4)
      throw Read_error(file_name, line,
                       std::to_string(t.size()) + " fields, expected 1 ('t': a vertex) or 4 "
                                                  "('t b0 b1 b2': a face and barycentric weights)");
    if(t.size() == 1) {
      const std::size_t v = internal::index_field(t[0], nv, file_name, line, "vertex", target_mesh_name);
      phi.images[i] = Surface_point::at_vertex(static_cast<int>(v));
      continue;
    }
    const std::size_t f = internal::index_field(t[0], nf, file_name, line, "face", target_mesh_name);
    const auto& face = *(std::begin(target_faces) + f);
    CGAL_precondition_msg(std::distance(std::begin(face), std::end(face)) == 3, "the target faces must be triangles");
    auto corner = std::begin(face);
    Surface_point p;
    double sum = 0.;
    for(int k = 0; k < 3; ++k, ++corner) {
      const std::string bk = "weight b" + std::to_string(k);
      double b = 0.;
      if(!internal::parse_double(t[k + 1], b)) throw Read_error(file_name, line, bk + " = " + quote(t[k + 1]) + " is not a number");
      if(std::isnan(b)) throw Read_error(file_name, line, bk + " is NaN");
      if(!std::isfinite(b)) throw Read_error(file_name, line, bk + " is not finite");
      if(b < -1e-6) throw Read_error(file_name, line, bk + " = " + t[k + 1] + " is negative");
      p.vertices[k] = static_cast<int>(*corner);
      p.weights[k] = b;
      sum += b;
    }
    if(!(std::abs(sum - 1.) <= 1e-6))
      throw Read_error(file_name, line,
                       "the weights sum to " + internal::format_double(sum, "%.9g") + ", not 1 (tolerance 1e-6)");
    phi.images[i] = p;
  }
  return phi;
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Reads a pointwise map file (see the overload above) from `source` into `target`, two
/// triangle meshes whose vertices and faces are numbered by their vertex and face index maps
/// (for a `CGAL::Surface_mesh` read from a file, the order of the file).
///
/// \tparam SourceMesh, TargetMesh models of `FaceListGraph`
/// \throws Read_error as the overload above
template <typename SourceMesh, typename TargetMesh>
Pointwise_map read_pointwise_map(std::istream& in, const std::string& file_name, const SourceMesh& source,
                                 const TargetMesh& target, const std::string& source_mesh_name,
                                 const std::string& target_mesh_name)
{
  return read_pointwise_map(in, file_name, std::size_t(num_vertices(source)), std::size_t(num_vertices(target)),
                            internal::face_triples(target), source_mesh_name, target_mesh_name);
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Writes `phi` in the format `read_pointwise_map()` reads: `t` for an image at a target
/// vertex (three equal vertices, or a weight of exactly 1), otherwise the target face that
/// has the image's three vertices and their weights in the order of that face (17
/// significant digits).
///
/// \tparam PolygonRange a random access range of the target's faces, each a range of three
///         vertex indices
/// \param out the stream to write to
/// \param phi the map
/// \param target_faces the faces of the target mesh
/// \throws Invalid_input when the three vertices of an image are not those of a face
template <typename PolygonRange>
void write_pointwise_map(std::ostream& out, const Pointwise_map& phi, const PolygonRange& target_faces)
{
  std::map<std::array<int, 3>, std::size_t> face_of;
  std::size_t f = 0;
  for(const auto& face : target_faces) {
    std::array<int, 3> key = {{0, 0, 0}};
    int k = 0;
    for(auto v : face)
      if(k < 3) key[k++] = static_cast<int>(v);
    std::sort(key.begin(), key.end());
    face_of.emplace(key, f++);
  }
  const std::ios_base::fmtflags flags = out.flags();
  const std::streamsize precision = out.precision(17);
  for(std::size_t i = 0; i < phi.images.size(); ++i) {
    const Surface_point& p = phi.images[i];
    int at_vertex = -1;
    if(p.vertices[0] == p.vertices[1] && p.vertices[1] == p.vertices[2]) at_vertex = p.vertices[0];
    for(int k = 0; k < 3; ++k)
      if(p.weights[k] == 1.) at_vertex = p.vertices[k];
    if(at_vertex >= 0) {
      out << at_vertex << '\n';
      continue;
    }
    std::array<int, 3> key = p.vertices;
    std::sort(key.begin(), key.end());
    const auto it = face_of.find(key);
    if(it == face_of.end())
      throw Invalid_input("the image of source vertex " + std::to_string(i) +
                          " lies on three vertices that are not a face of the target");
    out << it->second;
    for(auto v : *(std::begin(target_faces) + it->second))
      for(int k = 0; k < 3; ++k)
        if(p.vertices[k] == static_cast<int>(v)) {
          out << ' ' << p.weights[k];
          break;
        }
    out << '\n';
  }
  out.precision(precision);
  out.flags(flags);
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Writes a functional map with the bases it refers to, as text:
///
///     functional_map <|V_s|> <k_s> <|V_t|> <k_t>
///     k_t lines of k_s numbers: the rows of C
///     1 line of k_s numbers: the source eigenvalues
///     |V_s| lines of k_s numbers: the source eigenfunctions, one vertex per line
///     1 line of k_t numbers: the target eigenvalues
///     |V_t| lines of k_t numbers: the target eigenfunctions, one vertex per line
///
/// Vertices are in the order of the mesh files; the eigenfunctions are orthonormal for the
/// lumped mass of the meshes scaled to unit area (`lumped_vertex_mass()`), which is how
/// `read_functional_map()` checks that a basis belongs to a mesh. C maps source
/// coefficients to target coefficients (the pull-back through a map from the target to
/// the source: a file for `--map12` holds \f$ C_{21} \f$, source \f$ M_2 \f$, target \f$ M_1 \f$).
///
/// \param out the stream to write to (17 significant digits)
/// \param fm the functional map; its bases are written up to its sizes \f$ k_s, k_t \f$
inline void write_functional_map(std::ostream& out, const Functional_map& fm)
{
  const Laplace_beltrami_basis& bs = *fm.source_basis;
  const Laplace_beltrami_basis& bt = *fm.target_basis;
  out << std::setprecision(17);
  out << "functional_map " << bs.eigenfunctions().rows() << ' ' << fm.source_size() << ' '
      << bt.eigenfunctions().rows() << ' ' << fm.target_size() << '\n';
  for(int i = 0; i < fm.target_size(); ++i) {
    for(int j = 0; j < fm.source_size(); ++j) out << (j ? " " : "") << fm.C(i, j);
    out << '\n';
  }
  internal::write_basis(out, bs.first(fm.source_size()));
  internal::write_basis(out, bt.first(fm.target_size()));
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Reads what `write_functional_map()` writes, for a source mesh and a target mesh of the
/// given lumped masses. The file is refused, with a `Read_error` naming its line, when it is
/// malformed (a missing, short or long line, a number that is not finite), when its vertex
/// counts do not match the meshes, or when a basis is not orthonormal for its mesh.
///
/// \param in the stream to read
/// \param file_name the name of the file, for the messages
/// \param source_mass the lumped vertex mass of the source mesh (`Cross_field_shape::vertex_mass()`)
/// \param target_mass the lumped vertex mass of the target mesh
/// \return the map and its two bases
/// \throws Read_error on a file that cannot be used
inline Functional_map read_functional_map(std::istream& in, const std::string& file_name,
                                          const Eigen::VectorXd& source_mass, const Eigen::VectorXd& target_mass)
{
  std::string s;
  std::size_t line = 1;
  if(!std::getline(in, s)) throw Read_error(file_name, 1, "empty file");
  std::istringstream is(s);
  std::string word;
  long long nvs = 0, ks = 0, nvt = 0, kt = 0;
  if(!(is >> word >> nvs >> ks >> nvt >> kt) || word != "functional_map")
    throw Read_error(file_name, 1,
                     "'functional_map <source vertices> <source basis size> <target vertices> <target basis size>' "
                     "expected");
  if(nvs != source_mass.size() || nvt != target_mass.size())
    throw Read_error(file_name, 1,
                     "the map is between meshes of " + std::to_string(nvs) + " and " + std::to_string(nvt) +
                         " vertices, the meshes have " + std::to_string(source_mass.size()) + " and " +
                         std::to_string(target_mass.size()));
  if(ks < 1 || kt < 1 || ks >= nvs || kt >= nvt)
    throw Read_error(file_name, 1, "basis sizes must lie in [1, vertices - 1]");
  Functional_map fm;
  fm.C.resize(kt, ks);
  std::vector<double> row(ks);
  for(int i = 0; i < kt; ++i) {
    internal::read_numbers(in, int(ks), line, row.data(), file_name);
    for(int j = 0; j < ks; ++j) fm.C(i, j) = row[j];
  }
  fm.source_basis = internal::read_basis(in, int(nvs), int(ks), source_mass, line, file_name);
  fm.target_basis = internal::read_basis(in, int(nvt), int(kt), target_mass, line, file_name);
  return fm;
}

/// \ingroup PkgConsistentCrossFieldsIO
/// Whether the text in `in` is a functional map file (its first word is `functional_map`)
/// rather than a pointwise map file. Reads the first word only; the caller rewinds or
/// reopens the stream to read the map.
inline bool is_functional_map_file(std::istream& in)
{
  std::string word;
  in >> word;
  return word == "functional_map";
}

} // namespace IO
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
