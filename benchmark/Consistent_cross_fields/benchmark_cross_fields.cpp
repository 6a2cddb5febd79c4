// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// benchmark_cross_fields: the timings of SPEC 7 on libcgal-demo's camel (mirror-symmetric
// across the x plane through its area centroid), remeshed to the vertex counts of the
// paper.
//
//   benchmark_cross_fields camel.off [V1 V2 ...] [--runs N] [--cache DIR] [--basis-k K]
//                          [--quads [--quad-edge-fraction F]] [--unit-length]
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
//   reduced the same design with Design_options::basis_size = K (default 100; the first K
//           Laplace-Beltrami eigenfunctions, computed inside the design and timed with it),
//           on a second fresh Cross_field_shape so that no cached eigenbasis is reused
//   quads   with --quads only: quad_mesh() on the field of `design`, on its shape, with the
//           default Quad_mesh_options (edge length 2% of the bounding-box diagonal) or, with
//           --quad-edge-fraction F, the edge length F times that diagonal
//   unit    with --unit-length only: the same design with Design_options::unit_length
//           (L-BFGS from the normalized quadratic solution, the default minimizer), timed
//           whole, on the same shape (its eigenbasis cached by `design`)
// and prints the medians as markdown tables on stdout: the full-basis table with the
// per-stage medians of Design_report::stage_seconds, the CG iterations and the paper's
// point-to-point times for the nearest size; the reduced-basis table (--basis-k 0 skips the
// reduced design) with the basis, solve and CG iterations, the peak resident memory and the
// paper's reduced-basis times; and the symmetry angle errors (quality_measures.h) of all
// fields; with --quads, the quadrangulation table (quad_mesh() time and its stages, their
// shares, the ratio to the floor, flipped triangles, irregular vertices, singularities and
// Quad_mesh_report::valid()); with --unit-length, the unit-length table (its time, the
// ratio to the quadratic design of the same run, iterations, energies and symmetry errors).
// Progress goes to stderr.
//
// With --cache DIR the remeshed meshes are written to DIR/<input stem>_v<V>.off and reused
// when present. Exit status: 0 on success, 2 on a usage error, 1 on any other error (also
// when a quad_mesh() run threw: the tables are printed first, the failure in its row).

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/quad_mesh.h>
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

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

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

/// A count's median: an integer, or a half when the number of runs is even.
std::string count(double x) { return x == std::floor(x) ? fixed(x, 0) : fixed(x, 1); }

/// The peak resident set size of the process so far, in MB (getrusage ru_maxrss: KB on
/// Linux, bytes on macOS); negative where getrusage is not available.
double peak_resident_mb()
{
#if defined(__unix__) || defined(__APPLE__)
  struct rusage u;
  if(getrusage(RUSAGE_SELF, &u) != 0) return -1.;
#if defined(__APPLE__)
  return double(u.ru_maxrss) / (1024. * 1024.);
#else
  return double(u.ru_maxrss) / 1024.;
#endif
#else
  return -1.;
#endif
}

// ---------------------------------------------------------------------------------------
// options

struct Options
{
  std::string mesh;
  std::vector<int> sizes;
  int runs = 3;
  std::string cache;
  int basis_k = 100; // 0: no reduced-basis design
  bool quads = false; // --quads: time quad_mesh() on the designed field
  bool unit_length = false; // --unit-length: time the unit-length design
  double quad_edge_fraction = 0.; // 0: Quad_mesh_options{} (its default edge length)
};

const char* const usage_text =
    "usage: benchmark_cross_fields camel.off [V1 V2 ...] [--runs N] [--cache DIR] [--basis-k K]\n"
    "  V1 V2 ...    target vertex counts (default 5000 11000 20000 27000 50000)\n"
    "  --runs N     timed runs per size, the median is reported (default 3)\n"
    "  --cache DIR  write the remeshed meshes to DIR and reuse them when present\n"
    "  --basis-k K  also time the design in the reduced basis of K Laplace-Beltrami\n"
    "               eigenfunctions (default 100; 0 skips it)\n"
    "  --quads      also time quad_mesh() on the designed field (the quadrangulation table)\n"
    "  --unit-length also time the unit-length design (the unit-length table)\n"
    "  --quad-edge-fraction F\n"
    "               with --quads: quad edge length F times the bounding-box diagonal\n"
    "               (default: Quad_mesh_options{}, i.e. 0.02)\n";

