// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's named parameters, in one chain with CGAL's. CGAL 5.5's list of named
// parameters is closed (the member functions of `CGAL::Named_function_parameters` come from
// one list inside CGAL), so the package has its own class: `Named_parameters` derives from
// `CGAL::Named_function_parameters`, so every CGAL function and `get_parameter()` take it,
// and its member functions are CGAL's parameters and the package's, each returning a
// `Named_parameters` again. A chain therefore starts from a function of
// `CGAL::Consistent_cross_fields::parameters` and may then name any parameter in any order:
//
//   namespace CCFP = CGAL::Consistent_cross_fields::parameters;
//   auto np = CCFP::vertex_point_map(vpm).alpha_consistency(0.5).edge_length(0.02);
//
// A chain of CGAL's own parameters alone (`CGAL::parameters::vertex_point_map(vpm)`) is
// accepted as it is by every function of the package.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_NAMED_PARAMETERS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <type_traits>

// The package's parameters: X(tag, name). One list, so that the tags, the member functions
// and the free functions cannot disagree.
#define CGAL_CCF_NAMED_PARAMETERS(X)                  \
  X(alpha_consistency_t, alpha_consistency)           \
  X(alpha_alignment_t, alpha_alignment)               \
  X(number_of_test_functions_t, number_of_test_functions) \
  X(basis_size_t, basis_size)                         \
  X(solver_tolerance_t, solver_tolerance)             \
  X(unit_length_t, unit_length)                       \
  X(unit_length_solver_t, unit_length_solver)         \
  X(unit_length_iterations_t, unit_length_iterations) \
  X(edge_length_t, edge_length)                       \
  X(cancellation_distance_t, cancellation_distance)   \
  X(number_of_threads_t, number_of_threads)           \
  X(progress_callback_t, progress_callback)           \
  X(face_reference_direction_map_t, face_reference_direction_map) \
  X(face_alignment_direction_map_t, face_alignment_direction_map) \
  X(face_alignment_weight_map_t, face_alignment_weight_map) \
  X(curvature_weight_threshold_t, curvature_weight_threshold) \
  X(boundary_alignment_strength_t, boundary_alignment_strength) \
  X(stiffening_iterations_t, stiffening_iterations)   \
  X(curvature_sizing_t, curvature_sizing)             \
  X(min_size_ratio_t, min_size_ratio)                 \
  X(feature_angle_t, feature_angle)                   \
  X(relaxation_sweeps_t, relaxation_sweeps)           \
  X(repair_rounds_t, repair_rounds)                   \
  X(repair_distance_t, repair_distance)               \
  X(refinement_rounds_t, refinement_rounds)           \
  X(handle_sizing_t, handle_sizing)                   \
  X(vertex_symmetry_t, vertex_symmetry)               \
  X(mirror_side_t, mirror_side)                       \
  X(mirror_snap_distance_t, mirror_snap_distance)     \
  X(max_mirror_gap_t, max_mirror_gap)                 \
  X(max_stretch_t, max_stretch)                       \
  X(feature_alignment_t, feature_alignment)           \
  X(feature_release_vertices_t, feature_release_vertices) \
  X(feature_release_radius_t, feature_release_radius) \
  X(face_sizes_t, face_sizes)                         \
  X(untangle_t, untangle)                             \
  X(reround_cones_t, reround_cones)                   \
  X(max_rerounding_trials_t, max_rerounding_trials)   \
  X(relaxation_radius_t, relaxation_radius)           \
  X(split_high_indices_t, split_high_indices)         \
  X(simplification_rounds_t, simplification_rounds)   \
  X(focus_vertices_t, focus_vertices)                 \
  X(focus_distance_t, focus_distance)                 \
  X(merge_distance_t, merge_distance)

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal_np {

#define CGAL_CCF_TAG(TAG, NAME) enum TAG { NAME };
CGAL_CCF_NAMED_PARAMETERS(CGAL_CCF_TAG)
#undef CGAL_CCF_TAG

} // namespace internal_np

/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A chain of named parameters: a `CGAL::Named_function_parameters` (so that every \cgal
/// function and `CGAL::parameters::get_parameter()` take it) whose member functions are
/// \cgal's named parameters (`vertex_point_map()`, `geom_traits()`, `face_index_map()`, ...)
/// and the package's (`alpha_consistency()`, `edge_length()`, ...), each returning the chain
/// extended by one parameter. Chains start with a function of
/// `CGAL::Consistent_cross_fields::parameters`.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// the \cgal class this one extends
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  /// \cond SKIP_IN_MANUAL
  typedef Named_parameters<T, Tag, Base> self;

  Named_parameters(const T& v) : Cgal_parameters(v) {}
  Named_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}

