// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The closest-point queries of the stages that move quad vertices over the input surface
// (the relaxation, the untangling of the corners): a point a short step from a point of a
// known face. Measures, on one mesh, the search of an AABB tree from that hint (the baseline,
// `CGAL::AABB_tree::closest_point_and_primitive()` with a hint) against the grid of triangles
// the stages use (`internal::Triangle_grid`), in the same run: the median time per query over
// the runs, the ratio, and whether every answer is the same distance.
//
//     benchmark_closest_points mesh.off [--runs 5] [--queries 200000]
//
// Steps of 0.25, 1 and 4 mean edge lengths, in random tangent directions of the face.

#include <CGAL/Consistent_cross_fields/internal/Triangle_grid.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef std::vector<K::Triangle_3> Triangles;
typedef CGAL::AABB_triangle_primitive<K, Triangles::const_iterator> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;

struct Query
{
  K::Point_3 p, hint;
  std::size_t face;
};

static double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " mesh.off [--runs N] [--queries N]" << std::endl;
    return 2;
  }
  int runs = 5;
  std::size_t count = 200000;
  for(int i = 2; i + 1 < argc; i += 2) {
    const std::string o = argv[i];
    if(o == "--runs") runs = std::max(1, std::atoi(argv[i + 1]));
    else if(o == "--queries") count = std::max(1, std::atoi(argv[i + 1]));
    else {
      std::cerr << "unknown option " << o << std::endl;
      return 2;
    }
  }
  CGAL::Surface_mesh<K::Point_3> mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh) || num_faces(mesh) == 0) {
    std::cerr << argv[1] << ": cannot read a triangle mesh" << std::endl;
    return 1;
  }
  Triangles triangles;
  for(auto f : faces(mesh)) {
    std::vector<K::Point_3> c;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) c.push_back(mesh.point(v));
    triangles.emplace_back(c[0], c[1], c[2]);
  }
  double edge = 0.;
  for(auto e : edges(mesh)) edge += std::sqrt(CGAL::squared_distance(mesh.point(source(halfedge(e, mesh), mesh)),
                                                                     mesh.point(target(halfedge(e, mesh), mesh))));
  edge /= double(num_edges(mesh));

  auto t0 = std::chrono::steady_clock::now();
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  auto t1 = std::chrono::steady_clock::now();
  const CGAL::Consistent_cross_fields::internal::Triangle_grid grid(triangles);
  auto t2 = std::chrono::steady_clock::now();
  std::cout << argv[1] << ": " << triangles.size() << " triangles, mean edge " << edge << "; build: tree "
            << std::chrono::duration<double>(t1 - t0).count() << " s, grid " << std::chrono::duration<double>(t2 - t1).count()
            << " s (cell " << grid.cell_size() / edge << " mean edges)" << std::endl;
  std::cout << "| step (mean edges) | tree, us/query | grid, us/query | ratio | same distances |" << std::endl;
  std::cout << "|---:|---:|---:|---:|---|" << std::endl;

  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0., 1.), g(-1., 1.);
  for(double step : {0.25, 1., 4.}) {
    std::vector<Query> queries;
    queries.reserve(count);
    for(std::size_t i = 0; i < count; ++i) {
      const std::size_t f = rng() % triangles.size();
      const K::Triangle_3& t = triangles[f];
      double a = u(rng), b = u(rng);
      if(a + b > 1.) {
        a = 1. - a;
        b = 1. - b;
      }
      const K::Point_3 hint = t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]);
      K::Vector_3 n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
      K::Vector_3 d(g(rng), g(rng), g(rng));
      const double nn = n.squared_length();
      if(nn > 0.) d = d - (d * n / nn) * n;
      const double dl = std::sqrt(d.squared_length());
      if(dl > 0.) d = d / dl;
      queries.push_back(Query{hint + step * edge * d, hint, f});
    }
    std::vector<double> tree_times, grid_times;
    std::vector<double> tree_d(count), grid_d(count);
    std::size_t declined = 0;
    for(int r = 0; r < runs; ++r) {
      auto a = std::chrono::steady_clock::now();
      for(std::size_t i = 0; i < count; ++i) {
        const auto hit = tree.closest_point_and_primitive(
            queries[i].p, std::make_pair(queries[i].hint, triangles.cbegin() + queries[i].face));
        tree_d[i] = CGAL::squared_distance(queries[i].p, hit.first);
      }
      auto b = std::chrono::steady_clock::now();
      declined = 0;
      for(std::size_t i = 0; i < count; ++i) {
        K::Point_3 c;
        std::size_t f = 0;
        if(grid.closest_point(queries[i].p, queries[i].face, c, f)) {
          grid_d[i] = CGAL::squared_distance(queries[i].p, c);
        } else { // declined: the tree answers, as in the stages
          ++declined;
          const auto hit = tree.closest_point_and_primitive(
              queries[i].p, std::make_pair(queries[i].hint, triangles.cbegin() + queries[i].face));
          grid_d[i] = CGAL::squared_distance(queries[i].p, hit.first);
        }
      }
      auto c = std::chrono::steady_clock::now();
      tree_times.push_back(std::chrono::duration<double>(b - a).count() / double(count) * 1e6);
      grid_times.push_back(std::chrono::duration<double>(c - b).count() / double(count) * 1e6);
    }
    std::size_t differ = 0;
    for(std::size_t i = 0; i < count; ++i)
      if(std::abs(tree_d[i] - grid_d[i]) > 1e-12 * std::max(tree_d[i], edge * edge)) ++differ;
    const double mt = median(tree_times), mg = median(grid_times);
    std::cout << "| " << step << " | " << std::setprecision(3) << mt << " | " << mg << " | " << mg / mt << " | "
              << (differ == 0 ? "yes" : std::to_string(differ) + " differ") << (declined ? " (" + std::to_string(declined) + " declined)" : "")
              << " |" << std::endl;
  }
  return 0;
}
