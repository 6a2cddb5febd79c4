// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_DESIGN_CROSS_FIELDS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_DESIGN_CROSS_FIELDS_H

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/Quadratic_solver.h>
#include <CGAL/Consistent_cross_fields/consistency_term.h>
#include <CGAL/Consistent_cross_fields/singularities.h>

#include <CGAL/Real_timer.h>

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// The parameters of the design (paper eq. 7). The defaults hold for any mesh, since every
/// energy is measured on the mesh scaled to unit area and the consistency term is
/// normalized (see `Full_basis_consistency_term`).
struct Design_options
{
  /// \f$ \alpha_c \f$: weight of consistency against smoothness
  double alpha_consistency = 0.9;
  /// \f$ \alpha_l \f$: weight of alignment to the principal curvature directions
  double alpha_alignment = 0.01;
  /// m: the first m non-constant Laplace-Beltrami eigenfunctions, weighted by
  /// \f$ 1/\lambda_i \f$, are the test functions of the full basis
  int number_of_test_functions = 20;
  /// told of the progress of long stages
  std::function<void(const std::string&, double)> progress;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// What a design computed and how long each stage took.
struct Design_report
{
  Solve_report solve;
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran
  double smoothness_energy = 0.;  ///< \f$ E_s \f$ of the solution y
  double alignment_energy = 0.;   ///< \f$ E_l \f$ of y
  double consistency_energy = 0.; ///< \f$ E_c \f$ of y (0 when \f$ \alpha_c = 0 \f$)
  double unit_smoothness_energy = 0.; ///< \f$ E_s \f$ of the unit cross field
  double unit_consistency_energy = 0.; ///< \f$ E_c \f$ of the unit cross field
  int number_of_test_functions = 0;
  int singularities = 0;