bool parse_integer(const std::string& s, int& x, long smallest)
{
  if(s.empty()) return false;
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if(end != s.c_str() + s.size() || v < smallest || v > 100000000) return false;
  x = static_cast<int>(v);
  return true;
}

bool parse_positive(const std::string& s, int& x) { return parse_integer(s, x, 1); }

Options parse_options(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--help" || a == "-h") {
      std::cout << usage_text;
      std::exit(0);
    }
    if(a == "--unit-length") {
      if(!CCF::has_unit_length_variant()) throw Usage_error("--unit-length: this build has no unit-length variant (Ceres)");
      o.unit_length = true;
      continue;
    }
    if(a == "--quads") {
      o.quads = true;
      continue;
    }
    if(a == "--quad-edge-fraction") {
      if(i + 1 >= argc) throw Usage_error(a + ": missing value");
      const std::string v = argv[++i];
      char* end = nullptr;
      const double x = v.empty() ? 0. : std::strtod(v.c_str(), &end);
      if(v.empty() || end != v.c_str() + v.size() || !(x > 0.) || !std::isfinite(x))
        throw Usage_error("--quad-edge-fraction: '" + v + "' must be a positive number");
      o.quad_edge_fraction = x;
      continue;
    }
    if(a == "--runs" || a == "--cache" || a == "--basis-k") {
      if(i + 1 >= argc) throw Usage_error(a + ": missing value");
      const std::string v = argv[++i];
      if(a == "--cache") {
        if(v.empty()) throw Usage_error("--cache: empty directory name");
        o.cache = v;
      } else if(a == "--basis-k") {
        if(!parse_integer(v, o.basis_k, 0))
          throw Usage_error("--basis-k: '" + v + "' must be a non-negative integer");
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
  if(o.quad_edge_fraction > 0. && !o.quads) throw Usage_error("--quad-edge-fraction needs --quads");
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

/// Per design stage, in the order the design ran them: the seconds of every run.
struct Stage_times
{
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
  void add(const std::vector<std::pair<std::string, double> >& stage_seconds)
  {
    for(const auto& s : stage_seconds) stage(s.first).push_back(s.second);
  }
  void add(const CCF::Design_report& report) { add(report.stage_seconds); }
  double median_of(const std::string& name) const
  {
    const std::vector<double>* x = find_stage(name);
    return x ? median(*x) : std::numeric_limits<double>::quiet_NaN();
  }
};

struct Size_result
{
  int vertices = 0, faces = 0;
  std::vector<double> shape, map, floor, design, design_iterations;
  Stage_times stages; // of the full-basis design
  CCF::Angle_error_summary design_error, floor_error;
  int design_singularities = 0, floor_singularities = 0;

  // the reduced-basis design (empty when --basis-k 0)
  std::vector<double> reduced, reduced_iterations;
  Stage_times reduced_stages;
  CCF::Angle_error_summary reduced_error;
  int reduced_singularities = 0;
  double peak_mb = -1.; // peak resident memory of the process after this size

  // quad_mesh() on the field of the full-basis design (with --quads only)
  std::vector<double> quad;   // seconds of the whole quad_mesh() call, per run
  Stage_times quad_stages;    // Quad_mesh_report::stage_seconds
  double quad_edge_length = 0.; // Quad_mesh_report::edge_length, mesh units
  // of the last run (quad_varies: some count differed between the runs)
  int quads = 0, quad_flipped = 0, quad_irregular = 0, quad_singularities = 0;
  bool quad_valid = false, quad_varies = false;
  std::string quad_message; // Quad_mesh_report::message(), or what quad_mesh() threw
  bool quad_threw = false;

  // the unit-length design (with --unit-length only)
  std::vector<double> unit;    // seconds of the whole design with unit_length, per run
  Stage_times unit_stages;
  CCF::Unit_length_report unit_report; // of the last run
  CCF::Angle_error_summary unit_error;
  int unit_singularities = 0;
};

/// The diagonal of the bounding box of the mesh's points.
double bounding_box_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::bbox_3(m.points().begin(), m.points().end());
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// One timed quad_mesh() run on `field` (the full-basis design of `shape`), into `r`.
void measure_quads(const CCF::Cross_field_shape& shape, const CCF::Cross_field& field, const Mesh& mesh,
                   double edge_fraction, const std::string& tag, Size_result& r)
{
  CCF::Quad_mesh_options options; // edge_length 0: 2% of the bounding-box diagonal
  if(edge_fraction > 0.) options.edge_length = edge_fraction * bounding_box_diagonal(mesh);
  std::string last_stage; // the rounding reports its progress often: say each stage once
  options.progress = [&](const std::string& stage, double) {
    if(stage == last_stage) return;
    last_stage = stage;
    say(tag + "  quad mesh: " + stage);
  };
  Mesh quads;
  CGAL::Real_timer t;
  t.start();
  const CCF::Quad_mesh_report report = CCF::quad_mesh(shape, field, quads, options);
  r.quad.push_back(t.time());
  r.quad_stages.add(report.stage_seconds);
  r.quad_edge_length = report.edge_length;

  const int counts[4] = {report.extraction.quads, report.parametrization.flipped_triangles,
                         report.extraction.irregular_vertices, report.parametrization.singularities};
  if(r.quad.size() > 1 && (counts[0] != r.quads || counts[1] != r.quad_flipped || counts[2] != r.quad_irregular ||
                           counts[3] != r.quad_singularities || report.valid() != r.quad_valid))
    r.quad_varies = true;
  r.quads = counts[0];
  r.quad_flipped = counts[1];
  r.quad_irregular = counts[2];
  r.quad_singularities = counts[3];
  r.quad_valid = report.valid();
  r.quad_message = report.message();
  say(tag + "quad mesh " + fixed(r.quad.back()) + " s: " + std::to_string(r.quads) + " quads, edge length " +
      fixed(report.edge_length, 5) + ", " + std::to_string(r.quad_flipped) + " flipped, " +
      std::to_string(r.quad_irregular) + " irregular, " + std::to_string(r.quad_singularities) +
      " singularities, " + (r.quad_valid ? "valid" : "not valid: " + r.quad_message));
}

/// The paper's point-to-point design times (SPEC 7) and the peer library's smoothest field
/// times, with the sizes they were measured at.
const std::vector<std::pair<int, double> > paper_point_to_point = {
    {5000, 5.}, {11000, 7.}, {20000, 13.}, {27000, 34.}, {50000, 90.}};
/// The paper's reduced-basis design times (MATLAB, design alone), same sizes.
const std::vector<std::pair<int, double> > paper_reduced = {
    {5000, 10.}, {11000, 18.}, {20000, 68.}, {27000, 90.}, {50000, 169.}};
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

Size_result measure(const Mesh& mesh, int runs, int basis_k, bool quads, double quad_edge_fraction, bool unit_length)
{
  Size_result r;
  r.vertices = int(num_vertices(mesh));
  r.faces = int(num_faces(mesh));
  for(int run = 0; run < runs; ++run) {
    const std::string tag = "  run " + std::to_string(run + 1) + "/" + std::to_string(runs) + ": ";
    CGAL::Real_timer t;

    // the map depends on the mesh only: the reduced design below reuses it
    CCF::Reflection_plane plane;
    CCF::Pointwise_map self_map;

    { // full basis; its shape is released before the reduced design builds its own
      say(tag + "shape");
      t.start();
      // a fresh shape every run: it caches the Laplace-Beltrami basis
      const CCF::Cross_field_shape shape(mesh);
      r.shape.push_back(t.time());

      say(tag + "map");
      t.reset();
      plane = CCF::axis_reflection_plane(mesh, 0);
      self_map = CCF::reflection_symmetry_map(mesh, plane);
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
      r.stages.add(report);
      r.design_iterations.push_back(report.solve.iterations);
      say(tag + "floor " + fixed(r.floor.back()) + " s, design " + fixed(r.design.back()) + " s, " +
          std::to_string(report.solve.iterations) + " CG iterations, solver residual " +
          scientific(report.solve.residual));

      if(quads && !r.quad_threw) {
        say(tag + "quad mesh");
        try {
          measure_quads(shape, field, mesh, quad_edge_fraction, tag, r);
        } catch(const std::exception& e) { // reported in the table; the later runs would fail alike
          r.quad_threw = true;
          r.quad_message = e.what();
          say(tag + "quad mesh failed: " + r.quad_message);
        }
      }

      if(unit_length) {
        say(tag + "unit-length design");
        CCF::Design_options unit_options;
        unit_options.unit_length = true;
        std::string last;
        unit_options.progress = [&](const std::string& stage, double) {
          if(stage != last) say(tag + "  unit-length design: " + stage);
          last = stage;
        };
        CCF::Design_report unit_report;
        t.reset();
        const CCF::Cross_field unit_field = CCF::design_symmetric_cross_field(shape, self_map, unit_options, unit_report);
        r.unit.push_back(t.time());
        r.unit_stages.add(unit_report);
        r.unit_report = unit_report.unit_length;
        say(tag + "unit-length design " + fixed(r.unit.back()) + " s, " + std::to_string(r.unit_report.iterations) +
            " iterations, energy " + fixed(r.unit_report.initial_energy, 3) + " -> " + fixed(r.unit_report.final_energy, 3));
        if(run + 1 == runs) {
          r.unit_error = CCF::symmetry_angle_error(shape, unit_field.crosses, plane);
          r.unit_singularities = unit_report.singularities;
        }
      }

      if(run + 1 == runs) { // the fields do not change from run to run: measure them once
        say(tag + "symmetry angle errors");
        r.design_error = CCF::symmetry_angle_error(shape, field.crosses, plane);
        r.floor_error = CCF::symmetry_angle_error(shape, floor_field.crosses, plane);
        r.design_singularities = report.singularities;
        r.floor_singularities = floor_report.singularities;
      }
    }

    if(basis_k > 0) {
      // a second fresh shape (not timed): the full design above cached a smaller eigenbasis
      // on its shape, and the reduced design must compute its own K functions, as it would alone
      say(tag + "shape for the reduced basis");
      const CCF::Cross_field_shape shape(mesh);

      say(tag + "reduced design (k = " + std::to_string(basis_k) + ")");
      CCF::Design_options options;
      options.basis_size = basis_k;
      options.progress = [&](const std::string& stage, double) { say(tag + "  reduced design: " + stage); };
      CCF::Design_report report;
      t.reset();
      const CCF::Cross_field field = CCF::design_symmetric_cross_field(shape, self_map, options, report);
      r.reduced.push_back(t.time());
      r.reduced_stages.add(report);
      r.reduced_iterations.push_back(report.solve.iterations);
      say(tag + "reduced design " + fixed(r.reduced.back()) + " s (basis " +
          fixed(report.seconds("reduced basis")) + " s), " + std::to_string(report.solve.iterations) +
          " CG iterations, solver residual " + scientific(report.solve.residual));

      if(run + 1 == runs) {
        say(tag + "symmetry angle errors of the reduced design");
        r.reduced_error = CCF::symmetry_angle_error(shape, field.crosses, plane);
        r.reduced_singularities = report.singularities;
      }
    }
  }
  r.peak_mb = peak_resident_mb();
  return r;
}

// ---------------------------------------------------------------------------------------
// the tables

std::string seconds_or_dash(double x) { return std::isnan(x) ? std::string("-") : fixed(x); }

/// The project's goal for quad_mesh(): under this many seconds at this many faces (2 cores).
const double quad_goal_seconds = 10.;
const int quad_goal_faces = 100000;

void print_quad_table(const std::vector<Size_result>& results, const std::vector<std::string>& stage_order,
                      int runs, double edge_fraction)
{
  std::ostream& out = std::cout;
  out << "\n## Quadrangulation (median of " << runs << (runs == 1 ? " run" : " runs") << ", seconds)\n\n";
  out << "Goal (project): quad_mesh() under " << fixed(quad_goal_seconds, 0) << " s at " << thousands(quad_goal_faces)
      << " faces on the 2-core target machine.\n\n";
  out << "| vertices | faces | edge length | quads | floor s | quad s | quad/floor |";
  for(const std::string& s : stage_order) out << " " << s << " s (%) |";
  out << " flipped triangles | irregular vertices | singularities | valid | goal |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|";
  for(std::size_t i = 0; i < stage_order.size(); ++i) out << "---:|";
  out << "---:|---:|---:|:---:|:---:|\n";
  std::vector<std::string> notes;
  for(const Size_result& r : results) {
    const double fl = median(r.floor), q = median(r.quad);
    // the goal applies at about 100k faces (within 10%)
    const bool at_goal_size = std::abs(double(r.faces) / quad_goal_faces - 1.) <= 0.1;
    out << "| " << r.vertices << " | " << r.faces << " |";
    if(r.quad_threw) {
      out << " - | - | " << fixed(fl) << " | failed | - |";
      for(std::size_t i = 0; i < stage_order.size(); ++i) out << " - |";
      out << " - | - | - | no | " << (at_goal_size ? "missed" : "-") << " |\n";
      notes.push_back(std::to_string(r.vertices) + " vertices: quad_mesh() threw after " +
                      std::to_string(r.quad.size()) + " successful run(s): " + r.quad_message);
      continue;
    }
    out << " " << fixed(r.quad_edge_length, 5) << " | " << r.quads << " | " << fixed(fl) << " | " << fixed(q) << " | "
        << (fl > 0. ? fixed(q / fl, 1) : std::string("-")) << " |";
    for(const std::string& s : stage_order) {
      const double x = r.quad_stages.median_of(s);
      if(std::isnan(x))
        out << " - |";
      else
        out << " " << fixed(x) << " (" << (q > 0. ? fixed(100. * x / q, 0) : std::string("-")) << "%) |";
    }
    out << " " << r.quad_flipped << " | " << r.quad_irregular << " | " << r.quad_singularities << " | "
        << (r.quad_valid ? "yes" : "no") << " | "
        << (at_goal_size ? (q < quad_goal_seconds ? "met" : "missed") : "-") << " |\n";
    if(!r.quad_valid)
      notes.push_back(std::to_string(r.vertices) + " vertices, not valid: " + r.quad_message);
    if(r.quad_varies)
      notes.push_back(std::to_string(r.vertices) + " vertices: the counts or valid() differed between the runs "
                      "(the table shows the last run)");
  }
  out << "\nquad: the whole CGAL::Consistent_cross_fields::quad_mesh() call on the field of the full-basis design "
         "(the design column of the first table) and on its Cross_field_shape, with "
      << (edge_fraction > 0. ? "Quad_mesh_options::edge_length = " + fixed(edge_fraction, 4) +
                                   " x the bounding-box diagonal"
                             : std::string("the default Quad_mesh_options{} (edge length 2% of the bounding-box "
                                           "diagonal)"))
      << "; edge length: Quad_mesh_report::edge_length in mesh units; quad/floor: the median quad time over the "
         "median floor (alpha_c = 0) of the first table, same program run; stage columns: the medians of "
         "Quad_mesh_report::stage_seconds and, in parentheses, their share of the median quad time (they need not "
         "add up to 100%: medians, and the few steps outside the stages); quads: Quad_extraction_report::quads; "
         "flipped triangles: Parametrization_report::flipped_triangles (after stiffening); irregular vertices: "
         "Quad_extraction_report::irregular_vertices (interior valence != 4, boundary valence != 3); "
         "singularities: Parametrization_report::singularities (vertices of nonzero index of the combed field); "
         "valid: Quad_mesh_report::valid(); counts and valid of the last run; goal: quad s against the "
      << fixed(quad_goal_seconds, 0) << " s goal, for the sizes within 10% of " << thousands(quad_goal_faces)
      << " faces only.\n";
  for(const std::string& n : notes) out << "\n- " << n;
  if(!notes.empty()) out << "\n";
  out << std::flush;
}

void print_unit_length_table(const std::vector<Size_result>& results, int runs)
{
  std::ostream& out = std::cout;
  out << "\n### Unit-length variant (medians of " << runs << " runs)\n\n";
  out << "| vertices | faces | design s | unit-length design s | unit/design | minimization s | iterations | "
         "energy: quadratic, normalized | unit length | shrink ratio | singularities: quadratic | unit | "
         "symmetry median deg: quadratic | unit | area > 10 deg: quadratic | unit |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Size_result& r : results) {
    const double d = median(r.design), u = median(r.unit);
    const CCF::Unit_length_report& ul = r.unit_report;
    out << "| " << r.vertices << " | " << r.faces << " | " << fixed(d) << " | " << fixed(u) << " | " << fixed(u / d, 1)
        << " | " << fixed(r.unit_stages.median_of("unit length")) << " | " << ul.iterations << " | "
        << fixed(ul.initial_energy, 3) << " | " << fixed(ul.final_energy, 3) << " | " << scientific(ul.shrink_ratio)
        << " | " << r.design_singularities << " | " << r.unit_singularities << " | " << fixed(r.design_error.median, 2)
        << " | " << fixed(r.unit_error.median, 2) << " | " << fixed(100. * r.design_error.area_above_10, 2) << "% | "
        << fixed(100. * r.unit_error.area_above_10, 2) << "% |\n";
  }
  out << "\ndesign: the quadratic design of the same run (the baseline); unit-length design: the same call with "
         "Design_options::unit_length, L-BFGS (the default minimizer, at most "
      << CCF::Design_options().unit_length_iterations
      << " iterations); minimization: its \"unit length\" stage; energy: the blended energy 1/2 y^T H y - b^T y of "
         "the normalized quadratic solution and of the result (Unit_length_report, last run); shrink ratio: smallest "
         "over median |u_f| of the quadratic solution.\n";
}

void print_tables(const std::vector<Size_result>& results, const std::vector<std::string>& stage_order,
                  int runs, int basis_k)
{
  std::ostream& out = std::cout;
  out << "\n## Field design on the camel (median of " << runs << (runs == 1 ? " run" : " runs")
      << ", seconds)\n\n";
  out << "| vertices | faces | shape s | map s | floor s | design s | design/floor |";
  for(const std::string& s : stage_order) out << " " << s << " s |";
  out << " CG iterations | paper p2p s | Directional s |\n";
  out << "|---:|---:|---:|---:|---:|---:|---:|";
  for(std::size_t i = 0; i < stage_order.size(); ++i) out << "---:|";
  out << "---:|---:|---:|\n";
  for(const Size_result& r : results) {
    const double fl = median(r.floor), de = median(r.design);
    const auto paper = nearest(paper_point_to_point, r.vertices);
    const auto peer = nearest(directional_faces, r.faces);
    out << "| " << r.vertices << " | " << r.faces << " | " << fixed(median(r.shape)) << " | "
        << fixed(median(r.map)) << " | " << fixed(fl) << " | " << fixed(de) << " | "
        << (fl > 0. ? fixed(de / fl, 1) : std::string("-")) << " |";
    for(const std::string& s : stage_order) out << " " << seconds_or_dash(r.stages.median_of(s)) << " |";
    out << " " << count(median(r.design_iterations)) << " |";
    out << " " << fixed(paper.second, 0) << " (" << thousands(paper.first) << " V) | " << fixed(peer.second, 2)
        << " (" << thousands(peer.first) << " F) |\n";
  }
  out << "\nfloor: alpha_c = 0 (smoothness and alignment, one sparse factorization); design: default "
         "Design_options (alpha_c = 0.9, alpha_l = 0.01, 20 test functions); stage columns: "
         "Design_report::stage_seconds of the design; CG iterations: Solve_report::iterations of the "
         "design. paper p2p: the paper's point-to-point design "
         "time at the nearest size (MATLAB, 3.2 GHz Xeon, SPEC 7); Directional: the peer library's "
         "smoothest field at the nearest face count (SPEC 7), the bar for the floor.\n";

  const bool reduced = basis_k > 0;
  if(reduced) {
    out << "\n## Reduced basis (k = " << basis_k << ") (median of " << runs << (runs == 1 ? " run" : " runs")
        << ", seconds)\n\n";
    out << "| vertices | faces | floor s | basis s | design s | design/floor | solve s | CG iterations "
           "| peak memory MB | paper reduced s |\n";
    out << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for(const Size_result& r : results) {
      const double fl = median(r.floor), de = median(r.reduced);
      const auto paper = nearest(paper_reduced, r.vertices);
      out << "| " << r.vertices << " | " << r.faces << " | " << fixed(fl) << " | "
          << seconds_or_dash(r.reduced_stages.median_of("reduced basis")) << " | " << fixed(de) << " | "
          << (fl > 0. ? fixed(de / fl, 1) : std::string("-")) << " | "
          << seconds_or_dash(r.reduced_stages.median_of("solve")) << " | " << count(median(r.reduced_iterations))
          << " | " << (r.peak_mb >= 0. ? fixed(r.peak_mb, 0) : std::string("-")) << " | "
          << fixed(paper.second, 0) << " (" << thousands(paper.first) << " V) |\n";
    }
    out << "\nfloor: the floor of the table above, same runs; basis: the \"reduced basis\" stage of "
           "Design_report::stage_seconds (the first "
        << basis_k
        << " Laplace-Beltrami eigenfunctions and the reduced functional map, computed inside the design on a "
           "fresh Cross_field_shape); design: the whole design_symmetric_cross_field with "
           "Design_options::basis_size = "
        << basis_k
        << ", the basis included, default options otherwise; solve: its \"solve\" stage; CG iterations: "
           "Solve_report::iterations. peak memory: getrusage ru_maxrss of the process after all runs of "
           "the size (a high-water mark over the whole program, so it never decreases down the table). "
           "paper reduced: the paper's reduced-basis design time at the nearest size (MATLAB, design "
           "alone).\n";
  }

  out << "\n## Symmetry angle error (SPEC 6; x mirror through the area centroid)\n\n";
  out << "| vertices | design median deg | design area > 10 deg | floor median deg | floor area > 10 deg |";
  if(reduced) out << " reduced median deg | reduced area > 10 deg |";
  out << " design singularities | floor singularities |";
  if(reduced) out << " reduced singularities |";
  out << "\n|---:|---:|---:|---:|---:|---:|---:|" << (reduced ? "---:|---:|---:|" : "") << "\n";
  for(const Size_result& r : results) {
    out << "| " << r.vertices << " | " << fixed(r.design_error.median, 2) << " | "
        << fixed(100. * r.design_error.area_above_10, 1) << "% | " << fixed(r.floor_error.median, 2) << " | "
        << fixed(100. * r.floor_error.area_above_10, 1) << "% |";
    if(reduced)
      out << " " << fixed(r.reduced_error.median, 2) << " | " << fixed(100. * r.reduced_error.area_above_10, 1)
          << "% |";
    out << " " << r.design_singularities << " | " << r.floor_singularities << " |";
    if(reduced) out << " " << r.reduced_singularities << " |";
    out << "\n";
  }
  if(reduced)
    out << "\ndesign: full basis; reduced: the design of the reduced-basis table (k = " << basis_k << ").\n";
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
    if(o.basis_k > 0 && o.basis_k > int(num_vertices(mesh)) - 1)
      throw std::runtime_error("--basis-k " + std::to_string(o.basis_k) + " does not fit the mesh of " +
                               std::to_string(num_vertices(mesh)) + " vertices (at most " +
                               std::to_string(int(num_vertices(mesh)) - 1) + ")");
    results.push_back(measure(mesh, o.runs, o.basis_k, o.quads, o.quad_edge_fraction, o.unit_length));
    // stage names as the design reported them, new ones appended
    for(const auto& s : results.back().stages.stages)
      if(std::find(stage_order.begin(), stage_order.end(), s.first) == stage_order.end()) stage_order.push_back(s.first);
  }
  print_tables(results, stage_order, o.runs, o.basis_k);
  if(o.unit_length) print_unit_length_table(results, o.runs);
  bool quads_threw = false;
  if(o.quads) {
    std::vector<std::string> quad_stage_order; // the union of the quad_mesh() stages, in order
    for(const Size_result& r : results) {
      quads_threw = quads_threw || r.quad_threw;
      for(const auto& s : r.quad_stages.stages)
        if(std::find(quad_stage_order.begin(), quad_stage_order.end(), s.first) == quad_stage_order.end())
          quad_stage_order.push_back(s.first);
    }
    print_quad_table(results, quad_stage_order, o.runs, o.quad_edge_fraction);
  }
  say("done");
  if(quads_threw) {
    std::cerr << "benchmark_cross_fields: error: quad_mesh() failed (see the quadrangulation table)" << std::endl;
    return 1;
  }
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
