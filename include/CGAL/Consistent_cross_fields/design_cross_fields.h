// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_DESIGN_CROSS_FIELDS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_DESIGN_CROSS_FIELDS_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Cross_field.h>
#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/Quadratic_solver.h>
#include <CGAL/Consistent_cross_fields/unit_length_refinement.h>
#include <CGAL/Consistent_cross_fields/consistency_term.h>
#include <CGAL/Consistent_cross_fields/singularities.h>
#include <CGAL/Consistent_cross_fields/singularity_simplification.h>
#include <CGAL/Consistent_cross_fields/internal/Union_find.h>

#include <CGAL/Real_timer.h>

#include <array>
#include <functional>
#include <memory>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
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
  /// \f$ 1/\lambda_i \f$, are the test functions of the full basis; in every basis the
  /// consistency strength is the eigenvalue of the m-th one
  int number_of_test_functions = 20;
  /// 0: the full (hat) basis, the sparse pull-back of pointwise maps; K > 0: the first K
  /// Laplace-Beltrami eigenfunctions of every shape, the maps reduced to \f$ B^+ C B \f$, and
  /// the first K - 1 non-constant eigenfunctions as test functions (SPEC 3)
  int basis_size = 0;
  /// the relative residual the conjugate gradients stop at (below 1e-6 no cross of the
  /// tested meshes turns by more than 0.001 degree)
  double solver_tolerance = 1e-6;
  /// the nonlinear variant (SPEC 4): after the quadratic solve, minimize the same blended
  /// energy with every \f$ |u_f| = 1 \f$ (one angle per face, with Ceres, started from the
  /// normalized quadratic solution); needs the package built with Ceres
  /// (`has_unit_length_variant()`)
  bool unit_length = false;
  /// the minimizer of the unit-length variant: L-BFGS (matrix-free, any basis) by default;
  /// sparse least squares (Levenberg-Marquardt with a sparse Cholesky) in the full basis
  /// on request
  Unit_length_solver unit_length_solver = Unit_length_solver::automatic;
  /// at most this many iterations of the unit-length minimizer
  int unit_length_iterations = 1000;
  /// the scale of the design: the target edge length h of the quad mesh the field is for,
  /// in the units of the mesh. When positive, the structure finer than h is removed after
  /// the solve (`simplify_singularities()`): opposite singularities closer than
  /// `cancellation_distance` h cancel, indices beyond a quarter split; with a pointwise
  /// self-map the cancellations are made in mirror couples. 0: the field as solved.
  double edge_length = 0.;
  /// see `Singularity_simplification_options::cancellation_distance`; 0 turns the
  /// simplification off. The default, 3, keeps the median symmetry error of the tested
  /// symmetric designs within 10% of the field as solved (2 leaves more singularities, 4
  /// costs more symmetry)
  double cancellation_distance = 3.;
  /// the threads the products of the solve may use: 1 for one, 0 (the default) for the
  /// hardware's. In the full basis the field is the same whatever the count.
  int threads = 0;
  /// told of the progress of long stages
  std::function<void(const std::string&, double)> progress;
};

/// \ingroup PkgConsistentCrossFieldsRef
/// What a design computed and how long each stage took.
struct Design_report
{
  Solve_report solve;             ///< the quadratic solve (CG iterations, residual, blocks)
  Unit_length_report unit_length; ///< the unit-length variant, if it ran
  std::vector<std::pair<std::string, double> > stage_seconds; ///< in the order they ran
  double smoothness_energy = 0.;  ///< \f$ E_s \f$ of the solution y
  double alignment_energy = 0.;   ///< \f$ E_l \f$ of y
  double consistency_energy = 0.; ///< \f$ E_c \f$ of y (0 when \f$ \alpha_c = 0 \f$)
  double unit_smoothness_energy = 0.; ///< \f$ E_s \f$ of the unit cross field
  double unit_consistency_energy = 0.; ///< \f$ E_c \f$ of the unit cross field
  int number_of_test_functions = 0; ///< test functions of the consistency terms (the largest over them)
  int singularities = 0;          ///< on all shapes
  std::vector<int> singularities_per_shape; ///< singular vertices of each shape, in the order of the shapes
  /// per shape, what the simplification at the scale of the quads did (empty when
  /// `Design_options::edge_length` is 0); its `singularities_before` are those of the solve
  std::vector<Singularity_simplification_report> simplification;

  /// the seconds of the stage named `stage` (see `stage_seconds`), 0 if it did not run
  double seconds(const std::string& stage) const
  {
    for(const auto& s : stage_seconds)
      if(s.first == stage) return s.second;
    return 0.;
  }
};

