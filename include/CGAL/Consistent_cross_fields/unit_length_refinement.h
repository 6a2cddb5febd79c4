// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_UNIT_LENGTH_REFINEMENT_H
#define CGAL_CONSISTENT_CROSS_FIELDS_UNIT_LENGTH_REFINEMENT_H

#include <CGAL/Consistent_cross_fields/Quadratic_solver.h>

#include <CGAL/Real_timer.h>

#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#endif

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What the unit-length refinement did (all zero when it did not run).
struct Unit_length_report
{
  bool ran = false;
  int iterations = 0;            ///< L-BFGS iterations
  int evaluations = 0;           ///< energy and gradient evaluations (one product with H each)
  double initial_energy = 0.;    ///< E of the normalized quadratic solution
  double final_energy = 0.;      ///< E of the result (never higher)
  double seconds = 0.;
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
#endif

/// Minimizes the blended energy over unit power vectors, from the normalized quadratic
/// solution `y0` (faces where y0 vanishes start at angle 0). Returns the unit power field.
inline Eigen::VectorXd unit_length_refinement(const Quadratic_problem& p, const Eigen::VectorXd& y0,
                                              int max_iterations, Unit_length_report& report)
{
#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES
  CGAL::Real_timer timer;
  timer.start();
  report = Unit_length_report();
  report.ran = true;
  const Unit_power_energy energy(p);
  const int nf = energy.number_of_angles();
  std::vector<double> phi(nf);
  for(int f = 0; f < nf; ++f) phi[f] = std::atan2(y0(2 * f + 1), y0(2 * f)); // atan2(0, 0) = 0
  report.initial_energy = energy.evaluate(phi.data(), nullptr);
  ceres::GradientProblem problem(new Ceres_unit_power_energy(energy, report.evaluations));
  ceres::GradientProblemSolver::Options options;
  options.line_search_direction_type = ceres::LBFGS;
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.function_tolerance = 1e-10;
  options.gradient_tolerance = 1e-10;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, phi.data(), &summary);
  report.iterations = static_cast<int>(summary.iterations.size());
  report.termination = summary.message;
  report.final_energy = energy.evaluate(phi.data(), nullptr);
  Eigen::VectorXd y(2 * nf);
  for(int f = 0; f < nf; ++f) {
    y(2 * f) = std::cos(phi[f]);
    y(2 * f + 1) = std::sin(phi[f]);
  }
  report.seconds = timer.time();
  return y;
#else
  (void)p;
  (void)y0;
  (void)max_iterations;
  (void)report;
  throw std::invalid_argument("the unit-length variant needs Ceres: the package was built without it "
                              "(CMake option CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES)");
#endif
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
