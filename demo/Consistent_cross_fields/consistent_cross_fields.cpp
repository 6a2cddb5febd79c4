// Copyright (c) 2026 The Consistent_cross_fields authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// consistent_cross_fields: the command-line program of the package (SPEC 8), a thin layer
// over the library. It reads one triangle mesh with a self-map (a given MAP file or a mirror
// symmetry), designs the consistent cross field and writes the field, its singularities, the
// quad mesh of the field (SPEC 5) and a JSON report.
//
// Every check (options, input files, map) happens before the computation, and the output
// files are written only after the whole computation succeeded, each to a temporary file
// in its own directory that is then renamed into place: no output file is ever partially
// written, and a failed run leaves existing files untouched.

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/map_quality.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/mirror_symmetric_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quad_mesh.h>
#include <CGAL/Consistent_cross_fields/transferred_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>
#include <CGAL/Consistent_cross_fields/IO/field_files.h>
#include <CGAL/Consistent_cross_fields/IO/map_files.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <memory>
#include <mutex>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <atomic>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace CCF = CGAL::Consistent_cross_fields;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;

const char* const program = "consistent_cross_fields";

// ---------------------------------------------------------------------------------------
// errors

/// An error that ends the run: the message goes to stderr after the common prefix.
struct Cli_error : std::runtime_error
{
  int status;
  Cli_error(const std::string& m, int s) : std::runtime_error(m), status(s) {}
};

[[noreturn]] void fail(const std::string& message) { throw Cli_error(message, 1); }
[[noreturn]] void usage_error(const std::string& message) { throw Cli_error(message, 2); }

// the mean distance of the mirror images of the vertices to the surface, as a fraction of the
// bounding-box diagonal, above which --symmetry warns that the mesh is not symmetric
constexpr double poor_mirror_distance = 0.02;

// the measures of pointwise_map_quality() above which a given pointwise map is called poor:
// the known conformal pairs and mirror self-maps of the tests stay below a Dirichlet ratio of
// 1.02 and 0.5% of distorted or folded area, 4-ring noise reaches 22 and 15%, a tear 3.6 and
// 8%, a half folded onto the other 50% (test pairs_map_quality)
constexpr double poor_dirichlet_ratio = 2., poor_distorted_area = 0.05, poor_folded_area = 0.05,
                 poor_round_trip = 0.02;

/// why `q` makes its map poor ("" if it does not); the round trip is judged apart, for the two
/// maps of a pair together (a self-map need not be its own inverse: a rotational symmetry)
std::string poor_map_reasons(const CCF::Pointwise_map_quality& q)
{
  std::string why;
  auto add = [&](bool poor, const std::string& what) {
    if(poor) why += (why.empty() ? "" : ", ") + what;
  };
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "its Dirichlet energy is %.3g times the area it maps onto (1 for a conformal map)",
                q.dirichlet_ratio);
  add(q.dirichlet_ratio > poor_dirichlet_ratio, buffer);
  std::snprintf(buffer, sizeof buffer, "%.3g%% of the area is torn or distorted", 100. * q.distorted_area);
  add(q.distorted_area > poor_distorted_area, buffer);
  std::snprintf(buffer, sizeof buffer, "%.3g%% of the area is folded over", 100. * q.folded_area);
  add(q.folded_area > poor_folded_area, buffer);
  return why;
}

/// the program's --curvature-sizing and --feature-angle: the library's
const double default_curvature_sizing = CCF::Quad_mesh_options().curvature_sizing;
const double default_feature_angle = CCF::Quad_mesh_options().feature_angle;

/// the exit status of a run whose quad mesh is not valid (see --keep-invalid)
constexpr int invalid_quads_status = 3;

std::string quote(const std::string& s) { return "'" + s + "'"; }

/// appends to `message` the parts of `more` ("; "-separated) that it does not have yet
void append_new_parts(std::string& message, const std::string& more)
{
  std::size_t begin = 0;
  while(begin < more.size()) {
    std::size_t end = more.find("; ", begin);
    if(end == std::string::npos) end = more.size();
    const std::string part = more.substr(begin, end - begin);
    if(!part.empty() && message.find(part) == std::string::npos) message += (message.empty() ? "" : "; ") + part;
    begin = end + 2;
  }
}

/// "'file', line N: " or "'file': "
std::string at(const std::string& file, long line = 0)
{
  return line > 0 ? quote(file) + ", line " + std::to_string(line) + ": " : quote(file) + ": ";
}

// ---------------------------------------------------------------------------------------
// number parsing (whole token, no leading or trailing garbage) and fields: those of the
// library's readers, so that the mesh and the map files read numbers alike

using CCF::IO::internal::parse_double;
using CCF::IO::internal::parse_integer;
using CCF::IO::internal::parse_double_field;
using CCF::IO::internal::parse_integer_field;
using CCF::IO::internal::split_fields;

std::string format_double(double x, const char* fmt = "%.10g")
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, x);
  return buf;
}

/// where the quad mesh lost the input's genus: the input's handles too small for its quads
std::string small_handles_text(const std::vector<CCF::Small_handle>& handles, double edge_length)
{
  std::string s = "the genus was lost at " + std::to_string(handles.size()) +
                  " handle(s) of the input that fit in a ball of about an edge length (";
  for(std::size_t i = 0; i < handles.size() && i < 5; ++i)
    s += (i ? "; " : "") + std::string("around vertex ") + std::to_string(handles[i].vertex) + ", radius " +
         format_double(handles[i].radius / edge_length, "%.2g") + " edge length";
  if(handles.size() > 5) s += "; ...";
  return s + "): quads of this size cannot keep them";
}

