// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_SINGULARITIES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_SINGULARITIES_H

#include <CGAL/Consistent_cross_fields/connection.h>

#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The power vectors of a field y (2 reals per face) as complex numbers.
///
/// \param y the power field, `Cross_field::power`
inline std::vector<Complex> power_vectors(const Eigen::VectorXd& y)
{
  std::vector<Complex> u(y.size() / 2);
  for(std::size_t f = 0; f < u.size(); ++f) u[f] = Complex(y(2 * f), y(2 * f + 1));
  return u;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Unit crosses from a power field (SPEC 4: normalize, then the 4th root): one unit
/// representative per face, in the face frame. A zero power vector gives zero.
///
/// \param u the power vectors (`power_vectors()`)
inline std::vector<Complex> unit_crosses(const std::vector<Complex>& u)
{
  std::vector<Complex> z(u.size());
  for(std::size_t f = 0; f < u.size(); ++f) {
    const Complex c = cross_from_power_vector(u[f]);
    z[f] = std::abs(c) > 0. ? c / std::abs(c) : Complex(0., 0.);
  }
  return z;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The transport \f$ r \f$ from face f to its neighbor across each of its edges, per face and
/// edge (1 on the boundary).
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param transports its connection (`Cross_field_shape::transports()`)
inline std::vector<std::array<Complex, 3> >
face_edge_transports(const Triangle_mesh_arrays& m, const std::vector<Edge_transport>& transports)
{
  std::vector<std::array<Complex, 3> > r(m.number_of_faces(), {{Complex(1.), Complex(1.), Complex(1.)}});
  for(const Edge_transport& e : transports) {
    r[e.face][e.edge_in_face] = e.rotation;
    r[e.other_face][m.neighbor_edge[e.face][e.edge_in_face]] = std::conj(e.rotation);
  }
  return r;
}

namespace internal {

/// whether `a` is not zero (`std::abs(a) > 0` for finite values, without the square root)
inline bool is_nonzero(const Complex& a) { return a.real() != 0. || a.imag() != 0.; }

/// \f$ \arg(a / b) \f$ in \f$ (-\pi, \pi] \f$ for nonzero a and b, computed as the argument
/// of \f$ a \bar b \f$ (the same angle, without the complex division; the division only
/// where that product underflows)
inline double relative_angle(const Complex& a, const Complex& b)
{
  const double x = a.real() * b.real() + a.imag() * b.imag();
  const double y = a.imag() * b.real() - a.real() * b.imag();
  return x != 0. || y != 0. ? std::atan2(y, x) : std::arg(a / b);
}

/// The fan of faces around every vertex, for `walk_vertex_fan()`: a first corner (face and
/// corner index, -1 for a vertex without faces) and the number of faces.
struct Vertex_fans
{
  std::vector<int> start_face, start_corner, size;
};

inline Vertex_fans vertex_fans(const Triangle_mesh_arrays& m)
{
  const int nv = m.number_of_vertices();
  Vertex_fans fans{std::vector<int>(nv, -1), std::vector<int>(nv, -1), std::vector<int>(nv, 0)};
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int v = m.faces[f][i];
      ++fans.size[v];
      if(fans.start_face[v] < 0) {
        fans.start_face[v] = f;
        fans.start_corner[v] = i;
      }
    }
  return fans;
}

/// Walks the faces around the interior vertex `v` counterclockwise from its first corner:
/// `corner(f, c)` at every corner of v (corner c of face f), then `step(f, e, g)` across the
/// edge e of f entering v into the next face g. Returns whether the walk went once around a
/// disk of faces (false on the boundary and at a vertex whose faces are not one fan).
template <class Corner, class Step>
bool walk_vertex_fan(const Triangle_mesh_arrays& m, const Vertex_fans& fans, int v, const Corner& corner,
                     const Step& step)
{
  if(fans.start_face[v] < 0 || m.vertex_on_boundary[v]) return false;
  int f = fans.start_face[v], c = fans.start_corner[v], steps = 0;
  do {
    corner(f, c);
    // counterclockwise, the next face is across the edge entering v
    const int e = (c + 2) % 3;
    const int g = m.neighbor[f][e];
    if(g < 0) break;
    step(f, e, g);
    const int eg = m.neighbor_edge[f][e];
    f = g;
    c = eg; // edge eg of g goes from v to the next corner: v is its first corner
    ++steps;
  } while((f != fans.start_face[v] || c != fans.start_corner[v]) && steps <= fans.size[v]);
  return f == fans.start_face[v] && c == fans.start_corner[v] && steps == fans.size[v];
}

/// the angle of corner c of face f
inline double corner_angle(const Triangle_mesh_arrays& m, int f, int c)
{
  const Eigen::Vector3d a = m.corner(f, (c + 1) % 3) - m.corner(f, c);
  const Eigen::Vector3d b = m.corner(f, (c + 2) % 3) - m.corner(f, c);
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

/// The angle defect of every vertex, \f$ 2\pi \f$ minus the sum of its corner angles in the
/// order of `walk_vertex_fan()`; NaN where the walk does not go around a disk (boundary
/// vertices, vertices without faces, faces that are not one fan).
inline std::vector<double> vertex_angle_defects(const Triangle_mesh_arrays& m, const Vertex_fans& fans)
{
  const int nv = m.number_of_vertices();
  std::vector<double> defect(nv, std::numeric_limits<double>::quiet_NaN());
  for(int v = 0; v < nv; ++v) {
    double angle_sum = 0.;
    if(walk_vertex_fan(m, fans, v, [&](int f, int c) { angle_sum += corner_angle(m, f, c); }, [](int, int, int) {}))
      defect[v] = 2. * M_PI - angle_sum;
  }
  return defect;
}

/// What the indices of many fields on one mesh share (`fan_geometry()`): the fans of faces
/// of its vertices and their angle defects.
struct Fan_geometry
{
  Vertex_fans fans;
  std::vector<double> angle_defects;
};

inline Fan_geometry fan_geometry(const Triangle_mesh_arrays& m)
{
  Fan_geometry g{vertex_fans(m), {}};
  g.angle_defects = vertex_angle_defects(m, g.fans);
  return g;
}

/// four times the index of the vertex v from the turns of the power field around it (see
/// `quarter_indices_from_turns()`): 0 on the boundary and where its faces are not a disk;
/// `angle_defects`, if given, holds the angle defects of the vertices
template <class EdgeTurn>
int quarter_index_at(const Triangle_mesh_arrays& m, const Vertex_fans& fans, int v, const EdgeTurn& turn_of,
                     const std::vector<double>* angle_defects)
{
  if(angle_defects && std::isnan((*angle_defects)[v])) return 0; // not a disk of faces
  double turn = 0., angle_sum = 0.;
  auto corner = [&](int f, int c) {
    if(!angle_defects) angle_sum += corner_angle(m, f, c);
  };
  if(!walk_vertex_fan(m, fans, v, corner, [&](int f, int e, int g) { turn += turn_of(f, e, g); })) return 0;
  const double defect = angle_defects ? (*angle_defects)[v] : 2. * M_PI - angle_sum;
  return static_cast<int>(std::lround((turn + 4. * defect) / (2. * M_PI)));
}

/// Walks the fan of faces of every interior vertex counterclockwise and returns, per vertex,
/// \f$ (\sum_j t(f_j, e_j, f_{j+1}) + 4 K_v) / 2\pi \f$ rounded, with \f$ K_v \f$ the angle
/// defect and t the turn of the power field across edge \f$ e_j \f$ of \f$ f_j \f$ (the edge
/// entering v) into the next face: four times the index of v. 0 on boundary vertices and
/// where the fan of faces is not a disk. `geometry`, if given, is `fan_geometry()` of the
/// mesh, whose fans and angle defects are then not computed again (the same numbers, bit for
/// bit: a stage that computes the indices of many fields on one mesh passes it).
template <class EdgeTurn>
std::vector<int> quarter_indices_from_turns(const Triangle_mesh_arrays& m, const EdgeTurn& turn_of,
                                            const Fan_geometry* geometry = nullptr)
{
  const int nv = m.number_of_vertices();
  const bool known = geometry != nullptr && int(geometry->angle_defects.size()) == nv;
  Vertex_fans own_fans;
  if(!known) own_fans = vertex_fans(m);
  const Vertex_fans& fans = known ? geometry->fans : own_fans;
  std::vector<int> index(nv, 0);
  for(int v = 0; v < nv; ++v) index[v] = quarter_index_at(m, fans, v, turn_of, known ? &geometry->angle_defects : nullptr);
  return index;
}

/// `quarter_indices_from_turns()` at the vertices `vertices` only, written into `index`
/// (one entry per vertex, the others left as they are): where the turns changed on the
/// faces and edges around a few vertices, the indices elsewhere are those already known.
template <class EdgeTurn>
void update_quarter_indices_from_turns(const Triangle_mesh_arrays& m, const EdgeTurn& turn_of,
                                       const std::vector<int>& vertices, const Fan_geometry& geometry,
                                       std::vector<int>& index)
{
  for(int v : vertices) index[v] = quarter_index_at(m, geometry.fans, v, turn_of, &geometry.angle_defects);
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// The index of every vertex, in quarters (index = value / 4), of the cross field with
/// power vectors `u`: 0 on boundary vertices and where the fan of faces is not a disk.
///
/// Around an interior vertex v, with its faces \f$ f_0 \dots f_{n-1} \f$ counterclockwise,
/// the field turns by \f$ \Delta_v = \sum_j \frac14 \arg(u_{j+1} / (r_{j,j+1} u_j)) \f$
/// relative to parallel transport, and \f$ \mathrm{index}(v) = (\Delta_v + K_v)/2\pi \f$
/// with \f$ K_v \f$ the angle defect. Every edge turn enters two vertices with opposite
/// signs, so on a closed mesh the indices sum to \f$ \sum K_v / 2\pi = \chi \f$ exactly
/// (Poincare-Hopf, a test of the package).
///
/// \param m the mesh (`Cross_field_shape::mesh()`)
/// \param transports its connection (`Cross_field_shape::transports()`)
/// \param u the power vectors of the field, one per face
/// \return four times the index of every vertex
inline std::vector<int> singularity_indices(const Triangle_mesh_arrays& m,
                                            const std::vector<Edge_transport>& transports,
                                            const std::vector<Complex>& u)
{
  const std::vector<std::array<Complex, 3> > r = face_edge_transports(m, transports);
  return internal::quarter_indices_from_turns(m, [&](int f, int e, int g) {
    const Complex moved = r[f][e] * u[f];
    return internal::is_nonzero(moved) && internal::is_nonzero(u[g]) ? internal::relative_angle(u[g], moved) : 0.;
  });
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
