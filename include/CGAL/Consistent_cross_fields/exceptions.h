// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The exception the package throws on input it cannot use.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_EXCEPTIONS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_EXCEPTIONS_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Consistent_cross_fields {

/// \ingroup PkgConsistentCrossFieldsRef
/// What every function of the package throws on input it cannot use: a mesh it cannot work
/// on (not triangles, non-manifold, zero area), a map out of range or with weights that are
/// not barycentric, a parameter out of its range. The message says which input and why.
/// A `std::invalid_argument`, so that code catching that keeps working. (The readers of
/// `IO` throw `IO::Read_error`, which names the file and the line; a failing solver throws
/// `std::runtime_error`.)
class Invalid_input : public std::invalid_argument
{
public:
  /// an exception with the message `what`
  explicit Invalid_input(const std::string& what) : std::invalid_argument(what) {}
};

} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