std::string lower(std::string s)
{
  for(char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// ---------------------------------------------------------------------------------------
// options

struct Options
{
  std::string mesh, mesh2, map12, map21;
  std::string symmetry; // "", "x", "y", "z", "auto"
  std::string self_map;
  std::string basis = "full";
  long long basis_k = 0; // > 0 when an integer K was given
  bool basis_given = false;
  double alpha_c = CCF::Design_options().alpha_consistency;
  double alpha_l = CCF::Design_options().alpha_alignment;
  bool alpha_c_given = false;
  int test_functions = CCF::Design_options().number_of_test_functions;
  std::string field, singularities, stats, field2, singularities2;
  std::string quads, quads2;  // quad meshes, .obj or .off
  double edge_length = 0.;    // target edge length of the quads in mesh units; 0: the default
  double curvature_sizing = -1.; // -1: default_curvature_sizing
  double feature_angle = -1.;    // -1: default_feature_angle
  int repair_rounds = CCF::Quad_mesh_options().repair_rounds;
  int refinement_rounds = CCF::Quad_mesh_options().refinement_rounds;
  double handle_sizing = CCF::Quad_mesh_options().handle_sizing;
  double cancellation_distance = CCF::Design_options().cancellation_distance; // in edge lengths
  std::string quad_layout;    // "", "mirror", "independent"; "": mirror with --symmetry and alpha_c > 0
  bool quiet = false;
  bool keep_invalid = false;  // write a quad mesh that is not valid (exit status 3)
  bool unit_length = false;   // the nonlinear variant
  CCF::Unit_length_solver unit_length_solver = CCF::Design_options().unit_length_solver;
  int unit_length_iterations = CCF::Design_options().unit_length_iterations;
  int threads = CCF::Design_options().threads; // 0: the hardware's
};

void print_help(std::ostream& out)
{
  const CCF::Design_options d;
  out << "Usage: " << program << " --mesh A.off [options]\n"
      << "\n"
      << "Designs a cross field on the triangle mesh A that is smooth, aligned to the principal\n"
      << "curvature directions and consistent with a self-map (a symmetry) of A, or cross fields\n"
      << "on two meshes A and B consistent with maps between them.\n"
      << "\n"
      << "Input:\n"
      << "  --mesh A            triangle mesh (OFF, OBJ, PLY, STL); vertices and faces keep the\n"
      << "                      order of the file, 0-based (required)\n"
      << "  --symmetry AXIS     self-map: reflection across the plane through the area centroid\n"
      << "                      normal to AXIS = x, y or z, or the best such plane (auto),\n"
      << "                      mapped back onto the surface by closest point\n"
      << "  --self-map MAP      self-map from a file: one line per vertex of A, in order,\n"
      << "                      either 't' (image is vertex t) or 't b0 b1 b2' (image in face t,\n"
      << "                      barycentric weights of its vertices in the order of the file)\n"
      << "  --mesh2 B           a second triangle mesh: design on the pair A, B\n"
      << "  --map12 MAP         map from A to B: one line per vertex of A, 't' (vertex t of B) or\n"
      << "                      't b0 b1 b2' (face t of B); or a functional map file (see below)\n"
      << "  --map21 MAP         map from B to A, the same way. If one direction is missing it is\n"
      << "                      derived: a pointwise map is inverted by closest point on the\n"
      << "                      images of the faces, a functional map by its pseudo-inverse\n"
      << "  A MAP file that starts with 'functional_map' is a functional map with its bases (the\n"
      << "  pull-back of the map it names, as written by the library's write_functional_map).\n"
      << "  One of --symmetry and --self-map (one mesh) or --map12/--map21 (two meshes) is\n"
      << "  required, unless --alpha-c 0 is given.\n"
      << "\n"
      << "Design:\n"
      << "  --basis full|K      functional basis: 'full' (hat functions, sparse map) or the first\n"
      << "                      K Laplace-Beltrami eigenfunctions of each mesh, with the first\n"
      << "                      K-1 non-constant ones as test functions (default full; with\n"
      << "                      functional map files, their basis size)\n"
      << "  --alpha-c F         weight of consistency against smoothness, in [0, 1] (default "
      << d.alpha_consistency << ")\n"
      << "  --alpha-l F         weight of alignment to principal curvatures, in [0, 1] (default "
      << d.alpha_alignment << ")\n"
      << "  --test-functions M  number of Laplace-Beltrami test functions of the consistency\n"
      << "                      term in the full basis, M >= 1 (default " << d.number_of_test_functions << ")\n"
      << "  --unit-length       the nonlinear variant: the same energy with every power vector of\n"
      << "                      unit length, minimized with Ceres from the quadratic solution\n"
      << "                      (one angle per face)"
      << (CCF::has_unit_length_variant() ? "" : "; NOT AVAILABLE in this build (built without Ceres)") << "\n"
      << "  --unit-length-solver lbfgs|least-squares\n"
      << "                      its minimizer: L-BFGS, matrix-free, any basis (default), or\n"
      << "                      Levenberg-Marquardt with a sparse Cholesky (full basis only)\n"
      << "  --unit-length-iterations N\n"
      << "                      at most N iterations of that minimizer, N >= 1 (default "
      << d.unit_length_iterations << ")\n"
      << "  --threads N         threads of the solve's products, N >= 1, or 0 for one per core\n"
      << "                      (default 0); the full-basis field is the same for every N\n"
      << "\n"
      << "Output (each written only if the whole run succeeds):\n"
      << "  --field OUT         one line per face: 'x y z', a unit vector of the cross (world)\n"
      << "  --singularities OUT one line per singular vertex: 'vertex_index index'\n"
      << "  --field2 OUT        the same for B\n"
      << "  --singularities2 OUT the same for B\n"
      << "  --quads OUT.obj     the quad mesh of the field (SPEC 5): a seamless integer-grid\n"
      << "                      parametrization and its integer iso-lines, as .obj or .off\n"
      << "                      (chosen by the extension). If it is not a valid all-quad mesh of\n"
      << "                      the whole surface (SPEC 6), the run fails: nothing is written\n"
      << "                      and the exit status is 3, unless --keep-invalid is given\n"
      << "  --quads2 OUT.obj    the same for B\n"
      << "  --stats OUT.json    timings, energies, solver report and counts as JSON\n"
      << "\n"
      << "Quadrangulation:\n"
      << "  --edge-length F     target edge length of the quads, in the units of the mesh, F > 0,\n"
      << "                      for both meshes (default "
      << CCF::Quad_mesh_options::default_edge_length_fraction
      << " times the diagonal of each mesh's\n"
      << "                      bounding box); needs --quads or --quads2. The field is designed\n"
      << "                      at that scale: opposite singularities closer than the\n"
      << "                      cancellation distance cancel, indices beyond 1/4 split\n"
      << "  --cancellation-distance F\n"
      << "                      in edge lengths, F >= 0 (default "
      << CCF::Design_options().cancellation_distance << "; 0 keeps the field as solved)\n"
      << "  --curvature-sizing F\n"
      << "                      where the surface bends fast (tails, horns, fingers), quads of\n"
      << "                      edge at most F times the radius of curvature, down to "
      << CCF::Quad_mesh_options().min_size_ratio << " times\n"
      << "                      the edge length, F >= 0; 0: one edge length everywhere (default\n"
      << "                      " << default_curvature_sizing << "; on a symmetric design the sizes are made symmetric)\n"
      << "  --feature-angle DEG sharp edges whose faces turn by at least DEG degrees (0 < DEG < 180),\n"
      << "                      along the field and in chains of at least an edge length, become\n"
      << "                      lines of quad edges; 0: none (default " << default_feature_angle << ")\n"
      << "  --quad-layout L     mirror: with --symmetry, the quads of one half of A (cut along\n"
      << "                      the plane, its own field aligned with the cut) and their mirror\n"
      << "                      image, glued along the plane: a quad mesh the mirror carries\n"
      << "                      onto itself; independent: the quads of the whole field. Default\n"
      << "                      mirror with --symmetry and an alpha-c above 0, else independent;\n"
      << "                      transfer: with two meshes and a pointwise map, the quads of B are\n"
      << "                      those of A carried by the map from A to B (the default with\n"
      << "                      --quads, --quads2 and an alpha-c above 0). A consistent layout that\n"
      << "                      is not valid gives way to a valid independent one unless asked for\n"
      << "  --repair-rounds N   where the integer-grid map still folds, change the singularities\n"
      << "                      near the folds and compute it again, at most N times (default "
      << CCF::Quad_mesh_options().repair_rounds << ";\n"
      << "                      0: no repair; 3 leaves a third fewer folds for about 1.4 times the\n"
      << "                      time of the quad stage)\n"
      << "  --refinement-rounds N where the quads of a valid map keep inverted corners or more than\n"
      << "                      1% of their corners below a scaled Jacobian of 0.5, halve the size\n"
      << "                      of the quads within an edge length of them and compute the quads\n"
      << "                      again, at most N times, keeping the better quads (default "
      << CCF::Quad_mesh_options().refinement_rounds << "; 0: no refinement)\n"
      << "  --handle-sizing F   around the handles of the input smaller than the quads (scan\n"
      << "                      tunnels of a few triangles), quads of F times the radius of the\n"
      << "                      ball that holds each, so that the quad mesh keeps the genus\n"
      << "                      (default 1/3; 0: none)\n"
      << "\n"
      << "Other:\n"
      << "  --keep-invalid      if a quad mesh is not valid, write every output anyway (the\n"
      << "                      quads that could be built, \"valid\": false in the stats) and\n"
      << "                      still exit with status 3\n"
      << "  --quiet             no progress messages on stderr (warnings are still printed)\n"
      << "  --help              this message\n"
      << "\n"
      << "Exit status: 0 success; 1 bad input or a failed stage; 2 bad usage; 3 a quad mesh\n"
      << "that is not valid. Outputs are written only on success (or 3 with --keep-invalid).\n";
}

// the value of option `name`: a finite number at least 0, or a usage error that says what
// was expected
double non_negative(const std::string& name, const std::string& value, const std::string& what,
                    const std::string& unit)
{
  double x = 0.;
  if(!parse_double(value, x) || std::isnan(x))
    usage_error(name + ": " + quote(value) + " is not a number (expected " + what + ", at least 0)");
  if(!(x >= 0.) || !std::isfinite(x)) usage_error(name + ": " + value + " must be finite and at least 0 (" + unit + ")");
  return x;
}

Options parse_options(int argc, char** argv)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  for(const std::string& a : args)
    if(a == "--help" || a == "-h") {
      print_help(std::cout);
      std::exit(0);
    }
  const std::set<std::string> with_value = {"--mesh", "--symmetry", "--self-map", "--basis",
                                            "--alpha-c", "--alpha-l", "--test-functions",
                                            "--field", "--singularities", "--stats",
                                            "--mesh2", "--map12", "--map21", "--field2",
                                            "--singularities2", "--quads", "--quads2",
                                            "--edge-length", "--cancellation-distance", "--curvature-sizing",
                                            "--repair-rounds", "--refinement-rounds", "--handle-sizing", "--feature-angle",
                                            "--quad-layout",
                                            "--unit-length-solver",
                                            "--unit-length-iterations", "--threads"};
  const std::set<std::string> flags = {"--quiet", "--unit-length", "--keep-invalid"};

  Options o;
  std::set<std::string> seen;
  for(std::size_t i = 0; i < args.size(); ++i) {
    std::string name = args[i], value;
    bool has_inline_value = false;
    if(name.compare(0, 2, "--") == 0) {
      const std::size_t eq = name.find('=');
      if(eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        has_inline_value = true;
      }
    } else {
      usage_error("unexpected argument " + quote(name) + " (options start with --; see --help)");
    }
    if(flags.count(name)) {
      if(has_inline_value) usage_error(name + " takes no value");
      if(!seen.insert(name).second) usage_error(name + " is given more than once");
      if(name == "--quiet") o.quiet = true;
      else if(name == "--keep-invalid") o.keep_invalid = true;
      else o.unit_length = true;
      continue;
    }
    if(!with_value.count(name)) usage_error("unknown option " + quote(name) + " (see --help)");
    if(!has_inline_value) {
      if(i + 1 >= args.size()) usage_error(name + ": missing value");
      if(args[i + 1].compare(0, 2, "--") == 0)
        usage_error(name + ": missing value (found the option " + quote(args[i + 1]) +
                    "; write " + name + "=VALUE for a value that starts with --)");
      value = args[++i];
    }
    if(!seen.insert(name).second) usage_error(name + " is given more than once");

    if(name == "--mesh") o.mesh = value;
    else if(name == "--mesh2") o.mesh2 = value;
    else if(name == "--map12") o.map12 = value;
    else if(name == "--map21") o.map21 = value;
    else if(name == "--field2") o.field2 = value;
    else if(name == "--singularities2") o.singularities2 = value;
    else if(name == "--self-map") o.self_map = value;
    else if(name == "--field") o.field = value;
    else if(name == "--singularities") o.singularities = value;
    else if(name == "--stats") o.stats = value;
    else if(name == "--quads" || name == "--quads2") {
      const std::string ext = lower(fs::path(value).extension().string());
      if(ext != ".obj" && ext != ".off")
        usage_error(name + ": " + quote(value) + ": unsupported quad mesh format " +
                    quote(ext.empty() ? std::string("(no extension)") : ext) + " (use .obj or .off)");
      (name == "--quads" ? o.quads : o.quads2) = value;
    } else if(name == "--edge-length") {
      double x = 0.;
      if(!parse_double(value, x) || std::isnan(x))
        usage_error("--edge-length: " + quote(value) + " is not a number (expected a positive length "
                    "in the units of the mesh)");
      if(!(x > 0.) || !std::isfinite(x))
        usage_error("--edge-length: " + value + " must be positive and finite (a length in the units "
                    "of the mesh)");
      o.edge_length = x;
    } else if(name == "--cancellation-distance") {
      o.cancellation_distance = non_negative(name, value, "a distance in edge lengths", "in edge lengths");
    } else if(name == "--curvature-sizing") {
      o.curvature_sizing = non_negative(name, value, "a factor of the radius of curvature", "0: no sizing");
    } else if(name == "--feature-angle") {
      o.feature_angle = non_negative(name, value, "an angle in degrees", "0: no feature lines");
      if(!(o.feature_angle < 180.))
        usage_error("--feature-angle: " + quote(value) + " must be an angle below 180 degrees (0: no feature lines)");
    } else if(name == "--repair-rounds") {
      long long n = 0;
      if(!parse_integer(value, n) || n < 0 || n > 100)
        usage_error("--repair-rounds: " + quote(value) + " must be an integer from 0 to 100");
      o.repair_rounds = static_cast<int>(n);
    } else if(name == "--handle-sizing") {
      o.handle_sizing = non_negative(name, value, "a factor of the radius of a handle", "0: none");
    } else if(name == "--refinement-rounds") {
      long long n = 0;
      if(!parse_integer(value, n) || n < 0 || n > 10)
        usage_error("--refinement-rounds: " + quote(value) + " must be an integer from 0 to 10");
      o.refinement_rounds = static_cast<int>(n);
    }
    else if(name == "--unit-length-solver") {
      if(value == "lbfgs") o.unit_length_solver = CCF::Unit_length_solver::lbfgs;
      else if(value == "least-squares") o.unit_length_solver = CCF::Unit_length_solver::sparse_least_squares;
      else usage_error("--unit-length-solver: " + quote(value) + " must be lbfgs or least-squares");
    } else if(name == "--unit-length-iterations") {
      long long n = 0;
      if(!parse_integer(value, n) || n < 1 || n > 100000000)
        usage_error("--unit-length-iterations: " + quote(value) + " must be a positive integer");
      o.unit_length_iterations = static_cast<int>(n);
    }
    else if(name == "--threads") {
      long long n = 0;
      if(!parse_integer(value, n) || n < 0 || n > 1024)
        usage_error("--threads: " + quote(value) + " must be an integer from 0 (the hardware's) to 1024");
      o.threads = static_cast<int>(n);
    }
    else if(name == "--quad-layout") {
      if(value != "mirror" && value != "transfer" && value != "independent")
        usage_error("--quad-layout: " + quote(value) + " must be mirror, transfer or independent");
      o.quad_layout = value;
    } else if(name == "--symmetry") {
      if(value != "x" && value != "y" && value != "z" && value != "auto")
        usage_error("--symmetry: " + quote(value) + " must be x, y, z or auto");
      o.symmetry = value;
    } else if(name == "--basis") {
      o.basis_given = true;
      long long k = 0;
      if(value == "full") o.basis = value;
      else if(parse_integer(value, k)) {
        if(k < 1) usage_error("--basis: K = " + value + " must be at least 1");
        o.basis = value;
        o.basis_k = k;
      } else
        usage_error("--basis: " + quote(value) + " must be 'full' or a positive integer K");
    } else if(name == "--alpha-c" || name == "--alpha-l") {
      double x = 0.;
      if(!parse_double(value, x) || std::isnan(x))
        usage_error(name + ": " + quote(value) + " is not a number (expected a value in [0, 1])");
      if(!(x >= 0. && x <= 1.))
        usage_error(name + ": " + value + " is outside [0, 1]");
      if(name == "--alpha-c") {
        o.alpha_c = x;
        o.alpha_c_given = true;
      } else
        o.alpha_l = x;
    } else if(name == "--test-functions") {
      long long m = 0;
      if(!parse_integer(value, m) || m < 1 || m > 1000000)
        usage_error("--test-functions: " + quote(value) + " must be a positive integer");
      o.test_functions = static_cast<int>(m);
    }
  }
  if(o.mesh.empty()) usage_error("--mesh is required (see --help)");
  if((seen.count("--unit-length-solver") || seen.count("--unit-length-iterations")) && !o.unit_length)
    usage_error("--unit-length-solver and --unit-length-iterations set the unit-length variant: give --unit-length too");
  if(o.unit_length && !CCF::has_unit_length_variant())
    usage_error("--unit-length: this build has no unit-length variant (it needs Ceres: install libceres-dev and "
                "configure with -DCGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES=ON)");
  if(seen.count("--cancellation-distance") && o.quads.empty() && o.quads2.empty())
    usage_error("--cancellation-distance is measured in edge lengths of the quad meshes: give --quads (or "
                "--quads2) too");
  if(seen.count("--edge-length") && o.quads.empty() && o.quads2.empty())
    usage_error("--edge-length is the edge length of the quad meshes: give --quads (or --quads2) too");
  if(seen.count("--curvature-sizing") && o.quads.empty() && o.quads2.empty())
    usage_error("--curvature-sizing sizes the quads of the quad meshes: give --quads (or --quads2) too");
  if(seen.count("--feature-angle") && o.quads.empty() && o.quads2.empty())
    usage_error("--feature-angle makes feature lines of the quad meshes: give --quads (or --quads2) too");
  if(seen.count("--repair-rounds") && o.quads.empty() && o.quads2.empty())
    usage_error("--repair-rounds repairs the quad meshes: give --quads (or --quads2) too");
  if(seen.count("--handle-sizing") && o.quads.empty() && o.quads2.empty())
    usage_error("--handle-sizing sizes the quad meshes: give --quads (or --quads2) too");
  if(seen.count("--refinement-rounds") && o.quads.empty() && o.quads2.empty())
    usage_error("--refinement-rounds refines the quad meshes: give --quads (or --quads2) too");
  if(!o.quad_layout.empty() && o.quads.empty())
    usage_error("--quad-layout chooses how the quad meshes are laid out: give --quads too");
  if(o.quad_layout == "mirror" && o.symmetry.empty())
    usage_error("--quad-layout mirror needs a mirror plane: give --symmetry x|y|z|auto");
  if(o.quad_layout == "transfer" && (o.mesh2.empty() || o.quads2.empty() || (o.map12.empty() && o.map21.empty())))
    usage_error("--quad-layout transfer carries the quads of A to B: give --mesh2, a map and --quads2 too");
  if(o.keep_invalid && o.quads.empty() && o.quads2.empty())
    usage_error("--keep-invalid keeps quad meshes that are not valid: give --quads (or --quads2) too");
  const bool no_consistency = o.alpha_c_given && o.alpha_c == 0.;
  if(o.mesh2.empty()) {
    for(const auto& [opt, v] : {std::make_pair("--map12", o.map12), std::make_pair("--map21", o.map21),
                                std::make_pair("--field2", o.field2), std::make_pair("--singularities2", o.singularities2),
                                std::make_pair("--quads2", o.quads2)})
      if(!v.empty()) usage_error(std::string(opt) + " needs a second mesh (--mesh2)");
    if(!o.symmetry.empty() && !o.self_map.empty())
      usage_error("--symmetry and --self-map exclude each other: give one self-map");
    if(o.symmetry.empty() && o.self_map.empty() && !no_consistency)
      usage_error("a self-map is required: give --symmetry x|y|z|auto or --self-map MAP "
                  "(or --alpha-c 0 for an independent design without consistency)");
  } else {
    if(!o.symmetry.empty()) usage_error("--symmetry is for one mesh: with --mesh2 give --map12 and/or --map21");
    if(!o.self_map.empty()) usage_error("--self-map is for one mesh: with --mesh2 give --map12 and/or --map21");
    if(o.map12.empty() && o.map21.empty() && !no_consistency)
      usage_error("two meshes need a map: give --map12 and/or --map21 "
                  "(or --alpha-c 0 for independent designs without consistency)");
  }
  return o;
}

// ---------------------------------------------------------------------------------------
// files

/// Fails unless `path` names an existing, readable regular file.
void check_readable(const std::string& path, const std::string& what)
{
  struct stat st;
  if(::stat(path.c_str(), &st) != 0)
    fail("cannot open " + what + " " + quote(path) + ": " + std::strerror(errno));
  if(S_ISDIR(st.st_mode)) fail("cannot read " + what + " " + quote(path) + ": it is a directory");
  std::ifstream in(path, std::ios::binary);
  if(!in) fail("cannot open " + what + " " + quote(path) + ": " + std::strerror(errno));
  char c;
  in.get(c);
  if(in.bad()) fail("cannot read " + what + " " + quote(path) + ": " + std::strerror(errno));
}

/// An output file given by an option: checked before the computation, written to a
/// temporary file in the same directory after it, renamed into place at the very end.
struct Output
{
  std::string option, path, temporary;
};

void check_output(const Output& out, const std::vector<std::string>& inputs)
{
  const std::string& p = out.path;
  if(p.empty()) usage_error(out.option + ": empty file name");
  struct stat st;
  if(::stat(p.c_str(), &st) == 0) {
    if(S_ISDIR(st.st_mode)) fail(out.option + ": " + quote(p) + " is a directory");
    if(!S_ISREG(st.st_mode)) fail(out.option + ": " + quote(p) + " exists and is not a regular file");
    for(const std::string& in : inputs) {
      std::error_code ec;
      if(!in.empty() && fs::equivalent(fs::path(in), fs::path(p), ec))
        fail(out.option + ": " + quote(p) + " is an input file of this run");
    }
  }
  fs::path dir = fs::path(p).parent_path();
  if(dir.empty()) dir = ".";
  if(::stat(dir.c_str(), &st) != 0)
    fail(out.option + ": cannot write " + quote(p) + ": directory " + quote(dir.string()) + ": " +
         std::strerror(errno));
  if(!S_ISDIR(st.st_mode))
    fail(out.option + ": cannot write " + quote(p) + ": " + quote(dir.string()) + " is not a directory");
  if(::access(dir.c_str(), W_OK) != 0)
    fail(out.option + ": cannot write " + quote(p) + ": directory " + quote(dir.string()) + ": " +
         std::strerror(errno));
}

void remove_temporaries(std::vector<Output>& outputs)
{
  for(Output& o : outputs)
    if(!o.temporary.empty()) {
      ::unlink(o.temporary.c_str());
      o.temporary.clear();
    }
}

/// Writes `content` to a fresh temporary file next to `out.path`.
void write_temporary(Output& out, const std::string& content)
{
  const fs::path target(out.path);
  fs::path dir = target.parent_path();
  std::string tmpl = (dir.empty() ? std::string() : dir.string() + "/") + "." +
                     target.filename().string() + ".tmp.XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if(fd < 0) fail(out.option + ": cannot create a temporary file next to " + quote(out.path) + ": " +
                  std::strerror(errno));
  out.temporary = name.data();
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  std::size_t done = 0;
  while(done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if(n < 0) {
      if(errno == EINTR) continue;
      const std::string e = std::strerror(errno);
      ::close(fd);
      fail(out.option + ": cannot write " + quote(out.path) + ": " + e);
    }
    done += static_cast<std::size_t>(n);
  }
  if(::close(fd) != 0) fail(out.option + ": cannot write " + quote(out.path) + ": " + std::strerror(errno));
}