#define CGAL_add_named_parameter(X, Y, Z)                                 \
  template <typename K>                                                    \
  Named_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const      \
  {                                                                        \
    return Named_parameters<K, CGAL::internal_np::X, self>(k, *this);     \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

#define CGAL_CCF_MEMBER(TAG, NAME)                                          \
  template <typename K>                                                      \
  Named_parameters<K, internal_np::TAG, self> NAME(const K& k) const         \
  {                                                                          \
    return Named_parameters<K, internal_np::TAG, self>(k, *this);           \
  }
  CGAL_CCF_NAMED_PARAMETERS(CGAL_CCF_MEMBER)
#undef CGAL_CCF_MEMBER
  /// \endcond
};

/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// Whether `T` is a chain of named parameters (\cgal's or the package's): the functions that
/// take an options structure take such a chain in its place.
template <class T>
struct is_named_parameters
{
  /// \cond SKIP_IN_MANUAL
private:
  template <class A, class B, class C>
  static std::true_type test(const CGAL::Named_function_parameters<A, B, C>*);
  static std::false_type test(...);

public:
  /// \endcond
  /// true for a `CGAL::Named_function_parameters` or a class derived from one
  static constexpr bool value = decltype(test(static_cast<const T*>(nullptr)))::value;
};

} // namespace Consistent_cross_fields

/// \cond SKIP_IN_MANUAL
// CGAL tells a chain from a mesh by matching `Named_function_parameters` exactly in one place
// (`area(face_range, tm)` against `area(tm, np)`, Polygon_mesh_processing/measure.h); the
// same for the package's chain
template <typename T, typename Tag, typename Base, typename NP>
class GetGeomTraits<Consistent_cross_fields::Named_parameters<T, Tag, Base>, NP>
{
public:
  struct type
  {};
};
/// \endcond

namespace Consistent_cross_fields {
namespace internal {

/// `value` becomes the parameter of `np` tagged `tag` if `np` names it, and stays otherwise:
/// the one line of every reader of an options structure (`design_options()`, ...)
template <class NamedParameters, class Tag, class T>
void read_parameter(const NamedParameters& np, Tag tag, T& value)
{
  value = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, tag), value);
}

} // namespace internal

