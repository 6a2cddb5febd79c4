// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_cross_fields: the timings of SPEC 7 on libcgal-demo's camel (mirror-symmetric
// across the x plane through its area centroid), remeshed to the vertex counts of the
// paper.
//
//   benchmark_cross_fields camel.off [V1 V2 ...] [--runs N] [--cache DIR]
//
// For every target vertex count V (default 5000 11000 20000 27000 50000) the mesh is
// remeshed with PMP::isotropic_remeshing (target edge length L0 sqrt(V0/V), corrected until
// the count is within 5% or three attempts were made), then, N times (default 3), on a fresh
// Cross_field_shape:
//   shape   the Cross_field_shape construction
//   map     axis_reflection_plane(mesh, 0) and reflection_symmetry_map
//   floor   design_symmetric_cross_field with alpha_consistency = 0 (smoothness and
//           alignment only: one sparse factorization, the floor of SPEC 7)
//   design  design_symmetric_cross_field with the default Design_options
// and prints the medians as a markdown table on stdout, with the per-stage medians of
// Design_report::stage_seconds, the paper's point-to-point times for the nearest size, and
// the symmetry angle errors (quality_measures.h). Progress goes to stderr.
//
// With --cache DIR the remeshed meshes are written to DIR/<input stem>_v<V>.off and reused
// when present. Exit status: 0 on success, 2 on a usage error, 1 on any other error.

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------------------------------
// progress and small helpers

CGAL::Real_timer wall_clock;

void say(const std::string& what)
{
  std::fprintf(stderr, "[%8.2f s] %s\n", wall_clock.time(), what.c_str());
  std::fflush(stderr);
}

double median(std::vector<double> x)
{
  if(x.empty()) return 0.;
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

std::string scientific(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2e", x);
  return buf;
}

std::string fixed(double x, int digits = 3)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, x);
  return buf;
}

// ---------------------------------------------------------------------------------------
// options

struct Options
{
  std::string mesh;
  std::vector<int> sizes;
  int runs = 3;
  std::string cache;
};

const char* const usage_text =
    "usage: benchmark_cross_fields camel.off [V1 V2 ...] [--runs N] [--cache DIR]\n"
    "  V1 V2 ...    target vertex counts (default 5000 11000 20000 27000 50000)\n"
    "  --runs N     timed runs per size, the median is reported (default 3)\n"
    "  --cache DIR  write the remeshed meshes to DIR and reuse them when present\n";

bool parse_positive(const std::string& s, int& x)
{
  if(s.empty()) return false;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(end != s.c_str() + s.size() || v < 1 || v > 100000000) return false;
  x = static_cast<int>(v);
  return true;
}

Options parse_options(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") {
      std::cout << usage_text;
      std::exit(0);
    }
    if(a == "--runs" || a == "--cache") {
      if(i + 1 >= argc) throw Usage_error(a + ": missing value");
      const std::string v = argv[++i];
      if(a == "--cache") {
        if(v.empty()) throw Usage_error("--cache: empty directory name");
        o.cache = v;
      } else if(!parse_positive(v, o.runs))
        throw Usage_error("--runs: '" + v + "' must be a positive integer");
      continue;
    }
    if(a.compare(0, 2, "--") == 0) throw Usage_error("unknown option '" + a + "'");
    if(o.mesh.empty()) {
      o.mesh = a;
      continue;
    }
    int v = 0;
    if(!parse_positive(a, v) || v < 4)
      throw Usage_error("target vertex count '" + a + "' must be an integer of at least 4");
    o.sizes.push_back(v);
  }
  if(o.mesh.empty()) throw Usage_error("the mesh (camel.off) is required");
  if(o.sizes.empty()) o.sizes = {5000, 11000, 20000, 27000, 50000};
  return o;
}

// ---------------------------------------------------------------------------------------
// meshes

Mesh read_mesh(const std::string& path)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || num_faces(m) == 0 || !CGAL::is_triangle_mesh(m))
    throw std::runtime_error("cannot read a triangle mesh from '" + path + "'");
  return m;
}

double mean_edge_length(const Mesh& m)
{
  double sum = 0.;
  for(auto e : edges(m)) sum += std::sqrt(CGAL::to_double(CGAL::squared_distance(
                              m.point(source(e, m)), m.point(target(e, m)))));
  return num_edges(m) > 0 ? sum / double(num_edges(m)) : 0.;
}