// ---------------------------------------------------------------------------------------
// mesh

struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<long> vertex_line, face_line; // 1-based lines in the file, when known (OFF)
  long vertex_line_of(std::size_t v) const { return v < vertex_line.size() ? vertex_line[v] : 0; }
  long face_line_of(std::size_t f) const { return f < face_line.size() ? face_line[f] : 0; }
};

bool read_with_cgal(const std::string& path, Soup& soup)
{
  soup = Soup();
  try {
    return CGAL::IO::read_polygon_soup(path, soup.points, soup.faces,
                                       CGAL::parameters::verbose(false));
  } catch(const std::exception&) {
    return false;
  }
}

/// The whole of a file, read at once.
std::string read_file(const std::string& path, const std::string& what)
{
  check_readable(path, what);
  std::ifstream in(path, std::ios::binary);
  std::string text;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if(size > 0) {
    text.resize(std::size_t(size));
    in.seekg(0, std::ios::beg);
    in.read(&text[0], size);
    text.resize(std::size_t(in.gcount()));
  }
  if(in.bad()) fail("cannot read " + what + " " + quote(path) + ": " + std::strerror(errno));
  return text;
}

/// The lines of `text` as std::getline gives them, each without its trailing '\r'.
std::vector<std::string_view> text_lines(const std::string& text)
{
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  while(begin < text.size()) {
    const void* nl = std::memchr(text.data() + begin, '\n', text.size() - begin);
    const std::size_t end = nl ? std::size_t(static_cast<const char*>(nl) - text.data()) : text.size();
    std::size_t stop = end;
    if(stop > begin && text[stop - 1] == '\r') --stop;
    lines.emplace_back(text.data() + begin, stop - begin);
    begin = end + 1;
  }
  return lines;
}

/// ASCII OFF, read line by line so that every error names its line. A binary OFF goes to
/// CGAL's reader. The file is read at once and its lines and fields are views into it.
void read_off(const std::string& path, Soup& soup)
{
  const std::string text = read_file(path, "mesh file");
  const std::vector<std::string_view> raw = text_lines(text);
  // the fields of the current line, comments removed
  std::size_t line = 0;     // index of the next line to look at
  std::size_t split = ~std::size_t(0); // the line whose fields `fields` holds
  std::vector<std::string_view> fields;
  auto fields_of = [&](std::size_t i) -> const std::vector<std::string_view>& {
    if(split != i) {
      std::string_view l = raw[i];
      const std::size_t hash = l.find('#');
      if(hash != std::string_view::npos) l = l.substr(0, hash);
      split_fields(l, fields);
      split = i;
    }
    return fields;
  };
  auto next_nonblank = [&]() {
    while(line < raw.size() && fields_of(line).empty()) ++line;
    return line < raw.size();
  };
  if(!next_nonblank()) fail(at(path) + "the file is empty");
  const std::vector<std::string> head(fields_of(line).begin(), fields_of(line).end());
  long head_line = long(line) + 1;
  std::size_t first_count = 0;
  const std::string& h = head[0];
  double dummy;
  if(h.size() >= 3 && h.compare(h.size() - 3, 3, "OFF") == 0) {
    const std::string prefix = h.substr(0, h.size() - 3);
    if(prefix.find('4') != std::string::npos || prefix.find('n') != std::string::npos)
      fail(at(path, head_line) + "header " + quote(h) + ": only 3D OFF meshes are supported");
    for(char c : prefix)
      if(c != 'S' && c != 'T' && c != 'C' && c != 'N')
        fail(at(path, head_line) + "unknown OFF header " + quote(h));
    if(head.size() > 1 && head[1] == "BINARY") {
      if(!read_with_cgal(path, soup)) fail(at(path) + "cannot read the binary OFF file");
      return;
    }
    first_count = 1;
  } else if(!parse_double(h, dummy)) {
    fail(at(path, head_line) + "not an OFF file (expected the header 'OFF', found " + quote(h) + ")");
  }
  // the counts: on the header line or on the next non-blank line
  std::vector<std::string> counts(head.begin() + first_count, head.end());
  long counts_line = head_line;
  ++line;
  if(counts.empty()) {
    if(!next_nonblank()) fail(at(path) + "the file ends before the counts 'vertices faces edges'");
    counts.assign(fields_of(line).begin(), fields_of(line).end());
    counts_line = long(line) + 1;
    ++line;
  }
  long long nv = -1, nf = -1;
  if(counts.size() < 2 || !parse_integer(counts[0], nv) || !parse_integer(counts[1], nf) || nv < 0 ||
     nf < 0)
    fail(at(path, counts_line) + "expected the counts 'vertices faces edges' (non-negative integers)");
  if(nv > 100000000 || nf > 100000000) fail(at(path, counts_line) + "implausibly large counts");

  soup.points.reserve(std::size_t(nv));
  soup.vertex_line.reserve(std::size_t(nv));
  for(long long v = 0; v < nv; ++v) {
    if(!next_nonblank())
      fail(at(path) + "the file ends after " + std::to_string(v) + " of the " + std::to_string(nv) +
           " vertices announced on line " + std::to_string(counts_line));
    const std::vector<std::string_view>& t = fields_of(line);
    const long l = long(line) + 1;
    if(t.size() < 3)
      fail(at(path, l) + "vertex " + std::to_string(v) + ": expected 3 coordinates, found " +
           std::to_string(t.size()));
    double x[3];
    for(int i = 0; i < 3; ++i)
      if(!parse_double_field(t[i], x[i]))
        fail(at(path, l) + "vertex " + std::to_string(v) + ": coordinate " + quote(std::string(t[i])) +
             " is not a number");
    soup.points.emplace_back(x[0], x[1], x[2]);
    soup.vertex_line.push_back(l);
    ++line;
  }
  soup.faces.reserve(std::size_t(nf));
  soup.face_line.reserve(std::size_t(nf));
  for(long long f = 0; f < nf; ++f) {
    if(!next_nonblank())
      fail(at(path) + "the file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
           " faces announced on line " + std::to_string(counts_line));
    const std::vector<std::string_view>& t = fields_of(line);
    const long l = long(line) + 1;
    long long n = 0;
    if(!parse_integer_field(t[0], n) || n < 0)
      fail(at(path, l) + "face " + std::to_string(f) + ": the vertex count " + quote(std::string(t[0])) +
           " is not a non-negative integer");
    if(static_cast<long long>(t.size()) < n + 1)
      fail(at(path, l) + "face " + std::to_string(f) + ": expected " + std::to_string(n) +
           " vertex indices, found " + std::to_string(t.size() - 1));
    std::vector<std::size_t> face;
    face.reserve(std::size_t(n));
    for(long long i = 1; i <= n; ++i) {
      long long id = 0;
      if(!parse_integer_field(t[i], id))
        fail(at(path, l) + "face " + std::to_string(f) + ": vertex index " + quote(std::string(t[i])) +
             " is not an integer");
      if(id < 0 || id >= nv)
        fail(at(path, l) + "face " + std::to_string(f) + ": vertex index " + std::string(t[i]) +
             " is out of range (the mesh has " + std::to_string(nv) + " vertices)");
      face.push_back(std::size_t(id));
    }
    soup.faces.push_back(std::move(face));
    soup.face_line.push_back(l);
    ++line;
  }
}

std::string line_note(long l) { return l > 0 ? " (line " + std::to_string(l) + ")" : ""; }