  double seconds(const std::string& stage) const
  {
    for(const auto& s : stage_seconds)
      if(s.first == stage) return s.second;
    return 0.;
  }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// A designed cross field on one shape.
struct Cross_field
{
  Eigen::VectorXd power;          ///< y: the power vectors, 2 reals per face, in the face frames
  std::vector<Complex> crosses;   ///< one unit vector of the cross per face, in the face frames
  std::vector<int> indices;       ///< per vertex, in quarters
};

namespace internal {

class Stage_clock
{
public:
  explicit Stage_clock(Design_report& r) : m_report(r) { m_timer.start(); }
  void lap(const std::string& stage)
  {
    m_report.stage_seconds.emplace_back(stage, m_timer.time());
    m_timer.reset();
  }

private:
  Design_report& m_report;
  CGAL::Real_timer m_timer;
};

inline void check_alphas(const Design_options& o)
{
  if(!(o.alpha_consistency >= 0. && o.alpha_consistency <= 1.))
    throw std::invalid_argument("alpha_consistency must lie in [0, 1]");
  if(!(o.alpha_alignment >= 0. && o.alpha_alignment <= 1.))
    throw std::invalid_argument("alpha_alignment must lie in [0, 1]");
}

/// the test functions of SPEC 3: the first m non-constant eigenfunctions, weights 1/lambda
inline void test_functions(const Cross_field_shape& shape, int m, Eigen::MatrixXd& F, Eigen::VectorXd& w,
                           double& largest_eigenvalue)
{
  const int nv = shape.number_of_vertices();
  const int k = (std::min)(nv - 1, m + 8); // room for the constant functions of each component
  const Laplace_beltrami_basis& B = shape.laplace_beltrami_basis(k);
  std::vector<int> keep;
  for(int i = 0; i < B.size() && int(keep.size()) < m; ++i)
    if(B.eigenvalues()(i) > 1e-8) keep.push_back(i);
  F.resize(nv, keep.size());
  w.resize(keep.size());
  for(std::size_t j = 0; j < keep.size(); ++j) {
    F.col(j) = B.eigenfunctions().col(keep[j]);
    w(j) = 1. / B.eigenvalues()(keep[j]);
  }
  largest_eigenvalue = keep.empty() ? 0. : B.eigenvalues()(keep.back());
}

inline void finish_cross_field(const Cross_field_shape& shape, Cross_field& field)
{
  const std::vector<Complex> u = power_vectors(field.power);
  field.crosses = unit_crosses(u);
  field.indices = singularity_indices(shape.mesh(), shape.transports(), u);
}

inline Eigen::VectorXd unit_power_field(const std::vector<Complex>& crosses)
{
  Eigen::VectorXd y(2 * crosses.size());
  for(std::size_t f = 0; f < crosses.size(); ++f) {
    const Complex p = power_vector(crosses[f]);
    y(2 * f) = p.real();
    y(2 * f + 1) = p.imag();
  }
  return y;
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Designs the cross field of one shape that is smooth, aligned and consistent with a
/// self-map (paper eq. 7 with the full-basis consistency of eq. 6): assembles
/// \f$ H = (1-\alpha_l)[(1-\alpha_c) H_s + \alpha_c H_c] + \alpha_l H_l \f$, solves
/// \f$ H y = \alpha_l H_l w \f$ (or the smallest generalized eigenvector when the right-hand
/// side vanishes), then takes the unit crosses and the singularities.
///
/// With \f$ \alpha_c = 0 \f$ the self-map is not used (independent design).
/// Throws `std::invalid_argument` if an alpha lies outside [0, 1] or the map does not fit
/// the mesh, `std::runtime_error` if a solver fails.
template <class SparseSolverTraits = Default_sparse_solver_traits>
Cross_field design_symmetric_cross_field(const Cross_field_shape& shape, const Pointwise_map& self_map,
                                         const Design_options& options, Design_report& report)
{
  internal::check_alphas(options);
  const int nf = shape.number_of_faces(), nv = shape.number_of_vertices();
  const double ac = options.alpha_consistency, al = options.alpha_alignment;
  if(ac > 0. && (int(self_map.images.size()) != nv || self_map.number_of_target_vertices != nv))
    throw std::invalid_argument("the self-map must have one image per vertex of the mesh");
  report = Design_report();
  internal::Stage_clock clock(report);
  auto progress = [&](const std::string& s, double x) {
    if(options.progress) options.progress(s, x);
  };

  // H = (1-al)[(1-ac) H_s + ac H_c] + al H_l: the Hermitian part holds H_s, H_l and the
  // isotropic diagonal of H_c; the rest of H_c is applied matrix-free (never formed)
  Quadratic_problem problem;
  problem.hermitian_part = ((1. - al) * (1. - ac)) * shape.smoothness_matrix();
  problem.dof_area = shape.unknown_areas();
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(nf);
  std::unique_ptr<Full_basis_consistency_term> consistency;
  if(ac > 0.) {
    progress("test functions", 0.);
    Eigen::MatrixXd F;
    Eigen::VectorXd w;
    double strength = 0.;
    internal::test_functions(shape, options.number_of_test_functions, F, w, strength);
    report.number_of_test_functions = static_cast<int>(F.cols());
    clock.lap("test functions");
    progress("consistency", 0.);
    const Sparse_matrix C = pull_back_matrix(self_map);
    const Consistency_shape s{&shape.mesh(), &shape.frames(), &shape.interpolation(), &shape.vertex_mass(), 0};
    consistency = std::make_unique<Full_basis_consistency_term>(s, s, C, F, w, strength);
    const double gamma = (1. - al) * ac;
    Eigen::VectorXd d = Eigen::VectorXd::Zero(nf);
    consistency->add_isotropic_diagonal(gamma, d);
    diagonal += d;
    const Full_basis_consistency_term* term = consistency.get();
    problem.extra_product = [term, gamma, d](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
      term->apply(gamma, y, out);
      for(Eigen::Index f = 0; f < d.size(); ++f) {
        out(2 * f) -= d(f) * y(2 * f);
        out(2 * f + 1) -= d(f) * y(2 * f + 1);
      }
    };
    problem.extra_couplings = [term](const std::function<void(int, int)>& unite) { term->for_each_coupling(unite); };
    clock.lap("consistency");
  }
  const Alignment_term& align = shape.alignment();
  problem.rhs = Eigen::VectorXd::Zero(2 * nf);
  if(al > 0. && !align.is_zero()) {
    for(int f = 0; f < nf; ++f) diagonal(f) += al * align.hessian_diagonal(2 * f);
    problem.rhs = al * align.rhs;
  }
  for(int f = 0; f < nf; ++f) problem.hermitian_part.coeffRef(f, f) += diagonal(f);
  clock.lap("assembly");
  progress("solve", 0.);
  Cross_field field;
  field.power = solve_quadratic_power_field<SparseSolverTraits>(problem, report.solve);
  if(!report.solve.success) throw std::runtime_error(report.solve.message);
  clock.lap("solve");
  internal::finish_cross_field(shape, field);
  const Eigen::VectorXd unit = internal::unit_power_field(field.crosses);
  report.smoothness_energy = shape.smoothness_energy(field.power);
  report.unit_smoothness_energy = shape.smoothness_energy(unit);
  report.alignment_energy = align.energy(field.power);
  if(consistency) {
    report.consistency_energy = consistency->energy(field.power);
    report.unit_consistency_energy = consistency->energy(unit);
  }
  for(int i : field.indices) report.singularities += (i != 0);
  clock.lap("singularities");
  return field;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The one-call entry point on a FaceGraph: designs the symmetric cross field (see the
/// overload on `Cross_field_shape`) and writes one unit vector of the cross of every face
/// (world coordinates) into `cross_map` and the index of every vertex (a multiple of 1/4)
/// into `index_map`.
///
/// \tparam FaceVectorMap a writable property map face -> `Vector_3`
/// \tparam VertexIndexValueMap a writable property map vertex -> `double`
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{alpha_consistency} default 0.9 \cgalParamNEnd
///   \cgalParamNBegin{alpha_alignment} default 0.01 \cgalParamNEnd
///   \cgalParamNBegin{number_of_test_functions} default 20 \cgalParamNEnd
///   \cgalParamNBegin{and those of `Cross_field_shape`} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class TriangleMesh, class FaceVectorMap, class VertexIndexValueMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Design_report design_symmetric_cross_field(const TriangleMesh& tm, const Pointwise_map& self_map,
                                           FaceVectorMap cross_map, VertexIndexValueMap index_map,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace np_ = Consistent_cross_fields::internal_np;
  Design_options o;
  o.alpha_consistency = choose_parameter(get_parameter(np, np_::alpha_consistency), o.alpha_consistency);
  o.alpha_alignment = choose_parameter(get_parameter(np, np_::alpha_alignment), o.alpha_alignment);
  o.number_of_test_functions =
      choose_parameter(get_parameter(np, np_::number_of_test_functions), o.number_of_test_functions);
  const Cross_field_shape shape(tm, np);
  Design_report report;
  const Cross_field field = design_symmetric_cross_field(shape, self_map, o, report);
  typedef typename boost::property_traits<FaceVectorMap>::value_type Vector;
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for(auto f : faces(tm)) {
    const int i = static_cast<int>(get(fim, f));
    const Eigen::Vector3d d = shape.frames().to_vector(i, field.crosses[i]);
    put(cross_map, f, Vector(d.x(), d.y(), d.z()));
  }
  for(auto v : vertices(tm)) put(index_map, v, field.indices[get(vim, v)] / 4.);
  return report;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