namespace parameters {

/// \cond SKIP_IN_MANUAL
// \cgal's parameters, starting a chain of the package's class
#define CGAL_add_named_parameter(X, Y, Z)                            \
  template <typename K>                                               \
  Named_parameters<K, CGAL::internal_np::X> Z(const K& k)             \
  {                                                                   \
    return Named_parameters<K, CGAL::internal_np::X>(k);              \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter

// the package's: a chain of one, or the older form that extends a chain given last
#define CGAL_CCF_FREE(TAG, NAME)                                                          \
  template <typename K>                                                                    \
  Named_parameters<K, internal_np::TAG> NAME(const K& k)                                   \
  {                                                                                        \
    return Named_parameters<K, internal_np::TAG>(k);                                      \
  }                                                                                        \
  template <typename K, typename T, typename Tag, typename Base>                          \
  Named_parameters<K, internal_np::TAG, CGAL::Named_function_parameters<T, Tag, Base> >   \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& base)             \
  {                                                                                        \
    return Named_parameters<K, internal_np::TAG, CGAL::Named_function_parameters<T, Tag, Base> >(k, base); \
  }
CGAL_CCF_NAMED_PARAMETERS(CGAL_CCF_FREE)
#undef CGAL_CCF_FREE
/// \endcond

#ifdef DOXYGEN_RUNNING
// What the manual lists; the definitions are generated from CGAL_CCF_NAMED_PARAMETERS above.
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The weight \f$ \alpha_c \in [0,1] \f$ of the consistency energy against smoothness (paper
/// eq. 7), a `double`. Default: 0.9. 0 is the independent design; see \ref ccfParameters.
/// (`Design_options::alpha_consistency`)
template <class K>
Named_parameters<K, unspecified_type> alpha_consistency(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The weight \f$ \alpha_l \in [0,1] \f$ of the alignment energy (paper eq. 7), a `double`.
/// Default: 0.01. 0 gives the smoothest (consistent) field (`Design_options::alpha_alignment`).
template <class K>
Named_parameters<K, unspecified_type> alpha_alignment(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The number m of Laplace-Beltrami eigenfunctions used as test functions of the consistency
/// (full basis) and whose m-th eigenvalue sets its strength (every basis), an `int` of at least
/// 1. Default: 20 (`Design_options::number_of_test_functions`).
template <class K>
Named_parameters<K, unspecified_type> number_of_test_functions(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: 0 for the full basis, K > 0 for the first K Laplace-Beltrami eigenfunctions
/// (`Design_options::basis_size`). Default: 0.
template <class K>
Named_parameters<K, unspecified_type> basis_size(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the relative residual the conjugate gradients stop at
/// (`Design_options::solver_tolerance`). Default: 1e-6.
template <class K>
Named_parameters<K, unspecified_type> solver_tolerance(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `bool`: the unit-length variant (`Design_options::unit_length`, \ref ccfUnitLength).
/// Default: false. Needs the package built with Ceres.
template <class K>
Named_parameters<K, unspecified_type> unit_length(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `Unit_length_solver`: the minimizer of the unit-length variant
/// (`Design_options::unit_length_solver`). Default: `Unit_length_solver::automatic`.
template <class K>
Named_parameters<K, unspecified_type> unit_length_solver(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: at most this many iterations of the unit-length minimizer
/// (`Design_options::unit_length_iterations`). Default: 1000.
template <class K>
Named_parameters<K, unspecified_type> unit_length_iterations(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the target edge length of the quads, in the units of the mesh. In a design,
/// the scale at which the singularities are simplified (`Design_options::edge_length`,
/// default 0: none); in `quad_mesh()`, the size of the quads (`Quad_mesh_options::edge_length`,
/// default 0: 2% of the diagonal of the bounding box).
template <class K>
Named_parameters<K, unspecified_type> edge_length(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: opposite singularities closer than this many edge lengths cancel
/// (`Design_options::cancellation_distance`). Default: 3.
template <class K>
Named_parameters<K, unspecified_type> cancellation_distance(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: the threads the products of the solve may use, 0 for the hardware's
/// (`Design_options::threads`). Default: 0. The full-basis field is the same whatever the count.
template <class K>
Named_parameters<K, unspecified_type> number_of_threads(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A callable `void(const std::string& stage, double fraction)` told of the progress of the
/// long stages (`Design_options::progress`, `Quad_mesh_options::progress`). Default: none.
template <class K>
Named_parameters<K, unspecified_type> progress_callback(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> `Vector_3` whose projection on the face plane is the first axis
/// of the face frame (`Cross_field_shape`). The result does not depend on it (paper, Proposition 1).
template <class K>
Named_parameters<K, unspecified_type> face_reference_direction_map(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> `Vector_3`: user-given alignment directions replacing the
/// principal curvature directions (`Cross_field_shape`).
template <class K>
Named_parameters<K, unspecified_type> face_alignment_direction_map(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> number type: user-given alignment weights replacing
/// \f$ |k_1-k_2|^2 \f$, used as given (`Cross_field_shape`).
template <class K>
Named_parameters<K, unspecified_type> face_alignment_weight_map(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: alignment weights \f$ |k_1-k_2|^2 \f$ below it (on the mesh scaled to unit
/// area) are set to zero (`Cross_field_shape`). Default: 0.1 (the paper's value).
template <class K>
Named_parameters<K, unspecified_type> curvature_weight_threshold(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: faces with a boundary edge are aligned to it with the weight \f$ s / A_f \f$
/// (`Cross_field_shape`); 0 turns it off. Default: \f$ 10^4 \f$.
template <class K>
Named_parameters<K, unspecified_type> boundary_alignment_strength(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: re-solves of the parametrization with its folds stiffened
/// (`Quad_mesh_options::stiffening_iterations`). Default: 8.
template <class K>
Named_parameters<K, unspecified_type> stiffening_iterations(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: quads of edge at most this times the radius of curvature
/// (`Quad_mesh_options::curvature_sizing`). Default: 0.5 in `quad_mesh()`, 0 in
/// `integer_grid_parametrization()`; 0: one edge length everywhere.
template <class K>
Named_parameters<K, unspecified_type> curvature_sizing(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the smallest size the curvature sizing asks for, as a fraction of the edge
/// length (`Quad_mesh_options::min_size_ratio`). Default: 0.25.
template <class K>
Named_parameters<K, unspecified_type> min_size_ratio(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`, in degrees: sharp edges whose faces turn by at least this become feature
/// lines of the quads (`Quad_mesh_options::feature_angle`). Default: 80 in `quad_mesh()`, 0
/// in `integer_grid_parametrization()`; 0: none.
template <class K>
Named_parameters<K, unspecified_type> feature_angle(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: sweeps of the relaxation of the quad vertices
/// (`Quad_mesh_options::relaxation_sweeps`). Default: 20.
template <class K>
Named_parameters<K, unspecified_type> relaxation_sweeps(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: rounds of repair of the layout (`Quad_mesh_options::repair_rounds`). Default: 1.
template <class K>
Named_parameters<K, unspecified_type> repair_rounds(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: how far, in edge lengths, a repair looks for the opposite singularity
/// (`Quad_mesh_options::repair_distance`). Default: 6.
template <class K>
Named_parameters<K, unspecified_type> repair_distance(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: rounds of refinement where the quads stay poor
/// (`Quad_mesh_options::refinement_rounds`). Default: 1.
template <class K>
Named_parameters<K, unspecified_type> refinement_rounds(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `std::vector<int>`: the map of the vertices onto themselves that the field respects
/// (`symmetry_vertex_map()`), so that the repairs and the sizes of `quad_mesh()` are symmetric
/// (`Quad_mesh_options::vertex_symmetry`). Default: empty.
template <class K>
Named_parameters<K, unspecified_type> vertex_symmetry(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the quads around the handles smaller than them get this fraction of the radius
/// of the ball that holds each (`Quad_mesh_options::handle_sizing`). Default: 1/3; 0: none.
template <class K>
Named_parameters<K, unspecified_type> handle_sizing(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: the half that `mirror_symmetric_quad_mesh()` quadrangulates, +1, -1 or 0 for
/// the finer one (`Mirror_quad_mesh_options::side`). Default: 0.
template <class K>
Named_parameters<K, unspecified_type> mirror_side(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: input vertices closer to the mirror plane than this fraction of the mean edge
/// are moved onto it before the cut (`Mirror_quad_mesh_options::snap`). Default: 0.05.
template <class K>
Named_parameters<K, unspecified_type> mirror_snap_distance(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the largest distance, in edge lengths, of a mirrored quad vertex to the input
/// for which the mesh counts as symmetric (`Mirror_quad_mesh_options::max_mirror_gap`). Default: 1.
template <class K>
Named_parameters<K, unspecified_type> max_mirror_gap(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the largest stretch of a face under the map, in multiples of its median, for
/// which `transfer_quad_mesh()` counts the map as continuous (`Quad_transfer_options::max_stretch`).
/// Default: 4.
template <class K>
Named_parameters<K, unspecified_type> max_stretch(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`, in degrees: a feature line is followed by the grid where the field turns
/// from it by at most this (`Parametrization_options::feature_alignment`). Default: 20.
template <class K>
Named_parameters<K, unspecified_type> feature_alignment(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `std::vector<int>`: vertices near which the feature lines are released
/// (`Parametrization_options::feature_release_vertices`). Default: empty.
template <class K>
Named_parameters<K, unspecified_type> feature_release_vertices(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the radius, in edge lengths, of `feature_release_vertices`
/// (`Parametrization_options::feature_release_radius`). Default: 2.
template <class K>
Named_parameters<K, unspecified_type> feature_release_radius(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `std::vector<double>`: empty, or one size factor in (0, 1] per face
/// (`Parametrization_options::face_sizes`). Default: empty.
template <class K>
Named_parameters<K, unspecified_type> face_sizes(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `bool`: untangle the folds left by the rounding (`Parametrization_options::untangle`).
/// Default: true.
template <class K>
Named_parameters<K, unspecified_type> untangle(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `bool`: move the cones next to a winding defect to a neighboring grid point
/// (`Parametrization_options::reround_cones`). Default: true.
template <class K>
Named_parameters<K, unspecified_type> reround_cones(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: at most this many cone moves are tried
/// (`Parametrization_options::max_rerounding_trials`). Default: 96.
template <class K>
Named_parameters<K, unspecified_type> max_rerounding_trials(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`: the field is re-solved within this many edge lengths of a cancellation
/// (`Singularity_simplification_options::relaxation_radius`). Default: 1.
template <class K>
Named_parameters<K, unspecified_type> relaxation_radius(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `bool`: split the indices beyond a quarter into quarter singularities
/// (`Singularity_simplification_options::split_high_indices`). Default: true.
template <class K>
Named_parameters<K, unspecified_type> split_high_indices(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: at most this many rounds of pairing and re-solving
/// (`Singularity_simplification_options::rounds`). Default: 8.
template <class K>
Named_parameters<K, unspecified_type> simplification_rounds(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `std::vector<int>`: vertices where a quad layout failed
/// (`Singularity_simplification_options::focus_vertices`). Default: empty.
template <class K>
Named_parameters<K, unspecified_type> focus_vertices(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`, in edge lengths (`Singularity_simplification_options::focus_distance`). Default: 6.
template <class K>
Named_parameters<K, unspecified_type> focus_distance(const K& value);
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `double`, in edge lengths (`Singularity_simplification_options::merge_distance`). Default: 1.5.
template <class K>
Named_parameters<K, unspecified_type> merge_distance(const K& value);
#endif

/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The empty chain: every parameter at its default.
inline Named_parameters<bool, CGAL::internal_np::all_default_t> default_values()
{
  return Named_parameters<bool, CGAL::internal_np::all_default_t>(true);
}

} // namespace parameters
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