/// \ingroup PkgConsistentCrossFieldsRef
/// The design options of a chain of named parameters: the parameters `np` names
/// (`alpha_consistency`, `alpha_alignment`, `number_of_test_functions`, `basis_size`,
/// `solver_tolerance`, `unit_length`, `unit_length_solver`, `unit_length_iterations`,
/// `edge_length`, `cancellation_distance`, `number_of_threads`, `progress_callback`; see
/// \ref PkgConsistentCrossFieldsNamedParameters), the others as in `defaults`. Every function
/// that takes `Design_options` takes such a chain in its place.
template <class NamedParameters>
Design_options design_options(const NamedParameters& np, Design_options defaults = Design_options())
{
  namespace np_ = Consistent_cross_fields::internal_np;
  Design_options& o = defaults;
  internal::read_parameter(np, np_::alpha_consistency, o.alpha_consistency);
  internal::read_parameter(np, np_::alpha_alignment, o.alpha_alignment);
  internal::read_parameter(np, np_::number_of_test_functions, o.number_of_test_functions);
  internal::read_parameter(np, np_::basis_size, o.basis_size);
  internal::read_parameter(np, np_::solver_tolerance, o.solver_tolerance);
  internal::read_parameter(np, np_::unit_length, o.unit_length);
  internal::read_parameter(np, np_::unit_length_solver, o.unit_length_solver);
  internal::read_parameter(np, np_::unit_length_iterations, o.unit_length_iterations);
  internal::read_parameter(np, np_::edge_length, o.edge_length);
  internal::read_parameter(np, np_::cancellation_distance, o.cancellation_distance);
  internal::read_parameter(np, np_::number_of_threads, o.threads);
  internal::read_parameter(np, np_::progress_callback, o.progress);
  return o;
}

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
  if(o.unit_length && o.unit_length_iterations < 1)
    throw Invalid_input("unit_length_iterations must be at least 1");
  if(o.unit_length && !has_unit_length_variant())
    throw Invalid_input("the unit-length variant needs Ceres: the package was built without it "
                        "(CMake option CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES)");
  if(!(o.alpha_consistency >= 0. && o.alpha_consistency <= 1.))
    throw Invalid_input("alpha_consistency must lie in [0, 1]");
  if(!(o.alpha_alignment >= 0. && o.alpha_alignment <= 1.))
    throw Invalid_input("alpha_alignment must lie in [0, 1]");
  if(!(o.edge_length >= 0.) || !std::isfinite(o.edge_length))
    throw Invalid_input("edge_length must be 0 or a positive length");
  if(o.threads < 0) throw Invalid_input("threads must be 0 (the hardware's) or positive");
  if(!(o.cancellation_distance >= 0.) || !std::isfinite(o.cancellation_distance))
    throw Invalid_input("cancellation_distance must be non-negative");
  if(o.number_of_test_functions < 1)
    throw Invalid_input("number_of_test_functions must be at least 1 (it is " +
                        std::to_string(o.number_of_test_functions) + ")");
  if(o.basis_size < 0) throw Invalid_input("basis_size must be 0 (the full basis) or positive");
  if(!(o.solver_tolerance > 0. && o.solver_tolerance < 1.))
    throw Invalid_input("solver_tolerance must lie in (0, 1)");
}

/// The simplification at the scale of the quads (Design_options::edge_length) of the field
/// of shape k of a design: crosses, indices, period jumps and the directions of the power
/// vectors change, and so do the singularity counts of the report.
inline void simplify_at_scale(const Cross_field_shape& shape, Cross_field& field, const Design_options& o,
                              std::vector<int> symmetry, std::size_t k, Design_report& report)
{
  if(o.edge_length == 0. || o.cancellation_distance == 0.) return;
  CGAL::Real_timer t;
  t.start();
  Singularity_simplification_options so;
  so.edge_length = o.edge_length;
  so.cancellation_distance = o.cancellation_distance;
  so.vertex_symmetry = std::move(symmetry);
  Singularity_simplification_report r;
  field = simplify_singularities(shape, field, so, r);
  int count = 0;
  for(int i : field.indices) count += (i != 0);
  if(report.simplification.size() <= k) report.simplification.resize(k + 1);
  report.simplification[k] = r;
  if(k < report.singularities_per_shape.size()) {
    report.singularities += count - report.singularities_per_shape[k];
    report.singularities_per_shape[k] = count;
  }
  const std::string stage = "singularity simplification";
  bool found = false;
  for(auto& s : report.stage_seconds)
    if(s.first == stage) {
      s.second += t.time();
      found = true;
    }
  if(!found) report.stage_seconds.emplace_back(stage, t.time());
}

/// the connected components of the vertices of `m` (an isolated vertex is one)
inline int number_of_vertex_components(const Triangle_mesh_arrays& m)
{
  Union_find components(m.number_of_vertices());
  int count = m.number_of_vertices();
  for(const std::array<int, 3>& t : m.faces)
    for(int i = 0; i < 2; ++i) count -= components.join(t[i], t[i + 1]) ? 1 : 0;
  return count;
}

