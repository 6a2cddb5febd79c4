// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_CROSS_FIELD_SHAPE_H
#define CGAL_CONSISTENT_CROSS_FIELDS_CROSS_FIELD_SHAPE_H

#include <CGAL/Consistent_cross_fields/Laplace_beltrami_basis.h>
#include <CGAL/Consistent_cross_fields/energy_terms.h>
#include <CGAL/Consistent_cross_fields/named_parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <memory>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// Everything the design needs of one mesh, computed once: the mesh as plain arrays scaled
/// to unit area, the face frames, the connection and smoothness Hessian, the alignment term,
/// the face-to-vertex interpolation and the vertex mass; the Laplace-Beltrami eigenpairs on
/// demand. Frames, curvatures and energies are all measured on the mesh scaled to unit
/// area, so every threshold and weight means the same on every input (SPEC 2).
class Cross_field_shape
{
public:
  /// Computes everything the design needs of `tm`.
  ///
  /// \tparam TriangleMesh a model of `FaceListGraph`, triangles only
  /// \tparam NamedParameters a sequence of named parameters, \cgal's
  ///         (`CGAL::parameters`) and the package's (`CGAL::Consistent_cross_fields::parameters`)
  /// \param tm the triangle mesh; it is read once and not referenced afterwards
  /// \param np an optional sequence of named parameters among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
  ///                    as key type and a \cgal 3D point as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index in
  ///                           `[0, num_vertices(tm))`: the vertex order of every output}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
  ///                    as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{face_index_map}
  ///     \cgalParamDescription{a property map associating to each face of `tm` a unique index in
  ///                           `[0, num_faces(tm))`: the face order of every output}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor`
  ///                    as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{face_reference_direction_map}
  ///     \cgalParamDescription{per face, a direction whose projection on the face plane is the
  ///                           first axis of the face frame; the cross field does not depend on it}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor`
  ///                    as key type and a \cgal 3D vector as value type}
  ///     \cgalParamDefault{the first edge of every face}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{face_alignment_direction_map}
  ///     \cgalParamDescription{per face, the direction the field is aligned to (projected on the face
  ///                           plane); it replaces the boundary alignment too}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor`
  ///                    as key type and a \cgal 3D vector as value type}
  ///     \cgalParamDefault{the direction of the larger principal curvature}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{face_alignment_weight_map}
  ///     \cgalParamDescription{per face, the weight \f$ s_f \f$ of the alignment, used as given (no
  ///                           threshold; it replaces the boundary weights too); 0 leaves the face to
  ///                           smoothness and consistency}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor`
  ///                    as key type and a number type as value type}
  ///     \cgalParamDefault{\f$ |k_1 - k_2|^2 \f$ on the unit-area mesh, set to 0 below `curvature_weight_threshold`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{curvature_weight_threshold}
  ///     \cgalParamDescription{curvature weights \f$ |k_1 - k_2|^2 \f$ below it are set to 0, so that
  ///                           nearly umbilic regions do not pull the field}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{0.1 (the paper's value)}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{boundary_alignment_strength}
  ///     \cgalParamDescription{faces with a boundary edge are aligned to it (the longest one) with
  ///                           the weight \f$ s / A_f \f$, so that the boundary is an iso-line of the
  ///                           field and of the quad mesh; 0 turns it off}
  ///     \cgalParamType{`double`}
  ///     \cgalParamDefault{\f$ 10^4 \f$}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Invalid_input on a mesh the package cannot use: faces that are not triangles,
  /// non-manifold or inconsistently oriented edges, zero total area, two coincident vertices
  /// joined by an edge (their indices would be undefined), index maps that do not number the
  /// vertices or faces 0..n-1 (a `Surface_mesh` with removed elements not collected)
  template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Cross_field_shape(const TriangleMesh& tm,
                             const NamedParameters& np = CGAL::parameters::default_values())
      : m_mesh(internal::make_triangle_mesh_arrays(tm, np))
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    using CGAL::parameters::is_default_parameter;
    namespace np_ = Consistent_cross_fields::internal_np;
    auto fim = CGAL::get_initialized_face_index_map(tm, np);
    const int nf = m_mesh.number_of_faces();

    auto ref_map = get_parameter(np, np_::face_reference_direction_map);
    if constexpr(!is_default_parameter<NamedParameters, np_::face_reference_direction_map_t>::value) {
      std::vector<Eigen::Vector3d> ref(nf);
      for(auto f : faces(tm)) ref[get(fim, f)] = to_eigen(get(ref_map, f));
      m_frames = Face_frames(m_mesh, ref);
    } else {
      m_frames = Face_frames(m_mesh);
    }
    m_transports = power_connection(m_mesh, m_frames);
    m_smoothness = Consistent_cross_fields::smoothness_matrix(m_transports, nf);
    m_interpolation = face_to_vertex_interpolation(m_mesh, m_frames);
    m_mass = lumped_vertex_mass(m_mesh);