/// Rejects what the package cannot use as it is, saying why. Nothing is repaired.
/// Whether the triangles `faces` (vertices below `nv`, three distinct per face) form an
/// oriented manifold: every oriented edge is used once, and the faces around every vertex
/// form one fan. The same answer as CGAL's is_polygon_soup_a_polygon_mesh() for triangles,
/// in time linear in the faces up to a sort.
bool is_oriented_manifold_soup(const std::vector<std::vector<std::size_t> >& faces, std::size_t nv)
{
  std::vector<std::pair<std::size_t, std::size_t> > oriented;
  oriented.reserve(3 * faces.size());
  for(const auto& t : faces)
    for(int i = 0; i < 3; ++i) oriented.emplace_back(t[i], t[(i + 1) % 3]);
  std::sort(oriented.begin(), oriented.end());
  if(std::adjacent_find(oriented.begin(), oriented.end()) != oriented.end()) return false;
  // the faces around every vertex (compressed rows), each with its two other vertices
  std::vector<std::size_t> start(nv + 1, 0);
  for(const auto& t : faces)
    for(std::size_t v : t) ++start[v + 1];
  for(std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<std::size_t> slot(start.begin(), start.end() - 1), around(start[nv]);
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t v : faces[f]) around[slot[v]++] = f;
  std::vector<std::size_t> parent;
  std::vector<std::pair<std::size_t, std::size_t> > ends; // (other vertex, local face)
  for(std::size_t v = 0; v < nv; ++v) {
    const std::size_t d = start[v + 1] - start[v];
    if(d <= 1) continue;
    parent.resize(d);
    for(std::size_t i = 0; i < d; ++i) parent[i] = i;
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    ends.clear();
    for(std::size_t i = 0; i < d; ++i)
      for(std::size_t w : faces[around[start[v] + i]])
        if(w != v) ends.emplace_back(w, i);
    std::sort(ends.begin(), ends.end());
    std::size_t fans = d;
    for(std::size_t j = 1; j < ends.size(); ++j)
      if(ends[j].first == ends[j - 1].first) {
        const std::size_t a = find(ends[j].second), b = find(ends[j - 1].second);
        if(a != b) {
          parent[a] = b;
          --fans;
        }
      }
    if(fans != 1) return false;
  }
  return true;
}

void validate_soup(const std::string& path, const Soup& s)
{
  const std::size_t nv = s.points.size(), nf = s.faces.size();
  if(nv == 0 && nf == 0) fail(at(path) + "the mesh is empty");
  if(nv == 0) fail(at(path) + "the mesh has no vertices");
  if(nf == 0) fail(at(path) + "the mesh has no faces");
  for(std::size_t v = 0; v < nv; ++v) {
    const Point_3& p = s.points[v];
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      fail(at(path, s.vertex_line_of(v)) + "vertex " + std::to_string(v) +
           " has a non-finite coordinate (" + format_double(p.x(), "%g") + " " +
           format_double(p.y(), "%g") + " " + format_double(p.z(), "%g") + ")");
  }
  for(std::size_t f = 0; f < nf; ++f) {
    const std::vector<std::size_t>& t = s.faces[f];
    // the face and its line, for the messages (built only when one is needed)
    auto where = [&]() { return at(path, s.face_line_of(f)) + "face " + std::to_string(f); };
    for(std::size_t v : t)
      if(v >= nv)
        fail(where() + " refers to vertex " + std::to_string(v) + ", but the mesh has " +
             std::to_string(nv) + " vertices");
    if(t.size() != 3)
      fail(where() + " has " + std::to_string(t.size()) +
           " vertices: only triangle meshes are supported");
    if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
      fail(where() + " uses a vertex twice (" + std::to_string(t[0]) + " " + std::to_string(t[1]) +
           " " + std::to_string(t[2]) + ")");
  }
  std::vector<char> used(nv, 0);
  for(const auto& t : s.faces)
    for(std::size_t v : t) used[v] = 1;
  for(std::size_t v = 0; v < nv; ++v)
    if(!used[v])
      fail(at(path, s.vertex_line_of(v)) + "vertex " + std::to_string(v) +
           " is not used by any face (isolated vertices are not supported)");
  if(!is_oriented_manifold_soup(s.faces, nv)) {
    // name the first offending edge if there is one
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edges;
    for(std::size_t f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i) {
        const std::size_t a = s.faces[f][i], b = s.faces[f][(i + 1) % 3];
        edges[std::make_pair((std::min)(a, b), (std::max)(a, b))].push_back(f);
      }
    std::string detail;
    for(const auto& e : edges) {
      if(e.second.size() > 2) {
        detail = ": edge (" + std::to_string(e.first.first) + ", " + std::to_string(e.first.second) +
                 ") has " + std::to_string(e.second.size()) + " incident faces (" +
                 std::to_string(e.second[0]) + ", " + std::to_string(e.second[1]) + ", " +
                 std::to_string(e.second[2]) + (e.second.size() > 3 ? ", ..." : "") + ")";
        break;
      }
    }
    if(detail.empty()) {
      std::map<std::pair<std::size_t, std::size_t>, std::size_t> oriented;
      for(std::size_t f = 0; f < nf && detail.empty(); ++f)
        for(int i = 0; i < 3; ++i) {
          const std::size_t a = s.faces[f][i], b = s.faces[f][(i + 1) % 3];
          auto r = oriented.emplace(std::make_pair(a, b), f);
          if(!r.second) {
            detail = ": faces " + std::to_string(r.first->second) + " and " + std::to_string(f) +
                     " traverse edge (" + std::to_string(a) + ", " + std::to_string(b) +
                     ") in the same direction (inconsistent orientation)";
            break;
          }
        }
    }
    if(detail.empty()) {
      // a vertex whose incident faces form several fans (joined through the vertex only)
      std::vector<std::vector<std::size_t> > incident(nv);
      for(std::size_t f = 0; f < nf; ++f)
        for(std::size_t v : s.faces[f]) incident[v].push_back(f);
      for(std::size_t v = 0; v < nv && detail.empty(); ++v) {
        const std::vector<std::size_t>& fs = incident[v];
        std::vector<std::size_t> parent(fs.size());
        for(std::size_t i = 0; i < fs.size(); ++i) parent[i] = i;
        auto find = [&](std::size_t x) {
          while(parent[x] != x) x = parent[x] = parent[parent[x]];
          return x;
        };
        std::map<std::size_t, std::size_t> by_neighbor; // other end of an edge at v -> face
        for(std::size_t i = 0; i < fs.size(); ++i)
          for(std::size_t w : s.faces[fs[i]]) {
            if(w == v) continue;
            auto r = by_neighbor.emplace(w, i);
            if(!r.second) parent[find(i)] = find(r.first->second);
          }
        std::set<std::size_t> fans;
        for(std::size_t i = 0; i < fs.size(); ++i) fans.insert(find(i));
        if(fans.size() > 1)
          detail = ": the faces around vertex " + std::to_string(v) + " form " +
                   std::to_string(fans.size()) + " separate fans (a non-manifold vertex)";
      }
    }
    if(detail.empty()) detail = ": a vertex whose incident faces do not form a single fan";
    fail(at(path) + "the mesh is non-manifold or non-orientable" + detail);
  }
}

/// Builds the Surface_mesh and checks that it keeps the order of the file.
void build_mesh(const std::string& path, const Soup& s, Mesh& mesh)
{
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(s.points, s.faces, mesh);
  auto internal_error = [&](const std::string& what) {
    fail(at(path) + "internal error: the surface mesh does not keep the order of the file (" + what +
         ")");
  };
  if(mesh.number_of_vertices() != s.points.size() || mesh.number_of_faces() != s.faces.size())
    internal_error("different numbers of vertices or faces");
  for(Mesh::Vertex_index v : mesh.vertices()) {
    const std::size_t i = std::size_t(v);
    if(i >= s.points.size() || mesh.point(v) != s.points[i]) internal_error("vertex " + std::to_string(i));
  }
  for(Mesh::Face_index f : mesh.faces()) {
    const std::size_t j = std::size_t(f);
    if(j >= s.faces.size()) internal_error("face " + std::to_string(j));
    std::size_t k = 0;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) {
      if(k >= 3 || std::size_t(v) != s.faces[j][k]) internal_error("face " + std::to_string(j));
      ++k;
    }
    if(k != 3) internal_error("face " + std::to_string(j));
  }
}

void read_mesh(const std::string& path, Mesh& mesh, Soup& soup)
{
  check_readable(path, "mesh file");
  const std::string ext = lower(fs::path(path).extension().string());
  if(ext == ".off") read_off(path, soup);
  else if(ext == ".obj" || ext == ".ply" || ext == ".stl") {
    if(!read_with_cgal(path, soup))
      fail(at(path) + "cannot read the " + ext.substr(1) + " file (CGAL's reader failed: malformed "
           "content, or a coordinate that is not a number)");
  } else
    fail(at(path) + "unsupported mesh format " + quote(ext.empty() ? std::string("(no extension)") : ext) +
         " (use .off, .obj, .ply or .stl)");
  validate_soup(path, soup);
  build_mesh(path, soup, mesh);
}

int boundary_loops(const Mesh& mesh)
{
  std::vector<char> seen(mesh.number_of_halfedges(), 0);
  int loops = 0;
  for(Mesh::Halfedge_index h : mesh.halfedges()) {
    if(!mesh.is_border(h) || seen[std::size_t(h)]) continue;
    ++loops;
    Mesh::Halfedge_index g = h;
    do {
      seen[std::size_t(g)] = 1;
      g = mesh.next(g);
    } while(g != h && !seen[std::size_t(g)]);
  }
  return loops;
}

// ---------------------------------------------------------------------------------------
// map files

/// whether a map file holds a functional map (its first word is 'functional_map')
bool is_functional_map_file(const std::string& path)
{
  check_readable(path, "map file");
  std::ifstream in(path);
  return CCF::IO::is_functional_map_file(in);
}

/// A functional map file: the pull-back C of the map it names, from `source` (the mesh the
/// map goes to) to `target` (the mesh the map starts from).
CCF::Functional_map read_functional_map_file(const std::string& path, const std::string& source_path,
                                             const CCF::Cross_field_shape& source, const std::string& target_path,
                                             const CCF::Cross_field_shape& target)
{
  std::ifstream in(path);
  try {
    return CCF::IO::read_functional_map(in, path, source.vertex_mass(), target.vertex_mass());
  } catch(const CCF::IO::Read_error& e) {
    fail(path + ": line " + std::to_string(e.line_number()) + ": " + e.reason() + " (functional map from " +
         quote(source_path) + " to " + quote(target_path) + ")");
  }
}

/// A pointwise map file (CCF::IO::read_pointwise_map()): one line per vertex of the source
/// mesh (`source_vertices` of them, from `source_path`), images in the target mesh (`soup`,
/// from `mesh_path`).
CCF::Pointwise_map read_map(const std::string& path, const std::string& mesh_path, const Soup& soup,
                            std::size_t source_vertices, const std::string& source_path)
{
  check_readable(path, "map file");
  std::ifstream in(path, std::ios::binary);
  try {
    return CCF::IO::read_pointwise_map(in, path, source_vertices, soup.points.size(), soup.faces, source_path,
                                       mesh_path);
  } catch(const CCF::IO::Read_error& e) {
    if(in.bad()) fail("cannot read map file " + quote(path) + ": " + std::strerror(errno));
    fail(at(e.file_name(), long(e.line_number())) + e.reason());
  }
}

// ---------------------------------------------------------------------------------------
// JSON

/// a JSON array of integers
std::string json_int_list(const std::vector<int>& v)
{
  std::string s = "[";
  for(std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(unsigned char c : s) {
    switch(c) {
    case '"': out += "\\\""; break;
    case '\\': out += "\\\\"; break;
    case '\b': out += "\\b"; break;
    case '\f': out += "\\f"; break;
    case '\n': out += "\\n"; break;
    case '\r': out += "\\r"; break;
    case '\t': out += "\\t"; break;
    default:
      if(c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof(buf), "\\u%04x", c);
        out += buf;
      } else
        out += char(c);
    }
  }
  return out + "\"";
}

std::string json_number(double x, const char* fmt = "%.10g")
{
  return std::isfinite(x) ? format_double(x, fmt) : "null";
}

std::string json_vector(const Eigen::Vector3d& v)
{
  return "[" + json_number(v.x()) + ", " + json_number(v.y()) + ", " + json_number(v.z()) + "]";
}

// ---------------------------------------------------------------------------------------
// quad meshes

double bounding_box_diagonal(const Mesh& m)
{
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(Mesh::Vertex_index v : m.vertices()) {
    const Point_3& p = m.point(v);
    for(int i = 0; i < 3; ++i) {
      lo[i] = (std::min)(lo[i], p[i]);
      hi[i] = (std::max)(hi[i], p[i]);
    }
  }
  double d2 = 0.;
  for(int i = 0; i < 3; ++i) d2 += (hi[i] - lo[i]) * (hi[i] - lo[i]);
  return std::sqrt(d2);
}

double surface_area(const Mesh& m)
{
  double a = 0.;
  for(Mesh::Face_index f : m.faces()) {
    const Mesh::Halfedge_index h = m.halfedge(f);
    const Point_3& p = m.point(m.source(h));
    const Point_3& q = m.point(m.target(h));
    const Point_3& r = m.point(m.target(m.next(h)));
    a += 0.5 * std::sqrt(CGAL::cross_product(q - p, r - p).squared_length());
  }
  return a;
}

