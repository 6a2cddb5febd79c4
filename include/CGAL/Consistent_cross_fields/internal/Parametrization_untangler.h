// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_PARAMETRIZATION_UNTANGLER_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_PARAMETRIZATION_UNTANGLER_H

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <tuple>
#include <utility>
#include <limits>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// One face of a parametrization seen by the untangler: its corners' wedges, the gradients
/// of its hat functions in the face frame, its area, and the rotation that takes the frame
/// to the axes of the combed cross.
struct Untangling_face
{
  std::array<int, 3> wedge;
  std::array<std::array<double, 2>, 3> gradient;
  double area = 0.;
  /// the combed cross in the frame, times the face's size factor (`Grid_energy::size()`):
  /// a unit vector where the quads have the edge length h
  double cos_angle = 1., sin_angle = 0.;
};

/// The per-face energy of the untangler and its derivative with respect to the normalized
/// Jacobian \f$ \tilde J = h J R_\varphi \f$ (the identity where the map follows the scaled
/// cross field):
/// \f[ e(\tilde J) = |\tilde J - I|^2 + \frac{|\tilde J|^2 + \lambda (\det^2 \tilde J + 1)}{\chi(\det \tilde J, \varepsilon)},
///     \qquad \chi(D, \varepsilon) = \frac{D + \sqrt{\varepsilon^2 + D^2}}{2}. \f]
/// The second term is the regularized barrier of Garanzha et al. ("Foldover-free maps in 50
/// lines of code", 2021): finite for every \f$ \varepsilon > 0 \f$, and as \f$ \varepsilon \f$
/// shrinks it separates folded from unfolded Jacobians. The first term keeps the map aligned
/// to the cross field (the barrier alone does not see rotations).
struct Untangling_energy
{
  static constexpr double lambda = 0.5;

  static double chi(double D, double eps) { return 0.5 * (D + std::sqrt(eps * eps + D * D)); }
  static double chi_derivative(double D, double eps) { return 0.5 * (1. + D / std::sqrt(eps * eps + D * D)); }

  /// e(J) and, if `dJ` is not null, de/dJ
  static double value(const std::array<std::array<double, 2>, 2>& J, double eps,
                      std::array<std::array<double, 2>, 2>* dJ)
  {
    const double a = J[0][0], b = J[0][1], c = J[1][0], d = J[1][1];
    const double D = a * d - b * c;
    const double frob = a * a + b * b + c * c + d * d;
    const double x = chi(D, eps);
    const double numerator = frob + lambda * (D * D + 1.);
    const double barrier = numerator / x;
    const double fit = (a - 1.) * (a - 1.) + b * b + c * c + (d - 1.) * (d - 1.);
    if(dJ) {
      // d(numerator)/dJ = 2J + 2 lambda D cof(J); d(chi)/dJ = chi'(D) cof(J)
      const std::array<std::array<double, 2>, 2> cof = {{{d, -c}, {-b, a}}};
      const double s = 2. * lambda * D / x - barrier / x * chi_derivative(D, eps);
      for(int i = 0; i < 2; ++i)
        for(int j = 0; j < 2; ++j) (*dJ)[i][j] = 2. * J[i][j] / x + s * cof[i][j] + 2. * (J[i][j] - (i == j ? 1. : 0.));
    }
    return fit + barrier;
  }
};

/// Removes the fold-overs of a parametrization x = N y + d while its constraints (seams,
/// integers, boundary lines: everything that N and d encode) stay exact: the unknowns listed
/// as `moving` are optimized with L-BFGS on the sum of the face energies of
/// `Untangling_energy` weighted by area, for a decreasing sequence of \f$ \varepsilon \f$
/// chosen from the smallest determinant, as in Garanzha et al. 2021.
class Parametrization_untangler
{
public:
  /// `faces` are the faces whose energy counts (every face with a wedge that a moving
  /// unknown moves); `y` is the current value of all unknowns. N is row major: only the
  /// rows of the faces' wedges are read, so that an untangler for a small region does not
  /// cost a pass over the whole matrix.
  Parametrization_untangler(const Eigen::SparseMatrix<double, Eigen::RowMajor>& Nr, const Eigen::VectorXd& d,
                            const Eigen::VectorXd& y,
                            std::vector<int> moving, std::vector<Untangling_face> faces, double h)
      : m_moving(std::move(moving)), m_faces(std::move(faces)), m_h(h)
  {
    // the wedges of the faces, renumbered; their values at y; the rows of N for them,
    // restricted to the moving unknowns
    std::vector<int> local_wedge;
    std::vector<int> id;
    for(Untangling_face& f : m_faces)
      for(int& w : f.wedge) {
        if(w >= static_cast<int>(id.size())) id.resize(w + 1, -1);
        if(id[w] < 0) {
          id[w] = static_cast<int>(local_wedge.size());
          local_wedge.push_back(w);
        }
        w = id[w];
      }
    const int nw = static_cast<int>(local_wedge.size());
    std::vector<int> column(Nr.cols(), -1);
    for(std::size_t k = 0; k < m_moving.size(); ++k) column[m_moving[k]] = static_cast<int>(k);
    std::vector<Eigen::Triplet<double> > t;
    m_base.resize(2 * nw);
    for(int w = 0; w < nw; ++w)
      for(int a = 0; a < 2; ++a) {
        const int row = 2 * local_wedge[w] + a;
        double value = d(row);
        for(Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(Nr, row); it; ++it) {
          value += it.value() * y(it.col());
          if(column[it.col()] >= 0) t.emplace_back(2 * w + a, column[it.col()], it.value());
        }
        m_base(2 * w + a) = value;
      }
    m_N.resize(2 * nw, static_cast<int>(m_moving.size()));
    m_N.setFromTriplets(t.begin(), t.end());
    m_Nt = m_N.transpose();
  }