/// the test functions of SPEC 3: the first m non-constant eigenfunctions, weights 1/lambda
inline void test_functions(const Cross_field_shape& shape, int m, Eigen::MatrixXd& F, Eigen::VectorXd& w,
                           double& largest_eigenvalue)
{
  const int nv = shape.number_of_vertices();
  // room for the constant function of each connected component (eigenvalue 0)
  const int k = (std::min)(nv - 1, m + number_of_vertex_components(shape.mesh()));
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

namespace internal {

/// the reduced test functions of SPEC 3: the first min(k_s, k_t) - 1 non-constant
/// eigenfunctions of the source basis, as coefficient vectors, weights 1/lambda
inline void reduced_test_functions(const Laplace_beltrami_basis& source, int target_size, Eigen::MatrixXd& F,
                                   Eigen::VectorXd& w, double& largest_eigenvalue)
{
  const int m = (std::min)(source.size(), target_size) - 1;
  std::vector<int> keep;
  for(int i = 0; i < source.size() && int(keep.size()) < m; ++i)
    if(source.eigenvalues()(i) > 1e-8) keep.push_back(i);
  F = Eigen::MatrixXd::Zero(source.size(), keep.size());
  w.resize(keep.size());
  for(std::size_t j = 0; j < keep.size(); ++j) {
    F(keep[j], j) = 1.;
    w(j) = 1. / source.eigenvalues()(keep[j]);
  }
  largest_eigenvalue = keep.empty() ? 0. : source.eigenvalues()(keep.back());
}

/// One direction of consistency to build: functions on `source` go to functions on
/// `target` by the pull-back `full` (full basis) or the functional map `reduced`.
struct Consistency_request
{
  int source = 0, target = 0;        ///< indices of the shapes
  const Sparse_matrix* full = nullptr;
  const Functional_map* reduced = nullptr;
};

/// The design of eq. 7 (one shape) or eq. 11 (several) with the given consistency terms:
/// assembles \f$ H = (1-\alpha_l)[(1-\alpha_c) H_s + \alpha_c H_c] + \alpha_l H_l \f$, solves
/// \f$ H y = \alpha_l H_l w \f$ (or the smallest generalized eigenvector when the right-hand
/// side vanishes), then takes the unit crosses and the singularities of every shape.
template <class SparseSolverTraits>
std::vector<Cross_field> design(const std::vector<const Cross_field_shape*>& shapes,
                                const std::vector<Consistency_request>& requests, const Design_options& options,
                                Design_report& report)
{
  check_alphas(options);
  const double ac = options.alpha_consistency, al = options.alpha_alignment;
  report = Design_report();
  Stage_clock clock(report);
  auto progress = [&](const std::string& s, double x) {
    if(options.progress) options.progress(s, x);
  };
  const int ns = static_cast<int>(shapes.size());
  std::vector<int> face_offset(ns + 1, 0);
  for(int k = 0; k < ns; ++k) face_offset[k + 1] = face_offset[k] + shapes[k]->number_of_faces();
  const int nf = face_offset[ns];

  // H_s and H_l are block diagonal over the shapes (the Hermitian part, which the
  // preconditioner factors); H_c couples them and is applied matrix-free
  Quadratic_problem problem;
  problem.hermitian_part.resize(nf, nf);
  problem.dof_area.resize(2 * nf);
  problem.rhs = Eigen::VectorXd::Zero(2 * nf);
  {
    std::vector<Eigen::Triplet<Complex> > t;
    for(int k = 0; k < ns; ++k) {
      const Complex_sparse_matrix& S = shapes[k]->smoothness_matrix();
      for(int c = 0; c < S.outerSize(); ++c)
        for(Complex_sparse_matrix::InnerIterator it(S, c); it; ++it)
          t.emplace_back(face_offset[k] + int(it.row()), face_offset[k] + int(it.col()),
                         ((1. - al) * (1. - ac)) * it.value());
      problem.dof_area.segment(2 * face_offset[k], 2 * shapes[k]->number_of_faces()) = shapes[k]->unknown_areas();
    }
    problem.hermitian_part.setFromTriplets(t.begin(), t.end());
  }
  Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(nf);
  std::vector<std::unique_ptr<Consistency_term> > terms;
  std::vector<const Consistency_term*> raw; // the same terms, for the products and the unit-length variant
  if(ac > 0. && !requests.empty()) {
    progress("eigenbasis", 0.);
    // the full-basis test functions of every source shape (the reduced bases come with
    // their maps)
    std::vector<Eigen::MatrixXd> F(ns);
    std::vector<Eigen::VectorXd> w(ns);
    std::vector<double> strength(ns, 0.);
    for(const Consistency_request& r : requests)
      if(r.full && F[r.source].size() == 0)
        test_functions(*shapes[r.source], options.number_of_test_functions, F[r.source], w[r.source], strength[r.source]);
    clock.lap("eigenbasis");
    progress("consistency", 0.);
    for(const Consistency_request& r : requests) {
      const Cross_field_shape& s = *shapes[r.source];
      const Cross_field_shape& t = *shapes[r.target];
      const Consistency_shape cs{&s.mesh(), &s.frames(), &s.interpolation(), &s.vertex_mass(), 2 * face_offset[r.source]};
      const Consistency_shape ct{&t.mesh(), &t.frames(), &t.interpolation(), &t.vertex_mass(), 2 * face_offset[r.target]};
      if(r.full) {
        terms.push_back(std::make_unique<Full_basis_consistency_term>(cs, ct, *r.full, F[r.source], w[r.source],
                                                                      strength[r.source]));
      } else {
        Eigen::MatrixXd Fr;
        Eigen::VectorXd wr;
        double sr = 0.;
        reduced_test_functions(*r.reduced->source_basis, r.reduced->target_size(), Fr, wr, sr);
        // the strength is that of the full basis, the eigenvalue of the M-th test function
        // (M = number_of_test_functions), whatever k: alpha_c then means the same at every
        // basis size, and the reduced design tends to the full one as k grows
        if(Fr.cols() > 0) sr = 1. / wr((std::min)(int(Fr.cols()), options.number_of_test_functions) - 1);
        terms.push_back(std::make_unique<Reduced_basis_consistency_term>(
            cs, ct, r.reduced->C, r.reduced->source_basis->eigenfunctions().leftCols(r.reduced->source_size()),
            r.reduced->target_basis->eigenfunctions().leftCols(r.reduced->target_size()), Fr, wr, sr));
      }
      terms.back()->set_threads(options.threads);
      report.number_of_test_functions = (std::max)(report.number_of_test_functions, terms.back()->number_of_test_functions());
    }
    const double gamma = (1. - al) * ac;
    // The preconditioner is the factorization of the Hermitian part alone while there is a
    // smoothness term. Holding the isotropic diagonal of H_c there too would penalize the
    // smooth consistent fields, which H_c leaves free: the preconditioned spectrum would
    // reach down to 0.08 and CG take twice the iterations (camel, 50k vertices: 64 instead
    // of 28). Without smoothness (alpha_c = 1) the Hermitian part is the alignment's
    // diagonal alone, zero on umbilic faces: there that diagonal makes it definite.
    Eigen::VectorXd d = Eigen::VectorXd::Zero(nf);
    if(!((1. - al) * (1. - ac) > 0.)) {
      for(const auto& term : terms) term->add_isotropic_diagonal(gamma, d);
      diagonal += d;
    }
    for(const auto& term : terms) raw.push_back(term.get());
    problem.extra_product = [raw, gamma, d](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
      for(const Consistency_term* term : raw) term->apply(gamma, y, out);
      for(Eigen::Index f = 0; f < d.size(); ++f) {
        out(2 * f) -= d(f) * y(2 * f);
        out(2 * f + 1) -= d(f) * y(2 * f + 1);
      }
    };
    problem.extra_couplings = [raw](const std::function<void(int, int)>& unite) {
      for(const Consistency_term* term : raw) term->for_each_coupling(unite);
    };
    clock.lap("consistency");
  }
  if(al > 0.)
    for(int k = 0; k < ns; ++k) {
      const Alignment_term& align = shapes[k]->alignment();
      if(align.is_zero()) continue;
      for(int f = 0; f < shapes[k]->number_of_faces(); ++f)
        diagonal(face_offset[k] + f) += al * align.hessian_diagonal(2 * f);
      problem.rhs.segment(2 * face_offset[k], 2 * shapes[k]->number_of_faces()) = al * align.rhs;
    }
  for(int f = 0; f < nf; ++f) problem.hermitian_part.coeffRef(f, f) += diagonal(f);
  if(options.unit_length) check_unit_length_solver(raw, options.unit_length_solver); // before the solve
  clock.lap("assembly");
  progress("solve", 0.);
  Eigen::VectorXd y = solve_quadratic_power_field<SparseSolverTraits>(problem, report.solve, options.solver_tolerance);
  if(!report.solve.success) throw std::runtime_error(report.solve.message);
  clock.lap("solve");
  if(options.unit_length) {
    progress("unit length", 0.);
    y = unit_length_refinement(problem, raw, (1. - al) * ac, y, options.unit_length_solver,
                               options.unit_length_iterations, options.progress, report.unit_length);
    clock.lap("unit length");
  }

  std::vector<Cross_field> fields(ns);
  Eigen::VectorXd unit(2 * nf);
  for(int k = 0; k < ns; ++k) {
    const Cross_field_shape& s = *shapes[k];
    fields[k].power = y.segment(2 * face_offset[k], 2 * s.number_of_faces());
    finish_cross_field(s, fields[k]);
    unit.segment(2 * face_offset[k], 2 * s.number_of_faces()) = unit_power_field(fields[k].crosses);
    report.smoothness_energy += s.smoothness_energy(fields[k].power);
    report.unit_smoothness_energy += s.smoothness_energy(unit.segment(2 * face_offset[k], 2 * s.number_of_faces()));
    report.alignment_energy += s.alignment().energy(fields[k].power);
    int count = 0;
    for(int i : fields[k].indices) count += (i != 0);
    report.singularities_per_shape.push_back(count);
    report.singularities += count;
  }
  for(const auto& term : terms) {
    report.consistency_energy += term->energy(y);
    report.unit_consistency_energy += term->energy(unit);
  }
  clock.lap("singularities");
  return fields;
}

inline void check_map(const Pointwise_map& phi, const Cross_field_shape& source, const Cross_field_shape& target,
                      const char* what)
{
  check_pointwise_map(phi, source.number_of_vertices(), target.number_of_vertices(), what);
}

inline void check_functional_map(const Functional_map& fm, const Cross_field_shape& source,
                                 const Cross_field_shape& target, const char* what)
{
  if(!fm.source_basis || !fm.target_basis ||
     fm.source_basis->eigenfunctions().rows() != source.number_of_vertices() ||
     fm.target_basis->eigenfunctions().rows() != target.number_of_vertices() ||
     fm.source_size() > fm.source_basis->size() || fm.target_size() > fm.target_basis->size())
    throw Invalid_input(std::string(what) + " does not fit the meshes (vertex counts or basis sizes)");
}

inline std::shared_ptr<const Laplace_beltrami_basis> basis_of(const Cross_field_shape& s, int k)
{
  if(k < 1 || k > s.number_of_vertices() - 1)
    throw Invalid_input("the basis size must lie in [1, " + std::to_string(s.number_of_vertices() - 1) + "]");
  return std::make_shared<const Laplace_beltrami_basis>(s.laplace_beltrami_basis(k).first(k));
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// Designs the cross field of one shape that is smooth, aligned and consistent with a
/// self-map (paper eq. 7 with the consistency of eq. 6): in the full (hat) basis with the
/// sparse pull-back of `self_map` when `options.basis_size` is 0, else in the basis of the
/// first `basis_size` Laplace-Beltrami eigenfunctions with the reduced functional map
/// \f$ B^+ C B \f$. Then the unit crosses and the singularities.
///
/// With \f$ \alpha_c = 0 \f$ the self-map is not used (independent design).
/// Throws `Invalid_input` if an option is out of its range (an alpha outside [0, 1], the basis
/// size, the number of test functions or the tolerance) or if the map does not fit the mesh
/// (`check_pointwise_map()`: sizes, indices in range, barycentric weights), `std::runtime_error`
/// if a solver fails.
template <class SparseSolverTraits = Default_sparse_solver_traits>
Cross_field design_symmetric_cross_field(const Cross_field_shape& shape, const Pointwise_map& self_map,
                                         const Design_options& options, Design_report& report)
{
  internal::check_alphas(options);
  const bool use = options.alpha_consistency > 0.;
  if(use) internal::check_map(self_map, shape, shape, "the self-map");
  const Sparse_matrix C = use ? pull_back_matrix(self_map) : Sparse_matrix();
  Functional_map reduced;
  std::vector<internal::Consistency_request> requests;
  double basis_seconds = -1.;
  if(use) {
    internal::Consistency_request r;
    if(options.basis_size > 0) {
      CGAL::Real_timer t;
      t.start();
      const auto B = internal::basis_of(shape, options.basis_size);
      reduced = reduced_functional_map(C, B, B);
      basis_seconds = t.time();
      r.reduced = &reduced;
    } else {
      r.full = &C;
    }
    requests.push_back(r);
  }
  Cross_field f = internal::design<SparseSolverTraits>({&shape}, requests, options, report)[0];
  if(basis_seconds >= 0.)
    report.stage_seconds.insert(report.stage_seconds.begin(), std::make_pair(std::string("reduced basis"), basis_seconds));
  internal::simplify_at_scale(shape, f, options, use ? symmetry_vertex_map(self_map) : std::vector<int>(), 0, report);
  return f;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Designs the cross field of one shape consistent with a self-map given as a functional map
/// in a reduced basis (`fm.source_basis` and `fm.target_basis` are the shape's).
template <class SparseSolverTraits = Default_sparse_solver_traits>
Cross_field design_symmetric_cross_field(const Cross_field_shape& shape, const Functional_map& fm,
                                         const Design_options& options, Design_report& report)
{
  internal::check_alphas(options);
  std::vector<internal::Consistency_request> requests;
  if(options.alpha_consistency > 0.) {
    internal::check_functional_map(fm, shape, shape, "the functional self-map");
    internal::Consistency_request r;
    r.reduced = &fm;
    requests.push_back(r);
  }
  Cross_field f = internal::design<SparseSolverTraits>({&shape}, requests, options, report)[0];
  internal::simplify_at_scale(shape, f, options, std::vector<int>(), 0, report);
  return f;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Designs consistent cross fields on two shapes (paper eq. 11, consistency of eq. 10 in both
/// directions) from pointwise maps: `map12` sends every vertex of shape 1 into shape 2, and
/// its pull-back is \f$ C_{21} \f$; `map21` the other way, \f$ C_{12} \f$. The meshes may
/// differ in connectivity, vertex count and genus. `options.basis_size` 0 uses the full
/// basis, K the first K eigenfunctions of each shape (reduced maps \f$ B^+ C B \f$).
/// To derive a missing direction, see `inverse_pointwise_map()`.
template <class SparseSolverTraits = Default_sparse_solver_traits>
std::array<Cross_field, 2> design_consistent_cross_fields(const Cross_field_shape& shape1,
                                                          const Cross_field_shape& shape2,
                                                          const Pointwise_map& map12, const Pointwise_map& map21,
                                                          const Design_options& options, Design_report& report)
{
  internal::check_alphas(options);
  const bool use = options.alpha_consistency > 0.;
  std::vector<internal::Consistency_request> requests;
  Sparse_matrix C12, C21;
  Functional_map R12, R21;
  double basis_seconds = -1.;
  if(use) {
    internal::check_map(map12, shape1, shape2, "the map from mesh 1 to mesh 2");
    internal::check_map(map21, shape2, shape1, "the map from mesh 2 to mesh 1");
    C21 = pull_back_matrix(map12); // functions on 2 -> functions on 1
    C12 = pull_back_matrix(map21);
    internal::Consistency_request a, b;
    a.source = 0;
    a.target = 1;
    b.source = 1;
    b.target = 0;
    if(options.basis_size > 0) {
      CGAL::Real_timer t;
      t.start();
      const auto B1 = internal::basis_of(shape1, options.basis_size);
      const auto B2 = internal::basis_of(shape2, options.basis_size);
      R12 = reduced_functional_map(C12, B1, B2);
      R21 = reduced_functional_map(C21, B2, B1);
      basis_seconds = t.time();
      a.reduced = &R12;
      b.reduced = &R21;
    } else {
      a.full = &C12;
      b.full = &C21;
    }
    requests = {a, b};
  }
  std::vector<Cross_field> f = internal::design<SparseSolverTraits>({&shape1, &shape2}, requests, options, report);
  internal::simplify_at_scale(shape1, f[0], options, std::vector<int>(), 0, report);
  internal::simplify_at_scale(shape2, f[1], options, std::vector<int>(), 1, report);
  if(basis_seconds >= 0.)
    report.stage_seconds.insert(report.stage_seconds.begin(), std::make_pair(std::string("reduced basis"), basis_seconds));
  return {{f[0], f[1]}};
}

/// \ingroup PkgConsistentCrossFieldsRef
/// Designs consistent cross fields on two shapes from functional maps in reduced bases:
/// `C12` takes functions on shape 1 to shape 2, `C21` the other way (see
/// `inverse_functional_map()` for a missing direction).
template <class SparseSolverTraits = Default_sparse_solver_traits>
std::array<Cross_field, 2> design_consistent_cross_fields(const Cross_field_shape& shape1,
                                                          const Cross_field_shape& shape2, const Functional_map& C12,
                                                          const Functional_map& C21, const Design_options& options,
                                                          Design_report& report)
{
  internal::check_alphas(options);
  std::vector<internal::Consistency_request> requests;
  if(options.alpha_consistency > 0.) {
    internal::check_functional_map(C12, shape1, shape2, "the functional map from mesh 1 to mesh 2");
    internal::check_functional_map(C21, shape2, shape1, "the functional map from mesh 2 to mesh 1");
    internal::Consistency_request a, b;
    a.source = 0;
    a.target = 1;
    a.reduced = &C12;
    b.source = 1;
    b.target = 0;
    b.reduced = &C21;
    requests = {a, b};
  }
  std::vector<Cross_field> f = internal::design<SparseSolverTraits>({&shape1, &shape2}, requests, options, report);
  internal::simplify_at_scale(shape1, f[0], options, std::vector<int>(), 0, report);
  internal::simplify_at_scale(shape2, f[1], options, std::vector<int>(), 1, report);
  return {{f[0], f[1]}};
}

namespace internal {

/// Writes the field of `shape` (made from `tm` with `np`) into FaceGraph property maps: one
/// unit vector of the cross of every face, in world coordinates, and the index of every
/// vertex as a multiple of 1/4. The value types are checked at compile time.
template <class TriangleMesh, class FaceVectorMap, class VertexIndexValueMap, class NamedParameters>
void write_cross_field(const TriangleMesh& tm, const Cross_field_shape& shape, const Cross_field& field,
                       FaceVectorMap cross_map, VertexIndexValueMap index_map, const NamedParameters& np)
{
  typedef typename boost::property_traits<VertexIndexValueMap>::value_type Index_value;
  static_assert(std::is_floating_point<Index_value>::value,
                "the index map must hold a floating-point type: the indices are multiples of 1/4");
  typedef typename boost::property_traits<FaceVectorMap>::value_type Vector;
  static_assert(std::is_constructible<Vector, double, double, double>::value,
                "the cross map must hold a 3D vector type constructible from its three coordinates");
  auto fim = CGAL::get_initialized_face_index_map(tm, np);
  auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  for(auto f : faces(tm)) {
    const int i = static_cast<int>(get(fim, f));
    const Eigen::Vector3d d = shape.frames().to_vector(i, field.crosses[i]);
    put(cross_map, f, Vector(d.x(), d.y(), d.z()));
  }
  for(auto v : vertices(tm)) put(index_map, v, Index_value(field.indices[get(vim, v)]) / Index_value(4));
}

} // namespace internal

/// \ingroup PkgConsistentCrossFieldsRef
/// `design_symmetric_cross_field()` with a chain of named parameters in place of the
/// options (`design_options(np)`), e.g.
/// `parameters::alpha_consistency(0.5).edge_length(h).number_of_threads(1)`.
template <class SparseSolverTraits = Default_sparse_solver_traits, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
Cross_field design_symmetric_cross_field(const Cross_field_shape& shape, const Pointwise_map& self_map,
                                         const NamedParameters& np, Design_report& report)
{
  return design_symmetric_cross_field<SparseSolverTraits>(shape, self_map, design_options(np), report);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `design_symmetric_cross_field()` of a functional self-map with a chain of named parameters
/// in place of the options (`design_options(np)`).
template <class SparseSolverTraits = Default_sparse_solver_traits, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
Cross_field design_symmetric_cross_field(const Cross_field_shape& shape, const Functional_map& fm,
                                         const NamedParameters& np, Design_report& report)
{
  return design_symmetric_cross_field<SparseSolverTraits>(shape, fm, design_options(np), report);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `design_consistent_cross_fields()` of pointwise maps with a chain of named parameters in
/// place of the options (`design_options(np)`).
template <class SparseSolverTraits = Default_sparse_solver_traits, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
std::array<Cross_field, 2> design_consistent_cross_fields(const Cross_field_shape& shape1,
                                                          const Cross_field_shape& shape2,
                                                          const Pointwise_map& map12, const Pointwise_map& map21,
                                                          const NamedParameters& np, Design_report& report)
{
  return design_consistent_cross_fields<SparseSolverTraits>(shape1, shape2, map12, map21, design_options(np), report);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// `design_consistent_cross_fields()` of functional maps with a chain of named parameters in
/// place of the options (`design_options(np)`).
template <class SparseSolverTraits = Default_sparse_solver_traits, class NamedParameters,
          class = std::enable_if_t<is_named_parameters<NamedParameters>::value> >
std::array<Cross_field, 2> design_consistent_cross_fields(const Cross_field_shape& shape1,
                                                          const Cross_field_shape& shape2, const Functional_map& C12,
                                                          const Functional_map& C21, const NamedParameters& np,
                                                          Design_report& report)
{
  return design_consistent_cross_fields<SparseSolverTraits>(shape1, shape2, C12, C21, design_options(np), report);
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The one-call entry point on a FaceGraph: designs the symmetric cross field (see the
/// overload on `Cross_field_shape`) and writes one unit vector of the cross of every face
/// (world coordinates) into `cross_map` and the index of every vertex (a multiple of 1/4)
/// into `index_map`.
///
/// \tparam TriangleMesh a model of `FaceGraph`, a triangle mesh
/// \tparam FaceVectorMap a writable property map face -> `Vector_3`
/// \tparam VertexIndexValueMap a writable property map vertex -> a floating-point type (checked
///         at compile time: an integer map would receive the quarters rounded to 0)
/// \param tm the mesh
/// \param self_map the self-map (e.g. from `reflection_symmetry_map()`)
/// \param cross_map receives one unit vector of the cross of every face
/// \param index_map receives the index of every vertex
/// \param np the named parameters below, and those of `Cross_field_shape`
/// \return what the design computed (`Design_report`)
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{alpha_consistency}
///     \cgalParamDescription{the weight \f$ \alpha_c \f$ of consistency against smoothness}
///     \cgalParamType{`double` in [0, 1]}
///     \cgalParamDefault{0.9}
///   \cgalParamNEnd
///   \cgalParamNBegin{alpha_alignment}
///     \cgalParamDescription{the weight \f$ \alpha_l \f$ of the alignment to the principal curvature directions}
///     \cgalParamType{`double` in [0, 1]}
///     \cgalParamDefault{0.01}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_test_functions}
///     \cgalParamDescription{the number m of Laplace-Beltrami test functions of the consistency term}
///     \cgalParamType{`int`, at least 1}
///     \cgalParamDefault{20}
///   \cgalParamNEnd
///   \cgalParamNBegin{basis_size}
///     \cgalParamDescription{0 for the full basis, K for the first K Laplace-Beltrami eigenfunctions}
///     \cgalParamType{`int`}
///     \cgalParamDefault{0}
///   \cgalParamNEnd
///   \cgalParamNBegin{unit_length}
///     \cgalParamDescription{the unit-length variant (\ref ccfUnitLength); needs Ceres}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress_callback}
///     \cgalParamDescription{told of the progress of the stages, as `Design_options::progress`}
///     \cgalParamType{a callable `void(const std::string&, double)`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver_tolerance, unit_length_solver, unit_length_iterations, edge_length, cancellation_distance, number_of_threads}
///     \cgalParamDescription{the other design options (`design_options()`, \ref PkgConsistentCrossFieldsNamedParameters)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// The parameters may come in one chain, in any order, with \cgal's:
/// `parameters::vertex_point_map(vpm).alpha_consistency(0.5).number_of_threads(1)`.
template <class TriangleMesh, class FaceVectorMap, class VertexIndexValueMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!std::is_same<TriangleMesh, Cross_field_shape>::value> >
Design_report design_symmetric_cross_field(const TriangleMesh& tm, const Pointwise_map& self_map,
                                           FaceVectorMap cross_map, VertexIndexValueMap index_map,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  const Design_options o = design_options(np);
  const Cross_field_shape shape(tm, np);
  Design_report report;
  const Cross_field field = design_symmetric_cross_field(shape, self_map, o, report);
  internal::write_cross_field(tm, shape, field, cross_map, index_map, np);
  return report;
}

/// \ingroup PkgConsistentCrossFieldsRef
/// The one-call entry point for two meshes given as FaceGraphs: designs their consistent
/// cross fields (see the overload on `Cross_field_shape`s) and writes one unit vector of the
/// cross of every face (world coordinates) and the index of every vertex (a multiple of 1/4)
/// of each mesh into its property maps. The meshes may differ in connectivity, vertex count
/// and genus.
///
/// \tparam TriangleMesh1, TriangleMesh2 models of `FaceGraph`, triangle meshes
/// \tparam FaceVectorMap1, FaceVectorMap2 writable property maps face -> `Vector_3`
/// \tparam VertexIndexValueMap1, VertexIndexValueMap2 writable property maps vertex -> a
///         floating-point type (checked at compile time)
/// \param tm1, tm2 the meshes
/// \param map12 the pointwise map from `tm1` into `tm2` (one image per vertex of `tm1`)
/// \param map21 the map from `tm2` into `tm1`; if it has no images, it is derived from
///        `map12` (`inverse_pointwise_map()`)
/// \param cross_map1, index_map1 receive the crosses and indices of `tm1`
/// \param cross_map2, index_map2 receive those of `tm2`
/// \param np1 the named parameters of `tm1` (its point and index maps, those of
///        `Cross_field_shape`) and of the design (`design_options()`)
/// \param np2 the named parameters of `tm2` (those of `Cross_field_shape`)
/// \return what the design computed (`Design_report`)
/// \throws Invalid_input on a mesh or a map the design cannot use, or options out of range
template <class TriangleMesh1, class TriangleMesh2, class FaceVectorMap1, class VertexIndexValueMap1,
          class FaceVectorMap2, class VertexIndexValueMap2,
          class NamedParameters1 = CGAL::parameters::Default_named_parameters,
          class NamedParameters2 = CGAL::parameters::Default_named_parameters,
          class = std::enable_if_t<!std::is_same<TriangleMesh1, Cross_field_shape>::value> >
Design_report design_consistent_cross_fields(const TriangleMesh1& tm1, const TriangleMesh2& tm2,
                                             const Pointwise_map& map12, const Pointwise_map& map21,
                                             FaceVectorMap1 cross_map1, VertexIndexValueMap1 index_map1,
                                             FaceVectorMap2 cross_map2, VertexIndexValueMap2 index_map2,
                                             const NamedParameters1& np1 = CGAL::parameters::default_values(),
                                             const NamedParameters2& np2 = CGAL::parameters::default_values())
{
  const Design_options o = design_options(np1);
  const Cross_field_shape shape1(tm1, np1), shape2(tm2, np2);
  const Pointwise_map derived =
      map21.images.empty() ? inverse_pointwise_map(shape1.mesh(), shape2.mesh(), map12) : Pointwise_map();
  Design_report report;
  const std::array<Cross_field, 2> fields =
      design_consistent_cross_fields(shape1, shape2, map12, map21.images.empty() ? derived : map21, o, report);
  internal::write_cross_field(tm1, shape1, fields[0], cross_map1, index_map1, np1);
  internal::write_cross_field(tm2, shape2, fields[1], cross_map2, index_map2, np2);
  return report;
}

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
