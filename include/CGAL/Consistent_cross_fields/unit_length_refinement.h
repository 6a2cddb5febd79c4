// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_UNIT_LENGTH_REFINEMENT_H
#define CGAL_CONSISTENT_CROSS_FIELDS_UNIT_LENGTH_REFINEMENT_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/Consistent_cross_fields/Quadratic_solver.h>
#include <CGAL/Consistent_cross_fields/consistency_term.h>

#include <CGAL/Real_timer.h>

#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES
#include <ceres/ceres.h>
#endif

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// How the unit-length variant minimizes (`Design_options::unit_length_solver`).
enum class Unit_length_solver
{
  /// L-BFGS, the faster of the two on every mesh measured (see the user manual)
  automatic,
  /// Levenberg-Marquardt on the residuals of every term, with Ceres' sparse normal Cholesky
  /// (SuiteSparse): only where every consistency term has sparse rows (the full basis);
  /// fewer iterations than L-BFGS, but each factorizes a matrix whose pattern joins every
  /// face to the faces around its image under the map
  sparse_least_squares,
  /// L-BFGS on the energy and its gradient, one product with the Hessian per evaluation
  /// (matrix-free, so any basis)
  lbfgs
};

/// \ingroup PkgConsistentCrossFieldsRef
/// What the unit-length variant did (all zero when it did not run).
struct Unit_length_report
{
  bool ran = false;              ///< true if the variant ran
  std::string method;            ///< "sparse least squares" or "L-BFGS"
  int iterations = 0;            ///< iterations of the minimizer
  int evaluations = 0;           ///< evaluations of the energy (L-BFGS) or residuals and Jacobian
  int residual_blocks = 0;       ///< residual blocks of the least-squares problem (0 for L-BFGS)
  double initial_energy = 0.;    ///< the blended energy of the normalized quadratic solution
  double final_energy = 0.;      ///< the blended energy of the result (never higher)
  double shrink_ratio = 0.;      ///< smallest over median \f$ |y_f| \f$ of the quadratic solution
  double seconds = 0.;           ///< time of the minimization
  std::string termination;       ///< Ceres' message
};

/// \ingroup PkgConsistentCrossFieldsRef
/// True if the package was built with Ceres (`CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES`, CMake
/// option `CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES`): the unit-length variant is available.
inline constexpr bool has_unit_length_variant()
{
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES
  return true;
#else
  return false;
#endif
}

namespace internal {

/// The blended energy of eq. 7 / 11, \f$ E(y) = \frac12 y^T H y - b^T y \f$, on unit power
/// vectors \f$ y_f = (\cos\varphi_f, \sin\varphi_f) \f$: one angle per face (the power angle,
/// four times the angle of the cross). Its gradient is
/// \f$ \partial E / \partial \varphi_f = (Hy - b)_f \cdot (-\sin\varphi_f, \cos\varphi_f) \f$,
/// one product with H per evaluation, so that full and reduced bases, one shape and pairs are
/// all the same problem, whatever the density of the consistency rows.
class Unit_power_energy
{
public:
  explicit Unit_power_energy(const Quadratic_problem& p) : m_p(p) {}

  int number_of_angles() const { return static_cast<int>(m_p.rhs.size() / 2); }