  /// Untangles the moving unknowns of y in place; returns the number of folded faces (of
  /// those it sees) at the end. Each outer iteration minimizes for one \f$ \varepsilon \f$;
  /// the iterate with the fewest folds (then the largest smallest determinant) is the one
  /// kept, and the iterations stop after `patience` of them in a row without fewer folds:
  /// the last folds near clustered singularities often go only after many small steps of
  /// \f$ \varepsilon \f$, while an iterate can also trade one fold for another.
  int untangle(Eigen::VectorXd& y, int outer_iterations = 200, int inner_iterations = 200, int patience = 20) const
  {
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(m_moving.size());
    auto [smallest, folded] = smallest_determinant(delta);
    if(folded == 0 || m_moving.empty()) return folded;
    const double mu0 = 0.1;
    double eps = smallest < mu0 ? 2. * std::sqrt(mu0 * (mu0 - smallest)) : 1e-3;
    double previous = energy(delta, eps, nullptr);
    // stop when `patience` rounds in a row have not reduced the folds: what is left has no room
    int fewest = folded, stale = 0;
    Eigen::VectorXd best = delta;
    double best_smallest = smallest;
    for(int outer = 0; outer < outer_iterations; ++outer) {
      minimize(delta, eps, inner_iterations);
      const double now = energy(delta, eps, nullptr);
      std::tie(smallest, folded) = smallest_determinant(delta);
      if(folded < fewest || (folded == fewest && smallest > best_smallest)) {
        best = delta;
        best_smallest = smallest;
      }
      if(folded == 0 && smallest > 1e-6) break;
      if(folded < fewest) {
        fewest = folded;
        stale = 0;
      } else if(++stale >= patience) {
        break;
      }
      const double sigma = (std::max)(1. - now / previous, 0.1);
      const double mu = (1. - sigma) * Untangling_energy::chi(smallest, eps);
      eps = smallest < mu ? 2. * std::sqrt(mu * (mu - smallest)) : 1e-10;
      eps = (std::max)(eps, 1e-10);
      previous = energy(delta, eps, nullptr);
    }
    for(std::size_t k = 0; k < m_moving.size(); ++k) y(m_moving[k]) += best(k);
    return smallest_determinant(best).second;
  }

private:
  Eigen::VectorXd parameters(const Eigen::VectorXd& delta) const { return m_base + m_N * delta; }

  // the normalized Jacobian of a face for the parameters x (2 per local wedge)
  std::array<std::array<double, 2>, 2> jacobian(const Eigen::VectorXd& x, const Untangling_face& f) const
  {
    double J[2][2] = {{0., 0.}, {0., 0.}};
    for(int a = 0; a < 2; ++a)
      for(int i = 0; i < 3; ++i) {
        const double xi = x(2 * f.wedge[i] + a);
        J[a][0] += xi * f.gradient[i][0];
        J[a][1] += xi * f.gradient[i][1];
      }
    // times h R(phi): the columns turned by the angle of the cross
    std::array<std::array<double, 2>, 2> Jt;
    for(int a = 0; a < 2; ++a) {
      Jt[a][0] = m_h * (J[a][0] * f.cos_angle + J[a][1] * f.sin_angle);
      Jt[a][1] = m_h * (-J[a][0] * f.sin_angle + J[a][1] * f.cos_angle);
    }
    return Jt;
  }

  std::pair<double, int> smallest_determinant(const Eigen::VectorXd& delta) const
  {
    const Eigen::VectorXd x = parameters(delta);
    double smallest = std::numeric_limits<double>::infinity();
    int folded = 0;
    for(const Untangling_face& f : m_faces) {
      const auto J = jacobian(x, f);
      const double D = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      smallest = (std::min)(smallest, D);
      folded += !(D > 0.);
    }
    return {smallest, folded};
  }

