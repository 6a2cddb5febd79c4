// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Sparse Gaussian elimination of linear equality constraints, with integer variables kept
// integer: the constraint solver behind the seamless parametrization.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_LINEAR_CONSTRAINT_ELIMINATOR_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_LINEAR_CONSTRAINT_ELIMINATOR_H

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// Eliminates constraints \f$ \sum_j c_j x_j = b \f$ one at a time. Every constraint, once
/// the variables eliminated before are substituted, either is redundant (counted, and
/// checked to hold) or eliminates one of its variables: a continuous one if it has one (the
/// largest coefficient), else an integer variable of coefficient +-1 (the least used one),
/// so that integer values of the free integer variables give integer values of every
/// eliminated integer variable. At the end every variable is an affine function of the free
/// ones: \f$ x = N y + d \f$.
class Linear_constraint_eliminator
{
public:
  typedef std::vector<std::pair<int, double> > Row;

  explicit Linear_constraint_eliminator(std::vector<char> is_integer)
      : m_integer(std::move(is_integer)), m_expr(m_integer.size()), m_constant(m_integer.size(), 0.),
        m_eliminated(m_integer.size(), 0), m_occurs(m_integer.size()), m_scratch(m_integer.size(), 0.),
        m_mark(m_integer.size(), 0)
  {}

  int number_of_variables() const { return static_cast<int>(m_integer.size()); }
  int redundant_constraints() const { return m_redundant; }
  int inconsistent_constraints() const { return m_inconsistent; }
  /// integer constraints that had no +-1 coefficient: rounding may leave them fractional
  int non_unimodular_constraints() const { return m_non_unimodular; }

  void add(const Row& row, double rhs)
  {
    // substitute the eliminated variables
    std::vector<int> touched;
    auto accumulate = [&](int j, double c) {
      if(!m_mark[j]) {
        m_mark[j] = 1;
        touched.push_back(j);
      }
      m_scratch[j] += c;
    };
    for(const auto& [j, c] : row) {
      if(m_eliminated[j]) {
        for(const auto& [k, ck] : m_expr[j]) accumulate(k, c * ck);
        rhs -= c * m_constant[j];
      } else {
        accumulate(j, c);
      }
    }
    Row r;
    for(int j : touched) {
      if(std::abs(m_scratch[j]) > 1e-12) r.emplace_back(j, m_scratch[j]);
      m_scratch[j] = 0.;
      m_mark[j] = 0;
    }
    if(r.empty()) {
      ++m_redundant;
      if(std::abs(rhs) > 1e-6) ++m_inconsistent;
      return;
    }
    // pivot: a continuous variable, else an integer one of unit coefficient
    int pivot = -1;
    for(std::size_t a = 0; a < r.size(); ++a)
      if(!m_integer[r[a].first] &&
         (pivot < 0 || std::abs(r[a].second) > std::abs(r[pivot].second) + 1e-12 ||
          (std::abs(r[a].second) > std::abs(r[pivot].second) - 1e-12 &&
           m_occurs[r[a].first].size() < m_occurs[r[pivot].first].size())))
        pivot = static_cast<int>(a);
    if(pivot < 0) {
      // an integer row: divided by the gcd of its coefficients when they are integers
      long long g = 0;
      bool integral = true;
      for(const auto& [j, c] : r) {
        const double rc = std::nearbyint(c);
        if(std::abs(c - rc) > 1e-9 || std::abs(rc) > 1e9) integral = false;
        else g = std::gcd(g, static_cast<long long>(std::llabs(static_cast<long long>(rc))));
      }
      if(integral && g > 1) {
        for(auto& jc : r) jc.second = std::nearbyint(jc.second) / double(g);
        rhs /= double(g);
      }
      for(std::size_t a = 0; a < r.size(); ++a)
        if(std::abs(std::abs(r[a].second) - 1.) < 1e-9 &&
           (pivot < 0 || m_occurs[r[a].first].size() < m_occurs[r[pivot].first].size()))
          pivot = static_cast<int>(a);
      if(pivot < 0) {
        ++m_non_unimodular;
        pivot = 0;
        for(std::size_t a = 1; a < r.size(); ++a)
          if(std::abs(r[a].second) < std::abs(r[pivot].second)) pivot = static_cast<int>(a);
      }
    }
    const int p = r[pivot].first;
    const double cp = r[pivot].second;
    Row e;
    e.reserve(r.size() - 1);
    for(const auto& [j, c] : r)
      if(j != p) e.emplace_back(j, -c / cp);
    const double ep = rhs / cp;
    // substitute p in the expressions that use it
    for(int q : m_occurs[p]) {
      Row& eq = m_expr[q];
      auto it = std::find_if(eq.begin(), eq.end(), [p](const std::pair<int, double>& x) { return x.first == p; });
      if(it == eq.end()) continue; // a stale entry
      const double c = it->second;
      eq.erase(it);
      for(const auto& [k, ck] : eq) {
        m_mark[k] = 1;
        m_scratch[k] = ck;
      }
      std::vector<int> added;
      for(const auto& [k, ck] : e) {
        if(!m_mark[k]) {
          m_mark[k] = 1;
          added.push_back(k);
          m_scratch[k] = 0.;
        }
        m_scratch[k] += c * ck;
      }
      Row merged;
      merged.reserve(eq.size() + added.size());
      for(const auto& [k, ck] : eq) merged.emplace_back(k, 0.);
      for(int k : added) merged.emplace_back(k, 0.);
      Row kept;
      for(auto& [k, ck] : merged) {
        ck = m_scratch[k];
        m_scratch[k] = 0.;
        m_mark[k] = 0;
        if(std::abs(ck) > 1e-12) kept.emplace_back(k, ck);
      }
      for(int k : added) m_occurs[k].push_back(q);
      eq.swap(kept);
      m_constant[q] += c * ep;
    }
    m_occurs[p].clear();
    m_occurs[p].shrink_to_fit();
    m_eliminated[p] = 1;
    m_constant[p] = ep;
    for(const auto& [k, ck] : e) m_occurs[k].push_back(p);
    m_expr[p].swap(e);
  }

  /// Numbers the free variables and returns \f$ N \f$ (variables x free variables) and d.
  void finish(Eigen::SparseMatrix<double>& N, Eigen::VectorXd& d, std::vector<int>& free_index,
              std::vector<int>& free_variables) const
  {
    const int n = number_of_variables();
    free_index.assign(n, -1);
    free_variables.clear();
    for(int j = 0; j < n; ++j)
      if(!m_eliminated[j]) {
        free_index[j] = static_cast<int>(free_variables.size());
        free_variables.push_back(j);
      }
    std::vector<Eigen::Triplet<double> > t;
    t.reserve(n + n / 4);
    d = Eigen::VectorXd::Zero(n);
    for(int j = 0; j < n; ++j) {
      if(!m_eliminated[j]) {
        t.emplace_back(j, free_index[j], 1.);
      } else {
        d(j) = m_constant[j];
        for(const auto& [k, ck] : m_expr[j]) t.emplace_back(j, free_index[k], ck);
      }
    }
    N.resize(n, static_cast<int>(free_variables.size()));
    N.setFromTriplets(t.begin(), t.end());
  }

  bool is_integer(int j) const { return m_integer[j] != 0; }

private:
  std::vector<char> m_integer;
  std::vector<Row> m_expr;
  std::vector<double> m_constant;
  std::vector<char> m_eliminated;
  std::vector<std::vector<int> > m_occurs;
  std::vector<double> m_scratch;
  std::vector<char> m_mark;
  int m_redundant = 0, m_inconsistent = 0, m_non_unimodular = 0;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