/// Isotropic remeshing of `input` to about `target` vertices. The vertex density goes
/// like 1/L^2, so L = L0 sqrt(V0/V) is the first guess and L *= sqrt(V_got/V) the
/// correction; every attempt starts from the input. The closest attempt is kept.
Mesh remesh_to_vertex_count(const Mesh& input, int target)
{
  const double l0 = mean_edge_length(input);
  double length = l0 * std::sqrt(double(num_vertices(input)) / double(target));
  Mesh best;
  double best_error = std::numeric_limits<double>::infinity();
  for(int attempt = 0; attempt < 3; ++attempt) {
    Mesh m = input;
    PMP::isotropic_remeshing(faces(m), length, m, CGAL::parameters::number_of_iterations(3));
    m.collect_garbage();
    const double got = double(num_vertices(m));
    const double error = std::abs(got - target) / target;
    say("  remeshing to " + std::to_string(target) + " vertices: edge length " + fixed(length, 5) + " gave " +
        std::to_string(num_vertices(m)) + " vertices (" + fixed(100. * error, 1) + "% off)");
    if(error < best_error) {
      best_error = error;
      best = std::move(m);
    }
    if(error <= 0.05) break;
    length *= std::sqrt(got / target);
  }
  return best;
}

/// The mesh of `target` vertices: from the cache when it is there, remeshed (and cached)
/// otherwise. A freshly remeshed mesh is written with 17 digits (doubles round-trip exactly)
/// and read back, so that the run that writes the cache and the runs that reuse it time the
/// very same mesh, in the same vertex order.
Mesh sized_mesh(const Mesh& input, const Options& o, int target)
{
  if(o.cache.empty()) return remesh_to_vertex_count(input, target);
  const fs::path file = fs::path(o.cache) / (fs::path(o.mesh).stem().string() + "_v" + std::to_string(target) + ".off");
  if(fs::exists(file)) {
    say("  reusing the cached mesh " + file.string());
    return read_mesh(file.string());
  }
  Mesh m = remesh_to_vertex_count(input, target);
  std::error_code ec;
  fs::create_directories(o.cache, ec);
  // written to a temporary name and renamed, so that an interrupted run leaves no partial file
  const fs::path tmp = file.string() + ".tmp";
  if(!CGAL::IO::write_OFF(tmp.string(), m, CGAL::parameters::stream_precision(17)))
    throw std::runtime_error("cannot write the cached mesh '" + tmp.string() + "'");
  fs::rename(tmp, file);
  say("  cached the mesh as " + file.string());
  return read_mesh(file.string());
}

// ---------------------------------------------------------------------------------------
// measurements

struct Size_result
{
  int vertices = 0, faces = 0;
  std::vector<double> shape, map, floor, design;
  // per design stage, in the order the design ran them: the seconds of every run
  std::vector<std::pair<std::string, std::vector<double> > > stages;

  std::vector<double>& stage(const std::string& name)
  {
    for(auto& s : stages)
      if(s.first == name) return s.second;
    stages.emplace_back(name, std::vector<double>());
    return stages.back().second;
  }
  const std::vector<double>* find_stage(const std::string& name) const
  {
    for(const auto& s : stages)
      if(s.first == name) return &s.second;
    return nullptr;
  }
  CCF::Angle_error_summary design_error, floor_error;
  int design_singularities = 0, floor_singularities = 0;
};

/// The paper's point-to-point design times (SPEC 7) and the peer library's smoothest field
/// times, with the sizes they were measured at.
const std::vector<std::pair<int, double> > paper_point_to_point = {
    {5000, 5.}, {11000, 7.}, {20000, 13.}, {27000, 34.}, {50000, 90.}};
const std::vector<std::pair<int, double> > directional_faces = {
    {10000, 0.04}, {22000, 0.10}, {41000, 0.24}, {54000, 0.34}, {99000, 0.77}};

std::pair<int, double> nearest(const std::vector<std::pair<int, double> >& table, int n)
{
  std::pair<int, double> best = table.front();
  for(const auto& t : table)
    if(std::abs(std::log(double(n) / t.first)) < std::abs(std::log(double(n) / best.first))) best = t;
  return best;
}

std::string thousands(int n) { return std::to_string((n + 500) / 1000) + "k"; }