  double energy(const Eigen::VectorXd& delta, double eps, Eigen::VectorXd* gradient) const
  {
    const Eigen::VectorXd x = parameters(delta);
    Eigen::VectorXd gx;
    if(gradient) gx = Eigen::VectorXd::Zero(x.size());
    double e = 0.;
    for(const Untangling_face& f : m_faces) {
      const auto J = jacobian(x, f);
      std::array<std::array<double, 2>, 2> dJ;
      e += f.area * Untangling_energy::value(J, eps, gradient ? &dJ : nullptr);
      if(!gradient) continue;
      // back through Jt = h J R: dE/dJ = h dE/dJt R^T
      double G[2][2];
      for(int a = 0; a < 2; ++a) {
        G[a][0] = m_h * (dJ[a][0] * f.cos_angle - dJ[a][1] * f.sin_angle);
        G[a][1] = m_h * (dJ[a][0] * f.sin_angle + dJ[a][1] * f.cos_angle);
      }
      for(int i = 0; i < 3; ++i)
        for(int a = 0; a < 2; ++a)
          gx(2 * f.wedge[i] + a) += f.area * (G[a][0] * f.gradient[i][0] + G[a][1] * f.gradient[i][1]);
    }
    if(gradient) *gradient = m_Nt * gx;
    return e;
  }

  /// The minimization for one \f$ \varepsilon \f$ ends when a step lowers the energy by less
  /// than this fraction of it: it need not converge, since the next \f$ \varepsilon \f$ goes on
  /// from where it stops. On the camel at 100k faces, 1e-6 instead of 1e-12 takes the
  /// untangling from 15.2 s to 1.9 s (and that of the repair from 1.9 s to 0.25 s) with the
  /// same quad mesh; on the sweep at 2% the organic meshes keep their folds (15 against 16)
  /// and the quad stage takes 88 s instead of 150 s (1e-5 leaves more folds on the camel at
  /// 100k: 9 against 1).
  static constexpr double inner_tolerance = 1e-6;

  // L-BFGS with a backtracking (Armijo) line search
  void minimize(Eigen::VectorXd& delta, double eps, int iterations) const
  {
    Eigen::VectorXd g;
    double e = energy(delta, eps, &g);
    std::deque<Eigen::VectorXd> S, Y;
    std::deque<double> rho;
    const int memory = 8;
    for(int it = 0; it < iterations; ++it) {
      Eigen::VectorXd q = g;
      std::vector<double> alpha(S.size());
      for(int k = static_cast<int>(S.size()) - 1; k >= 0; --k) {
        alpha[k] = rho[k] * S[k].dot(q);
        q -= alpha[k] * Y[k];
      }
      if(!S.empty()) q *= S.back().dot(Y.back()) / Y.back().squaredNorm();
      for(std::size_t k = 0; k < S.size(); ++k) q += (alpha[k] - rho[k] * Y[k].dot(q)) * S[k];
      Eigen::VectorXd direction = -q;
      double slope = direction.dot(g);
      if(!(slope < 0.)) {
        direction = -g;
        slope = -g.squaredNorm();
        S.clear();
        Y.clear();
        rho.clear();
      }
      if(!(slope < 0.)) break;
      double step = S.empty() ? (std::min)(1., 1. / std::sqrt(g.squaredNorm())) : 1.;
      Eigen::VectorXd trial;
      double e_trial = e;
      bool accepted = false;
      for(int ls = 0; ls < 40 && !accepted; ++ls) {
        trial = delta + step * direction;
        e_trial = energy(trial, eps, nullptr);
        accepted = std::isfinite(e_trial) && e_trial <= e + 1e-4 * step * slope;
        if(!accepted) step *= 0.5;
      }
      if(!accepted) break;
      Eigen::VectorXd g_new;
      e_trial = energy(trial, eps, &g_new);
      const Eigen::VectorXd s = trial - delta, yy = g_new - g;
      const double sy = s.dot(yy);
      const double decrease = e - e_trial;
      delta.swap(trial);
      e = e_trial;
      g.swap(g_new);
      if(sy > 1e-12 * s.norm() * yy.norm()) {
        S.push_back(s);
        Y.push_back(yy);
        rho.push_back(1. / sy);
        if(static_cast<int>(S.size()) > memory) {
          S.pop_front();
          Y.pop_front();
          rho.pop_front();
        }
      }
      if(decrease < inner_tolerance * (1. + std::abs(e))) break;
    }
  }

  std::vector<int> m_moving;
  std::vector<Untangling_face> m_faces;
  double m_h;
  Eigen::VectorXd m_base;
  Eigen::SparseMatrix<double> m_N, m_Nt;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
