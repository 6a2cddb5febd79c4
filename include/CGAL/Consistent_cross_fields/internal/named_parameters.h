// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Named parameters of the package. CGAL 5.5's list of named parameters is closed, so the
// package defines its own tags; the free functions below return
// `CGAL::Named_function_parameters` and take an optional base pack, so they chain with
// CGAL's own parameters:
//
//   namespace CCFP = CGAL::Consistent_cross_fields::parameters;
//   auto np = CCFP::alpha_consistency(0.5, CGAL::parameters::vertex_point_map(vpm));

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal_np {

enum alpha_consistency_t { alpha_consistency };
enum alpha_alignment_t { alpha_alignment };
enum number_of_test_functions_t { number_of_test_functions };
enum face_reference_direction_map_t { face_reference_direction_map };
enum face_alignment_direction_map_t { face_alignment_direction_map };
enum face_alignment_weight_map_t { face_alignment_weight_map };
enum curvature_weight_threshold_t { curvature_weight_threshold };
enum boundary_alignment_strength_t { boundary_alignment_strength };
enum progress_callback_t { progress_callback };
enum unit_length_t { unit_length };
enum basis_size_t { basis_size };

} // namespace internal_np

namespace parameters {

#define CGAL_CCF_NAMED_PARAMETER(TAG, NAME)                                                 \
  template <typename K>                                                                     \
  CGAL::Named_function_parameters<K, internal_np::TAG##_t> NAME(const K& k)                 \
  {                                                                                         \
    return CGAL::Named_function_parameters<K, internal_np::TAG##_t>(k);                     \
  }                                                                                         \
  template <typename K, typename T, typename Tag, typename Base>                            \
  CGAL::Named_function_parameters<K, internal_np::TAG##_t,                                  \
                                  CGAL::Named_function_parameters<T, Tag, Base> >           \
  NAME(const K& k, const CGAL::Named_function_parameters<T, Tag, Base>& base)               \
  {                                                                                         \
    return CGAL::Named_function_parameters<K, internal_np::TAG##_t,                         \
                                           CGAL::Named_function_parameters<T, Tag, Base> >( \
        k, base);                                                                           \
  }

/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The weight \f$ \alpha_c \in [0,1] \f$ of the consistency energy against smoothness (paper
/// eq. 7), a `double`. Default: 0.9. 0 is the independent design; see \ref ccfParameters.
CGAL_CCF_NAMED_PARAMETER(alpha_consistency, alpha_consistency)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The weight \f$ \alpha_l \in [0,1] \f$ of the alignment energy (paper eq. 7), a `double`.
/// Default: 0.01. 0 gives the smoothest (consistent) field; see \ref ccfParameters.
CGAL_CCF_NAMED_PARAMETER(alpha_alignment, alpha_alignment)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// The number m of Laplace-Beltrami eigenfunctions used as test functions of the consistency
/// (full basis) and whose m-th eigenvalue sets its strength (every basis), an `int` of at least
/// 1. Default: 20.
CGAL_CCF_NAMED_PARAMETER(number_of_test_functions, number_of_test_functions)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> `Vector_3` whose projection on the face plane is the first axis
/// of the face frame. The result does not depend on it (paper, Proposition 1).
CGAL_CCF_NAMED_PARAMETER(face_reference_direction_map, face_reference_direction_map)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> `Vector_3`: user-given alignment directions replacing the
/// principal curvature directions.
CGAL_CCF_NAMED_PARAMETER(face_alignment_direction_map, face_alignment_direction_map)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A readable map face -> number type: user-given alignment weights replacing
/// \f$ |k_1-k_2|^2 \f$ (used as given, without `curvature_weight_threshold`).
CGAL_CCF_NAMED_PARAMETER(face_alignment_weight_map, face_alignment_weight_map)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// Alignment weights \f$ |k_1-k_2|^2 \f$ below this value (measured on the mesh scaled to
/// unit area) are set to zero, a `double`. Default: 0.1 (the paper's value).
CGAL_CCF_NAMED_PARAMETER(curvature_weight_threshold, curvature_weight_threshold)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// Faces with a boundary edge are aligned to it with the weight \f$ s / A_f \f$: their
/// alignment energy is \f$ \alpha_l s |u_f - w_f|^2 / 2 \f$, against a smoothness weight of
/// about 1.7 per edge, so that the default s = 1e4 (100 at the default \f$ \alpha_l \f$)
/// makes the boundary an iso-line of the field and of the quad mesh. 0 turns it off. A
/// `double`; default: \f$ 10^4 \f$.
CGAL_CCF_NAMED_PARAMETER(boundary_alignment_strength, boundary_alignment_strength)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A callable `void(const std::string& stage, double fraction)` told of the progress of the
/// design (`design_symmetric_cross_field()` on a `FaceGraph`, as `Design_options::progress`).
CGAL_CCF_NAMED_PARAMETER(progress_callback, progress_callback)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// A `bool`: the unit-length variant (`Design_options::unit_length`, \ref ccfUnitLength).
/// Default: false. Needs the package built with Ceres.
CGAL_CCF_NAMED_PARAMETER(unit_length, unit_length)
/// \ingroup PkgConsistentCrossFieldsNamedParameters
/// An `int`: 0 for the full basis, K > 0 for the first K Laplace-Beltrami eigenfunctions
/// (`Design_options::basis_size`). Default: 0.
CGAL_CCF_NAMED_PARAMETER(basis_size, basis_size)

#undef CGAL_CCF_NAMED_PARAMETER

} // namespace parameters
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
