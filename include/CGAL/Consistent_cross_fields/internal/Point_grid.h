// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Nearest-point queries among a fixed set of points, through a uniform grid of cells hashed
// by their integer coordinates: deterministic, and linear in the number of points to build.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_POINT_GRID_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_POINT_GRID_H

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

class Point_grid
{
public:
  /// the grid of `points` with cells of side `cell` (positive)
  Point_grid(const std::vector<Eigen::Vector3d>& points, double cell) : m_points(points), m_cell(cell)
  {
    for(std::size_t i = 0; i < points.size(); ++i) {
      m_cells[key(coordinates(points[i]))].push_back(i);
      m_lo = i == 0 ? points[i] : Eigen::Vector3d(m_lo.cwiseMin(points[i]));
      m_hi = i == 0 ? points[i] : Eigen::Vector3d(m_hi.cwiseMax(points[i]));
    }
  }

  /// the index of the point nearest to `p` (ties: the smallest index), or -1 if there is no point
  long nearest(const Eigen::Vector3d& p) const
  {
    if(m_points.empty()) return -1;
    const Eigen::Array3i c = coordinates(p);
    long best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    // rings of cells around the cell of p; a point of ring r is at least (r - 1) cells away,
    // and every point is within the distance to the bounding box plus its diagonal
    const Eigen::Vector3d outside = (m_lo - p).cwiseMax(p - m_hi).cwiseMax(Eigen::Vector3d::Zero());
    const int last_ring = static_cast<int>(std::ceil((outside.norm() + (m_hi - m_lo).norm()) / m_cell)) + 2;
    for(int r = 0; r <= last_ring; ++r) {
      if(best >= 0 && double(r - 1) * m_cell > std::sqrt(best_d)) break;
      for(int dx = -r; dx <= r; ++dx)
        for(int dy = -r; dy <= r; ++dy)
          // the shell of ring r only: all z on its x and y faces, its two z faces elsewhere
          for(int dz = -r; dz <= r; dz += (std::abs(dx) == r || std::abs(dy) == r || r == 0) ? 1 : 2 * r) {
            auto it = m_cells.find(key(c + Eigen::Array3i(dx, dy, dz)));
            if(it == m_cells.end()) continue;
            for(std::size_t i : it->second) {
              const double d = (m_points[i] - p).squaredNorm();
              if(d < best_d || (d == best_d && long(i) < best)) {
                best_d = d;
                best = long(i);
              }
            }
          }
    }
    return best;
  }

  /// the indices of the points within distance `radius` of `p`, in increasing order
  std::vector<std::size_t> within(const Eigen::Vector3d& p, double radius) const
  {
    std::vector<std::size_t> out;
    const int r = static_cast<int>(std::ceil(radius / m_cell));
    const Eigen::Array3i c = coordinates(p);
    for(int dx = -r; dx <= r; ++dx)
      for(int dy = -r; dy <= r; ++dy)
        for(int dz = -r; dz <= r; ++dz) {
          auto it = m_cells.find(key(c + Eigen::Array3i(dx, dy, dz)));
          if(it == m_cells.end()) continue;
          for(std::size_t i : it->second)
            if((m_points[i] - p).squaredNorm() <= radius * radius) out.push_back(i);
        }
    std::sort(out.begin(), out.end());
    return out;
  }

private:
  Eigen::Array3i coordinates(const Eigen::Vector3d& p) const
  {
    return (p.array() / m_cell).floor().cast<int>();
  }
  static std::uint64_t key(const Eigen::Array3i& c)
  {
    const std::uint64_t x = std::uint64_t(std::uint32_t(c[0]) & 0x1fffff), y = std::uint64_t(std::uint32_t(c[1]) & 0x1fffff),
                        z = std::uint64_t(std::uint32_t(c[2]) & 0x1fffff);
    return (x << 42) | (y << 21) | z;
  }
  const std::vector<Eigen::Vector3d>& m_points;
  double m_cell;
  std::unordered_map<std::uint64_t, std::vector<std::size_t> > m_cells;
  Eigen::Vector3d m_lo = Eigen::Vector3d::Zero(), m_hi = Eigen::Vector3d::Zero();
};

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_POINT_GRID_H