/// A polygon mesh as OBJ or OFF text, coordinates with 17 significant digits (exact round
/// trip of the doubles), vertices numbered in the order of the mesh.
std::string polygon_mesh_text(const Mesh& m, bool obj)
{
  std::map<Mesh::Vertex_index, std::size_t> id;
  std::string s;
  char buf[128];
  if(obj) s += "# quad mesh written by consistent_cross_fields\n";
  else {
    std::snprintf(buf, sizeof(buf), "OFF\n%zu %zu 0\n", std::size_t(m.number_of_vertices()),
                  std::size_t(m.number_of_faces()));
    s += buf;
  }
  for(Mesh::Vertex_index v : m.vertices()) {
    const std::size_t i = id.size();
    id[v] = i;
    const Point_3& p = m.point(v);
    std::snprintf(buf, sizeof(buf), "%s%.17g %.17g %.17g\n", obj ? "v " : "", p.x(), p.y(), p.z());
    s += buf;
  }
  for(Mesh::Face_index f : m.faces()) {
    std::vector<std::size_t> vs;
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m)) vs.push_back(id.at(v));
    s += obj ? "f" : std::to_string(vs.size());
    for(std::size_t i : vs) s += " " + std::to_string(obj ? i + 1 : i);
    s += "\n";
  }
  return s;
}

/// more quads than this (estimated from the surface area and the edge length) is refused
const double max_estimated_quads = 2e7;

// ---------------------------------------------------------------------------------------

class Progress
{
public:
  explicit Progress(bool quiet) : m_quiet(quiet) { m_total.start(); }
  void say(const std::string& what)
  {
    if(m_quiet) return;
    const std::lock_guard<std::mutex> lock(m_mutex); // the quads of a pair, computed side by side, both report
    std::fprintf(stderr, "[%6.2f s] %s ...\n", m_total.time(), what.c_str());
    std::fflush(stderr);
  }
  double total() const { return m_total.time(); }

private:
  bool m_quiet;
  CGAL::Real_timer m_total;
  std::mutex m_mutex;
};

