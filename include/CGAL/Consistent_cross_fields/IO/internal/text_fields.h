// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// What the readers of the text formats share: lines, whitespace-separated fields, and
// numbers that must fill their whole field.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_IO_INTERNAL_TEXT_FIELDS_H
#define CGAL_CONSISTENT_CROSS_FIELDS_IO_INTERNAL_TEXT_FIELDS_H

#include <CGAL/Consistent_cross_fields/IO/Read_error.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace IO {
namespace internal {

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

inline std::string format_double(double x, const char* fmt = "%.10g")
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, x);
  return buf;
}

/// a double filling the whole of `s` (no blank, no trailing garbage); an overflow gives
/// +-HUGE_VAL, an infinite value that the callers reject
inline bool parse_double(const std::string& s, double& x)
{
  if(s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  errno = 0;
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

/// a decimal integer filling the whole of `s`, in the range of long long
inline bool parse_integer(const std::string& s, long long& x)
{
  if(s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return false;
  errno = 0;
  char* end = nullptr;
  x = std::strtoll(s.c_str(), &end, 10);
  return end == s.c_str() + s.size() && errno == 0;
}

/// calls `emit(begin, end)` for every whitespace-separated field of `line`, in order
template <class Emit>
void for_each_field(std::string_view line, Emit emit)
{
  const char* c = line.data();
  const char* const end = c + line.size();
  while(c < end) {
    while(c < end && std::isspace(static_cast<unsigned char>(*c))) ++c;
    const char* start = c;
    while(c < end && !std::isspace(static_cast<unsigned char>(*c))) ++c;
    if(c == start) break;
    emit(start, c);
  }
}

/// the whitespace-separated fields of `line`, into `out` (cleared first; reusing it avoids
/// allocations when reading large files line by line)
inline void split_fields(const std::string& line, std::vector<std::string>& out)
{
  std::size_t n = 0;
  for_each_field(line, [&](const char* start, const char* end) {
    if(n < out.size()) out[n].assign(start, end);
    else out.emplace_back(start, end);
    ++n;
  });
  out.resize(n);
}

/// the same fields as views into `line`, which must outlive them
inline void split_fields(std::string_view line, std::vector<std::string_view>& out)
{
  out.clear();
  for_each_field(line, [&](const char* start, const char* end) { out.emplace_back(start, std::size_t(end - start)); });
}

/// parse_double() of a field, by std::from_chars where that reads the whole field (the
/// common case, without a copy), by parse_double() itself otherwise: the same answers
inline bool parse_double_field(std::string_view s, double& x)
{
  if(s.empty()) return false;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), x);
  if(r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  return parse_double(std::string(s), x);
}

/// parse_integer() of a field, the same way
inline bool parse_integer_field(std::string_view s, long long& x)
{
  if(s.empty()) return false;
  const std::from_chars_result r = std::from_chars(s.data(), s.data() + s.size(), x);
  if(r.ec == std::errc() && r.ptr == s.data() + s.size()) return true;
  return parse_integer(std::string(s), x);
}

inline std::vector<std::string> split_fields(const std::string& line)
{
  std::vector<std::string> out;
  split_fields(line, out);
  return out;
}

inline bool is_blank(const std::string& line)
{
  for(char c : line)
    if(!std::isspace(static_cast<unsigned char>(c))) return false;
  return true;
}

/// the lines of `in` (a trailing '\r' removed from each), without the trailing blank lines
inline std::vector<std::string> read_lines(std::istream& in, const std::string& file_name)
{
  std::vector<std::string> lines;
  std::string line;
  while(std::getline(in, line)) {
    if(!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  if(in.bad()) throw Read_error(file_name, 0, "cannot read the stream");
  while(!lines.empty() && is_blank(lines.back())) lines.pop_back();
  return lines;
}

/// the index in field `s` of line `line`, in [0, n): a vertex or a face (`what`) of the mesh
/// `mesh_name`
inline std::size_t index_field(const std::string& s, std::size_t n, const std::string& file_name, std::size_t line,
                               const std::string& what, const std::string& mesh_name)
{
  long long id = 0;
  double x = 0.;
  if(!parse_integer(s, id)) {
    if(parse_double(s, x)) throw Read_error(file_name, line, "the index " + quote(s) + " is not an integer");
    throw Read_error(file_name, line, "the index " + quote(s) + " is not a number");
  }
  if(id < 0 || id >= static_cast<long long>(n))
    throw Read_error(file_name, line,
                     what + " index " + s + " is out of range (the mesh " + quote(mesh_name) + " has " +
                         std::to_string(n) + (what == "vertex" ? " vertices" : " " + what + "s") +
                         (n > 0 ? ", 0.." + std::to_string(n - 1) : std::string()) + ")");
  return static_cast<std::size_t>(id);
}

} // namespace internal
} // namespace IO
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