Size_result measure(const Mesh& mesh, int runs)
{
  Size_result r;
  r.vertices = int(num_vertices(mesh));
  r.faces = int(num_faces(mesh));
  for(int run = 0; run < runs; ++run) {
    const std::string tag = "  run " + std::to_string(run + 1) + "/" + std::to_string(runs) + ": ";
    CGAL::Real_timer t;

    say(tag + "shape");
    t.start();
    // a fresh shape every run: it caches the Laplace-Beltrami basis
    const CCF::Cross_field_shape shape(mesh);
    r.shape.push_back(t.time());

    say(tag + "map");
    t.reset();
    const CCF::Reflection_plane plane = CCF::axis_reflection_plane(mesh, 0);
    const CCF::Pointwise_map self_map = CCF::reflection_symmetry_map(mesh, plane);
    r.map.push_back(t.time());

    say(tag + "floor (alpha_c = 0)");
    CCF::Design_options floor_options;
    floor_options.alpha_consistency = 0.;
    CCF::Design_report floor_report;
    t.reset();
    const CCF::Cross_field floor_field =
        CCF::design_symmetric_cross_field(shape, self_map, floor_options, floor_report);
    r.floor.push_back(t.time());

    say(tag + "design (default options)");
    CCF::Design_options options;
    options.progress = [&](const std::string& stage, double) { say(tag + "  design: " + stage); };
    CCF::Design_report report;
    t.reset();
    const CCF::Cross_field field = CCF::design_symmetric_cross_field(shape, self_map, options, report);
    r.design.push_back(t.time());
    for(const auto& s : report.stage_seconds) r.stage(s.first).push_back(s.second);
    say(tag + "floor " + fixed(r.floor.back()) + " s, design " + fixed(r.design.back()) + " s, solver residual " +
        scientific(report.solve.residual));

    if(run + 1 == runs) { // the fields do not change from run to run: measure them once
      say(tag + "symmetry angle errors");
      r.design_error = CCF::symmetry_angle_error(shape, field.crosses, plane);
      r.floor_error = CCF::symmetry_angle_error(shape, floor_field.crosses, plane);
      r.design_singularities = report.singularities;
      r.floor_singularities = floor_report.singularities;
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------
// the tables

void print_tables(const std::vector<Size_result>& results, const std::vector<std::string>& stage_order,
                  int runs)
{
  std::ostream& out = std::cout;
  out << "\n## Field design on the camel (median of " << runs << (runs == 1 ? " run" : " runs")
      << ", seconds)\n\n";
  out << "| vertices | faces | shape s | map s | floor s | design s | design/floor |";
  for(const std::string& s : stage_order) out << " " << s << " s |";
  out << " paper p2p s | Directional s |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|";
  for(std::size_t i = 0; i < stage_order.size(); ++i) out << "---:|";
  out << "---:|---:|\n";
  for(const Size_result& r : results) {
    const double fl = median(r.floor), de = median(r.design);
    const auto paper = nearest(paper_point_to_point, r.vertices);
    const auto peer = nearest(directional_faces, r.faces);
    out << "| " << r.vertices << " | " << r.faces << " | " << fixed(median(r.shape)) << " | "
        << fixed(median(r.map)) << " | " << fixed(fl) << " | " << fixed(de) << " | "
        << (fl > 0. ? fixed(de / fl, 1) : std::string("-")) << " |";
    for(const std::string& s : stage_order) {
      const std::vector<double>* x = r.find_stage(s);
      out << " " << (x ? fixed(median(*x)) : std::string("-")) << " |";
    }
    out << " " << fixed(paper.second, 0) << " (" << thousands(paper.first) << " V) | " << fixed(peer.second, 2)
        << " (" << thousands(peer.first) << " F) |\n";
  }
  out << "\nfloor: alpha_c = 0 (smoothness and alignment, one sparse factorization); design: default "
         "Design_options (alpha_c = 0.9, alpha_l = 0.01, 20 test functions); stage columns: "
         "Design_report::stage_seconds of the design. paper p2p: the paper's point-to-point design "
         "time at the nearest size (MATLAB, 3.2 GHz Xeon, SPEC 7); Directional: the peer library's "
         "smoothest field at the nearest face count (SPEC 7), the bar for the floor.\n";

  out << "\n## Symmetry angle error (SPEC 6; x mirror through the area centroid)\n\n";
  out << "| vertices | design median deg | design area > 10 deg | floor median deg | floor area > 10 deg "
         "| design singularities | floor singularities |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Size_result& r : results)
    out << "| " << r.vertices << " | " << fixed(r.design_error.median, 2) << " | "
        << fixed(100. * r.design_error.area_above_10, 1) << "% | " << fixed(r.floor_error.median, 2) << " | "
        << fixed(100. * r.floor_error.area_above_10, 1) << "% | " << r.design_singularities << " | "
        << r.floor_singularities << " |\n";
  out << std::flush;
}

int run(int argc, char** argv)
{
  wall_clock.start();
  const Options o = parse_options(argc, argv);
  say("reading " + o.mesh);
  const Mesh input = read_mesh(o.mesh);
  say("input: " + std::to_string(num_vertices(input)) + " vertices, " + std::to_string(num_faces(input)) +
      " faces, mean edge length " + fixed(mean_edge_length(input), 5));

  std::vector<Size_result> results;
  std::vector<std::string> stage_order; // union of the stage names, in the order they ran
  for(int target : o.sizes) {
    say("size " + std::to_string(target));
    const Mesh mesh = sized_mesh(input, o, target);
    say("  " + std::to_string(num_vertices(mesh)) + " vertices, " + std::to_string(num_faces(mesh)) + " faces");
    results.push_back(measure(mesh, o.runs));
    // stage names as the design reported them, new ones appended
    for(const auto& s : results.back().stages)
      if(std::find(stage_order.begin(), stage_order.end(), s.first) == stage_order.end()) stage_order.push_back(s.first);
  }
  print_tables(results, stage_order, o.runs);
  say("done");
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  try {
    return run(argc, argv);
  } catch(const Usage_error& e) {
    std::cerr << "benchmark_cross_fields: error: " << e.what() << "\n" << usage_text;
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "benchmark_cross_fields: error: " << e.what() << std::endl;
    return 1;
  }
}
