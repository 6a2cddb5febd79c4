// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_IO_READ_ERROR_H
#define CGAL_CONSISTENT_CROSS_FIELDS_IO_READ_ERROR_H

#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Consistent_cross_fields {
namespace IO {

/// \ingroup PkgConsistentCrossFieldsIO
/// The exception thrown by every reader of the package's file formats on input it cannot
/// use: it names the file (the `file_name` given to the reader), the line (1-based; 0 when
/// the fault is the file as a whole, such as a wrong line count) and the reason.
///
/// `what()` is `"FILE:LINE: reason"`, or `"FILE: reason"` when the line is 0. A program
/// that formats its messages in its own way takes the three parts apart with
/// `file_name()`, `line_number()` and `reason()`.
class Read_error : public std::runtime_error
{
public:
  /// an error in `file_name` at `line_number` (0: the whole file)
  Read_error(const std::string& file_name, std::size_t line_number, const std::string& reason)
    : std::runtime_error(file_name + ":" + (line_number > 0 ? std::to_string(line_number) + ":" : std::string()) + " " +
                         reason),
      m_file(file_name), m_line(line_number), m_reason(reason)
  {}

  /// the name of the file (or stream) that was read, as the reader was given it
  const std::string& file_name() const { return m_file; }
  /// the 1-based line of the fault, 0 when it concerns the whole file
  std::size_t line_number() const { return m_line; }
  /// what is wrong, without the file and the line
  const std::string& reason() const { return m_reason; }

private:
  std::string m_file;
  std::size_t m_line;
  std::string m_reason;
};

} // namespace IO
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