int run(int argc, char** argv, std::vector<Output>& outputs)
{
  const Options o = parse_options(argc, argv);
  const bool pair = !o.mesh2.empty();
  Progress progress(o.quiet);
  std::vector<std::pair<std::string, double> > stages;
  CGAL::Real_timer stage;

  // outputs: checked before anything is computed
  if(!o.field.empty()) outputs.push_back({"--field", o.field, ""});
  if(!o.singularities.empty()) outputs.push_back({"--singularities", o.singularities, ""});
  if(!o.field2.empty()) outputs.push_back({"--field2", o.field2, ""});
  if(!o.singularities2.empty()) outputs.push_back({"--singularities2", o.singularities2, ""});
  if(!o.quads.empty()) outputs.push_back({"--quads", o.quads, ""});
  if(!o.quads2.empty()) outputs.push_back({"--quads2", o.quads2, ""});
  if(!o.stats.empty()) outputs.push_back({"--stats", o.stats, ""});
  for(std::size_t i = 0; i < outputs.size(); ++i) {
    check_output(outputs[i], {o.mesh, o.mesh2, o.self_map, o.map12, o.map21});
    for(std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if(outputs[i].path == outputs[j].path ||
         fs::equivalent(fs::path(outputs[i].path), fs::path(outputs[j].path), ec))
        usage_error(outputs[j].option + " and " + outputs[i].option + " name the same file " +
                    quote(outputs[i].path));
    }
  }

  // the meshes
  Mesh mesh, mesh2;
  Soup soup, soup2;
  progress.say("reading mesh " + o.mesh);
  stage.start();
  read_mesh(o.mesh, mesh, soup);
  if(pair) {
    progress.say("reading mesh " + o.mesh2);
    read_mesh(o.mesh2, mesh2, soup2);
  }
  const long long nv = static_cast<long long>(mesh.number_of_vertices());
  const long long nf = static_cast<long long>(mesh.number_of_faces());
  const long long nv2 = static_cast<long long>(mesh2.number_of_vertices());
  if(o.basis_k > 0)
    for(const auto& [path, n] : {std::make_pair(o.mesh, nv), std::make_pair(o.mesh2, nv2)})
      if(!path.empty() && o.basis_k > n - 1)
        usage_error("--basis " + o.basis + ": K is too large: the mesh " + quote(path) + " has " +
                    std::to_string(n) + " vertices, so K must be at most " + std::to_string(n - 1));
  // the target edge lengths of the quad meshes, and a bound on their size
  const std::array<bool, 2> want_quads = {!o.quads.empty(), !o.quads2.empty()};
  std::array<double, 2> edge_length = {0., 0.};
  for(int k = 0; k < 2; ++k) {
    if(!want_quads[k]) continue;
    const Mesh& m = k == 0 ? mesh : mesh2;
    const std::string& path = k == 0 ? o.mesh : o.mesh2;
    edge_length[k] = o.edge_length > 0. ? o.edge_length
                                        : CCF::Quad_mesh_options::default_edge_length_fraction * bounding_box_diagonal(m);
    const double estimate = surface_area(m) / (edge_length[k] * edge_length[k]);
    if(!(estimate <= max_estimated_quads))
      usage_error(std::string(o.edge_length > 0. ? "--edge-length " + format_double(o.edge_length, "%g")
                                                 : std::string("the default edge length ") +
                                                       format_double(edge_length[k], "%g")) +
                  ": the quad mesh of " + quote(path) + " would have about " + format_double(estimate, "%.3g") +
                  " quads (surface area " + format_double(surface_area(m), "%g") + "), more than the " +
                  format_double(max_estimated_quads, "%g") + " this program makes; give a larger --edge-length");
  }
  stages.emplace_back("read mesh", stage.time());
  stage.reset();

  progress.say("preparing the shape (frames, connection, curvatures)");
  // the library checks the mesh; its message gets the file's name
  auto make_shape = [](const Mesh& m, const std::string& path) {
    try {
      return std::make_unique<CCF::Cross_field_shape>(m);
    } catch(const CCF::Invalid_input& e) {
      fail("the mesh " + quote(path) + " cannot be used: " + e.what());
    }
  };
  const std::unique_ptr<CCF::Cross_field_shape> shape_1 = make_shape(mesh, o.mesh);
  const CCF::Cross_field_shape& shape = *shape_1;
  std::unique_ptr<CCF::Cross_field_shape> shape2;
  if(pair) shape2 = make_shape(mesh2, o.mesh2);
  stages.emplace_back("shape", stage.time());
  stage.reset();

  CCF::Design_options options;
  options.alpha_consistency = o.alpha_c;
  options.alpha_alignment = o.alpha_l;
  options.number_of_test_functions = o.test_functions;
  options.basis_size = static_cast<int>(o.basis_k);
  options.unit_length = o.unit_length;
  options.unit_length_solver = o.unit_length_solver;
  options.unit_length_iterations = o.unit_length_iterations;
  // the design at the scale of the quads: the edge length of the quad mesh (the smaller of
  // the two for a pair)
  options.edge_length = want_quads[0] && want_quads[1] ? (std::min)(edge_length[0], edge_length[1])
                                                       : (std::max)(edge_length[0], edge_length[1]);
  options.cancellation_distance = o.cancellation_distance;
  options.threads = o.threads;
  // one line per stage, and every tenth of the unit-length iterations
  std::string last_stage;
  int last_tenth = -1;
  options.progress = [&](const std::string& s, double x) {
    const int tenth = static_cast<int>(x * 10.);
    if(s == last_stage && (s != "unit length" || tenth == last_tenth)) return;
    if(s == "unit length" && s == last_stage)
      progress.say(s + " (" + std::to_string(static_cast<int>(x * o.unit_length_iterations)) + " of at most " +
                   std::to_string(o.unit_length_iterations) + " iterations)");
    else
      progress.say(s);
    last_stage = s;
    last_tenth = tenth;
  };
  const bool consistency = o.alpha_c > 0.;
  // without consistency (alpha-c 0) the design does not use the maps, but given pointwise
  // maps are still read when both quad meshes are asked for, to measure how they correspond
  const bool pair_maps_asked =
      pair && (consistency || (!o.quads.empty() && !o.quads2.empty() && (!o.map12.empty() || !o.map21.empty())));
  const bool f12 = pair_maps_asked && !o.map12.empty() && is_functional_map_file(o.map12);
  const bool f21 = pair_maps_asked && !o.map21.empty() && is_functional_map_file(o.map21);
  const bool read_pair_maps = pair_maps_asked && (consistency || (!f12 && !f21));

  // the maps: pointwise, or functional with their bases; a missing direction derived
  CCF::Pointwise_map self_map, map12, map21;
  CCF::Functional_map functional_self, functional12, functional21; // C_12: functions on A -> on B
  bool functional = false;
  CCF::Reflection_plane plane;
  double mirror_distance = 0., relative_mirror_distance = 0.;
  bool poor_symmetry = false;
  std::string map_description = "none";
  auto check_not_full = [&](const std::string& path) {
    if(o.basis_given && o.basis_k == 0)
      usage_error("--basis full: " + quote(path) + " is a functional map in a reduced basis; leave --basis out "
                  "or give its size");
  };
  auto check_functional_basis = [&](const CCF::Functional_map& fm, const std::string& path) {
    if(o.basis_k > 0 && (fm.source_size() != o.basis_k || fm.target_size() != o.basis_k))
      usage_error("--basis " + o.basis + ": " + quote(path) + " is a functional map between bases of " +
                  std::to_string(fm.source_size()) + " and " + std::to_string(fm.target_size()) + " functions");
  };
  if(!pair && !o.self_map.empty() && consistency) {
    progress.say("reading map " + o.self_map);
    if(is_functional_map_file(o.self_map)) {
      functional = true;
      check_not_full(o.self_map);
      functional_self = read_functional_map_file(o.self_map, o.mesh, shape, o.mesh, shape);
      check_functional_basis(functional_self, o.self_map);
      map_description = "functional self-map " + o.self_map;
    } else {
      self_map = read_map(o.self_map, o.mesh, soup, soup.points.size(), o.mesh);
      map_description = "self-map " + o.self_map;
    }
  } else if(!pair && !o.symmetry.empty()) {
    progress.say("computing the symmetry map (" + o.symmetry + ")");
    if(o.symmetry == "auto") plane = CCF::best_reflection_plane(mesh);
    else plane = CCF::axis_reflection_plane(mesh, o.symmetry == "x" ? 0 : o.symmetry == "y" ? 1 : 2);
    self_map = CCF::reflection_symmetry_map(mesh, plane, CGAL::parameters::default_values(), &mirror_distance);
    map_description = "symmetry " + o.symmetry;
    // a plane the mesh is not symmetric across: the mirror images of the vertices land far from
    // the surface. On libcgal-demo's meshes the exact symmetries give below 0.03% of the
    // diagonal, nearly symmetric characters (armadillo, femur, man) 0.8 to 1.3%, wrong axes and
    // asymmetric shapes 2.5 to 12% (benchmark README, "Poor symmetry maps")
    relative_mirror_distance = mirror_distance / bounding_box_diagonal(mesh);
    poor_symmetry = relative_mirror_distance > poor_mirror_distance && consistency;
    if(poor_symmetry)
      std::fprintf(stderr,
                   "%s: warning: %s is far from symmetric across the plane of --symmetry %s: the mirror images of "
                   "its vertices lie on average %.3g from the surface (%.2g%% of the bounding-box diagonal, more "
                   "than %g%%); the consistency will pull the field toward a symmetry the mesh does not have "
                   "(--symmetry auto chooses the best plane; --alpha-c 0 designs without the map)\n",
                   program, quote(o.mesh).c_str(), o.symmetry.c_str(), mirror_distance,
                   100. * relative_mirror_distance, 100. * poor_mirror_distance);
  } else if(read_pair_maps) {
    if(!o.map12.empty() && !o.map21.empty() && f12 != f21)
      usage_error("--map12 and --map21: one is a functional map and the other a pointwise map; give two of a kind");
    functional = f12 || f21;
    if(f12) check_not_full(o.map12);
    if(f21) check_not_full(o.map21);
    std::string derived;
    if(!o.map12.empty()) {
      progress.say("reading map " + o.map12);
      if(f12) { // the pull-back of A -> B: functions on B -> functions on A, C_21
        functional21 = read_functional_map_file(o.map12, o.mesh2, *shape2, o.mesh, shape);
        check_functional_basis(functional21, o.map12);
      } else
        map12 = read_map(o.map12, o.mesh2, soup2, soup.points.size(), o.mesh);
    }
    if(!o.map21.empty()) {
      progress.say("reading map " + o.map21);
      if(f21) {
        functional12 = read_functional_map_file(o.map21, o.mesh, shape, o.mesh2, *shape2);
        check_functional_basis(functional12, o.map21);
      } else
        map21 = read_map(o.map21, o.mesh, soup, soup2.points.size(), o.mesh2);
    }
    if(o.map12.empty()) {
      progress.say("deriving the map from A to B");
      derived = "; map12 derived";
      if(functional) functional21 = CCF::inverse_functional_map(functional12);
      else map12 = CCF::inverse_pointwise_map(shape2->mesh(), shape.mesh(), map21);
    } else if(o.map21.empty()) {
      progress.say("deriving the map from B to A");
      derived = "; map21 derived";
      if(functional) functional12 = CCF::inverse_functional_map(functional21);
      else map21 = CCF::inverse_pointwise_map(shape.mesh(), shape2->mesh(), map12);
    }
    map_description = std::string(functional ? "functional" : "pointwise") + " maps" + derived;
    if(functional && o.quad_layout == "transfer")
      usage_error("--quad-layout transfer carries the quads by a pointwise map: " + quote(o.map12.empty() ? o.map21 : o.map12) +
                  " is a functional map");
  }
  // how far the given pointwise maps are from continuous, conformal ones
  struct Measured_map
  {
    std::string name;
    CCF::Pointwise_map_quality quality;
  };
  std::vector<Measured_map> measured_maps;
  bool poor_map = false;
  if(!functional && pair && consistency) {
    progress.say("measuring the maps");
    measured_maps.push_back({"map12", CCF::pointwise_map_quality(shape.mesh(), shape2->mesh(), map12, &map21)});
    measured_maps.push_back({"map21", CCF::pointwise_map_quality(shape2->mesh(), shape.mesh(), map21, &map12)});
  } else if(!functional && !pair && !o.self_map.empty() && consistency) {
    progress.say("measuring the map");
    measured_maps.push_back({"self_map", CCF::pointwise_map_quality(shape.mesh(), shape.mesh(), self_map, &self_map)});
  }
  for(const Measured_map& mm : measured_maps) {
    const std::string why = poor_map_reasons(mm.quality);
    if(why.empty()) continue;
    poor_map = true;
    const std::string& path = mm.name == "map12" ? o.map12 : mm.name == "map21" ? o.map21 : o.self_map;
    const std::string which = path.empty() ? "the map derived for --" + mm.name : quote(path);
    std::fprintf(stderr,
                 "%s: warning: %s is far from a continuous, conformal correspondence: %s; the consistency will "
                 "pull the field toward what the map says (--alpha-c 0 designs without the map)\n",
                 program, which.c_str(), why.c_str());
  }
  if(measured_maps.size() == 2) {
    const double round_trip = std::max(measured_maps[0].quality.round_trip_distance, measured_maps[1].quality.round_trip_distance);
    if(round_trip > poor_round_trip) {
      poor_map = true;
      std::fprintf(stderr,
                   "%s: warning: %s and %s are far from inverse to each other: a round trip lands on average up to "
                   "%.3g times the root of the area away from its start (more than %g); the two meshes are pulled "
                   "toward different correspondences\n",
                   program, (o.map12.empty() ? std::string("the derived map12") : quote(o.map12)).c_str(),
                   (o.map21.empty() ? std::string("the derived map21") : quote(o.map21)).c_str(), round_trip,
                   poor_round_trip);
    }
  }
  stages.emplace_back("map", stage.time());
  stage.reset();

  // the design
  CCF::Design_report report;
  std::vector<CCF::Cross_field> fields;
  if(!pair) {
    fields.push_back(functional ? CCF::design_symmetric_cross_field(shape, functional_self, options, report)
                                : CCF::design_symmetric_cross_field(shape, self_map, options, report));
  } else {
    const std::array<CCF::Cross_field, 2> f =
        functional ? CCF::design_consistent_cross_fields(shape, *shape2, functional12, functional21, options, report)
                   : CCF::design_consistent_cross_fields(shape, *shape2, map12, map21, options, report);
    fields.assign(f.begin(), f.end());
  }
  for(const auto& s : report.stage_seconds) stages.push_back(s);
  stage.reset();
  const int basis_used = functional ? (pair ? functional12.source_size() : functional_self.source_size())
                                    : static_cast<int>(o.basis_k);

  CCF::Angle_error_summary symmetry_error;
  if(!o.symmetry.empty()) {
    progress.say("measuring the symmetry angle error");
    symmetry_error = CCF::symmetry_angle_error(shape, fields[0].crosses, plane);
    stages.emplace_back("symmetry error", stage.time());
    stage.reset();
  }

  struct Counts
  {
    int positive = 0, negative = 0;
    long long index_sum_quarters = 0;
  };
  std::vector<Counts> counts(fields.size());
  for(std::size_t k = 0; k < fields.size(); ++k)
    for(int i : fields[k].indices) {
      counts[k].positive += (i > 0);
      counts[k].negative += (i < 0);
      counts[k].index_sum_quarters += i;
    }

  // the quad meshes: best effort, reported; an exception ends the run
  struct Quads
  {
    Mesh mesh;
    CCF::Quad_mesh_report report;
    CCF::Quad_mesh_quality quality; // SPEC 5 and 6, measured against the input mesh
    bool mirrored = false;          // laid out as a half and its mirror image
    CCF::Mirror_quad_mesh_report mirror;
    bool transferred = false;       // B's quads: A's carried by the map
    CCF::Quad_transfer_report transfer;
    std::string mirror_fallback;    // why the mirrored or transferred layout was tried and not kept
    bool consistency_measured = false; // under the mirror of --symmetry (SPEC 6)
    CCF::Quad_mesh_consistency consistency;
    bool valid = false;
    std::string message;
    std::vector<CCF::Small_handle> small_handles; // named in the message where the genus was lost
  };
  std::array<Quads, 2> quads;
  // the options of mesh k's quads, without the progress
  auto quad_options = [&](int k) {
    CCF::Quad_mesh_options qo;
    qo.edge_length = o.edge_length; // 0: the library's default, the one computed above
    qo.curvature_sizing = o.curvature_sizing >= 0. ? o.curvature_sizing : default_curvature_sizing;
    qo.feature_angle = o.feature_angle >= 0. ? o.feature_angle : default_feature_angle;
    qo.repair_rounds = o.repair_rounds;
    qo.refinement_rounds = o.refinement_rounds;
    qo.handle_sizing = o.handle_sizing;
    // a symmetric design is repaired in mirror couples and sized symmetrically
    if(k == 0 && !pair && o.alpha_c > 0. && !self_map.images.empty())
      qo.vertex_symmetry = CCF::symmetry_vertex_map(self_map);
    return qo;
  };
  // the library's progress, each stage said once, after `prefix`
  auto reporter = [&progress](const std::string& prefix) {
    return [&progress, prefix, last = std::string()](const std::string& s, double) mutable {
      if(s != last) progress.say(prefix + s);
      last = s;
    };
  };
  // the quads of mesh k's own field, their irregular vertices matched with its singularities
  auto independent_layout = [&](int k, Quads& r, const CCF::Quad_mesh_options& options) {
    std::vector<int> source;
    r.report = CCF::quad_mesh(k == 0 ? shape : *shape2, fields[std::size_t(k)], r.mesh, options, &source);
    CGAL::Real_timer t;
    t.start();
    if(r.mesh.number_of_faces() > 0)
      r.quality = CCF::quad_mesh_quality(r.mesh, k == 0 ? mesh : mesh2, source, r.report.singular_vertices);
    r.report.stage_seconds.emplace_back("quality", t.time());
  };
  // Where B's quads do not depend on A's (no transfer: alpha_c = 0, a functional map or
  // --quad-layout independent), they are computed beside A's on a second core; the results
  // are the same as one after the other.
  const bool transfer_wanted = pair && !functional && want_quads[0] && want_quads[1] &&
                               (o.quad_layout == "transfer" || (o.quad_layout.empty() && o.alpha_c > 0.));
  Quads quads2_beside;
  std::exception_ptr quads2_error;
  std::thread quads2_thread;
  if(pair && want_quads[0] && want_quads[1] && !transfer_wanted && CCF::internal::thread_count(o.threads) > 1) {
    CCF::Quad_mesh_options qo2 = quad_options(1);
    qo2.progress = reporter("mesh 2: ");
    progress.say("quadrangulating mesh 2 " + quote(o.mesh2) + " beside mesh 1 (target edge length " +
                 format_double(edge_length[1], "%.6g") + ")");
    quads2_thread = std::thread([&, qo2]() {
      try {
        independent_layout(1, quads2_beside, qo2);
      } catch(...) {
        quads2_error = std::current_exception();
      }
    });
  }
  // joins the thread on every way out, an exception included
  struct Join
  {
    std::thread& t;
    ~Join()
    {
      if(t.joinable()) t.join();
    }
  } join_quads2{quads2_thread};
  for(int k = 0; k < 2; ++k) {
    if(!want_quads[k]) continue;
    Quads& q = quads[k];
    const std::string what = "mesh " + std::to_string(k + 1) + " " + quote(k == 0 ? o.mesh : o.mesh2);
    const bool computed_beside = k == 1 && quads2_thread.joinable();
    if(!computed_beside)
      progress.say("quadrangulating " + what + " (target edge length " + format_double(edge_length[k], "%.6g") + ")");
    CCF::Quad_mesh_options qo = quad_options(k);
    qo.progress = reporter("");
    q.mirrored = k == 0 && !pair && !o.symmetry.empty() &&
                 (o.quad_layout == "mirror" || (o.quad_layout.empty() && o.alpha_c > 0.));
    q.transferred = k == 1 && transfer_wanted && quads[0].mesh.number_of_faces() > 0;
    // The mirrored layout's fallback, the independent layout, computed in advance on a second
    // core while the mirrored one runs: where that one is valid the advance computation is
    // stopped at its next stage (its progress callback throws `Cancelled`) and thrown away,
    // otherwise it is the fallback, the same as computed after. The quads do not depend on it.
    struct Cancelled
    {};
    std::atomic<bool> cancel_advance{false};
    Quads advance;
    std::exception_ptr advance_error;
    std::thread advance_thread;
    struct Stop_and_join
    {
      std::atomic<bool>& cancel;
      std::thread& t;
      ~Stop_and_join()
      {
        cancel = true;
        if(t.joinable()) t.join();
      }
    } stop_advance{cancel_advance, advance_thread};
    if(q.mirrored && o.quad_layout.empty() && CCF::internal::thread_count(o.threads) > 1) {
      CCF::Quad_mesh_options qa = qo;
      qa.progress = [&cancel_advance, say = reporter("independent layout, in advance: ")](const std::string& st,
                                                                                           double x) mutable {
        if(cancel_advance) throw Cancelled();
        say(st, x);
      };
      advance_thread = std::thread([&, qa, k]() {
        try {
          independent_layout(k, advance, qa);
        } catch(const Cancelled&) {
        } catch(...) {
          advance_error = std::current_exception();
        }
      });
    }
    try {
      // the default: the independent layout where the consistent one is not valid, kept if it
      // is valid (or if `always`)
      auto fall_back = [&](const std::string& why, bool always) {
        Quads independent;
        progress.say("the " + std::string(q.mirrored ? "mirrored" : "transferred") + " layout is not valid (" + why +
                     "): " + (advance_thread.joinable() ? "waiting for the independent layout" : "trying the independent layout"));
        if(advance_thread.joinable()) {
          advance_thread.join();
          if(advance_error) std::rethrow_exception(advance_error);
          independent = std::move(advance);
        } else
          independent_layout(k, independent, qo);
        if(!always && !(independent.report.valid() && independent.quality.valid() && independent.mesh.number_of_faces() > 0)) {
          // not kept, but its time was spent
          for(const auto& st : independent.report.stage_seconds)
            q.report.stage_seconds.emplace_back("independent (not kept) " + st.first, st.second);
          return;
        }
        q.mirror_fallback = why;
        std::vector<std::pair<std::string, double> > times = q.report.stage_seconds;
        for(const auto& st : independent.report.stage_seconds) times.emplace_back("independent " + st.first, st.second);
        q.mesh = std::move(independent.mesh);
        q.report = independent.report;
        q.report.stage_seconds = times;
        q.quality = independent.quality;
        q.mirrored = q.transferred = false;
      };
      if(q.mirrored) {
        // the half's own field and quads, glued to their mirror image
        CCF::Mirror_quad_mesh_options mo;
        mo.design = options;
        mo.quads = qo;
        mo.quads.vertex_symmetry.clear();
        CCF::mirror_symmetric_quad_mesh(mesh, plane, q.mesh, mo, q.mirror);
        q.report = q.mirror.half;
        q.report.stage_seconds = q.mirror.stage_seconds;
        q.quality = q.mirror.quality;
        if(q.mirror.valid() && q.mesh.number_of_faces() > 0) cancel_advance = true;
        if(!(q.mirror.valid() && q.mesh.number_of_faces() > 0) && o.quad_layout.empty())
          fall_back(q.mirror.message(), q.mirror.largest_vertex_mirror_gap > q.mirror.max_mirror_gap ||
                                            q.mirror.largest_mirror_gap > q.mirror.max_mirror_gap ||
                                            q.mesh.number_of_faces() == 0);
      } else if(q.transferred) {
        // the quads of A carried to B by the map
        CCF::transfer_quad_mesh(quads[0].mesh, mesh, mesh2, map12, q.mesh, CCF::Quad_transfer_options(), q.transfer);
        q.report = CCF::Quad_mesh_report();
        q.report.edge_length = quads[0].report.edge_length * q.transfer.median_stretch;
        q.report.stage_seconds = q.transfer.stage_seconds;
        q.quality = q.transfer.quality;
        if(!q.transfer.valid() && o.quad_layout.empty()) fall_back(q.transfer.message(), false);
      } else if(computed_beside) {
        quads2_thread.join();
        if(quads2_error) std::rethrow_exception(quads2_error);
        q.mesh = std::move(quads2_beside.mesh);
        q.report = std::move(quads2_beside.report);
        q.quality = std::move(quads2_beside.quality);
      } else {
        independent_layout(k, q, qo);
      }
      CGAL::Real_timer consistency_timer;
      consistency_timer.start();
      if(k == 0 && !pair && !o.symmetry.empty() && q.mesh.number_of_faces() > 0) {
        q.consistency = CCF::quad_mesh_consistency(q.mesh, q.mesh, [&](const Eigen::Vector3d& x) { return plane.reflect_point(x); });
        q.consistency_measured = true;
        q.report.stage_seconds.emplace_back("consistency", consistency_timer.time());
      }
      if(k == 1 && pair && !functional && !map12.images.empty() && want_quads[0] && quads[0].mesh.number_of_faces() > 0 &&
         q.mesh.number_of_faces() > 0) {
        // A's quads carried by the map from A to B, against B's (without consistency, alpha-c
        // 0, only given pointwise maps are read, and only when both quad meshes are asked for)
        q.consistency = CCF::quad_mesh_consistency(quads[0].mesh, q.mesh,
                                                   CCF::Extended_pointwise_map<Mesh, Mesh>(mesh, mesh2, map12));
        q.consistency_measured = true;
        q.report.stage_seconds.emplace_back("consistency", consistency_timer.time());
      }
    } catch(const std::bad_alloc&) {
      throw;
    } catch(const std::exception& e) {
      fail("quadrangulating " + what + " failed: " + e.what());
    }
    for(const auto& s : q.report.stage_seconds) stages.emplace_back((k == 0 ? "quads " : "quads2 ") + s.first, s.second);
    stage.reset();
    q.valid = (q.mirrored ? q.mirror.valid() : q.transferred ? q.transfer.valid() : q.report.valid()) &&
              q.mesh.number_of_faces() > 0 && q.quality.valid();
    q.message = q.mirrored ? q.mirror.message() : q.transferred ? q.transfer.message() : q.report.message();
    if(q.mesh.number_of_faces() > 0 && !q.quality.valid())
      append_new_parts(q.message, q.quality.message());
    if(q.mesh.number_of_faces() > 0 && !q.quality.topology_matches) {
      // say why the genus was lost where the input's handles are too small for the quads
      if(!q.report.small_handles.empty() || q.mirrored || q.transferred)
        q.small_handles = q.mirrored || q.transferred ? CCF::small_handles(k == 0 ? mesh : mesh2, edge_length[k])
                                                      : q.report.small_handles;
      if(!q.small_handles.empty()) q.message += "; " + small_handles_text(q.small_handles, edge_length[k]);
    }
    if(q.mesh.number_of_faces() == 0)
      q.message = "no quad could be built" + (q.message.empty() ? std::string(" (is the edge length larger than the "
                                                                              "mesh?)")
                                                                 : "; " + q.message);
    if(!q.valid) {
      // never a broken mesh presented as a result: nothing is written unless asked for
      if(!o.keep_invalid)
        throw Cli_error("the quad mesh of " + what + " is not valid: " + q.message +
                            "; nothing was written (--keep-invalid writes it anyway)",
                        invalid_quads_status);
      const std::size_t n = q.mesh.number_of_faces();
      const std::string written = n == 0 ? std::string("writing an empty quad mesh")
                                         : "writing the " + std::to_string(n) + " quads that could be built";
      std::fprintf(stderr, "%s: warning: the quad mesh of %s is not valid: %s; %s (--keep-invalid)\n", program,
                   what.c_str(), q.message.c_str(), written.c_str());
    }
  }

  // the outputs: all to temporary files first
  progress.say("writing");
  auto field_text = [&](const CCF::Cross_field_shape& sh, const CCF::Cross_field& field) {
    std::ostringstream s;
    CCF::IO::write_field(s, sh, field);
    return s.str();
  };
  auto singularity_text = [&](const CCF::Cross_field& field) {
    std::ostringstream s;
    CCF::IO::write_singularities(s, field.indices);
    return s.str();
  };
  for(Output& out : outputs) {
    if(out.option == "--field") write_temporary(out, field_text(shape, fields[0]));
    else if(out.option == "--singularities") write_temporary(out, singularity_text(fields[0]));
    else if(out.option == "--field2") write_temporary(out, field_text(*shape2, fields[1]));
    else if(out.option == "--singularities2") write_temporary(out, singularity_text(fields[1]));
    else if(out.option == "--quads" || out.option == "--quads2")
      write_temporary(out, polygon_mesh_text(quads[out.option == "--quads" ? 0 : 1].mesh,
                                             lower(fs::path(out.path).extension().string()) == ".obj"));
  }
  for(Output& out : outputs) {
    if(out.option != "--stats") continue;
    stages.emplace_back("write", stage.time());
    std::ostringstream j;
    auto quality_json = [&](const CCF::Quad_mesh_quality& a) {
      std::ostringstream s;
      s << "{\"valid\": " << (a.valid() ? "true" : "false") << ", \"message\": " << json_string(a.message())
        << ", \"quads\": " << a.quads << ", \"non_quad_faces\": " << a.non_quad_faces
        << ", \"non_manifold_vertices\": " << a.non_manifold_vertices
        << ", \"topology_matches\": " << (a.topology_matches ? "true" : "false")
        << ", \"boundary_vertices_off_input_boundary\": " << a.boundary_vertices_off_input_boundary
        << ", \"irregular_interior_vertices\": " << a.irregular_interior_vertices
        << ", \"irregular_boundary_vertices\": " << a.irregular_boundary_vertices << ", \"valences\": {";
      const char* sep = "";
      for(const auto& [valence, count] : a.irregular_interior_valences) {
        s << sep << "\"" << valence << "\": " << count;
        sep = ", ";
      }
      s << "}, \"irregular_vertices_off_singularities\": " << a.irregular_vertices_off_singularities
        << ", \"singularities_without_irregular_vertex\": " << a.singularities_without_irregular_vertex
        << ", \"inverted_corners\": " << a.inverted_corners
        << ", \"scaled_jacobian\": {\"min\": " << json_number(a.min_scaled_jacobian)
        << ", \"percentile_1\": " << json_number(a.scaled_jacobian_percentile_1)
        << ", \"mean\": " << json_number(a.mean_scaled_jacobian) << "}"
        << ", \"edge_length\": {\"min\": " << json_number(a.min_edge_length) << ", \"max\": "
        << json_number(a.max_edge_length) << ", \"mean\": " << json_number(a.mean_edge_length)
        << ", \"variation\": " << json_number(a.edge_length_variation)
        << ", \"collapsed\": " << a.collapsed_edges << "}"
        << ", \"distance_to_input\": {\"max\": " << json_number(a.vertex_distance.max)
        << ", \"mean\": " << json_number(a.vertex_distance.mean)
        << ", \"centroid_max\": " << json_number(a.centroid_distance.max)
        << ", \"centroid_mean\": " << json_number(a.centroid_distance.mean) << "}}";
      return s.str();
    };
    auto quads_json = [&](const Quads& q) {
      const CCF::Quad_mesh_report& r = q.report;
      const Mesh& m = q.mesh;
      const long long v = static_cast<long long>(m.number_of_vertices()), f = static_cast<long long>(m.number_of_faces());
      const int loops = boundary_loops(m);
      std::ostringstream s;
      s << "{\"edge_length\": " << json_number(r.edge_length) << ", \"quads\": " << f << ", \"vertices\": " << v
        << ", \"irregular_vertices\": " << (q.mirrored || q.transferred
                                                        ? q.quality.irregular_interior_vertices + q.quality.irregular_boundary_vertices
                                                        : r.extraction.irregular_vertices)
        << ", \"flipped_triangles\": " << r.parametrization.flipped_triangles
        << ", \"degenerate_triangles\": " << r.parametrization.degenerate_triangles
        << ", \"folded_before_untangling\": " << r.parametrization.flipped_before_untangling
        << ", \"winding_defects\": " << r.parametrization.winding_defects
        << ", \"rerounded_cones\": " << r.parametrization.rerounded_cones
        << ", \"rerounding_trials\": " << r.parametrization.rerounding_trials
        << ", \"layout_repair\": {\"rounds\": " << r.repair_rounds
        << ", \"defect_vertices_before\": " << r.defects_before_repair
        << ", \"defect_vertices_after\": " << r.parametrization.defect_vertices.size()
        << ", \"cancelled_pairs\": " << r.repair_cancelled_pairs
        << ", \"merged_pairs\": " << r.repair_merged_pairs
        << ", \"spread_singularities\": " << r.repair_spread_singularities
        << ", \"moved_singularities\": " << r.repair_moved_singularities << "}"
        // input vertices: a mirrored layout's defects are vertices of the half ("mirror")
        << ", \"defect_vertices\": " << json_int_list(q.mirrored ? std::vector<int>() : r.parametrization.defect_vertices)
        << ", \"feature_lines\": {\"edges\": " << r.parametrization.feature_edges
        << ", \"released_edges\": " << r.released_feature_edges << "}"
        << ", \"curvature_sizing\": {\"factor\": " << json_number(r.parametrization.curvature_sizing)
        << ", \"smallest_size\": " << json_number(r.parametrization.smallest_size)
        << ", \"resized_area\": " << json_number(r.parametrization.resized_area) << "}"
        << ", \"merged_vertices\": " << r.merged_vertices << ", \"rejected_merges\": " << r.rejected_groups
        << ", \"holes_closed\": " << r.extraction.filled_holes << ", \"hole_quads\": " << r.extraction.hole_quads
        << ", \"holes_left_open\": " << r.extraction.open_holes
        << ", \"removed_doublets\": " << r.removed_doublets
        << ", \"relaxation\": {\"sweeps\": " << r.relaxation.sweeps
        << ", \"moved_vertices\": " << r.relaxation.moved_vertices
        << ", \"inverted_corners_before\": " << r.relaxation.inverted_corners_before
        << ", \"inverted_corners_after\": " << r.relaxation.inverted_corners_after
        << ", \"min_scaled_jacobian_before\": " << json_number(r.relaxation.min_scaled_jacobian_before)
        << ", \"min_scaled_jacobian_after\": " << json_number(r.relaxation.min_scaled_jacobian_after)
        << ", \"untangled_regions\": " << r.relaxation.untangled_regions
        << ", \"untangled_regions_kept\": " << r.relaxation.untangled_regions_kept
        << ", \"poor_corners\": " << r.relaxation.poor_corners
        << ", \"budgets_exhausted\": " << r.relaxation.budgets_exhausted
        << ", \"trial_moves\": " << r.relaxation.trial_moves
        << ", \"untangling_steps\": " << r.relaxation.untangling_steps
        << ", \"untangling_budgets_exhausted\": " << r.relaxation.untangling_budgets_exhausted << "}"
        << ", \"refinement\": {\"rounds\": " << r.refinement_rounds
        << ", \"kept\": " << r.refinement_rounds_kept << "}"
        << ", \"refined_handles\": " << r.refined_handles
        << ", \"failed_traces\": " << r.extraction.failed_traces
        << ", \"dropped_faces\": " << r.extraction.dropped_faces
        << ", \"singularities\": " << r.parametrization.singularities
        << ", \"irregular_vertices_off_singularities\": " << r.irregular_vertices_off_singularities
        << ", \"singularities_without_irregular_vertex\": " << r.singularities_without_irregular_vertex
        << ", \"seam_mismatches\": " << r.parametrization.seam_mismatches
        << ", \"valid\": " << (q.valid ? "true" : "false") << ", \"message\": " << json_string(q.message)
        << ", \"closed\": " << (loops == 0 ? "true" : "false") << ", \"boundary_loops\": " << loops
        << ", \"euler_characteristic\": " << (v - static_cast<long long>(m.number_of_edges()) + f)
        << ", \"quality\": " << quality_json(q.quality);
      s << ", \"layout\": " << json_string(q.mirrored ? "mirror" : q.transferred ? "transfer" : "independent");
      if(!q.mirror_fallback.empty()) s << ", \"consistent_layout_not_kept\": " << json_string(q.mirror_fallback);
      if(!q.small_handles.empty()) {
        s << ", \"small_handles\": [";
        for(std::size_t i = 0; i < q.small_handles.size(); ++i)
          s << (i ? ", " : "") << "{\"vertex\": " << q.small_handles[i].vertex
            << ", \"radius\": " << json_number(q.small_handles[i].radius) << ", \"genus\": " << q.small_handles[i].genus << "}";
        s << "]";
      }
      if(q.transferred)
        s << ", \"transfer\": {\"torn_vertices\": " << q.transfer.torn_vertices
          << ", \"median_stretch\": " << json_number(q.transfer.median_stretch) << "}";
      if(q.mirrored)
        s << ", \"mirror\": {\"side\": " << q.mirror.side << ", \"half_vertices\": " << q.mirror.half_vertices
          << ", \"half_faces\": " << q.mirror.half_faces << ", \"cut_points\": " << q.mirror.cut_points
          << ", \"snapped_vertices\": " << q.mirror.snapped_vertices
          << ", \"faces_in_plane\": " << q.mirror.faces_in_plane
          << ", \"half_singularities\": " << q.mirror.design.singularities
          << ", \"plane_vertices\": " << q.mirror.plane_vertices
          << ", \"irregular_plane_vertices\": " << q.mirror.irregular_plane_vertices
          << ", \"largest_mirror_gap\": " << json_number(q.mirror.largest_mirror_gap)
          << ", \"largest_vertex_mirror_gap\": " << json_number(q.mirror.largest_vertex_mirror_gap)
          << ", \"sides_tried\": " << q.mirror.sides_tried
          << ", \"relaxed_pairs\": " << q.mirror.relaxed_pairs
          << ", \"untangled_regions\": " << q.mirror.untangled_regions
          << ", \"untangled_regions_kept\": " << q.mirror.untangled_regions_kept
          << ", \"half_defect_vertices\": " << q.mirror.half.parametrization.defect_vertices.size()
          << ", \"half_error\": " << json_string(q.mirror.half_error) << "}";
      if(q.consistency_measured)
        s << ", \"consistency\": {\"median_distance\": " << json_number(q.consistency.median_distance)
          << ", \"max_distance\": " << json_number(q.consistency.max_distance)
          << ", \"landed_share\": " << json_number(q.consistency.landed_share)
          << ", \"irregular_vertices\": " << q.consistency.irregular_vertices
          << ", \"matched_irregular_vertices\": " << q.consistency.matched_irregular_vertices
          << ", \"matched_irregular_share\": " << json_number(q.consistency.matched_irregular_share) << "}";
      s << "}";
      return s.str();
    };
    // the simplification at the scale of the quads, as more members of "singularities"
    auto simplification_json = [&](int k) {
      std::ostringstream s;
      if(std::size_t(k) < report.simplification.size()) {
        const CCF::Singularity_simplification_report& r = report.simplification[std::size_t(k)];
        s << ", \"before_simplification\": " << r.singularities_before << ", \"cancelled_pairs\": " << r.cancelled_pairs
          << ", \"asymmetric_cancellations\": " << r.asymmetric_cancellations
          << ", \"without_mirror_before\": " << r.singularities_without_mirror
          << ", \"without_mirror_after\": " << r.singularities_without_mirror_after
          << ", \"split\": " << r.split_singularities << ", \"asymmetric_splits\": " << r.asymmetric_splits
          << ", \"relaxed_faces\": " << r.relaxed_faces
          << ", \"close_pairs_before\": " << r.close_pairs_before << ", \"close_pairs_after\": " << r.close_pairs_after
          << ", \"index_mismatches\": " << r.index_mismatches;
      }
      return s.str();
    };
    auto mesh_json = [&](const std::string& path, const Mesh& m, const Counts& c, int k) {
      const long long v = static_cast<long long>(m.number_of_vertices()), f = static_cast<long long>(m.number_of_faces());
      std::ostringstream s;
      s << "{\"file\": " << json_string(path) << ", \"vertices\": " << v << ", \"faces\": " << f
        << ", \"euler_characteristic\": " << (v - static_cast<long long>(m.number_of_edges()) + f)
        << ", \"boundary_loops\": " << boundary_loops(m) << ", \"singularities\": {\"count\": "
        << (c.positive + c.negative) << ", \"index_sum\": " << json_number(c.index_sum_quarters / 4.)
        << ", \"positive\": " << c.positive << ", \"negative\": " << c.negative;
      s << simplification_json(k) << "}";
      if(want_quads[std::size_t(k)]) s << ", \"quads\": " << quads_json(quads[std::size_t(k)]);
      s << "}";
      return s.str();
    };
    j << "{\n";
    j << "  \"mesh\": " << json_string(o.mesh) << ",\n";
    j << "  \"vertices\": " << nv << ",\n";
    j << "  \"faces\": " << nf << ",\n";
    j << "  \"euler_characteristic\": "
      << (nv - static_cast<long long>(mesh.number_of_edges()) + nf) << ",\n";
    j << "  \"boundary_loops\": " << boundary_loops(mesh) << ",\n";
    if(pair) {
      j << "  \"mesh1\": " << mesh_json(o.mesh, mesh, counts[0], 0) << ",\n";
      j << "  \"mesh2\": " << mesh_json(o.mesh2, mesh2, counts[1], 1) << ",\n";
    }
    j << "  \"alpha_c\": " << json_number(o.alpha_c) << ",\n";
    j << "  \"alpha_l\": " << json_number(o.alpha_l) << ",\n";
    j << "  \"threads\": " << CCF::internal::thread_count(options.threads) << ",\n";
    if(options.edge_length > 0.)
      j << "  \"design_scale\": {\"edge_length\": " << json_number(options.edge_length)
        << ", \"cancellation_distance\": " << json_number(options.cancellation_distance) << "},\n";
    j << "  \"basis\": " << json_string(basis_used > 0 ? std::to_string(basis_used) : std::string("full")) << ",\n";
    j << "  \"test_functions\": " << o.test_functions << ",\n";
    j << "  \"test_functions_used\": " << report.number_of_test_functions << ",\n";
    j << "  \"map\": " << json_string(map_description) << ",\n";
    if(!o.symmetry.empty())
      j << "  \"symmetry_plane\": {\"point\": " << json_vector(plane.point)
        << ", \"normal\": " << json_vector(plane.normal)
        << ", \"mean_mirror_distance\": " << json_number(mirror_distance)
        << ", \"relative_mirror_distance\": " << json_number(relative_mirror_distance)
        << ", \"poor\": " << (poor_symmetry ? "true" : "false") << "},\n";
    if(!measured_maps.empty()) {
      j << "  \"map_quality\": {";
      for(const Measured_map& mm : measured_maps)
        j << json_string(mm.name) << ": {\"dirichlet_ratio\": " << json_number(mm.quality.dirichlet_ratio)
          << ", \"distorted_area\": " << json_number(mm.quality.distorted_area)
          << ", \"folded_area\": " << json_number(mm.quality.folded_area)
          << ", \"median_stretch\": " << json_number(mm.quality.median_stretch)
          << ", \"round_trip_distance\": " << json_number(mm.quality.round_trip_distance) << "}, ";
      j << "\"poor\": " << (poor_map ? "true" : "false") << "},\n";
    }
    // a stage that ran more than once under one name (the library's stages repeat in its own
    // rounds) is one key with the sum of its times, in the order it first ran: a JSON reader
    // keeps one value per key, and no time may be lost
    std::vector<std::pair<std::string, double> > summed;
    std::map<std::string, std::size_t> position;
    for(const auto& st : stages) {
      const auto it = position.emplace(st.first, summed.size());
      if(it.second) summed.push_back(st);
      else summed[it.first->second].second += st.second;
    }
    j << "  \"stages\": {";
    for(std::size_t i = 0; i < summed.size(); ++i)
      j << (i ? ", " : "") << json_string(summed[i].first) << ": " << json_number(summed[i].second, "%.6g");
    j << "},\n";
    j << "  \"total_seconds\": " << json_number(progress.total(), "%.6g") << ",\n";
    j << "  \"energies\": {\"smoothness\": " << json_number(report.smoothness_energy)
      << ", \"alignment\": " << json_number(report.alignment_energy)
      << ", \"consistency\": " << json_number(report.consistency_energy)
      << ", \"unit_smoothness\": " << json_number(report.unit_smoothness_energy)
      << ", \"unit_consistency\": " << json_number(report.unit_consistency_energy) << "},\n";
    j << "  \"solver\": {\"residual\": " << json_number(report.solve.residual)
      << ", \"tolerance\": " << json_number(report.solve.tolerance)
      << ", \"iterations\": " << report.solve.iterations
      << ", \"blocks\": " << report.solve.blocks
      << ", \"homogeneous_blocks\": " << report.solve.homogeneous_blocks
      << ", \"smallest_eigenvalue\": "
      << (report.solve.homogeneous_blocks > 0 ? json_number(report.solve.smallest_eigenvalue) : "null")
      << "},\n";
    if(report.unit_length.ran) {
      const CCF::Unit_length_report& u = report.unit_length;
      j << "  \"unit_length\": {\"method\": " << json_string(u.method) << ", \"iterations\": " << u.iterations
        << ", \"evaluations\": " << u.evaluations << ", \"residual_blocks\": " << u.residual_blocks
        << ", \"initial_energy\": " << json_number(u.initial_energy)
        << ", \"final_cost\": " << json_number(u.final_energy)
        << ", \"shrink_ratio\": " << json_number(u.shrink_ratio) << ", \"seconds\": " << json_number(u.seconds, "%.6g")
        << ", \"termination\": " << json_string(u.termination) << "},\n";
    }
    j << "  \"singularities\": {\"count\": " << (counts[0].positive + counts[0].negative)
      << ", \"index_sum\": " << json_number(counts[0].index_sum_quarters / 4.) << ", \"positive\": " << counts[0].positive
      << ", \"negative\": " << counts[0].negative << simplification_json(0) << "}";
    if(want_quads[0]) j << ",\n  \"quads\": " << quads_json(quads[0]);
    if(!o.symmetry.empty())
      j << ",\n  \"symmetry_angle_error\": {\"median_deg\": " << json_number(symmetry_error.median)
        << ", \"mean_deg\": " << json_number(symmetry_error.mean)
        << ", \"area_above_10deg\": " << json_number(symmetry_error.area_above_10) << "}";
    j << "\n}\n";
    write_temporary(out, j.str());
  }
  // every output is complete: move them into place
  for(Output& out : outputs) {
    if(std::rename(out.temporary.c_str(), out.path.c_str()) != 0)
      fail(out.option + ": cannot write " + quote(out.path) + ": " + std::strerror(errno));
    out.temporary.clear();
  }
  if(!o.quiet) {
    std::fprintf(stderr, "[%6.2f s] done: %lld vertices, %lld faces, %d singularities\n", progress.total(), nv, nf,
                 counts[0].positive + counts[0].negative);
    if(want_quads[0])
      std::fprintf(stderr, "           quad mesh: %zu quads, %zu vertices%s\n", std::size_t(quads[0].mesh.number_of_faces()),
                   std::size_t(quads[0].mesh.number_of_vertices()), quads[0].valid ? "" : " (not valid, see the warning)");
    if(pair)
      std::fprintf(stderr, "           mesh 2: %lld vertices, %zu faces, %d singularities\n", nv2,
                   std::size_t(mesh2.number_of_faces()), counts[1].positive + counts[1].negative);
    if(want_quads[1])
      std::fprintf(stderr, "           quad mesh 2: %zu quads, %zu vertices%s\n",
                   std::size_t(quads[1].mesh.number_of_faces()), std::size_t(quads[1].mesh.number_of_vertices()),
                   quads[1].valid ? "" : " (not valid, see the warning)");
  }
  // kept with --keep-invalid, but still not a success
  for(int k = 0; k < 2; ++k)
    if(want_quads[k] && !quads[k].valid) return invalid_quads_status;
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<Output> outputs;
  int status = 0;
  try {
    status = run(argc, argv, outputs);
  } catch(const Cli_error& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    status = e.status;
  } catch(const std::bad_alloc&) {
    std::cerr << program << ": error: out of memory" << std::endl;
    status = 1;
  } catch(const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << std::endl;
    status = 1;
  } catch(...) {
    std::cerr << program << ": error: unknown exception" << std::endl;
    status = 1;
  }
  remove_temporaries(outputs);
  return status;
}
