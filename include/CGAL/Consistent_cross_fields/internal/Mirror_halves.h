// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two geometric steps of the mirror-symmetric quad mesh: cutting a triangle mesh along
// its mirror plane into the half on one side, and gluing a polygon mesh of that half to its
// mirror image along the plane. Both work on polygon soups (points and index lists), which
// CGAL turns into a FaceGraph once they are checked to be manifold.

#ifndef CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_HALVES_H
#define CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_HALVES_H

#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Consistent_cross_fields {
namespace internal {

/// A polygon soup with, per point, the input vertex it is (or -1 for a new point).
struct Mirror_soup
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<int> source_vertex;
  int faces_in_plane = 0; ///< input triangles lying in the plane, which neither half keeps
};

/// The part of the triangle mesh (`points`, `triangles`) on the side `side` (+1: where the
/// plane's normal points, -1: the other) of `plane`, as triangles. Vertices closer to the
/// plane than `snap` are moved onto it first, so that no sliver is cut off next to them
/// (unless that would flatten a triangle into the plane: only triangles that lie in it in
/// the input are left to neither half, `faces_in_plane`); an
/// edge between the two sides is split where it crosses the plane. The points no kept
/// triangle uses are left out. The boundary of the half along the plane lies exactly in it.
inline Mirror_soup split_along_plane(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<std::array<int, 3> >& triangles,
                                     const Reflection_plane& plane, int side, double snap)
{
  const std::size_t nv = points.size();
  std::vector<double> d(nv);
  std::vector<Eigen::Vector3d> p(points);
  std::vector<char> snapped(nv, 0);
  for(std::size_t v = 0; v < nv; ++v) {
    d[v] = side * (points[v] - plane.point).dot(plane.normal);
    snapped[v] = d[v] != 0. && std::abs(d[v]) <= snap;
  }
  // a triangle whose three vertices would all lie in the plane, not all of them there
  // before, would be flattened into it and kept by neither half (a hole): its vertex
  // farthest from the plane keeps its place (one pass: keeping a vertex in place never
  // flattens another triangle)
  for(const std::array<int, 3>& t : triangles) {
    int farthest = -1;
    bool flat = true;
    for(int v : t) {
      flat = flat && (snapped[v] || d[v] == 0.);
      if(snapped[v] && (farthest < 0 || std::abs(d[v]) > std::abs(d[farthest]))) farthest = v;
    }
    if(flat && farthest >= 0) snapped[farthest] = 0;
  }
  for(std::size_t v = 0; v < nv; ++v)
    if(snapped[v]) {
      p[v] -= (side * d[v]) * plane.normal;
      d[v] = 0.;
    }
  Mirror_soup soup;
  std::vector<long> new_index(nv, -1);
  auto vertex = [&](int v) {
    if(new_index[v] < 0) {
      new_index[v] = static_cast<long>(soup.points.size());
      soup.points.push_back(p[v]);
      soup.source_vertex.push_back(v);
    }
    return static_cast<std::size_t>(new_index[v]);
  };
  std::map<std::pair<int, int>, std::size_t> crossing;
  auto cut_point = [&](int a, int b) {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    auto it = crossing.find(key);
    if(it != crossing.end()) return it->second;
    const double t = d[key.first] / (d[key.first] - d[key.second]);
    Eigen::Vector3d x = p[key.first] + t * (p[key.second] - p[key.first]);
    x -= (x - plane.point).dot(plane.normal) * plane.normal; // exactly in the plane
    const std::size_t i = soup.points.size();
    soup.points.push_back(x);
    soup.source_vertex.push_back(-1);
    crossing.emplace(key, i);
    return i;
  };
  for(const std::array<int, 3>& t : triangles) {
    if(d[t[0]] == 0. && d[t[1]] == 0. && d[t[2]] == 0.) {
      ++soup.faces_in_plane;
      continue;
    }
    // the polygon of the triangle on the kept side (Sutherland-Hodgman against the plane)
    std::vector<std::size_t> polygon;
    bool positive = false;
    for(int i = 0; i < 3; ++i) {
      const int a = t[i], b = t[(i + 1) % 3];
      if(d[a] >= 0.) polygon.push_back(vertex(a));
      positive = positive || d[a] > 0.;
      if((d[a] > 0. && d[b] < 0.) || (d[a] < 0. && d[b] > 0.)) polygon.push_back(cut_point(a, b));
    }
    if(!positive || polygon.size() < 3) continue;
    if(polygon.size() == 3) {
      soup.polygons.push_back(polygon);
      continue;
    }
    // a quadrilateral: split along its shorter diagonal
    const auto& q = soup.points;
    const int k = (q[polygon[0]] - q[polygon[2]]).squaredNorm() <= (q[polygon[1]] - q[polygon[3]]).squaredNorm() ? 0 : 1;
    soup.polygons.push_back({polygon[k], polygon[k + 1], polygon[(k + 2) % 4]});
    soup.polygons.push_back({polygon[k], polygon[(k + 2) % 4], polygon[(k + 3) % 4]});
  }
  return soup;
}

/// For every point of the soup that `glue_mirror_image()` makes of points with `on_plane`
/// flags, the index of its mirror image: itself on the plane, otherwise its reflected copy
/// (appended after the points, in their order) and back.
inline std::vector<int> mirror_image_partners(const std::vector<char>& on_plane)
{
  std::vector<int> partner(on_plane.size(), -1);
  for(std::size_t v = 0; v < on_plane.size(); ++v) {
    if(on_plane[v]) {
      partner[v] = static_cast<int>(v);
      continue;
    }
    partner[v] = static_cast<int>(partner.size());
    partner.push_back(static_cast<int>(v));
  }
  return partner;
}

/// The polygon mesh `half` (points and polygons) glued to its mirror image across `plane`:
/// the points with `on_plane` set are shared by both copies, the others are reflected, and
/// the polygons of the copy are reversed so that the whole is consistently oriented.
/// `mirrored`, if given, receives per point of the result whether it is a reflected copy.
inline Mirror_soup glue_mirror_image(const std::vector<Eigen::Vector3d>& points,
                                     const std::vector<std::vector<std::size_t> >& polygons,
                                     const std::vector<char>& on_plane, const Reflection_plane& plane,
                                     std::vector<char>* mirrored = nullptr)
{
  Mirror_soup glued;
  glued.points = points;
  glued.source_vertex.assign(points.size(), -1);
  std::vector<std::size_t> image(points.size());
  for(std::size_t v = 0; v < points.size(); ++v) {
    if(on_plane[v]) {
      image[v] = v;
      continue;
    }
    image[v] = glued.points.size();
    glued.points.push_back(plane.reflect_point(points[v]));
  }
  glued.source_vertex.resize(glued.points.size(), -1);
  glued.polygons = polygons;
  for(const std::vector<std::size_t>& f : polygons) {
    std::vector<std::size_t> g;
    for(auto it = f.rbegin(); it != f.rend(); ++it) g.push_back(image[*it]);
    glued.polygons.push_back(g);
  }
  if(mirrored) {
    mirrored->assign(glued.points.size(), 0);
    std::fill(mirrored->begin() + static_cast<long>(points.size()), mirrored->end(), 1);
  }
  return glued;
}

} // namespace internal
} // namespace Consistent_cross_fields
} // namespace CGAL

#endif // CGAL_CONSISTENT_CROSS_FIELDS_INTERNAL_MIRROR_HALVES_H