  double evaluate(const double* phi, double* gradient) const
  {
    const int nf = number_of_angles();
    Eigen::VectorXd y(2 * nf);
    for(int f = 0; f < nf; ++f) {
      y(2 * f) = std::cos(phi[f]);
      y(2 * f + 1) = std::sin(phi[f]);
    }
    Eigen::VectorXd Hy = apply_hermitian(m_p.hermitian_part, y);
    if(m_p.extra_product) m_p.extra_product(y, Hy);
    const double e = 0.5 * y.dot(Hy) - m_p.rhs.dot(y);
    if(gradient)
      for(int f = 0; f < nf; ++f) {
        const double gx = Hy(2 * f) - m_p.rhs(2 * f), gy = Hy(2 * f + 1) - m_p.rhs(2 * f + 1);
        gradient[f] = -gx * y(2 * f + 1) + gy * y(2 * f);
      }
    return e;
  }

private:
  const Quadratic_problem& m_p;
};

inline Eigen::VectorXd unit_power_vectors(const std::vector<double>& phi)
{
  Eigen::VectorXd y(2 * phi.size());
  for(std::size_t f = 0; f < phi.size(); ++f) {
    y(2 * f) = std::cos(phi[f]);
    y(2 * f + 1) = std::sin(phi[f]);
  }
  return y;
}

#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES

class Ceres_unit_power_energy : public ceres::FirstOrderFunction
{
public:
  Ceres_unit_power_energy(const Unit_power_energy& e, int& evaluations) : m_e(e), m_evaluations(evaluations) {}
  bool Evaluate(const double* parameters, double* cost, double* gradient) const override
  {
    ++m_evaluations;
    *cost = m_e.evaluate(parameters, gradient);
    return std::isfinite(*cost);
  }
  int NumParameters() const override { return m_e.number_of_angles(); }

private:
  const Unit_power_energy& m_e;
  int& m_evaluations;
};

/// The residuals \f$ r = W y_F - t \f$ of a block of faces F, linear in their unit power
/// vectors \f$ y_f = (\cos\varphi_f, \sin\varphi_f) \f$; one angle (a parameter block of
/// size 1) per face, analytic Jacobian \f$ \partial r / \partial \varphi_f = -\sin\varphi_f W_{:,2f} + \cos\varphi_f W_{:,2f+1} \f$.
class Unit_power_residuals : public ceres::CostFunction
{
public:
  Unit_power_residuals(const Eigen::MatrixXd& W, const Eigen::VectorXd& t) : m_W(W), m_t(t)
  {
    set_num_residuals(static_cast<int>(W.rows()));
    for(Eigen::Index j = 0; j < W.cols() / 2; ++j) mutable_parameter_block_sizes()->push_back(1);
  }

