// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_UNION_FIND_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_UNION_FIND_H

#include <algorithm>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// A union-find on the integers 0..n-1 (vertices, faces).
class Union_find
{
public:
  explicit Union_find(int n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int v)
  {
    while(parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  // the smaller index becomes the representative: the result does not depend on the order.
  // Returns false if a and b were joined already.
  bool join(int a, int b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return false;
    parent_[(std::max)(a, b)] = (std::min)(a, b);
    return true;
  }

private:
  std::vector<int> parent_;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
