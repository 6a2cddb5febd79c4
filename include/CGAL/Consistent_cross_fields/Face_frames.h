// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_FACE_FRAMES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_FACE_FRAMES_H

#include <CGAL/Consistent_cross_fields/Triangle_mesh_arrays.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// A tangent vector of a face, as a complex number in the face frame.
typedef std::complex<double> Complex;

/// \ingroup PkgConsistentCrossFieldsRef
/// Per-face orthonormal tangent frames \f$ (b_f, n_f \times b_f) \f$, unit normals and
/// areas of a triangle mesh given as `Triangle_mesh_arrays` (unit total area).
///
/// The frames are arbitrary (SPEC 2): by default \f$ b_f \f$ is the first edge of the face,
/// or the projection of a user-given reference direction. Every quantity of the package
/// that compares two faces goes through the connection (`connection.h`), so no result
/// depends on this choice (paper, Proposition 1; tested).
///
/// Degenerate faces (zero area) get the normal of their corners' vertex normals, so that
/// every face has a valid frame.
class Face_frames
{
public:
  Face_frames() = default;

  /// Frames from the first edge of every face of `m` (`Cross_field_shape::mesh()`).
  explicit Face_frames(const Triangle_mesh_arrays& m)
  {
    std::vector<Eigen::Vector3d> none;
    build(m, none);
  }

  /// Frames from per-face reference directions (projected on the face plane; a direction
  /// parallel to the normal falls back to the first edge).
  /// \param m the mesh (`Cross_field_shape::mesh()`)
  /// \param reference_directions one world direction per face
  Face_frames(const Triangle_mesh_arrays& m,
              const std::vector<Eigen::Vector3d>& reference_directions)
  {
    build(m, reference_directions);
  }

  /// the number of faces
  int number_of_faces() const { return static_cast<int>(m_area.size()); }
  /// area of the face, on the mesh scaled to unit total area
  double area(int f) const { return m_area[f]; }
  /// the unit normal \f$ n_f \f$ of face `f`
  const Eigen::Vector3d& normal(int f) const { return m_normal[f]; }
  /// the first axis \f$ b_f \f$ of the frame of `f` (unit, tangent): the real axis of its complex numbers
  const Eigen::Vector3d& first_axis(int f) const { return m_b[f]; }
  /// the second axis \f$ n_f \times b_f \f$ of the frame of `f`: the imaginary axis
  const Eigen::Vector3d& second_axis(int f) const { return m_t[f]; }
  /// the areas of all faces, in face order (unit total area)
  const std::vector<double>& areas() const { return m_area; }

  /// tangent part of `v` in the frame of `f`
  Complex to_complex(int f, const Eigen::Vector3d& v) const
  {
    return Complex(v.dot(m_b[f]), v.dot(m_t[f]));
  }
  /// the tangent vector of `f` represented by `z`
  Eigen::Vector3d to_vector(int f, const Complex& z) const
  {
    return z.real() * m_b[f] + z.imag() * m_t[f];
  }

private:
  void build(const Triangle_mesh_arrays& m, const std::vector<Eigen::Vector3d>& ref)
  {
    const int nf = m.number_of_faces();
    m_area.resize(nf);
    m_normal.resize(nf);
    m_b.resize(nf);
    m_t.resize(nf);
    std::vector<Eigen::Vector3d> cross(nf);
    std::vector<Eigen::Vector3d> vertex_normal(m.number_of_vertices(), Eigen::Vector3d::Zero());
    for(int f = 0; f < nf; ++f) {
      cross[f] = m.edge(f, 0).cross(-m.edge(f, 2));
      m_area[f] = 0.5 * cross[f].norm();
      for(int i = 0; i < 3; ++i) vertex_normal[m.faces[f][i]] += cross[f];
    }
    // a face is degenerate when its area is negligible against its squared longest edge
    for(int f = 0; f < nf; ++f) {
      double longest = 0.;
      for(int i = 0; i < 3; ++i) longest = (std::max)(longest, m.edge(f, i).squaredNorm());
      Eigen::Vector3d n = cross[f];
      if(!(n.norm() > 1e-12 * longest)) {
        n = Eigen::Vector3d::Zero();
        for(int i = 0; i < 3; ++i) n += vertex_normal[m.faces[f][i]].normalized();
      }
      if(!(n.norm() > 0.)) n = Eigen::Vector3d::UnitZ();
      m_normal[f] = n.normalized();
      Eigen::Vector3d b = Eigen::Vector3d::Zero();
      if(!ref.empty()) b = tangent_part(f, ref[f]);
      for(int i = 0; i < 3 && !(b.norm() > 1e-12); ++i) b = tangent_part(f, m.edge(f, i));
      if(!(b.norm() > 1e-12)) b = m_normal[f].unitOrthogonal();
      m_b[f] = b.normalized();
      m_t[f] = m_normal[f].cross(m_b[f]);
    }
  }

  Eigen::Vector3d tangent_part(int f, const Eigen::Vector3d& v) const
  {
    return v - v.dot(m_normal[f]) * m_normal[f];
  }

  std::vector<double> m_area;
  std::vector<Eigen::Vector3d> m_normal, m_b, m_t;
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