  bool Evaluate(double const* const* phi, double* residuals, double** jacobians) const override
  {
    const Eigen::Index n = m_W.rows(), k = m_W.cols() / 2;
    Eigen::Map<Eigen::VectorXd> r(residuals, n);
    r = -m_t;
    for(Eigen::Index j = 0; j < k; ++j) {
      const double c = std::cos(phi[j][0]), s = std::sin(phi[j][0]);
      r += c * m_W.col(2 * j) + s * m_W.col(2 * j + 1);
      if(jacobians && jacobians[j])
        Eigen::Map<Eigen::VectorXd>(jacobians[j], n) = -s * m_W.col(2 * j) + c * m_W.col(2 * j + 1);
    }
    return true;
  }

private:
  Eigen::MatrixXd m_W;
  Eigen::VectorXd m_t;
};

class Progress_callback : public ceres::IterationCallback
{
public:
  Progress_callback(const std::function<void(const std::string&, double)>& progress, int max_iterations)
      : m_progress(progress), m_max(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override
  {
    if(m_progress) m_progress("unit length", (std::min)(1., double(s.iteration) / (std::max)(1, m_max)));
    return ceres::SOLVER_CONTINUE;
  }

private:
  const std::function<void(const std::string&, double)>& m_progress;
  int m_max;
};

/// For unit power vectors, the blended energy is, up to a constant, a sum of squares of
/// residuals that are linear in the power vectors: every Hermitian off-diagonal entry
/// \f$ h = H_{fg} \f$ (the smoothness) gives \f$ \sqrt{|h|}\,(z_f + (h/|h|) z_g) \f$; every
/// face with \f$ b_f \neq 0 \f$ gives \f$ \sqrt{|b_f|}\,(y_f - \hat b_f) \f$, as
/// \f$ -b_f \cdot y_f = \frac{|b_f|}{2} |y_f - \hat b_f|^2 + \f$ const (a residual that vanishes
/// when the face is aligned, so that the Gauss-Newton curvature \f$ |b_f| \f$ is the true one);
/// the consistency terms give their own sparse rows. The diagonal of H adds constants
/// only. Returns the number of residual blocks.
inline int add_unit_power_residuals(const Quadratic_problem& p, const std::vector<const Consistency_term*>& terms,
                                    double gamma, std::vector<double>& phi, ceres::Problem& problem)
{
  int blocks = 0;
  const Complex_sparse_matrix& H = p.hermitian_part;
  for(int g = 0; g < H.outerSize(); ++g)
    for(Complex_sparse_matrix::InnerIterator it(H, g); it; ++it) {
      const int f = static_cast<int>(it.row());
      if(f >= g) continue; // each pair once (the upper triangle, f < g)
      const Complex h = it.value(); // H(f, g)
      const double w = std::abs(h);
      if(!(w > 0.)) continue;
      const Complex c = h / w;
      const double s = std::sqrt(w);
      // sqrt(w) (z_f + c z_g) as two reals
      Eigen::MatrixXd W(2, 4);
      W << s, 0., s * c.real(), -s * c.imag(),
           0., s, s * c.imag(), s * c.real();
      problem.AddResidualBlock(new Unit_power_residuals(W, Eigen::Vector2d::Zero()), nullptr, &phi[f], &phi[g]);
      ++blocks;
    }
  for(int f = 0; f < static_cast<int>(phi.size()); ++f) {
    const Eigen::Vector2d b = p.rhs.segment<2>(2 * f);
    const double n = b.norm();
    if(!(n > 0.)) continue;
    const double s = std::sqrt(n);
    problem.AddResidualBlock(new Unit_power_residuals(s * Eigen::Matrix2d::Identity(), b / s), nullptr, &phi[f]);
    ++blocks;
  }
  std::vector<double*> parameters;
  for(const Consistency_term* term : terms)
    term->for_each_residual_block(gamma, [&](const std::vector<int>& faces, const Eigen::MatrixXd& W) {
      parameters.clear();
      for(int f : faces) parameters.push_back(&phi[f]);
      problem.AddResidualBlock(new Unit_power_residuals(W, Eigen::VectorXd::Zero(W.rows())), nullptr, parameters);
      ++blocks;
    });
  return blocks;
}

#endif // CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES

/// The start of the unit-length minimization: the power angles of `y0`. A face where y0
/// (nearly) vanishes, below 1e-4 of the median length, has no angle of its own (rounding
/// would pick one, in its frame): it takes the direction of its smoothness neighbours
/// carried into its frame, \f$ -\sum_{g \neq f} H_{fg} z_g \f$, so that the start, like the
/// rest of the design, does not depend on the face frames (Proposition 1).
inline std::vector<double> starting_angles(const Quadratic_problem& p, const Eigen::VectorXd& y0)
{
  const int nf = static_cast<int>(y0.size() / 2);
  std::vector<Complex> z(nf);
  std::vector<double> length(nf);
  for(int f = 0; f < nf; ++f) {
    z[f] = Complex(y0(2 * f), y0(2 * f + 1));
    length[f] = std::abs(z[f]);
  }
  std::vector<double> sorted = length;
  if(nf > 0) std::nth_element(sorted.begin(), sorted.begin() + nf / 2, sorted.end());
  const double floor = nf > 0 ? 1e-4 * sorted[nf / 2] : 0.;
  std::vector<char> known(nf);
  std::vector<int> unknown;
  for(int f = 0; f < nf; ++f) {
    known[f] = length[f] > floor;
    if(!known[f]) unknown.push_back(f);
  }
  // the hermitian part is symmetric in pattern: column f lists the neighbours of f
  const Complex_sparse_matrix& H = p.hermitian_part;
  for(int sweep = 0; sweep < 1000 && !unknown.empty(); ++sweep) {
    std::vector<int> still;
    std::vector<std::pair<int, Complex> > found;
    for(int f : unknown) {
      Complex s(0., 0.);
      for(Complex_sparse_matrix::InnerIterator it(H, f); it; ++it) {
        const int g = static_cast<int>(it.row());
        if(g != f && known[g]) s -= std::conj(it.value()) * (z[g] / std::abs(z[g]));
      }
      if(std::abs(s) > 0.) found.emplace_back(f, s);
      else still.push_back(f);
    }
    if(found.empty()) break; // isolated faces: angle 0
    for(const auto& fs : found) {
      z[fs.first] = fs.second;
      known[fs.first] = 1;
    }
    unknown.swap(still);
  }
  std::vector<double> phi(nf);
  for(int f = 0; f < nf; ++f) phi[f] = std::arg(z[f]); // arg(0) = 0
  return phi;
}

/// Throws `Invalid_input` if `solver` is the sparse least squares and a term has no
/// sparse residuals (a reduced basis): the design calls it before the quadratic solve.
inline void check_unit_length_solver(const std::vector<const Consistency_term*>& terms, Unit_length_solver solver)
{
  if(solver != Unit_length_solver::sparse_least_squares) return;
  for(const Consistency_term* t : terms)
    if(!t->has_sparse_residuals())
      throw Invalid_input("the sparse least-squares unit-length solver needs consistency terms with sparse "
                          "rows (the full basis); use L-BFGS for a reduced basis");
}

inline double shrink_ratio(const Eigen::VectorXd& y)
{
  std::vector<double> length(y.size() / 2);
  for(std::size_t f = 0; f < length.size(); ++f) length[f] = std::hypot(y(2 * f), y(2 * f + 1));
  if(length.empty()) return 0.;
  std::vector<double> sorted = length;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  return median > 0. ? *std::min_element(length.begin(), length.end()) / median : 0.;
}

/// Minimizes the blended energy of `p` over unit power vectors, from the normalized
/// quadratic solution `y0` (see `starting_angles()`), and returns the unit
/// power field. `terms` are the consistency terms behind `p.extra_product`, with weight
/// `gamma` (their residuals make the sparse least-squares problem). The result's energy is
/// never higher than the start's.
inline Eigen::VectorXd unit_length_refinement(const Quadratic_problem& p,
                                              const std::vector<const Consistency_term*>& terms, double gamma,
                                              const Eigen::VectorXd& y0, Unit_length_solver solver,
                                              int max_iterations,
                                              const std::function<void(const std::string&, double)>& progress,
                                              Unit_length_report& report)
{
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES
  CGAL::Real_timer timer;
  timer.start();
  report = Unit_length_report();
  report.ran = true;
  report.shrink_ratio = shrink_ratio(y0);
  check_unit_length_solver(terms, solver);
  const bool sparse = solver == Unit_length_solver::sparse_least_squares;
  const Unit_power_energy energy(p);
  const int nf = energy.number_of_angles();
  std::vector<double> phi = starting_angles(p, y0);
  const std::vector<double> start = phi;
  report.initial_energy = energy.evaluate(phi.data(), nullptr);
  Progress_callback callback(progress, max_iterations);
  const int threads = (std::max)(1, int(std::thread::hardware_concurrency()));
  if(sparse) {
    report.method = "sparse least squares";
    ceres::Problem problem;
    report.residual_blocks = add_unit_power_residuals(p, terms, gamma, phi, problem);
    ceres::Solver::Options options;
    options.minimizer_type = ceres::TRUST_REGION;
    options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    if(ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)) {
      options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      options.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
    } else if(ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::EIGEN_SPARSE)) {
      options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
      options.sparse_linear_algebra_library_type = ceres::EIGEN_SPARSE;
    } else {
      options.linear_solver_type = ceres::CGNR;
    }
    options.max_num_iterations = max_iterations;
    options.function_tolerance = 1e-10;
    options.gradient_tolerance = 1e-10;
    options.parameter_tolerance = 1e-10;
    options.num_threads = threads;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    options.callbacks.push_back(&callback);
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.evaluations = summary.num_residual_evaluations;
    report.termination = summary.message;
  } else {
    report.method = "L-BFGS";
    ceres::GradientProblem problem(new Ceres_unit_power_energy(energy, report.evaluations));
    ceres::GradientProblemSolver::Options options;
    options.line_search_direction_type = ceres::LBFGS;
    options.max_num_iterations = max_iterations;
    options.logging_type = ceres::SILENT;
    options.minimizer_progress_to_stdout = false;
    options.function_tolerance = 1e-10;
    options.gradient_tolerance = 1e-10;
    options.parameter_tolerance = 1e-10;
    options.callbacks.push_back(&callback);
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(options, problem, phi.data(), &summary);
    report.iterations = static_cast<int>(summary.iterations.size()) - 1;
    report.termination = summary.message;
  }
  report.final_energy = energy.evaluate(phi.data(), nullptr);
  if(!(report.final_energy <= report.initial_energy)) { // never worse than the start
    phi = start;
    report.final_energy = report.initial_energy;
  }
  report.seconds = timer.time();
  return unit_power_vectors(phi);
#else
  (void)p;
  (void)terms;
  (void)gamma;
  (void)y0;
  (void)solver;
  (void)max_iterations;
  (void)progress;
  (void)report;
  throw Invalid_input("the unit-length variant needs Ceres: the package was built without it "
                      "(CMake option CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES)");
#endif
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
