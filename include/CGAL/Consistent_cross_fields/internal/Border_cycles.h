// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_BORDER_CYCLES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_BORDER_CYCLES_H

#include <CGAL/Consistent_cross_fields/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// One border halfedge of every cycle of border halfedges of `m` (its boundary loops and
/// holes). The halfedge indices must be contiguous; `caller` names the function in the
/// message of the `Invalid_input` thrown otherwise.
template <class PolygonMesh>
std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> border_cycles(const PolygonMesh& m,
                                                                                         const char* caller)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  const auto him = CGAL::get_initialized_halfedge_index_map(m);
  std::vector<char> seen(num_halfedges(m), 0);
  auto index = [&](halfedge_descriptor h) {
    const std::size_t i = get(him, h);
    if(i >= seen.size())
      throw Invalid_input(std::string(caller) +
                          ": halfedge indices are not contiguous (call collect_garbage())");
    return i;
  };
  std::vector<halfedge_descriptor> cycles;
  for(halfedge_descriptor h : halfedges(m)) {
    if(!CGAL::is_border(h, m) || seen[index(h)]) continue;
    cycles.push_back(h);
    for(halfedge_descriptor g = h; !seen[index(g)]; g = next(g, m)) seen[index(g)] = 1;
  }
  return cycles;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif
