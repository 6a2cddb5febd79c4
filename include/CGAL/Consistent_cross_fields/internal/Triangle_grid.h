// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Closest points among a fixed set of triangles, for a point that is already known to lie
// near one of them: a uniform grid of cells, hashed by their integer coordinates, each
// listing the triangles whose bounding box meets it. The stages that move the vertices of a
// quad mesh over the input surface (`Relaxed_quads`) ask tens of closest points per trial
// move, each a small step from a point whose face is known. The distance to that face bounds
// the search: the closest point lies in the box of that radius around the point, whose few
// cells hold the only triangles that can be closer. A search from the root of an AABB tree
// (`CGAL::AABB_tree::closest_point_and_primitive()` with a hint) visits a path of boxes per
// query instead; this answers the same point (the same CGAL projection onto the same
// triangles, the least squared distance, ties broken by the smaller index) several times
// faster. A search whose box would cover too many cells is declined, for the tree to answer.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_TRIANGLE_GRID_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_TRIANGLE_GRID_H

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

class Triangle_grid
{
public:
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

  /// The grid of `triangles` (which must outlive it). The side of a cell is the mean of the
  /// largest extents of the triangles' bounding boxes, so that a cell meets a few triangles;
  /// a triangle whose box covers more than `max_cells_per_triangle` cells (a sliver across
  /// a CAD face) is listed apart and tested by every search.
  explicit Triangle_grid(const std::vector<K::Triangle_3>& triangles, std::size_t max_cells_per_triangle = 512)
      : m_triangles(triangles)
  {
    const std::size_t n = triangles.size();
    m_boxes.reserve(n);
    double extent = 0., span = 0.;
    for(const K::Triangle_3& t : triangles) {
      const CGAL::Bbox_3 b = t.bbox();
      m_boxes.push_back(b);
      if(m_boxes.size() == 1) m_lo = {{b.xmin(), b.ymin(), b.zmin()}};
      for(int a = 0; a < 3; ++a) m_lo[a] = (std::min)(m_lo[a], b.min(a));
      extent += (std::max)({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
    }
    for(const CGAL::Bbox_3& b : m_boxes)
      for(int a = 0; a < 3; ++a) span = (std::max)(span, b.max(a) - m_lo[a]);
    // at most 2^20 cells along an axis, so that the keys stay unique
    m_cell = (std::max)(n > 0 ? extent / double(n) : 1., span / double(1 << 20));
    if(!(m_cell > 0.)) m_cell = 1.;
    std::vector<std::pair<std::uint64_t, std::uint32_t> > entries;
    entries.reserve(8 * n);
    for(std::size_t t = 0; t < n; ++t) {
      const Cell_range range = cell_range(m_boxes[t]);
      const std::array<int, 3>&lo = range.lo, &hi = range.hi;
      const double cells = range.count();
      if(cells > double(max_cells_per_triangle)) {
        m_large.push_back(static_cast<std::uint32_t>(t));
        continue;
      }
      // the cells the triangle meets (each a little enlarged, so that the rounding of
      // cell_of() loses none), both of them for a triangle across two cells
      const bool small = cells <= 2.;
      for(int x = lo[0]; x <= hi[0]; ++x)
        for(int y = lo[1]; y <= hi[1]; ++y)
          for(int z = lo[2]; z <= hi[2]; ++z)
            if(small || CGAL::do_intersect(triangles[t], cell_box(x, y, z, 1e-6 * m_cell)))
              entries.emplace_back(key(x, y, z), static_cast<std::uint32_t>(t));
    }
    std::sort(entries.begin(), entries.end());
    m_entries.reserve(entries.size());
    for(std::size_t i = 0; i < entries.size();) {
      std::size_t j = i;
      for(; j < entries.size() && entries[j].first == entries[i].first; ++j) m_entries.push_back(entries[j].second);
      m_cells.emplace(entries[i].first, std::make_pair(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)));
      i = j;
    }
  }

  /// the side of a cell
  double cell_size() const { return m_cell; }

  /// The closest point to `p` among the triangles, `start` one of them that lies near `p`
  /// (the distance to it bounds the search): writes the point and the index of its triangle
  /// (the smallest index among equally close ones) and returns true, or returns false,
  /// leaving both unchanged, if the box of that radius covers more than `max_cells` cells.
  bool closest_point(const K::Point_3& p, std::size_t start, K::Point_3& closest, std::size_t& face,
                     std::size_t max_cells = 4096) const
  {
    const K::Point_3 c0 = project(p, start);
    const double d0 = squared_distance(p, c0);
    // a slightly larger box, so that the rounding of p -+ r loses no cell
    const double r = std::sqrt(d0) * (1. + 1e-9) +
                     1e-12 * (std::max)({std::abs(p.x()), std::abs(p.y()), std::abs(p.z()), m_cell});
    const Cell_range range = cell_range(CGAL::Bbox_3(p.x() - r, p.y() - r, p.z() - r, p.x() + r, p.y() + r, p.z() + r));
    if(range.count() > double(max_cells)) return false;
    const std::array<int, 3>&lo = range.lo, &hi = range.hi;
    K::Point_3 best_point = c0;
    std::size_t best = start;
    double best_d = d0;
    auto consider = [&](std::size_t t) {
      if(t == best || box_squared_distance(p, m_boxes[t]) > best_d) return;
      const K::Point_3 c = project(p, t);
      const double d = squared_distance(p, c);
      if(d < best_d || (d == best_d && t < best)) {
        best_d = d;
        best = t;
        best_point = c;
      }
    };
    for(std::uint32_t t : m_large) consider(t);
    // the cells of the box by shells around the cell of p, so that the bound shrinks early;
    // a cell farther than the bound is not looked up
    const std::array<int, 3> pc = cell_of(p.x(), p.y(), p.z());
    const int shells = (std::max)({pc[0] - lo[0], hi[0] - pc[0], pc[1] - lo[1], hi[1] - pc[1], pc[2] - lo[2], hi[2] - pc[2]});
    auto visit = [&](int x, int y, int z) {
      if(box_squared_distance(p, cell_box(x, y, z, 0.)) > best_d) return;
      const auto it = m_cells.find(key(x, y, z));
      if(it == m_cells.end()) return;
      for(std::uint32_t i = it->second.first; i < it->second.second; ++i) consider(m_entries[i]);
    };
    for(int k = 0; k <= shells; ++k) {
      // every cell of shell k is at least k - 1 cells away from p
      if(k >= 2 && double(k - 1) * double(k - 1) * m_cell * m_cell > best_d) break;
      for(int x = (std::max)(lo[0], pc[0] - k); x <= (std::min)(hi[0], pc[0] + k); ++x)
        for(int y = (std::max)(lo[1], pc[1] - k); y <= (std::min)(hi[1], pc[1] + k); ++y) {
          if(std::abs(x - pc[0]) == k || std::abs(y - pc[1]) == k) {
            for(int z = (std::max)(lo[2], pc[2] - k); z <= (std::min)(hi[2], pc[2] + k); ++z) visit(x, y, z);
          } else { // inside the shell's x and y range: its two z faces only
            if(pc[2] - k >= lo[2]) visit(x, y, pc[2] - k);
            if(pc[2] + k <= hi[2]) visit(x, y, pc[2] + k);
          }
        }
    }
    closest = best_point;
    face = best;
    return true;
  }

  /// The indices of the triangles that meet `box` (as `CGAL::AABB_tree::all_intersected_primitives()`
  /// finds them), in increasing order, or false if `box` covers more than `max_cells` cells.
  bool triangles_meeting(const CGAL::Bbox_3& box, std::vector<std::size_t>& out, std::size_t max_cells = 64) const
  {
    out.clear();
    const Cell_range range = cell_range(box);
    if(range.count() > double(max_cells)) return false;
    const std::array<int, 3>&lo = range.lo, &hi = range.hi;
    for(int x = lo[0]; x <= hi[0]; ++x)
      for(int y = lo[1]; y <= hi[1]; ++y)
        for(int z = lo[2]; z <= hi[2]; ++z) {
          const auto it = m_cells.find(key(x, y, z));
          if(it == m_cells.end()) continue;
          for(std::uint32_t i = it->second.first; i < it->second.second; ++i)
            if(meets(box, m_entries[i])) out.push_back(m_entries[i]);
        }
    for(std::uint32_t t : m_large)
      if(meets(box, t)) out.push_back(t);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return true;
  }

private:
  bool meets(const CGAL::Bbox_3& box, std::size_t t) const
  {
    return CGAL::do_overlap(box, m_boxes[t]) && CGAL::do_intersect(m_triangles[t], box);
  }
  K::Point_3 project(const K::Point_3& p, std::size_t t) const
  {
    return K().construct_projected_point_3_object()(m_triangles[t], p);
  }
  static double squared_distance(const K::Point_3& a, const K::Point_3& b)
  {
    const double x = a.x() - b.x(), y = a.y() - b.y(), z = a.z() - b.z();
    return x * x + y * y + z * z;
  }
  static double box_squared_distance(const K::Point_3& p, const CGAL::Bbox_3& b)
  {
    double d = 0.;
    for(int a = 0; a < 3; ++a) {
      const double q = a == 0 ? p.x() : a == 1 ? p.y() : p.z();
      const double g = (std::max)({b.min(a) - q, q - b.max(a), 0.});
      d += g * g;
    }
    return d;
  }
  /// cell (x, y, z), enlarged by `margin` on every side
  CGAL::Bbox_3 cell_box(int x, int y, int z, double margin) const
  {
    return CGAL::Bbox_3(m_lo[0] + x * m_cell - margin, m_lo[1] + y * m_cell - margin, m_lo[2] + z * m_cell - margin,
                        m_lo[0] + x * m_cell + m_cell + margin, m_lo[1] + y * m_cell + m_cell + margin,
                        m_lo[2] + z * m_cell + m_cell + margin);
  }
  /// the cells from the one of a box's lower corner to the one of its upper corner
  struct Cell_range
  {
    std::array<int, 3> lo, hi;
    double count() const { return double(hi[0] - lo[0] + 1) * double(hi[1] - lo[1] + 1) * double(hi[2] - lo[2] + 1); }
  };
  Cell_range cell_range(const CGAL::Bbox_3& b) const
  {
    return Cell_range{cell_of(b.xmin(), b.ymin(), b.zmin()), cell_of(b.xmax(), b.ymax(), b.zmax())};
  }
  std::array<int, 3> cell_of(double x, double y, double z) const
  {
    auto c = [this](double v, int a) {
      const double k = std::floor((v - m_lo[a]) / m_cell);
      return static_cast<int>((std::max)(-1., (std::min)(k, double(1 << 20))));
    };
    return {{c(x, 0), c(y, 1), c(z, 2)}};
  }
  static std::uint64_t key(int x, int y, int z)
  {
    auto k = [](int c) { return std::uint64_t(std::uint32_t(c + 1) & 0x1fffff); };
    return (k(x) << 42) | (k(y) << 21) | k(z);
  }

  const std::vector<K::Triangle_3>& m_triangles;
  std::vector<CGAL::Bbox_3> m_boxes;
  std::array<double, 3> m_lo{{0., 0., 0.}};
  double m_cell = 1.;
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t> > m_cells;
  std::vector<std::uint32_t> m_entries;
  std::vector<std::uint32_t> m_large;
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_TRIANGLE_GRID_H