    const double threshold = choose_parameter(get_parameter(np, np_::curvature_weight_threshold), 0.1);
    m_curvatures = principal_curvatures(m_mesh, m_frames);
    std::vector<Complex> dirs(nf);
    std::vector<double> weights(nf);
    for(int f = 0; f < nf; ++f) {
      dirs[f] = m_curvatures[f].direction;
      const double k = m_curvatures[f].k1 - m_curvatures[f].k2;
      weights[f] = k * k < threshold ? 0. : k * k;
    }
    // boundary faces follow their boundary edge (the longest one if several)
    const double boundary_strength = choose_parameter(get_parameter(np, np_::boundary_alignment_strength), 1e4);
    if(boundary_strength > 0.)
      for(int f = 0; f < nf; ++f) {
        int best = -1;
        for(int i = 0; i < 3; ++i)
          if(m_mesh.neighbor[f][i] < 0 &&
             (best < 0 || m_mesh.edge(f, i).squaredNorm() > m_mesh.edge(f, best).squaredNorm()))
            best = i;
        if(best < 0 || !(m_frames.area(f) > 0.)) continue;
        dirs[f] = m_frames.to_complex(f, m_mesh.edge(f, best));
        weights[f] = boundary_strength / m_frames.area(f);
      }
    if constexpr(!is_default_parameter<NamedParameters, np_::face_alignment_direction_map_t>::value) {
      auto dmap = get_parameter(np, np_::face_alignment_direction_map);
      for(auto f : faces(tm)) {
        const int i = static_cast<int>(get(fim, f));
        dirs[i] = m_frames.to_complex(i, to_eigen(get(dmap, f)));
      }
    }
    if constexpr(!is_default_parameter<NamedParameters, np_::face_alignment_weight_map_t>::value) {
      auto wmap = get_parameter(np, np_::face_alignment_weight_map);
      for(auto f : faces(tm)) weights[get(fim, f)] = CGAL::to_double(get(wmap, f));
    }
    m_alignment = alignment_term(m_frames, dirs, weights);
  }

  /// The mesh as arrays of points (scaled to unit area), faces and neighbors, in the order
  /// of the input's vertex and face index maps: every vertex and face index of the package
  /// refers to this order. Pass it to `inverse_pointwise_map()`, `extract_quad_mesh()` and
  /// the discretization functions.
  const Triangle_mesh_arrays& mesh() const { return m_mesh; }
  /// the face frames in which power vectors and crosses are expressed
  const Face_frames& frames() const { return m_frames; }
  /// the connection across every interior edge (`power_connection()`)
  const std::vector<Edge_transport>& transports() const { return m_transports; }
  /// \f$ A_s \f$, the smoothness Hessian in complex form (see `smoothness_matrix()`)
  const Complex_sparse_matrix& smoothness_matrix() const { return m_smoothness; }
  /// \f$ E_s(y) \f$
  double smoothness_energy(const Eigen::VectorXd& y) const { return hermitian_energy(m_smoothness, y); }
  /// the alignment term, with the weights of the named parameters (curvature threshold,
  /// boundary alignment, user maps)
  const Alignment_term& alignment() const { return m_alignment; }
  /// the principal curvatures and directions of every face, on the unit-area mesh
  const std::vector<Face_curvature>& curvatures() const { return m_curvatures; }
  /// \f$ I_V^F \f$
  const Sparse_matrix& interpolation() const { return m_interpolation; }
  /// the lumped vertex mass (`lumped_vertex_mass()`)
  const Eigen::VectorXd& vertex_mass() const { return m_mass; }
  /// the number of faces \f$ |F| \f$ (a power field has \f$ 2|F| \f$ unknowns)
  int number_of_faces() const { return m_mesh.number_of_faces(); }
  /// the number of vertices \f$ |V| \f$
  int number_of_vertices() const { return m_mesh.number_of_vertices(); }

  /// face areas twice (one per unknown), the mass \f$ G_F \f$ of power fields
  Eigen::VectorXd unknown_areas() const
  {
    Eigen::VectorXd a(2 * number_of_faces());
    for(int f = 0; f < number_of_faces(); ++f) a(2 * f) = a(2 * f + 1) = m_frames.area(f);
    return a;
  }

  /// The first k Laplace-Beltrami eigenpairs, computed at the first call that asks for at
  /// least k of them.
  const Laplace_beltrami_basis& laplace_beltrami_basis(int k) const
  {
    if(!m_basis || m_basis->size() < k) m_basis = std::make_shared<Laplace_beltrami_basis>(m_mesh, k);
    return *m_basis;
  }

private:
  template <class V>
  static Eigen::Vector3d to_eigen(const V& v)
  {
    return Eigen::Vector3d(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
  }

  Triangle_mesh_arrays m_mesh;
  Face_frames m_frames;
  std::vector<Edge_transport> m_transports;
  Complex_sparse_matrix m_smoothness;
  Alignment_term m_alignment;
  std::vector<Face_curvature> m_curvatures;
  Sparse_matrix m_interpolation;
  Eigen::VectorXd m_mass;
  mutable std::shared_ptr<Laplace_beltrami_basis> m_basis;
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
