// Tests of the quad mesh extraction from a seamless parametrization.
//
//   test_quad_extraction <case> [<data directory, ignored>]
//
// All inputs are synthetic: exact dyadic parameters, and a random grid automorphism per face
// so that every transition between charts is exercised (rotations and translations).
//   quad_plane  irregular triangulation of a square, boundary on iso-lines
//   quad_torus  torus of revolution with a flat seamless parametrization
//   quad_cube   surface of a cube: 8 singular corners of valence 3, grid points on edges
//   quad_flip   the plane with a fold, with a mirrored face, with the boundary off the
//               iso-lines, and with garbage parameters: reported, output still manifold;
//               the hole around a fold is closed with quads
//   quad_aligned  planes and cubes whose vertices and edges lie on the iso-lines
//   quad_cone   a disk around a cone vertex of valence 3, 5, 6 (and 4)
//   quad_fuzz   random planes, cubes and cones (valid), and random folded planes (invalid)
//   quad_large  a plane with about 100k triangles and 25k quads (timing)
//   quad_degenerate  two grid vertices rounded onto one grid point (zero-area faces between
//               them): the extraction alone leaves a hole, after the collapse of the
//               coincident vertices it gives the whole grid; a collapse that would pinch a
//               strip is refused
//   quad_holes  quadrangulation of polygons (hexagon, octagon, a non-convex octagon, odd and
//               degenerate ones) and the closing of holes cut into quad grids
//   quad_quality  quad_mesh_quality() on hand-made quad meshes (grids, sheared, reversed,
//               folded, lifted, with holes, a cube, a bow tie) and on extracted ones; also
//               run on every plane and cube extracted by the cases above
//   quad_relax  the relaxation of the quad vertices: randomly sheared and folded grids of a
//               plane become fold-free with the connectivity and the boundary unchanged, an
//               anchored vertex stays within its radius, a regular grid stays, a perturbed
//               cube stays on the cube and gets no worse
//   quad_fragments  a quad that shares no edge with another is dropped with its vertices
//   quad_doublets  a valence-2 vertex splitting a quad of a grid is removed, the two
//               vertices it joined carry its singularity; boundary corners stay
//   igp_constraints  the stages of integer_grid_parametrization() alone, on a flat square and
//               on a cube: the unknowns, and the seam, boundary and pin constraints, which
//               x = N y + d satisfies exactly for any y
//   igp_rounding  the greedy rounding (CHOLMOD's Schur path and chunked solves, on the square,
//               the cube and a system of 150 integers): the integers exactly integral, the
//               others the minimizer with the integers fixed (a direct solve), both ways alike
//   igp_degenerate  degenerate_faces() marks exactly the faces with two corners held on one
//               grid point by the integers alone (a constructed case, a coarse cube)
//   igp_stiffening  the local stiffening never returns more folds than it was given (and
//               removes those of a shaken patch); the untangling never adds folds
//   igp_exact   the exact values satisfy every seam transition exactly, on multiples of 2^-24
//   igp_cone_moves the moves of the cones by one grid unit (internal/Cone_rerounding.h) keep
//               every constraint exact and move a copy of the cone by exactly that unit, on the cube;
//               their defects judged where they change the map equal the whole map's
//   igp_features  feature lines (internal/Feature_lines.h): the edges of a box with the field
//               along them, of a slab thinner than half a quad one of each close parallel
//               pair, nothing below the angle or across the field; on a sheet folded at a
//               right angle off the grid, integer_grid_parametrization() puts the crease on an
//               integer iso-line with feature_angle and not without it, with no fold

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include <CGAL/Consistent_cross_fields/Cross_field_shape.h>
#include <CGAL/Consistent_cross_fields/integer_grid_parametrization.h>
#include <CGAL/Consistent_cross_fields/internal/Cone_rerounding.h>
#include <CGAL/Consistent_cross_fields/quad_extraction.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/internal/Coincident_vertex_collapse.h>
#include <CGAL/Consistent_cross_fields/internal/Feature_lines.h>
#include <CGAL/Consistent_cross_fields/internal/Grid_sizing.h>
#include <CGAL/Consistent_cross_fields/internal/Integer_grid_stages.h>
#include <CGAL/Consistent_cross_fields/internal/Parametrization_untangler.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_doublets.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_hole_filling.h>
#include <CGAL/Consistent_cross_fields/internal/Quad_mesh_relaxation.h>
#include <CGAL/Consistent_cross_fields/internal/Triangle_grid.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace CCF = CGAL::Consistent_cross_fields;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static int failures = 0;
#define VERIFY(cond)                                                                          \
  do {                                                                                       \
    if(!(cond)) {                                                                            \
      ++failures;                                                                            \
      std::cerr << __FILE__ << ":" << __LINE__ << ": VERIFY failed: " #cond << std::endl;     \
    }                                                                                        \
  } while(false)

typedef std::array<double, 2> UV;

static double dyadic(double x) { return std::ldexp(std::round(std::ldexp(x, 24)), -24); }

struct Input
{
  CCF::Triangle_mesh_arrays m;
  CCF::Seamless_parametrization p;
};

// Sets edge_rotation from the charts: R^r (uv_f(b) - uv_f(a)) == uv_g(b) - uv_g(a) exactly,
// and checks that the translations are integer. Returns false if an edge has no such r.
static bool set_rotations(Input& in)
{
  const auto& m = in.m;
  auto& p = in.p;
  bool ok = true;
  p.edge_rotation.assign(m.number_of_faces(), {0, 0, 0});
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i];
      if(g < 0) continue;
      const int j = m.neighbor_edge[f][i];
      const UV ef = {p.uv[f][(i + 1) % 3][0] - p.uv[f][i][0], p.uv[f][(i + 1) % 3][1] - p.uv[f][i][1]};
      const UV eg = {p.uv[g][j][0] - p.uv[g][(j + 1) % 3][0], p.uv[g][j][1] - p.uv[g][(j + 1) % 3][1]};
      int found = -1;
      for(int r = 0; r < 4; ++r)
        if(CCF::Seamless_parametrization::rotate(ef, r) == eg) found = r;
      if(found < 0) { ok = false; continue; }
      p.edge_rotation[f][i] = found;
      const UV x = CCF::Seamless_parametrization::rotate(p.uv[f][i], found);
      const double tu = p.uv[g][(j + 1) % 3][0] - x[0], tv = p.uv[g][(j + 1) % 3][1] - x[1];
      if(std::floor(tu) != tu || std::floor(tv) != tv) ok = false;
    }
  return ok;
}

// a random grid automorphism x -> R^r x + t per face
static void randomize_charts(Input& in, std::mt19937& rng)
{
  std::uniform_int_distribution<int> rr(0, 3), tt(-6, 6);
  for(auto& face : in.p.uv) {
    const int r = rr(rng);
    const double tu = tt(rng), tv = tt(rng);
    for(UV& x : face) {
      x = CCF::Seamless_parametrization::rotate(x, r);
      x[0] += tu;
      x[1] += tv;
    }
  }
}

struct Result
{
  Mesh q;
  CCF::Quad_extraction_report r;
  std::vector<int> source;
  double seconds = 0;
};

static Result extract(const Input& in)
{
  Result res;
  const auto t0 = std::chrono::steady_clock::now();
  res.r = CCF::extract_quad_mesh(in.m, in.p, res.q, &res.source);
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  " << res.r.quads << " quads, " << res.r.grid_points << " vertices, "
            << res.r.irregular_vertices << " irregular, " << res.r.flipped_triangles << " flipped, "
            << res.r.failed_traces << " failed traces, " << res.r.dropped_faces << " dropped; "
            << (res.r.valid() ? "valid" : "invalid: " + res.r.message()) << "; " << res.seconds * 1e3
            << " ms" << std::endl;
  return res;
}

static Eigen::Vector3d E(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

static int euler_characteristic(const Mesh& q)
{
  return int(num_vertices(q)) - int(num_edges(q)) + int(num_faces(q));
}

// structural checks every output must pass
static void check_output(const Result& res)
{
  const Mesh& q = res.q;
  VERIFY(CGAL::is_valid_polygon_mesh(q));
  VERIFY(CGAL::is_quad_mesh(q));
  std::vector<Mesh::Halfedge_index> nm;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(q, std::back_inserter(nm));
  VERIFY(nm.empty());
  for(auto v : vertices(q)) VERIFY(halfedge(v, q) != Mesh::null_halfedge());
  VERIFY(int(num_faces(q)) == res.r.quads);
  VERIFY(int(num_vertices(q)) == res.r.grid_points);
  VERIFY(res.source.size() == num_vertices(q));
}

// the input of an extraction as a Surface_mesh, in world coordinates
static Mesh to_surface_mesh(const CCF::Triangle_mesh_arrays& m)
{
  Mesh out;
  for(const Eigen::Vector3d& p : m.points) {
    const Eigen::Vector3d w = m.to_world(p);
    out.add_vertex(K::Point_3(w.x(), w.y(), w.z()));
  }
  for(const auto& t : m.faces)
    out.add_face(Mesh::Vertex_index(t[0]), Mesh::Vertex_index(t[1]), Mesh::Vertex_index(t[2]));
  return out;
}

static CCF::Quad_mesh_quality quality_of_extraction(const Input& in, const Result& res)
{
  return CCF::quad_mesh_quality(res.q, to_surface_mesh(in.m), res.source, in.p.vertex_is_singular);
}

// valence of every vertex
static int valence(Mesh::Vertex_index v, const Mesh& q) { return int(CGAL::degree(v, q)); }

// ------------------------------------------------------------------------------------------
// plane: the unit square, a (k+1) x (k+1) jittered grid of vertices, random diagonals; the
// parameter is n (x, y) rounded to dyadic values (boundary vertices stay on the boundary)
static Input make_plane(int k, int n, std::mt19937& rng, double jitter = 0.25)
{
  Input in;
  std::uniform_real_distribution<double> jit(-jitter, jitter);
  std::vector<UV> uvs;
  for(int j = 0; j <= k; ++j)
    for(int i = 0; i <= k; ++i) {
      double x = double(i) / k, y = double(j) / k;
      if(i > 0 && i < k) x += jit(rng) / k;
      if(j > 0 && j < k) y += jit(rng) / k;
      const UV u = {dyadic(n * x), dyadic(n * y)};
      uvs.push_back(u);
      in.m.points.push_back(Eigen::Vector3d(u[0] / n, u[1] / n, 0.));
    }
  std::bernoulli_distribution coin(0.5);
  auto id = [k](int i, int j) { return j * (k + 1) + i; };
  for(int j = 0; j < k; ++j)
    for(int i = 0; i < k; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(coin(rng)) {
        in.m.faces.push_back({a, b, c});
        in.m.faces.push_back({a, c, d});
      } else {
        in.m.faces.push_back({a, b, d});
        in.m.faces.push_back({b, c, d});
      }
    }
  CCF::internal::finish_triangle_mesh_arrays(in.m);
  for(const auto& t : in.m.faces) in.p.uv.push_back({uvs[t[0]], uvs[t[1]], uvs[t[2]]});
  in.p.vertex_is_singular.assign(in.m.number_of_vertices(), 0);
  for(int f = 0; f < in.p.number_of_faces(); ++f) VERIFY(in.p.doubled_parameter_area(f) > 0);
  return in;
}

static int case_plane()
{
  std::mt19937 rng(1);
  const int k = 13, n = 10;
  Input in = make_plane(k, n, rng);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.message().empty());
  VERIFY(res.r.quads == n * n);
  VERIFY(res.r.grid_points == (n + 1) * (n + 1));
  VERIFY(euler_characteristic(res.q) == 1);
  VERIFY(res.r.irregular_vertices == 4); // the corners, of valence 2
  // every vertex near a lattice point (i/n, j/n); boundary vertices on the boundary
  int corners = 0;
  for(auto v : vertices(res.q)) {
    const Eigen::Vector3d x = E(res.q.point(v));
    VERIFY(std::abs(x.x() * n - std::round(x.x() * n)) < 1e-6);
    VERIFY(std::abs(x.y() * n - std::round(x.y() * n)) < 1e-6);
    VERIFY(std::abs(x.z()) < 1e-12);
    const bool on_boundary = std::min({x.x(), x.y(), 1 - x.x(), 1 - x.y()}) < 1e-9;
    VERIFY(bool(CGAL::is_border(v, res.q)) == on_boundary);
    if(valence(v, res.q) == 2) {
      ++corners;
      VERIFY(res.source[v] >= 0); // the corners of the square are input vertices
    }
  }
  VERIFY(corners == 4);
  return 0;
}

// ------------------------------------------------------------------------------------------
static int case_torus()
{
  std::mt19937 rng(2);
  const int K1 = 23, K2 = 17, N = 8, M = 6;
  const double R = 3., r = 1.;
  std::uniform_real_distribution<double> jit(-0.3, 0.3);
  Input in;
  std::vector<UV> uvs;
  for(int j = 0; j < K2; ++j)
    for(int i = 0; i < K1; ++i) {
      const UV u = {dyadic(N * (i + jit(rng)) / K1), dyadic(M * (j + jit(rng)) / K2)};
      uvs.push_back(u);
      const double th = 2 * M_PI * u[0] / N, ph = 2 * M_PI * u[1] / M;
      in.m.points.push_back(Eigen::Vector3d((R + r * std::cos(ph)) * std::cos(th),
                                            (R + r * std::cos(ph)) * std::sin(th), r * std::sin(ph)));
    }
  std::bernoulli_distribution coin(0.5);
  std::vector<std::array<UV, 3> > face_uv;
  auto corner = [&](int i, int j, int& id) {
    id = (j % K2) * K1 + (i % K1);
    UV u = uvs[id];
    if(i == K1) u[0] += N;
    if(j == K2) u[1] += M;
    return u;
  };
  for(int j = 0; j < K2; ++j)
    for(int i = 0; i < K1; ++i) {
      int a, b, c, d;
      const UV ua = corner(i, j, a), ub = corner(i + 1, j, b), uc = corner(i + 1, j + 1, c),
               ud = corner(i, j + 1, d);
      if(coin(rng)) {
        in.m.faces.push_back({a, b, c}); face_uv.push_back({ua, ub, uc});
        in.m.faces.push_back({a, c, d}); face_uv.push_back({ua, uc, ud});
      } else {
        in.m.faces.push_back({a, b, d}); face_uv.push_back({ua, ub, ud});
        in.m.faces.push_back({b, c, d}); face_uv.push_back({ub, uc, ud});
      }
    }
  CCF::internal::finish_triangle_mesh_arrays(in.m);
  in.p.uv = face_uv;
  in.p.vertex_is_singular.assign(in.m.number_of_vertices(), 0);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.quads == N * M);
  VERIFY(res.r.grid_points == N * M);
  VERIFY(CGAL::is_closed(res.q));
  VERIFY(euler_characteristic(res.q) == 0);
  VERIFY(res.r.irregular_vertices == 0);
  for(auto v : vertices(res.q)) VERIFY(valence(v, res.q) == 4);
  return 0;
}

// ------------------------------------------------------------------------------------------
// cube [0, n]^3, each side triangulated by a k x k grid with random diagonals
static int check_cube(int n, int k, unsigned seed)
{
  std::cout << " cube n = " << n << ", k = " << k << std::endl;
  std::mt19937 rng(seed);
  Input in;
  std::map<std::array<int, 3>, int> index;
  std::vector<std::array<UV, 3> > face_uv;
  std::bernoulli_distribution coin(0.5);
  // per cube face: normal axis, side, chart axes (a1 x a2 = outward normal)
  struct Side { int ax, s, a1, a2; };
  const Side sides[6] = {{2, k, 0, 1}, {2, 0, 1, 0}, {0, k, 1, 2}, {0, 0, 2, 1}, {1, k, 2, 0}, {1, 0, 0, 2}};
  auto vertex = [&](const std::array<int, 3>& L) {
    auto it = index.find(L);
    if(it != index.end()) return it->second;
    const int id = in.m.number_of_vertices();
    in.m.points.push_back(Eigen::Vector3d(L[0], L[1], L[2]) * (double(n) / k));
    index[L] = id;
    return id;
  };
  for(const Side& S : sides)
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < k; ++i) {
        int ids[4];
        UV uvc[4];
        const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
        for(int c = 0; c < 4; ++c) {
          std::array<int, 3> L;
          L[S.ax] = S.s;
          L[S.a1] = i + di[c];
          L[S.a2] = j + dj[c];
          ids[c] = vertex(L);
          uvc[c] = {dyadic(double(n) * L[S.a1] / k), dyadic(double(n) * L[S.a2] / k)};
        }
        const int t[2][3] = {{0, 1, 2}, {0, 2, 3}}, t2[2][3] = {{0, 1, 3}, {1, 2, 3}};
        const auto& T = coin(rng) ? t : t2;
        for(int a = 0; a < 2; ++a) {
          in.m.faces.push_back({ids[T[a][0]], ids[T[a][1]], ids[T[a][2]]});
          face_uv.push_back({uvc[T[a][0]], uvc[T[a][1]], uvc[T[a][2]]});
        }
      }
  CCF::internal::finish_triangle_mesh_arrays(in.m);
  in.p.uv = face_uv;
  in.p.vertex_is_singular.assign(in.m.number_of_vertices(), 0);
  std::vector<int> corners;
  for(const auto& e : index) {
    int extreme = 0;
    for(int a = 0; a < 3; ++a) extreme += (e.first[a] == 0 || e.first[a] == k);
    if(extreme == 3) {
      corners.push_back(e.second);
      in.p.vertex_is_singular[e.second] = 1;
    }
  }
  VERIFY(corners.size() == 8);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.quads == 6 * n * n);
  VERIFY(res.r.grid_points == 6 * n * n + 2);
  VERIFY(CGAL::is_closed(res.q));
  VERIFY(euler_characteristic(res.q) == 2);
  VERIFY(res.r.irregular_vertices == 8);
  int valence3 = 0;
  double worst = 0;
  for(auto v : vertices(res.q)) {
    const int val = valence(v, res.q);
    VERIFY(val == 3 || val == 4);
    if(val == 3) {
      ++valence3;
      VERIFY(std::find(corners.begin(), corners.end(), res.source[v]) != corners.end());
    }
    const Eigen::Vector3d x = E(res.q.point(v));
    double d = HUGE_VAL;
    for(int a = 0; a < 3; ++a) {
      VERIFY(x[a] > -1e-9 && x[a] < n + 1e-9);
      d = std::min({d, std::abs(x[a]), std::abs(x[a] - n)});
    }
    worst = std::max(worst, d);
    // on the integer grid of the cube surface
    for(int a = 0; a < 3; ++a) VERIFY(std::abs(x[a] - std::round(x[a])) < 1e-6);
  }
  std::cout << "  largest distance to the cube surface " << worst << std::endl;
  VERIFY(worst < 1e-9);
  VERIFY(valence3 == 8);
  const CCF::Quad_mesh_quality qq = quality_of_extraction(in, res);
  VERIFY(qq.valid());
  VERIFY(qq.irregular_interior_valences == (std::map<int, int>{{3, 8}}));
  VERIFY(qq.min_scaled_jacobian > 1. - 1e-6);
  VERIFY(qq.topology_matches && qq.euler_characteristic == 2);
  return 0;
}

static int case_cube()
{
  return check_cube(5, 7, 3);
}

// ------------------------------------------------------------------------------------------
// Meshes whose vertices and edges lie on the integer iso-lines: traces pass exactly through
// input vertices and run along edges, grid points sit on vertices.
static void check_plane(int k, int n, double jitter, unsigned seed)
{
  std::cout << " plane k = " << k << ", n = " << n << ", jitter " << jitter << std::endl;
  std::mt19937 rng(seed);
  Input in = make_plane(k, n, rng, jitter);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.quads == n * n);
  VERIFY(res.r.grid_points == (n + 1) * (n + 1));
  VERIFY(euler_characteristic(res.q) == 1);
  VERIFY(res.r.irregular_vertices == 4);
  const CCF::Quad_mesh_quality qq = quality_of_extraction(in, res);
  VERIFY(qq.valid());
  VERIFY(qq.irregular_boundary_vertices == 4 && qq.irregular_interior_vertices == 0);
  VERIFY(qq.min_scaled_jacobian > 1. - 1e-6);
}

static int case_aligned()
{
  check_plane(12, 6, 0., 11);  // vertices at half-integers: every other vertex is a grid point
  check_plane(8, 8, 0., 12);   // every vertex is a grid point, diagonals between grid points
  check_plane(9, 3, 0., 13);   // vertices at thirds (rounded dyadic)
  check_cube(5, 10, 14);
  check_cube(4, 4, 15);
  check_cube(3, 8, 16);
  check_cube(2, 1, 17);        // one triangle pair per side, no vertex inside the sides
  return 0;
}

// ------------------------------------------------------------------------------------------
// A disk made of q quadrants [0, n]^2 around a cone vertex of q quads (q = 4: regular),
// quadrant i glued to quadrant i+1 by x_{i+1} = R^3 x_i along its edge u = 0.
static void check_cone(int q, int n, int k, unsigned seed)
{
  std::cout << " cone of " << q << " quadrants, n = " << n << ", k = " << k << std::endl;
  std::mt19937 rng(seed);
  Input in;
  std::map<std::array<int, 3>, int> index;
  std::function<int(int, int, int)> id = [&](int i, int a, int b) -> int {
    if(a == 0 && b == 0) i = 0;
    else if(a == 0) return id((i + 1) % q, b, 0);
    const std::array<int, 3> key = {i, a, b};
    auto it = index.find(key);
    if(it != index.end()) return it->second;
    const double u = double(n) * a / k, v = double(n) * b / k;
    const double r = std::sqrt(u * u + v * v), phi = (i + std::atan2(v, u) / (M_PI / 2)) * 2 * M_PI / q;
    in.m.points.push_back(Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), 0.1 * r * r));
    return index[key] = in.m.number_of_vertices() - 1;
  };
  const int center = id(0, 0, 0);
  std::bernoulli_distribution coin(0.5);
  for(int i = 0; i < q; ++i)
    for(int b = 0; b < k; ++b)
      for(int a = 0; a < k; ++a) {
        const int da[4] = {0, 1, 1, 0}, db[4] = {0, 0, 1, 1};
        int ids[4];
        UV uvc[4];
        for(int c = 0; c < 4; ++c) {
          ids[c] = id(i, a + da[c], b + db[c]);
          uvc[c] = {dyadic(double(n) * (a + da[c]) / k), dyadic(double(n) * (b + db[c]) / k)};
        }
        const int t[2][3] = {{0, 1, 2}, {0, 2, 3}}, t2[2][3] = {{0, 1, 3}, {1, 2, 3}};
        const auto& T = coin(rng) ? t : t2;
        for(int s = 0; s < 2; ++s) {
          in.m.faces.push_back({ids[T[s][0]], ids[T[s][1]], ids[T[s][2]]});
          in.p.uv.push_back({uvc[T[s][0]], uvc[T[s][1]], uvc[T[s][2]]});
        }
      }
  CCF::internal::finish_triangle_mesh_arrays(in.m);
  in.p.vertex_is_singular.assign(in.m.number_of_vertices(), 0);
  in.p.vertex_is_singular[center] = q != 4;
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.quads == q * n * n);
  VERIFY(euler_characteristic(res.q) == 1);
  VERIFY(res.r.irregular_vertices == (q != 4) + q); // the cone vertex and the q outer corners
  int found = 0;
  for(auto v : vertices(res.q))
    if(res.source[v] == center) {
      ++found;
      VERIFY(valence(v, res.q) == q);
      VERIFY(!CGAL::is_border(v, res.q));
    }
  VERIFY(found == 1);
}

static int case_cone()
{
  check_cone(3, 3, 7, 21);
  check_cone(5, 3, 7, 22);
  check_cone(6, 2, 6, 23);
  check_cone(4, 3, 5, 24);
  return 0;
}

/// moves the parameters of every vertex by a random dyadic vector of coordinates in
/// [-amplitude, amplitude], the same in all its charts (folds where it is large)
static void displace_parameters(Input& in, double amplitude, std::mt19937& rng)
{
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  std::vector<UV> shift(in.m.number_of_vertices());
  for(UV& x : shift) x = {dyadic(noise(rng)), dyadic(noise(rng))};
  for(int f = 0; f < in.m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      in.p.uv[f][i][0] += shift[in.m.faces[f][i]][0];
      in.p.uv[f][i][1] += shift[in.m.faces[f][i]][1];
    }
}

// ------------------------------------------------------------------------------------------
static int case_flip()
{
  const int k = 13, n = 10;
  for(int variant = 0; variant < 2; ++variant) {
    std::mt19937 rng(4 + variant);
    Input in = make_plane(k, n, rng);
    if(variant == 0) {
      // a fold: move an interior vertex across the opposite edge of one of its faces
      const int v = (k / 2) * (k + 1) + k / 2;
      int f = -1, c = -1;
      for(int g = 0; g < in.m.number_of_faces() && f < 0; ++g)
        for(int i = 0; i < 3; ++i)
          if(in.m.faces[g][i] == v) { f = g; c = i; }
      const UV a = in.p.uv[f][(c + 1) % 3], b = in.p.uv[f][(c + 2) % 3], x = in.p.uv[f][c];
      // reflect x across the line ab
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double t = ((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / (dx * dx + dy * dy);
      const UV y = {dyadic(2 * (a[0] + t * dx) - x[0]), dyadic(2 * (a[1] + t * dy) - x[1])};
      for(int g = 0; g < in.m.number_of_faces(); ++g)
        for(int i = 0; i < 3; ++i)
          if(in.m.faces[g][i] == v) in.p.uv[g][i] = y;
      randomize_charts(in, rng);
      VERIFY(set_rotations(in));
    } else {
      // a mirrored chart in one face: no transition to it is a rotation
      randomize_charts(in, rng);
      const int f = in.m.number_of_faces() / 2 + 3;
      for(UV& x : in.p.uv[f]) std::swap(x[0], x[1]);
      VERIFY(!set_rotations(in));
    }
    int flipped = 0;
    for(int f = 0; f < in.p.number_of_faces(); ++f) flipped += in.p.doubled_parameter_area(f) <= 0;
    VERIFY(flipped >= 1);
    Result res = extract(in);
    check_output(res);
    VERIFY(!res.r.valid());
    VERIFY(!res.r.message().empty());
    VERIFY(res.r.flipped_triangles == flipped);
    // the hole around the fold is closed with quads: nothing is left open
    VERIFY(res.r.filled_holes >= 1 && res.r.open_holes == 0);
    VERIFY(res.r.quads >= n * n - 12 && res.r.quads <= n * n + 2);
  }
  {
    // the boundary off the iso-lines: traces leave the surface
    std::mt19937 rng(6);
    Input in = make_plane(k, n, rng);
    for(auto& face : in.p.uv)
      for(UV& x : face) {
        x[0] += 0.375;
        x[1] += 0.25;
      }
    randomize_charts(in, rng);
    VERIFY(set_rotations(in));
    Result res = extract(in);
    check_output(res);
    VERIFY(!res.r.valid());
    VERIFY(res.r.failed_traces > 0);
    VERIFY(res.r.quads >= (n - 1) * (n - 1));
  }
  for(int variant = 0; variant < 3; ++variant) {
    // garbage: large random displacements of the vertex parameters (folds everywhere), and
    // random rotations that are not the transitions of the charts
    std::mt19937 rng(7 + variant);
    Input in = make_plane(k, n, rng);
    displace_parameters(in, 1.5, rng);
    randomize_charts(in, rng);
    set_rotations(in);
    if(variant == 2) {
      std::uniform_int_distribution<int> rr(0, 3);
      for(auto& e : in.p.edge_rotation)
        for(int& r : e) r = rr(rng);
    }
    Result res = extract(in);
    check_output(res);
    VERIFY(!res.r.valid());
  }
  return 0;
}

// ------------------------------------------------------------------------------------------
// many random instances, valid and invalid
static int case_fuzz()
{
  const int before = failures;
  for(unsigned seed = 100; seed < 140; ++seed) {
    std::mt19937 rng(seed);
    const int n = 1 + int(rng() % 6), k = 1 + int(rng() % 12);
    check_plane(std::max(k, 1), n, (rng() % 2) ? 0.25 : 0., seed);
    check_cube(1 + int(rng() % 4), 1 + int(rng() % 9), seed);
    check_cone(3 + int(rng() % 4), 1 + int(rng() % 3), 1 + int(rng() % 7), seed);
    if(failures != before) {
      std::cerr << "fuzz: failure with seed " << seed << std::endl;
      return 1;
    }
  }
  for(unsigned seed = 200; seed < 260; ++seed) {
    std::mt19937 rng(seed);
    Input in = make_plane(3 + int(rng() % 10), 1 + int(rng() % 8), rng);
    displace_parameters(in, 0.8, rng);
    randomize_charts(in, rng);
    set_rotations(in);
    Result res = extract(in);
    check_output(res);
    if(failures != before) {
      std::cerr << "fuzz: failure with seed " << seed << std::endl;
      return 1;
    }
  }
  return 0;
}

static int case_large()
{
  std::mt19937 rng(5);
  const int k = 224, n = 158; // 100352 triangles, 24964 quads
  Input in = make_plane(k, n, rng);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  std::cout << "  " << in.m.number_of_faces() << " input triangles" << std::endl;
  Result res = extract(in);
  check_output(res);
  VERIFY(res.r.valid());
  VERIFY(res.r.quads == n * n);
  VERIFY(euler_characteristic(res.q) == 1);
  VERIFY(res.seconds < 1.);
  return 0;
}

// ------------------------------------------------------------------------------------------
// quad_mesh_quality() (quality_measures.h) on hand-made quad meshes against triangle meshes

struct Grid_options
{
  bool triangles = false; // split every quad into two triangles
  bool reversed = false;  // clockwise faces seen from +z
  double width = 1.;      // the rectangle [0, width] x [0, 1]
  double shear = 0.;      // x += shear * y
  double z = 0.;          // the height of the plane
  int split = -1;         // with quads: the index of one quad split into two triangles
};

// an nx x ny grid of a rectangle of the plane z = const, counter-clockwise seen from +z
static Mesh grid_mesh(int nx, int ny, const Grid_options& o = Grid_options())
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      const double y = double(j) / ny;
      v.push_back(m.add_vertex(K::Point_3(o.width * i / nx + o.shear * y, y, o.z)));
    }
  auto id = [&](int i, int j) { return v[j * (nx + 1) + i]; };
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      Mesh::Vertex_index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if(o.reversed) std::swap(b, d);
      if(o.triangles || j * nx + i == o.split) {
        VERIFY(m.add_face(a, b, c) != Mesh::null_face());
        VERIFY(m.add_face(a, c, d) != Mesh::null_face());
      } else {
        VERIFY(m.add_face(a, b, c, d) != Mesh::null_face());
      }
    }
  return m;
}

// the surface of the unit cube, each side a k x k grid of quads or of quads split in two,
// oriented outwards
static Mesh cube_mesh(int k, bool triangles)
{
  Mesh m;
  std::map<std::array<int, 3>, Mesh::Vertex_index> index;
  struct Side { int ax, s, a1, a2; };
  const Side sides[6] = {{2, k, 0, 1}, {2, 0, 1, 0}, {0, k, 1, 2}, {0, 0, 2, 1}, {1, k, 2, 0}, {1, 0, 0, 2}};
  auto vertex = [&](const std::array<int, 3>& L) {
    auto it = index.find(L);
    if(it != index.end()) return it->second;
    return index[L] = m.add_vertex(K::Point_3(double(L[0]) / k, double(L[1]) / k, double(L[2]) / k));
  };
  for(const Side& S : sides)
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < k; ++i) {
        Mesh::Vertex_index c[4];
        const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
        for(int n = 0; n < 4; ++n) {
          std::array<int, 3> L;
          L[S.ax] = S.s;
          L[S.a1] = i + di[n];
          L[S.a2] = j + dj[n];
          c[n] = vertex(L);
        }
        if(triangles) {
          VERIFY(m.add_face(c[0], c[1], c[2]) != Mesh::null_face());
          VERIFY(m.add_face(c[0], c[2], c[3]) != Mesh::null_face());
        } else {
          VERIFY(m.add_face(c[0], c[1], c[2], c[3]) != Mesh::null_face());
        }
      }
  return m;
}

// for every vertex of q, the vertex of `input` at the same position, or -1
static std::vector<int> same_position(const Mesh& q, const Mesh& input)
{
  std::vector<int> out;
  for(auto v : vertices(q)) {
    int found = -1;
    for(auto w : vertices(input))
      if(CGAL::squared_distance(q.point(v), input.point(w)) < 1e-24) found = int(w);
    out.push_back(found);
  }
  return out;
}

static bool near(double a, double b, double eps = 1e-9) { return std::abs(a - b) <= eps; }

static bool mentions(const CCF::Quad_mesh_quality& q, const std::string& word)
{
  std::cout << "  message: " << q.message() << std::endl;
  return q.message().find(word) != std::string::npos;
}

// the measures of rectangles lying on their input
static void check_perfect_corners(const CCF::Quad_mesh_quality& q)
{
  VERIFY(q.corners == 4 * q.quads);
  VERIFY(q.inverted_corners == 0);
  VERIFY(near(q.min_scaled_jacobian, 1.));
  VERIFY(near(q.scaled_jacobian_percentile_1, 1.));
  VERIFY(near(q.mean_scaled_jacobian, 1.));
  VERIFY(q.vertex_distance.max < 1e-12 && q.centroid_distance.max < 1e-12);
}

// a regular grid on its own triangulation and on a finer one
static void quality_regular_grid()
{
  std::cout << " regular grid" << std::endl;
  const int n = 6;
  const Mesh q = grid_mesh(n, n);
  Grid_options t;
  t.triangles = true;
  for(int k : {n, 9}) {
    const Mesh input = grid_mesh(k, k, t);
    const CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(q, input);
    VERIFY(r.valid());
    VERIFY(r.message().empty());
    VERIFY(r.quads == n * n && r.non_quad_faces == 0);
    VERIFY(r.vertices == (n + 1) * (n + 1) && r.edges == 2 * n * (n + 1));
    VERIFY(r.non_manifold_vertices == 0);
    VERIFY(r.boundary_loops == 1 && r.input_boundary_loops == 1);
    VERIFY(r.euler_characteristic == 1 && r.input_euler_characteristic == 1);
    VERIFY(r.topology_matches);
    VERIFY(r.boundary_vertices_off_input_boundary == 0);
    VERIFY(r.irregular_interior_vertices == 0);
    VERIFY(r.irregular_interior_valences.empty());
    VERIFY(r.irregular_boundary_vertices == 4); // the corners, of valence 2
    VERIFY(!r.singularities_checked);
    VERIFY(near(r.input_diagonal, std::sqrt(2.)));
    check_perfect_corners(r);
    VERIFY(near(r.min_edge_length, 1. / n) && near(r.max_edge_length, 1. / n) && near(r.mean_edge_length, 1. / n));
    VERIFY(r.edge_length_variation < 1e-6);
    VERIFY(near(r.edge_length_ratio, 1.));
    VERIFY(r.collapsed_edges == 0);
    // an interior vertex pulled onto its neighbour: one collapsed edge, the others not
    Mesh pulled = q;
    const auto v = *std::next(vertices(pulled).begin(), (n / 2) * (n + 1) + n / 2);
    const auto u = target(halfedge(v, pulled), pulled) == v ? source(halfedge(v, pulled), pulled)
                                                           : target(halfedge(v, pulled), pulled);
    pulled.point(v) = pulled.point(u) + 1e-9 * (pulled.point(v) - pulled.point(u));
    VERIFY(CCF::quad_mesh_quality(pulled, input).collapsed_edges == 1);
  }
  // the singularities: none, then a regular vertex claimed singular
  const Mesh input = grid_mesh(n, n, t);
  const std::vector<int> source = same_position(q, input);
  VERIFY(std::count(source.begin(), source.end(), -1) == 0);
  std::vector<char> singular(num_vertices(input), 0);
  CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(q, input, source, singular);
  VERIFY(r.singularities_checked && r.valid());
  singular[(n / 2) * (n + 1) + n / 2] = 1;
  r = CCF::quad_mesh_quality(q, input, source, singular);
  VERIFY(r.singularities_without_irregular_vertex == 1 && r.irregular_vertices_off_singularities == 0);
  VERIFY(!r.valid() && mentions(r, "singularit"));
  // wrong sizes
  bool thrown = false;
  try {
    CCF::quad_mesh_quality(q, input, std::vector<int>(3, -1), singular);
  } catch(const std::invalid_argument&) {
    thrown = true;
  }
  VERIFY(thrown);
}

// a 2 x 1 rectangle: two edge lengths; sheared grids: scaled Jacobian sin(angle)
static void quality_stretched_and_sheared()
{
  std::cout << " stretched and sheared grids" << std::endl;
  const int n = 5;
  Grid_options o;
  o.width = 2.;
  Grid_options t = o;
  t.triangles = true;
  CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(grid_mesh(n, n, o), grid_mesh(n, n, t));
  VERIFY(r.valid());
  check_perfect_corners(r);
  VERIFY(near(r.min_edge_length, 1. / n) && near(r.max_edge_length, 2. / n));
  VERIFY(near(r.mean_edge_length, 1.5 / n));
  VERIFY(near(r.edge_length_variation, 1. / 3., 1e-6));
  VERIFY(near(r.edge_length_ratio, 2.));
  for(double degrees : {60., 20.}) {
    const double angle = degrees * M_PI / 180.;
    o = Grid_options();
    o.shear = 1. / std::tan(angle);
    t = o;
    t.triangles = true;
    r = CCF::quad_mesh_quality(grid_mesh(n, n, o), grid_mesh(n, n, t));
    std::cout << "  " << degrees << " degrees: scaled Jacobian " << r.min_scaled_jacobian << " .. "
              << r.mean_scaled_jacobian << std::endl;
    VERIFY(near(r.min_scaled_jacobian, std::sin(angle)));
    VERIFY(near(r.scaled_jacobian_percentile_1, std::sin(angle)));
    VERIFY(near(r.mean_scaled_jacobian, std::sin(angle)));
    VERIFY(r.inverted_corners == 0);
    VERIFY(r.valid() == (degrees == 60.));
    if(degrees == 20.) VERIFY(mentions(r, "percentile"));
  }
}

// a reversed grid and a folded one
static void quality_inverted()
{
  std::cout << " reversed and folded grids" << std::endl;
  const int n = 4;
  Grid_options t;
  t.triangles = true;
  const Mesh input = grid_mesh(n, n, t);
  Grid_options o;
  o.reversed = true;
  CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(grid_mesh(n, n, o), input);
  VERIFY(r.inverted_corners == 4 * n * n);
  VERIFY(near(r.inverted_corner_share(), 1.));
  VERIFY(near(r.min_scaled_jacobian, -1.) && near(r.mean_scaled_jacobian, -1.));
  VERIFY(r.topology_matches);
  VERIFY(!r.valid() && mentions(r, "inverted"));
  // move the vertex (2, 2) past its neighbour (3, 2): the quads on its right fold over
  Mesh q = grid_mesh(n, n);
  q.point(Mesh::Vertex_index(2 * (n + 1) + 2)) = K::Point_3(0.875, 0.5, 0.);
  r = CCF::quad_mesh_quality(q, input);
  std::cout << "  folded: " << r.inverted_corners << " inverted corners, min " << r.min_scaled_jacobian
            << std::endl;
  VERIFY(r.inverted_corners > 0 && r.inverted_corners < 16);
  VERIFY(r.min_scaled_jacobian < 0.);
  VERIFY(r.vertex_distance.max < 1e-12);
  VERIFY(r.topology_matches && r.boundary_vertices_off_input_boundary == 0);
  VERIFY(!r.valid() && mentions(r, "inverted"));
}

// the six sides of a cube, and finer, on a triangulated cube
static void quality_cube()
{
  std::cout << " cube" << std::endl;
  const Mesh input = cube_mesh(3, true);
  for(int k : {1, 2}) {
    const Mesh q = cube_mesh(k, false);
    CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(q, input);
    VERIFY(r.quads == 6 * k * k);
    VERIFY(r.euler_characteristic == 2 && r.input_euler_characteristic == 2);
    VERIFY(r.boundary_loops == 0 && r.input_boundary_loops == 0);
    VERIFY(r.topology_matches);
    VERIFY(r.irregular_interior_vertices == 8 && r.irregular_boundary_vertices == 0);
    VERIFY(r.irregular_interior_valences == (std::map<int, int>{{3, 8}}));
    check_perfect_corners(r); // the normal is that of the side under the corner
    VERIFY(r.valid());
    // the corners are singular input vertices
    const std::vector<int> source = same_position(q, input);
    std::vector<char> singular(num_vertices(input), 0);
    for(auto v : vertices(q))
      if(CGAL::degree(v, q) == 3) singular[source[v]] = 1;
    r = CCF::quad_mesh_quality(q, input, source, singular);
    VERIFY(r.singularities_checked && r.valid());
    // one corner not singular
    for(auto v : vertices(q))
      if(CGAL::degree(v, q) == 3) {
        singular[source[v]] = 0;
        break;
      }
    r = CCF::quad_mesh_quality(q, input, source, singular);
    VERIFY(r.irregular_vertices_off_singularities == 1 && r.singularities_without_irregular_vertex == 0);
    VERIFY(!r.valid() && mentions(r, "away from the singularities"));
  }
}

// the centroid of a flat quad over a pyramid of height 1/2 is off the surface
static void quality_centroids()
{
  std::cout << " pyramid" << std::endl;
  Mesh input, q;
  std::vector<Mesh::Vertex_index> c, d;
  for(const auto& p : {K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0)}) {
    c.push_back(input.add_vertex(p));
    d.push_back(q.add_vertex(p));
  }
  const auto apex = input.add_vertex(K::Point_3(0.5, 0.5, 0.5));
  for(int i = 0; i < 4; ++i) input.add_face(c[i], c[(i + 1) % 4], apex);
  q.add_face(d[0], d[1], d[2], d[3]);
  const CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(q, input);
  VERIFY(r.vertex_distance.max < 1e-12);
  VERIFY(near(r.centroid_distance.max, 0.5 / std::sqrt(2.)) && near(r.centroid_distance.mean, 0.5 / std::sqrt(2.)));
  VERIFY(near(r.centroid_distance.relative_max, 0.5 / std::sqrt(2.) / 1.5));
  VERIFY(near(r.min_scaled_jacobian, std::sqrt(0.5)) && near(r.mean_scaled_jacobian, std::sqrt(0.5)));
  VERIFY(r.topology_matches);
  VERIFY(r.valid());
}

// a grid lifted off its input by 1% of the diagonal, and by less than the tolerance
static void quality_offset()
{
  std::cout << " lifted grid" << std::endl;
  const int n = 6;
  Grid_options t;
  t.triangles = true;
  const Mesh input = grid_mesh(n, n, t);
  Grid_options o;
  o.z = 0.01 * std::sqrt(2.);
  CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(grid_mesh(n, n, o), input);
  VERIFY(near(r.vertex_distance.max, o.z) && near(r.vertex_distance.mean, o.z));
  VERIFY(near(r.vertex_distance.relative_max, 0.01) && near(r.vertex_distance.relative_mean, 0.01));
  VERIFY(near(r.centroid_distance.relative_max, 0.01));
  VERIFY(r.boundary_vertices_off_input_boundary == 4 * n);
  VERIFY(r.inverted_corners == 0 && near(r.min_scaled_jacobian, 1.));
  VERIFY(!r.valid() && mentions(r, "off the input surface"));
  o.z = 1e-8 * std::sqrt(2.);
  const Mesh q = grid_mesh(n, n, o);
  r = CCF::quad_mesh_quality(q, input);
  VERIFY(near(r.vertex_distance.relative_max, 1e-8, 1e-12));
  VERIFY(r.valid());
  r = CCF::quad_mesh_quality(q, input, {}, {}, 1e-9);
  VERIFY(!r.valid() && r.boundary_vertices_off_input_boundary == 4 * n);
}

// holes against a disk and against a closed surface; a triangle among the quads; a bow tie
static void quality_topology()
{
  std::cout << " holes, triangles, non-manifold vertex" << std::endl;
  const int n = 6;
  Grid_options t;
  t.triangles = true;
  Mesh q = grid_mesh(n, n);
  CGAL::Euler::remove_face(halfedge(Mesh::Face_index(2 * n + 2), q), q);
  q.collect_garbage();
  CCF::Quad_mesh_quality r = CCF::quad_mesh_quality(q, grid_mesh(n, n, t));
  VERIFY(r.quads == n * n - 1);
  VERIFY(r.boundary_loops == 2 && r.input_boundary_loops == 1);
  VERIFY(r.euler_characteristic == 0 && r.input_euler_characteristic == 1);
  VERIFY(!r.topology_matches);
  VERIFY(r.boundary_vertices_off_input_boundary == 4);
  VERIFY(!r.valid() && mentions(r, "topology"));
  Mesh c = cube_mesh(1, false);
  CGAL::Euler::remove_face(halfedge(*faces(c).begin(), c), c);
  c.collect_garbage();
  r = CCF::quad_mesh_quality(c, cube_mesh(3, true));
  VERIFY(r.boundary_loops == 1 && r.input_boundary_loops == 0);
  VERIFY(r.euler_characteristic == 1 && r.input_euler_characteristic == 2);
  VERIFY(!r.topology_matches && r.boundary_vertices_off_input_boundary == 4);
  VERIFY(!r.valid());
  // a quad split in two triangles
  Grid_options s;
  s.split = 3;
  r = CCF::quad_mesh_quality(grid_mesh(n, n, s), grid_mesh(n, n, t));
  VERIFY(r.quads == n * n - 1 && r.non_quad_faces == 2);
  VERIFY(r.corners == 4 * (n * n - 1));
  VERIFY(!r.valid() && mentions(r, "not quads"));
  // two squares sharing a corner
  Mesh bow, bow_input;
  std::vector<Mesh::Vertex_index> a, b;
  for(const auto& p : {K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(1, 1, 0), K::Point_3(0, 1, 0),
                       K::Point_3(2, 1, 0), K::Point_3(2, 2, 0), K::Point_3(1, 2, 0)}) {
    a.push_back(bow.add_vertex(p));
    b.push_back(bow_input.add_vertex(p));
  }
  VERIFY(bow.add_face(a[0], a[1], a[2], a[3]) != Mesh::null_face());
  VERIFY(bow.add_face(a[2], a[4], a[5], a[6]) != Mesh::null_face());
  for(const auto& f : std::vector<std::array<int, 3> >{{0, 1, 2}, {0, 2, 3}, {2, 4, 5}, {2, 5, 6}})
    VERIFY(bow_input.add_face(b[f[0]], b[f[1]], b[f[2]]) != Mesh::null_face());
  r = CCF::quad_mesh_quality(bow, bow_input);
  VERIFY(r.non_manifold_vertices == 1);
  VERIFY(r.inverted_corners == 0 && r.vertex_distance.max < 1e-12);
  VERIFY(!r.valid() && mentions(r, "non-manifold"));
}

// extracted quad meshes measured against their input
static void quality_extracted()
{
  std::cout << " extracted plane" << std::endl;
  std::mt19937 rng(31);
  Input in = make_plane(13, 10, rng);
  randomize_charts(in, rng);
  VERIFY(set_rotations(in));
  Result res = extract(in);
  const CCF::Quad_mesh_quality r = quality_of_extraction(in, res);
  VERIFY(r.singularities_checked);
  VERIFY(r.valid());
  VERIFY(r.irregular_interior_vertices == 0 && r.irregular_boundary_vertices == 4);
  VERIFY(r.min_scaled_jacobian > 1. - 1e-6);
  VERIFY(near(r.mean_edge_length, 0.1, 1e-6));
}

static int case_quality()
{
  quality_regular_grid();
  quality_stretched_and_sheared();
  quality_inverted();
  quality_cube();
  quality_centroids();
  quality_offset();
  quality_topology();
  quality_extracted();
  return 0;
}


// The untangler of the parametrization: a regular grid whose interior parameters are
// scrambled (many triangles fold) comes back without a fold, the boundary held exactly, and
// a grid already fine is left as it is.

// ------------------------------------------------------------------------------------------
// degenerate regions: coincident vertices merged before the extraction

// a k x l grid of unit cells in the parameter domain (vertex (i, j) at uv (i, j), point
// (i, j, 0) / k), each cell split along the same diagonal
static Input make_unit_grid(int k, int l)
{
  Input in;
  auto id = [k](int i, int j) { return j * (k + 1) + i; };
  for(int j = 0; j <= l; ++j)
    for(int i = 0; i <= k; ++i) in.m.points.push_back(Eigen::Vector3d(double(i) / k, double(j) / k, 0.));
  for(int j = 0; j < l; ++j)
    for(int i = 0; i < k; ++i) {
      in.m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      in.m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  CCF::internal::finish_triangle_mesh_arrays(in.m);
  for(const auto& t : in.m.faces) {
    std::array<UV, 3> uv;
    for(int c = 0; c < 3; ++c) uv[c] = {double(t[c] % (k + 1)), double(t[c] / (k + 1))};
    in.p.uv.push_back(uv);
  }
  in.p.vertex_is_singular.assign(in.m.number_of_vertices(), 0);
  return in;
}

// the parameter of vertex v set to `to` in every face around it
static void move_parameter(Input& in, int v, const UV& to)
{
  for(int f = 0; f < in.m.number_of_faces(); ++f)
    for(int c = 0; c < 3; ++c)
      if(in.m.faces[f][c] == v) in.p.uv[f][c] = to;
}

static int case_degenerate()
{
  const int k = 6;
  for(unsigned seed : {0u, 1u, 2u}) {
    Input in = make_unit_grid(k, k);
    // vertex (3, 2) onto the grid point of its neighbor (2, 2): the two faces of their edge
    // have zero area, every other face keeps a positive one
    const int a = 2 * (k + 1) + 2, b = 2 * (k + 1) + 3;
    move_parameter(in, b, {2., 2.});
    std::mt19937 rng(seed);
    if(seed > 0) randomize_charts(in, rng);
    VERIFY(set_rotations(in));
    int zero = 0;
    for(int f = 0; f < in.m.number_of_faces(); ++f) {
      const double A = in.p.doubled_parameter_area(f);
      VERIFY(A >= 0.);
      zero += A == 0.;
    }
    VERIFY(zero == 2);
    std::cout << "seed " << seed << ", without the collapse:" << std::endl;
    const Result raw = extract(in);
    check_output(raw);
    VERIFY(!raw.r.valid());
    CCF::internal::Coincident_vertex_collapse c;
    VERIFY(CCF::internal::collapse_coincident_vertices(in.m, in.p, c));
    VERIFY(c.merged_vertices == 1 && c.removed_faces == 2 && c.rejected_groups == 0);
    VERIFY(c.representative[b] == a && c.representative[a] == a);
    VERIFY(c.mesh.number_of_faces() == in.m.number_of_faces() - 2);
    VERIFY(int(c.face_origin.size()) == c.mesh.number_of_faces());
    VERIFY(CCF::internal::euler_characteristic(c.mesh) == CCF::internal::euler_characteristic(in.m));
    for(int f = 0; f < c.mesh.number_of_faces(); ++f) {
      VERIFY(c.parametrization.doubled_parameter_area(f) > 0.);
      for(int i = 0; i < 3; ++i) VERIFY(c.mesh.faces[f][i] != b);
    }
    // the merged vertex is flat: 2 pi of parameter angle around it, not singular
    VERIFY(!c.parametrization.vertex_is_singular[a]);
    std::cout << "  with the collapse:" << std::endl;
    Input merged;
    merged.m = c.mesh;
    merged.p = c.parametrization;
    const Result res = extract(merged);
    check_output(res);
    VERIFY(res.r.valid());
    VERIFY(res.r.quads == k * k);
    VERIFY(res.r.grid_points == (k + 1) * (k + 1));
    VERIFY(res.r.irregular_vertices == 4); // the corners of the square
  }
  // a strip one cell wide: merging the two ends of a rung would pinch it into two pieces
  // joined at a vertex; the collapse is refused and nothing changes
  {
    const int n = 4;
    Input in = make_unit_grid(n, 1);
    move_parameter(in, (n + 1) + 2, {2., 0.});
    CCF::internal::Coincident_vertex_collapse c;
    VERIFY(!CCF::internal::collapse_coincident_vertices(in.m, in.p, c));
  }
  return 0;
}

// ------------------------------------------------------------------------------------------
// holes closed with quads

static double polygon_area(const std::vector<Eigen::Vector3d>& p)
{
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < p.size(); ++i) a += p[i].cross(p[(i + 1) % p.size()]);
  return 0.5 * a.norm();
}

static void check_quadrangulation(const std::vector<Eigen::Vector3d>& p, int expected_quads, double min_worst)
{
  double worst = 0.;
  const auto quads = CCF::internal::best_polygon_quadrangulation(p, [](int, int) { return true; }, worst);
  std::cout << "  polygon of " << p.size() << " vertices: " << quads.size() << " quads, worst corner " << worst
            << std::endl;
  VERIFY(int(quads.size()) == expected_quads);
  if(expected_quads == 0) return;
  VERIFY(worst >= min_worst);
  // the quads tile the polygon: their areas add up, every polygon edge is used once and every
  // diagonal twice, with opposite orientations
  double area = 0.;
  std::map<std::pair<int, int>, int> use;
  for(const auto& q : quads) {
    area += polygon_area({p[q[0]], p[q[1]], p[q[2]], p[q[3]]});
    for(int i = 0; i < 4; ++i) ++use[{q[i], q[(i + 1) % 4]}];
  }
  VERIFY(std::abs(area - polygon_area(p)) < 1e-9 * polygon_area(p));
  const int n = int(p.size());
  for(int i = 0; i < n; ++i) {
    const bool once = use[{i, (i + 1) % n}] == 1 && use.count({(i + 1) % n, i}) == 0;
    VERIFY(once);
  }
  for(const auto& [e, c] : use) {
    if(e.second == (e.first + 1) % n) continue; // a polygon edge
    const auto back = use.find({e.second, e.first});
    const bool twice = c == 1 && back != use.end() && back->second == 1;
    VERIFY(twice);
  }
}

static std::vector<Eigen::Vector3d> regular_polygon(int n)
{
  std::vector<Eigen::Vector3d> p;
  for(int i = 0; i < n; ++i) p.push_back(Eigen::Vector3d(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0.));
  return p;
}

// a 5 x 5 grid of quads with the cells of `cells` (i + 5 j) removed, the outer boundary
// marked as the input's; returns the report of the closing
static CCF::internal::Quad_hole_filling_report fill_grid(const std::vector<int>& cells, Mesh& q)
{
  q = grid_mesh(5, 5);
  std::vector<Mesh::Face_index> f(faces(q).begin(), faces(q).end());
  for(int c : cells) CGAL::Euler::remove_face(halfedge(f[c], q), q);
  auto on_boundary = [&](Mesh::Vertex_index v) {
    const K::Point_3& p = q.point(v);
    return p.x() == 0. || p.x() == 1. || p.y() == 0. || p.y() == 1.;
  };
  return CCF::internal::fill_quad_mesh_holes(q, on_boundary);
}

static int count_border_cycles(const Mesh& q)
{
  int loops = 0;
  std::vector<char> seen(num_halfedges(q), 0);
  for(auto h : halfedges(q)) {
    if(!CGAL::is_border(h, q) || seen[h.idx()]) continue;
    ++loops;
    for(auto x : CGAL::halfedges_around_face(h, q)) seen[x.idx()] = 1;
  }
  return loops;
}

static int case_holes()
{
  check_quadrangulation(regular_polygon(4), 1, 0.99);
  check_quadrangulation(regular_polygon(6), 2, 0.8);
  check_quadrangulation(regular_polygon(8), 3, 0.6);
  check_quadrangulation(regular_polygon(12), 5, 0.3);
  check_quadrangulation(regular_polygon(5), 0, 0.);
  // an L-shaped octagon (three unit squares): the three squares, all corners right angles
  const std::vector<Eigen::Vector3d> L = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0},
                                          {1, 2, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0.5, 0}};
  check_quadrangulation({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}}, 3,
                        0.999);
  check_quadrangulation(L, 3, 0.);
  // a hexagon whose vertices repeat a point: no quad may use it twice
  {
    std::vector<Eigen::Vector3d> p = regular_polygon(6);
    double worst = 0.;
    const auto quads = CCF::internal::best_polygon_quadrangulation(
        p, [](int i, int j) { return !((i == 0 && j == 3) || (i == 3 && j == 0)); }, worst);
    VERIFY(quads.size() == 2);
    for(const auto& q : quads)
      VERIFY(!(std::count(q.begin(), q.end(), 0) && std::count(q.begin(), q.end(), 3)));
  }
  // holes in a grid: one cell (a loop of 4), two cells (6), an L of three (8); a cell on the
  // outer boundary is not a hole
  struct Case { std::vector<int> cells; int quads, filled, open; };
  for(const Case& c : {Case{{12}, 1, 1, 0}, Case{{12, 13}, 2, 1, 0}, Case{{12, 13, 17}, 3, 1, 0},
                       Case{{6, 18}, 2, 2, 0}, Case{{2}, 0, 0, 0}}) {
    Mesh q;
    const auto r = fill_grid(c.cells, q);
    std::cout << "  grid without " << c.cells.size() << " cell(s): " << r.filled_holes << " hole(s) closed with "
              << r.added_quads << " quad(s), " << r.open_holes << " open" << std::endl;
    VERIFY(r.added_quads == c.quads && r.filled_holes == c.filled && r.open_holes == c.open);
    VERIFY(CGAL::is_valid_polygon_mesh(q) && CGAL::is_quad_mesh(q));
    VERIFY(int(q.number_of_faces()) == 25 - int(c.cells.size()) + c.quads); // num_faces() counts removed faces
    VERIFY(count_border_cycles(q) == 1);
    // the new quads are oriented as the old ones: all normals +z
    for(auto f : faces(q)) {
      std::vector<Eigen::Vector3d> p;
      for(auto v : CGAL::vertices_around_face(halfedge(f, q), q)) p.push_back(E(q.point(v)));
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for(std::size_t i = 0; i < p.size(); ++i) n += p[i].cross(p[(i + 1) % p.size()]);
      VERIFY(n.z() > 0.);
    }
  }
  // a hole whose only quad has a reflex corner (one of its vertices pushed inside it) is
  // closed all the same, and counted: a closed mesh with a bad quad, not a hole
  {
    Mesh q = grid_mesh(5, 5);
    std::vector<Mesh::Face_index> f(faces(q).begin(), faces(q).end());
    CGAL::Euler::remove_face(halfedge(f[12], q), q);
    int moved = 0;
    for(auto v : vertices(q))
      if(std::abs(q.point(v).x() - 0.4) < 1e-12 && std::abs(q.point(v).y() - 0.4) < 1e-12) {
        q.point(v) = K::Point_3(0.55, 0.55, 0.);
        ++moved;
      }
    VERIFY(moved == 1);
    auto on_boundary = [&](Mesh::Vertex_index v) {
      const K::Point_3& p = q.point(v);
      return p.x() == 0. || p.x() == 1. || p.y() == 0. || p.y() == 1.;
    };
    const auto r = CCF::internal::fill_quad_mesh_holes(q, on_boundary);
    std::cout << "  a dart-shaped hole: " << r.filled_holes << " closed (" << r.inverted_fills
              << " with an inverted corner), " << r.open_holes << " open" << std::endl;
    VERIFY(r.filled_holes == 1 && r.inverted_fills == 1 && r.open_holes == 0 && r.added_quads == 1);
    VERIFY(count_border_cycles(q) == 1 && CGAL::is_valid_polygon_mesh(q));
  }
  // a hole of odd length stays open: cut a triangle-shaped notch by splitting a boundary
  // edge of a one-cell hole (5 vertices around it)
  {
    Mesh q = grid_mesh(5, 5);
    std::vector<Mesh::Face_index> f(faces(q).begin(), faces(q).end());
    CGAL::Euler::remove_face(halfedge(f[12], q), q);
    Mesh::Halfedge_index h = halfedge(f[7], q);
    while(!CGAL::is_border(opposite(h, q), q)) h = next(h, q);
    const K::Point_3 mid = CGAL::midpoint(q.point(source(h, q)), q.point(target(h, q)));
    const Mesh::Halfedge_index hn = CGAL::Euler::split_edge(h, q); // a pentagon next to a hole of 5 vertices
    q.point(target(hn, q)) = mid;
    auto on_boundary = [&](Mesh::Vertex_index v) {
      const K::Point_3& p = q.point(v);
      return p.x() == 0. || p.x() == 1. || p.y() == 0. || p.y() == 1.;
    };
    const auto r = CCF::internal::fill_quad_mesh_holes(q, on_boundary);
    std::cout << "  a hole of 5 vertices: " << r.filled_holes << " closed, " << r.open_holes << " open" << std::endl;
    VERIFY(r.open_holes == 1 && r.filled_holes == 0 && r.added_quads == 0);
    VERIFY(count_border_cycles(q) == 2);
  }
  return 0;
}

static int case_untangle()
{
  namespace CI = CGAL::Consistent_cross_fields::internal;
  const int n = 12;
  const double h = 1. / n;
  const int nv = (n + 1) * (n + 1);
  std::vector<std::array<double, 2> > p(nv);
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j) p[i * (n + 1) + j] = {j * h, i * h};
  std::vector<std::array<int, 3> > faces;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, d = c + 1;
      faces.push_back({a, b, d});
      faces.push_back({a, d, c});
    }
  std::vector<CI::Untangling_face> uf;
  for(const auto& f : faces) {
    CI::Untangling_face u;
    u.wedge = {f[0], f[1], f[2]};
    const std::array<std::array<double, 2>, 3> q = {p[f[0]], p[f[1]], p[f[2]]};
    const double a2 = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    for(int i = 0; i < 3; ++i) {
      const auto& P = q[(i + 1) % 3];
      const auto& R = q[(i + 2) % 3];
      u.gradient[i] = {-(R[1] - P[1]) / a2, (R[0] - P[0]) / a2};
    }
    u.area = 0.5 * a2;
    uf.push_back(u);
  }
  Eigen::SparseMatrix<double> N(2 * nv, 2 * nv);
  N.setIdentity();
  const Eigen::VectorXd d = Eigen::VectorXd::Zero(2 * nv);
  auto folds = [&](const Eigen::VectorXd& y) {
    int c = 0;
    for(const auto& f : faces) {
      const double a2 = (y(2 * f[1]) - y(2 * f[0])) * (y(2 * f[2] + 1) - y(2 * f[0] + 1)) -
                        (y(2 * f[1] + 1) - y(2 * f[0] + 1)) * (y(2 * f[2]) - y(2 * f[0]));
      c += !(a2 > 0.);
    }
    return c;
  };
  for(unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0., 0.6 * seed);
    Eigen::VectorXd y(2 * nv);
    std::vector<int> moving;
    for(int v = 0; v < nv; ++v) {
      y(2 * v) = p[v][0] / h;
      y(2 * v + 1) = p[v][1] / h;
      const int i = v / (n + 1), j = v % (n + 1);
      if(i > 0 && i < n && j > 0 && j < n) {
        moving.push_back(2 * v);
        moving.push_back(2 * v + 1);
        y(2 * v) += g(rng);
        y(2 * v + 1) += g(rng);
      }
    }
    const Eigen::VectorXd before = y;
    const int folded = folds(y);
    std::cout << "seed " << seed << ": " << folded << " folded triangles";
    VERIFY(folded > 10);
    const CI::Parametrization_untangler untangler(N, d, y, moving, uf, h);
    const int left = untangler.untangle(y);
    std::cout << " -> " << folds(y) << " after the untangling" << std::endl;
    VERIFY(left == 0 && folds(y) == 0);
    bool held = true;
    for(int v = 0; v < nv; ++v) {
      const int i = v / (n + 1), j = v % (n + 1);
      if(!(i > 0 && i < n && j > 0 && j < n)) held = held && y(2 * v) == before(2 * v) && y(2 * v + 1) == before(2 * v + 1);
    }
    VERIFY(held); // the unknowns that do not move are held exactly
  }
  Eigen::VectorXd y(2 * nv);
  std::vector<int> all;
  for(int v = 0; v < nv; ++v) {
    y(2 * v) = p[v][0] / h;
    y(2 * v + 1) = p[v][1] / h;
    all.push_back(2 * v);
    all.push_back(2 * v + 1);
  }
  const Eigen::VectorXd identity = y;
  CI::Parametrization_untangler(N, d, y, all, uf, h).untangle(y);
  VERIFY(y == identity); // a map without folds is left as it is
  return failures;
}

// ------------------------------------------------------------------------------------------
// the relaxation of the quad vertices (internal/Quad_mesh_relaxation.h) and the removal of
// doublets (internal/Quad_doublets.h)

// a Surface_mesh triangle mesh as the arrays the relaxation projects onto
static CCF::Triangle_mesh_arrays arrays_of(const Mesh& tm)
{
  CCF::Triangle_mesh_arrays m;
  for(auto v : vertices(tm)) m.points.emplace_back(tm.point(v).x(), tm.point(v).y(), tm.point(v).z());
  for(auto f : faces(tm)) {
    std::array<int, 3> t;
    int i = 0;
    for(auto v : vertices_around_face(halfedge(f, tm), tm)) t[i++] = int(v);
    m.faces.push_back(t);
  }
  CCF::internal::finish_triangle_mesh_arrays(m);
  return m;
}

static std::vector<std::vector<int> > face_lists(const Mesh& q)
{
  std::vector<std::vector<int> > out;
  for(auto f : faces(q)) {
    out.emplace_back();
    for(auto v : vertices_around_face(halfedge(f, q), q)) out.back().push_back(int(v));
  }
  return out;
}

// an n x n grid of quads of the unit square, its interior vertices moved in the plane by
// uniform random amounts in [-amplitude, amplitude] in x and y
static Mesh shaken_grid(int n, double amplitude, unsigned seed)
{
  Mesh q = grid_mesh(n, n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  for(auto v : vertices(q))
    if(!is_border(v, q)) q.point(v) = K::Point_3(q.point(v).x() + d(rng), q.point(v).y() + d(rng), 0.);
  return q;
}

static int case_relax()
{
  const int n = 8;
  Grid_options tri;
  tri.triangles = true;
  const Mesh input = grid_mesh(3 * n, 3 * n, tri);
  const CCF::Triangle_mesh_arrays m = arrays_of(input);
  const double h = 1. / n;
  for(unsigned seed = 1; seed <= 5; ++seed) {
    // interior vertices moved at random by up to 0.45 h: sheared and inverted corners
    Mesh q = shaken_grid(n, 0.45 * h, seed);
    const Mesh start = q;
    const auto faces_before = face_lists(q);
    const CCF::Quad_mesh_quality before = CCF::quad_mesh_quality(q, input);
    std::vector<char> moved;
    const CCF::Quad_relaxation_report r = CCF::internal::relax_quad_mesh(q, m, std::vector<char>(), 50, &moved);
    const CCF::Quad_mesh_quality after = CCF::quad_mesh_quality(q, input);
    std::cout << "seed " << seed << ": inverted corners " << before.inverted_corners << " -> " << after.inverted_corners
              << ", worst corner " << before.min_scaled_jacobian << " -> " << after.min_scaled_jacobian << " (report "
              << r.min_scaled_jacobian_before << " -> " << r.min_scaled_jacobian_after << "), " << r.sweeps
              << " sweeps, " << r.moved_vertices << " vertices moved" << std::endl;
    VERIFY(before.inverted_corners > 0 || before.min_scaled_jacobian < 0.5); // the test means something
    VERIFY(r.inverted_corners_before == before.inverted_corners);
    VERIFY(r.inverted_corners_after == after.inverted_corners);
    VERIFY(after.inverted_corners == 0);
    VERIFY(after.min_scaled_jacobian > 0.8);
    VERIFY(after.min_scaled_jacobian > before.min_scaled_jacobian);
    VERIFY(after.valid()); // on the plane, boundary on the boundary
    VERIFY(face_lists(q) == faces_before); // the connectivity does not change
    for(auto v : vertices(q)) {
      VERIFY(q.point(v).z() == 0.); // on the surface
      if(is_border(v, q)) VERIFY(q.point(v) == start.point(v)); // boundary vertices stay
      if(!is_border(v, q)) VERIFY(moved[std::size_t(v)] == (q.point(v) != start.point(v)));
    }
  }
  {
    // the budget of trial moves: a shaken grid relaxed with 3 trials per vertex stops there
    // (and says so), with the default budget it converges within it
    Mesh q = shaken_grid(n, 0.45 * h, 1), full = q;
    const CCF::Quad_relaxation_report tight =
        CCF::internal::relax_quad_mesh(q, m, std::vector<char>(), 50, nullptr, 1., false, 3);
    const CCF::Quad_relaxation_report loose = CCF::internal::relax_quad_mesh(full, m, std::vector<char>(), 50, nullptr, 1., false);
    long long movable = 0;
    for(auto v : vertices(q)) movable += !is_border(v, q);
    std::cout << "budget: " << tight.trial_moves << " trial moves with 3 per vertex (" << movable << " movable), "
              << loose.trial_moves << " with the default; " << tight.sweeps << " and " << loose.sweeps << " sweeps"
              << std::endl;
    VERIFY(tight.budgets_exhausted == 1 && tight.trial_moves >= 3 * movable && tight.trial_moves <= 3 * movable + 27);
    VERIFY(loose.budgets_exhausted == 0 && loose.trial_moves > tight.trial_moves &&
           loose.trial_moves <= CCF::internal::relaxation_trials_per_vertex * movable);
    VERIFY(loose.inverted_corners_after <= tight.inverted_corners_after);
  }
  {
    // an anchored vertex (an irregular one) moves at most its radius
    Mesh q = grid_mesh(n, n);
    const Mesh::Vertex_index a(std::size_t(3 * (n + 1) + 3));
    q.point(a) = K::Point_3(q.point(a).x() + 0.4 * h, q.point(a).y() + 0.4 * h, 0.);
    const K::Point_3 a0 = q.point(a);
    double shortest = HUGE_VAL;
    for(auto w : vertices_around_target(a, q)) shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(a0, q.point(w))));
    std::vector<char> anchored(num_vertices(q), 0);
    anchored[std::size_t(a)] = 1;
    CCF::internal::relax_quad_mesh(q, m, anchored, 50, nullptr, 0.25);
    const double moved = std::sqrt(CGAL::squared_distance(a0, q.point(a)));
    std::cout << "anchored vertex moved " << moved / shortest << " of its shortest edge (at most 0.25)" << std::endl;
    VERIFY(moved > 0. && moved <= 0.25 * shortest * (1. + 1e-12));
  }
  {
    // an interior vertex pulled onto its neighbour keeps right angles at the collapsed edge
    // (the scaled Jacobian does not see it); the relaxation's corner measure does, and the
    // relaxation pulls the two apart
    Mesh q = grid_mesh(n, n);
    const Mesh::Vertex_index v(std::size_t(3 * (n + 1) + 3)), u(std::size_t(3 * (n + 1) + 4));
    q.point(v) = q.point(u) + 1e-9 * (q.point(v) - q.point(u));
    VERIFY(CCF::quad_mesh_quality(q, input).collapsed_edges == 1);
    CCF::internal::relax_quad_mesh(q, m, std::vector<char>(), 50);
    const CCF::Quad_mesh_quality after = CCF::quad_mesh_quality(q, input);
    const double gap = std::sqrt(CGAL::squared_distance(q.point(v), q.point(u)));
    std::cout << "collapsed edge: " << gap / h << " h after the relaxation" << std::endl;
    VERIFY(after.collapsed_edges == 0 && gap > 0.5 * h && after.inverted_corners == 0);
    const Eigen::Vector3d up(0., 0., 1.), o(0., 0., 0.), a(1., 0., 0.), b(0., 1., 0.);
    // the measure: 1 on a square corner, the scaled Jacobian at an edge ratio of 1:2, w q
    // below about 1:(2 w), and 0 as an edge collapses
    auto measure = [&](double ratio, double w) {
      const Eigen::Vector3d c = ratio * b;
      return CCF::internal::relaxation_corner_measure(CCF::internal::scaled_jacobian(o, a, c, up),
                                                      CCF::internal::conformal_corner_quality(o, a, c, up), w);
    };
    for(double w : {CCF::internal::untangling_edge_weight, CCF::internal::relaxation_edge_weight}) {
      VERIFY(near(measure(1., w), 1.) && near(measure(0.5, w), 1.));
      VERIFY(near(measure(0.02, w), w * 0.04 / (1. + 0.02 * 0.02)));
      VERIFY(measure(1e-9, w) < 1e-7);
    }
    VERIFY(near(measure(0.1, 3.), 3. * 0.2 / 1.01) && near(measure(0.1, 8.), 1.));
  }
  {
    // a regular grid is left as it is
    Mesh q = grid_mesh(n, n);
    const Mesh start = q;
    const CCF::Quad_relaxation_report r = CCF::internal::relax_quad_mesh(q, m, std::vector<char>(), 50);
    double largest = 0.;
    for(auto v : vertices(q)) largest = std::max(largest, std::sqrt(CGAL::squared_distance(q.point(v), start.point(v))));
    std::cout << "regular grid: " << r.moved_vertices << " vertices moved, by at most " << largest / h << " h" << std::endl;
    VERIFY(largest < 1e-9 * h);
  }
  {
    // the surface of a cube: the vertices stay on it, the corners (valence 3, anchored) where
    // they are within an edge, nothing gets worse
    Mesh q = cube_mesh(4, false);
    const Mesh input_cube = cube_mesh(12, true);
    const CCF::Triangle_mesh_arrays mc = arrays_of(input_cube);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> d(-0.08, 0.08);
    std::vector<char> anchored(num_vertices(q), 0);
    for(auto v : vertices(q)) {
      anchored[std::size_t(v)] = degree(v, q) != 4;
      if(degree(v, q) != 4) continue;
      // moved within the side it lies on (the coordinate at 0 or 1 stays)
      const K::Point_3 p = q.point(v);
      double c[3] = {p.x(), p.y(), p.z()};
      bool on_edge = 0;
      int fixed_axes = 0;
      for(double& x : c) fixed_axes += (x == 0. || x == 1.);
      on_edge = fixed_axes > 1;
      if(!on_edge)
        for(double& x : c)
          if(x != 0. && x != 1.) x += d(rng);
      q.point(v) = K::Point_3(c[0], c[1], c[2]);
    }
    const CCF::Quad_mesh_quality before = CCF::quad_mesh_quality(q, input_cube);
    CCF::internal::relax_quad_mesh(q, mc, anchored, 30);
    const CCF::Quad_mesh_quality after = CCF::quad_mesh_quality(q, input_cube);
    std::cout << "cube: worst corner " << before.min_scaled_jacobian << " -> " << after.min_scaled_jacobian
              << ", off the surface " << after.vertex_distance.relative_max << std::endl;
    VERIFY(after.vertex_distance.relative_max <= 1e-9);
    VERIFY(after.min_scaled_jacobian >= before.min_scaled_jacobian);
    VERIFY(after.inverted_corners == 0);
    VERIFY(after.topology_matches);
  }
  return failures;
}

// The normal under a point (internal/Normal_under_point.h), as the quality measure and the
// relaxation judge a corner: the face's normal, and above a ridge, where the closest point
// is on an edge, the mean of both sides whatever the order of the faces.
static int case_normal_under_point()
{
  // a roof: two slopes of 45 degrees meeting at the ridge y = 0, z = 1
  std::vector<std::array<Eigen::Vector3d, 3> > roof = {
      {{Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(1, 0, 1)}},
      {{Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 0, 1)}},
      {{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(1, 1, 0)}},
      {{Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0)}}};
  const Eigen::Vector3d up(0, 0, 1), south = Eigen::Vector3d(0, -1, 1).normalized();
  for(int order = 0; order < 2; ++order) {
    if(order == 1) std::reverse(roof.begin(), roof.end());
    const CCF::internal::Surface_projector surface(roof);
    const auto ridge = surface.project(Eigen::Vector3d(0.5, 0., 1.5));
    const auto slope = surface.project(Eigen::Vector3d(0.5, -0.5, 0.7));
    const auto ridge_vertex = surface.project(Eigen::Vector3d(0., 0., 1.5)); // on the ridge's end
    std::cout << "order " << order << ": above the ridge " << ridge.second.transpose() << ", above the slope "
              << slope.second.transpose() << std::endl;
    VERIFY((ridge.first - Eigen::Vector3d(0.5, 0., 1.)).norm() < 1e-12);
    VERIFY((ridge.second - up).norm() < 1e-12);
    VERIFY((ridge_vertex.second - up).norm() < 1e-12); // three faces, both sides
    VERIFY((slope.second - south).norm() < 1e-12);
  }
  {
    // a part of a projector: the same closest points, normals and (whole-mesh) face indices
    // for points whose closest point lies well inside its box; faster on large meshes
    Grid_options tri;
    tri.triangles = true;
    const CCF::Triangle_mesh_arrays grid = arrays_of(grid_mesh(20, 20, tri));
    const CCF::internal::Surface_projector whole(grid);
    const CCF::internal::Surface_projector part(whole, CGAL::Bbox_3(0.2, 0.2, -1., 0.6, 0.5, 1.));
    VERIFY(!part.empty());
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.3, 0.4), z(-0.05, 0.05);
    for(int i = 0; i < 100; ++i) {
      const Eigen::Vector3d p(u(rng), u(rng), z(rng));
      std::size_t fw = 0, fp = 0, fh = 0;
      const auto a = whole.project(p, &fw), b = part.project(p, &fp);
      const auto c = part.project(p, a.first, fw, &fh); // a hint by whole-mesh index
      VERIFY((a.first - b.first).norm() < 1e-15 && (a.second - b.second).norm() < 1e-15);
      VERIFY((a.first - c.first).norm() < 1e-15);
      VERIFY(grid.faces[fp] == grid.faces[fw] || (a.first - b.first).norm() == 0.);
      VERIFY(fh < grid.faces.size());
    }
    const CCF::internal::Surface_projector none(whole, CGAL::Bbox_3(5., 5., 5., 6., 6., 6.));
    VERIFY(none.empty());
  }
  // the quality measure agrees: a corner astride the ridge is judged against the mean normal
  Mesh tm;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, -1, 0), Eigen::Vector3d(1, 0, 1),
                       Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0, 1, 0)})
    v.push_back(tm.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  tm.add_face(v[0], v[1], v[2]);
  tm.add_face(v[0], v[2], v[3]);
  tm.add_face(v[3], v[2], v[4]);
  tm.add_face(v[3], v[4], v[5]);
  const CCF::internal::Quality_input_surface<Mesh> quality(tm);
  VERIFY((quality.normal_near(Eigen::Vector3d(0.5, 0., 1.5)) - up).norm() < 1e-12);
  VERIFY((quality.normal_near(Eigen::Vector3d(0.5, -0.5, 0.7)) - south).norm() < 1e-12);
  return failures;
}

// The untangling of the corners the relaxation leaves poor (internal/Quad_corner_untangling.h):
// grids of the plane shaken by up to 2.5 edges, folded over themselves, which the relaxation
// alone leaves with inverted corners. With the untangling, every one has fewer inverted
// corners, most none at all; the vertices stay on the plane, the boundary where it was and
// the connectivity as it was; on its own, a region it changes is better than before.
static int case_corner_untangling()
{
  const int n = 10;
  Grid_options tri;
  tri.triangles = true;
  const Mesh input = grid_mesh(3 * n, 3 * n, tri);
  const CCF::Triangle_mesh_arrays m = arrays_of(input);
  const double h = 1. / n;
  int fully_untangled = 0;
  for(unsigned seed = 1; seed <= 6; ++seed) {
    const Mesh q = shaken_grid(n, 2.5 * h, seed);
    const auto faces_before = face_lists(q);
    Mesh plain = q, untangled = q;
    CCF::internal::relax_quad_mesh(plain, m, std::vector<char>(), 30, nullptr, 1., false);
    const CCF::Quad_relaxation_report r = CCF::internal::relax_quad_mesh(untangled, m, std::vector<char>(), 30);
    const CCF::Quad_mesh_quality a = CCF::quad_mesh_quality(plain, input), b = CCF::quad_mesh_quality(untangled, input);
    auto below = [](const Mesh& mesh) {
      int count = 0;
      for(auto f : faces(mesh)) {
        std::vector<Eigen::Vector3d> c;
        for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
          c.emplace_back(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z());
        for(int k = 0; k < 4; ++k)
          count += CCF::internal::scaled_jacobian(c[k], c[(k + 1) % 4], c[(k + 3) % 4], Eigen::Vector3d(0, 0, 1)) < 0.5;
      }
      return count;
    };
    const int below_a = below(plain), below_b = below(untangled);
    std::cout << "seed " << seed << ": relaxation alone " << a.inverted_corners << " inverted, " << below_a
              << " below 0.5; with the untangling " << b.inverted_corners << " inverted, " << below_b << " below 0.5 ("
              << r.untangled_regions_kept << " of " << r.untangled_regions << " regions kept)" << std::endl;
    VERIFY(a.inverted_corners > 0); // the relaxation alone cannot untangle it
    VERIFY(b.inverted_corners < a.inverted_corners && below_b < below_a);
    fully_untangled += b.inverted_corners == 0;
    VERIFY(r.untangled_regions_kept <= r.untangled_regions);
    VERIFY(face_lists(untangled) == faces_before);
    for(auto v : vertices(untangled)) {
      VERIFY(untangled.point(v).z() == 0.);
      if(is_border(v, untangled)) VERIFY(untangled.point(v) == q.point(v));
    }
  }
  VERIFY(fully_untangled >= 4);
  {
    // alone, on one shaken grid: the regions it keeps are better, the others unchanged
    const Mesh q = shaken_grid(n, 0.85 * h, 11);
    CCF::internal::Relaxed_quads rq =
        CCF::internal::relaxed_quads_from_mesh(q, CGAL::get_initialized_vertex_index_map(q), std::vector<char>(), 1.);
    const CCF::internal::Surface_projector surface(m);
    CCF::internal::attach_to_surface(rq, surface);
    const std::vector<CCF::internal::Tangled_region> regions = CCF::internal::tangled_regions(rq, 0.5, 2);
    std::vector<CCF::internal::Corner_tally> before;
    for(const auto& region : regions) before.push_back(CCF::internal::tally_corners(rq, region.quads, 0.5));
    const std::vector<Eigen::Vector3d> x0 = rq.x;
    std::vector<char> moved(rq.x.size(), 0);
    const CCF::internal::Corner_untangling_result u = CCF::internal::untangle_quad_corners(rq, surface, moved);
    std::cout << "alone: " << regions.size() << " regions, " << u.kept << " kept" << std::endl;
    VERIFY(!regions.empty() && u.regions > 0 && u.kept > 0);
    for(std::size_t i = 0; i < regions.size(); ++i) {
      bool changed = false;
      for(int v : regions[i].vertices) changed = changed || rq.x[v] != x0[v];
      const CCF::internal::Corner_tally after = CCF::internal::tally_corners(rq, regions[i].quads, 0.5);
      VERIFY(!changed || after.better_than(before[i]));
      for(int v : regions[i].vertices) VERIFY(bool(moved[v]) == (rq.x[v] != x0[v]));
    }
  }
  return failures;
}

// A quad that shares no edge with another is a fragment: dropped with its vertices, the
// others renumbered in order; a vertex no quad used stays; a mesh of one quad is kept.
static int case_fragments()
{
  struct V { int tag; };
  std::vector<V> v;
  for(int i = 0; i < 11; ++i) v.push_back({100 + i});
  // a strip of two quads (0..5), an isolated quad (6..9), vertex 10 unused
  const std::vector<std::array<int, 4> > q = {{0, 1, 4, 3}, {1, 2, 5, 4}, {6, 7, 8, 9}};
  const auto kept = CCF::internal::drop_isolated_quads(v, q);
  VERIFY(kept.second.size() == 2 && kept.first.size() == 7);
  VERIFY(kept.first.size() == 7 && kept.first[6].tag == 110);
  for(std::size_t k = 0; k < kept.second.size() && k < 2; ++k)
    for(int i = 0; i < 4; ++i) VERIFY(kept.first[kept.second[k][i]].tag == v[q[k][i]].tag);
  // two quads sharing only a vertex are both fragments
  const auto corner = CCF::internal::drop_isolated_quads(v, {{0, 1, 2, 3}, {2, 4, 5, 6}});
  VERIFY(corner.second.empty());
  const auto one = CCF::internal::drop_isolated_quads(v, {{0, 1, 2, 3}});
  VERIFY(one.second.size() == 1 && one.first.size() == v.size());
  std::cout << "  fragments: " << q.size() - kept.second.size() << " isolated quad dropped, " << kept.first.size()
            << " vertices kept" << std::endl;
  return 0;
}

static int case_doublets()
{
  const int n = 4;
  Mesh q = grid_mesh(n, n);
  // split the quad (b, c, a, d) at (1, 1) by a vertex x joined to its opposite corners a and b
  const auto id = [&](int i, int j) { return Mesh::Vertex_index(std::size_t(j * (n + 1) + i)); };
  const Mesh::Vertex_index b = id(1, 1), c = id(2, 1), a = id(2, 2), d = id(1, 2);
  Mesh::Face_index f0;
  for(auto f : faces(q)) {
    std::vector<Mesh::Vertex_index> fv;
    for(auto v : vertices_around_face(halfedge(f, q), q)) fv.push_back(v);
    if(std::find(fv.begin(), fv.end(), b) != fv.end() && std::find(fv.begin(), fv.end(), a) != fv.end()) f0 = f;
  }
  CGAL::Euler::remove_face(halfedge(f0, q), q);
  q.collect_garbage();
  const Mesh::Vertex_index x = q.add_vertex(K::Point_3(1.5 / n, 1.5 / n, 0.));
  VERIFY(q.add_face(x, b, c, a) != Mesh::null_face());
  VERIFY(q.add_face(x, a, d, b) != Mesh::null_face());
  VERIFY(degree(x, q) == 2 && degree(a, q) == 5 && degree(b, q) == 5);
  std::vector<int> source(num_vertices(q), -1);
  source[std::size_t(x)] = 3;
  std::vector<char> singular(10, 0);
  singular[3] = 1;
  const int removed = CCF::internal::remove_quad_mesh_doublets(q, source, singular);
  VERIFY(removed == 1);
  VERIFY(num_faces(q) == std::size_t(n * n) && num_vertices(q) == std::size_t((n + 1) * (n + 1)));
  VERIFY(source.size() == num_vertices(q));
  for(auto v : vertices(q)) {
    // the grid again: every interior vertex of valence 4, the corners of valence 2 kept
    VERIFY(degree(v, q) == (is_border(v, q) ? (degree(v, q) == 2 ? 2u : 3u) : 4u));
    const bool carries = source[std::size_t(v)] == 3;
    VERIFY(carries == (v == a || v == b)); // the two vertices of the split singularity
  }
  VERIFY(CGAL::is_valid_polygon_mesh(q) && CGAL::is_quad_mesh(q));
  // a grid has no doublet: its corners are on the boundary
  {
    Mesh g = grid_mesh(n, n);
    std::vector<int> src(num_vertices(g), -1);
    VERIFY(CCF::internal::remove_quad_mesh_doublets(g, src, singular) == 0); // corners are not doublets
    VERIFY(num_faces(g) == std::size_t(n * n));
  }
  return failures;
}

// ------------------------------------------------------------------------------------------
// the stages of integer_grid_parametrization() alone (internal/Integer_grid_system.h and
// internal/Integer_grid_stages.h), on a flat square (boundary iso-lines, no seam) and on the
// surface of a cube (8 singular corners, seams with rotations)

namespace CI = CGAL::Consistent_cross_fields::internal;

#ifdef CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD
typedef Eigen::CholmodSupernodalLLT<CCF::Sparse_matrix> Igp_solver;
#else
typedef Eigen::SimplicialLDLT<CCF::Sparse_matrix> Igp_solver;
#endif
typedef Eigen::SimplicialLDLT<CCF::Sparse_matrix> Igp_chunked_solver; // never the CHOLMOD Schur path

// one mesh with its cut, unknowns and constraints (filled in place: the energy refers to cm)
struct Igp_problem
{
  CI::Triangle_mesh_arrays m;
  CCF::Face_frames frames;
  CI::Cut_mesh cm;
  CI::Grid_unknowns u;
  CI::Grid_constraints c;
  double h = 1.;
};

// crosses: per face, a world direction of the cross
static void igp_setup(Igp_problem& P, const std::function<Eigen::Vector3d(int)>& direction, double h)
{
  P.frames = CCF::Face_frames(P.m);
  std::vector<CCF::Complex> crosses(P.m.number_of_faces());
  for(int f = 0; f < P.m.number_of_faces(); ++f) crosses[f] = P.frames.to_complex(f, direction(f));
  P.cm = CI::cut_mesh(P.m, P.frames, CCF::power_connection(P.m, P.frames), crosses);
  P.u = CI::grid_unknowns(P.m, P.cm);
  P.c = CI::eliminate_grid_constraints(P.m, P.frames, P.cm, P.u);
  P.h = h;
}

// the unit square as a k x k grid of triangles, the field at angle theta to the x axis, the
// square about 5.3 edge lengths wide
static void igp_square(Igp_problem& P, int k, double theta)
{
  for(int j = 0; j <= k; ++j)
    for(int i = 0; i <= k; ++i) P.m.points.emplace_back(double(i) / k, double(j) / k, 0.);
  for(int j = 0; j < k; ++j)
    for(int i = 0; i < k; ++i) {
      const int a = j * (k + 1) + i, b = a + 1, c = a + k + 1, d = c + 1;
      P.m.faces.push_back({a, b, d});
      P.m.faces.push_back({a, d, c});
    }
  CI::finish_triangle_mesh_arrays(P.m);
  igp_setup(P, [&](int) { return Eigen::Vector3d(std::cos(theta), std::sin(theta), 0.); }, 1. / 5.3);
}

// the surface of the cube, k x k squares per side, the field along the axes, a side about
// 3.4 edge lengths
static void igp_cube(Igp_problem& P, int k)
{
  P.m = arrays_of(cube_mesh(k, true));
  const double side = 1. / std::sqrt(6.); // on the unit-area mesh
  CCF::Face_frames frames(P.m);
  igp_setup(P,
            [&](int f) {
              const Eigen::Vector3d n = frames.normal(f);
              for(int a = 0; a < 3; ++a)
                if(std::abs(n(a)) < 0.5) return Eigen::Vector3d(Eigen::Vector3d::Unit(a));
              return Eigen::Vector3d(1., 0., 0.);
            },
            side / 3.4);
}

// free unknowns: random integers where they are integer, random multiples of 2^-8 elsewhere,
// so that every x = N y + d below is computed exactly
static Eigen::VectorXd igp_random_unknowns(const CI::Grid_constraints& c, std::mt19937& rng)
{
  std::uniform_int_distribution<int> I(-20, 20), R(-20 * 256, 20 * 256);
  Eigen::VectorXd y(c.number_of_free_unknowns());
  for(int j = 0; j < y.size(); ++j) y(j) = c.is_integer[j] ? double(I(rng)) : std::ldexp(double(R(rng)), -8);
  return y;
}

// checks the seam, boundary and pin constraints on x exactly; returns the seam constraints
// checked and counts those with a rotation
static int igp_check_constraints(const Igp_problem& P, const Eigen::VectorXd& x, int& rotated)
{
  const CI::Triangle_mesh_arrays& m = P.m;
  const int nf = m.number_of_faces();
  int seams = 0;
  for(int j = 0; j < P.u.number_of_variables; ++j)
    if(P.u.is_integer[j]) VERIFY(x(j) == std::nearbyint(x(j)));
  for(int f = 0; f < nf; ++f)
    for(int i = 0; i < 3; ++i) {
      const int g = m.neighbor[f][i], t = P.u.edge_variable[f][i];
      if(g >= 0 && P.cm.cut[f][i] && (f < g || (f == g && i < m.neighbor_edge[f][i]))) VERIFY(t >= 0);
      if(t < 0) continue;
      if(g < 0) {
        // the boundary: one coordinate of both ends on the integer line t
        const int a = CI::boundary_constant_coordinate(m, P.frames, P.cm, f, i);
        for(int corner : {3 * f + i, 3 * f + (i + 1) % 3}) VERIFY(x(2 * P.cm.wedge[corner] + a) == x(t));
        continue;
      }
      const int j = m.neighbor_edge[f][i];
      const auto R = CI::rotation_matrix(-P.cm.matching[f][i]);
      rotated += P.cm.matching[f][i] % 4 != 0;
      for(const auto& [cf, cg] : {std::make_pair(3 * f + i, 3 * g + (j + 1) % 3),
                                  std::make_pair(3 * f + (i + 1) % 3, 3 * g + j)}) {
        const int wf = P.cm.wedge[cf], wg = P.cm.wedge[cg];
        VERIFY(P.u.wedge_vertex[wf] == P.u.wedge_vertex[wg]);
        for(int a = 0; a < 2; ++a)
          VERIFY(x(2 * wg + a) == R[a][0] * x(2 * wf) + R[a][1] * x(2 * wf + 1) + x(t + a));
        ++seams;
      }
    }
  return seams;
}

static int case_igp_constraints()
{
  std::mt19937 rng(7);
  for(int mesh = 0; mesh < 2; ++mesh) {
    Igp_problem P;
    if(mesh == 0) igp_square(P, 8, 0.2);
    else igp_cube(P, 3);
    const int nf = P.m.number_of_faces();
    // the layout: wedges, then translations and lines, integer where they should be
    VERIFY(P.u.number_of_wedges == P.cm.number_of_wedges);
    for(int x = 0; x < 3 * nf; ++x) VERIFY(P.u.wedge_vertex[P.cm.wedge[x]] == P.m.faces[x / 3][x % 3]);
    int lines = 0, translations = 0, singular_wedges = 0;
    for(int f = 0; f < nf; ++f)
      for(int i = 0; i < 3; ++i)
        if(P.u.edge_variable[f][i] >= 0) (P.m.neighbor[f][i] < 0 ? lines : translations) += 1;
    for(int w = 0; w < P.u.number_of_wedges; ++w) {
      const bool singular = P.cm.index[P.u.wedge_vertex[w]] != 0;
      singular_wedges += singular;
      VERIFY(bool(P.u.is_integer[2 * w]) == singular && bool(P.u.is_integer[2 * w + 1]) == singular);
    }
    VERIFY(P.u.number_of_variables == 2 * P.u.number_of_wedges + lines + 2 * translations);
    for(int j = 2 * P.u.number_of_wedges; j < P.u.number_of_variables; ++j) VERIFY(P.u.is_integer[j]);
    VERIFY(P.c.inconsistent_constraints == 0 && P.c.non_unimodular_constraints == 0);
    VERIFY(P.c.number_of_free_unknowns() < P.u.number_of_variables);
    // the constraints hold exactly for any values of the free unknowns
    const Eigen::VectorXd y1 = igp_random_unknowns(P.c, rng), y2 = igp_random_unknowns(P.c, rng);
    const Eigen::VectorXd x1 = P.c.parameters(y1), x2 = P.c.parameters(y2);
    int rotated = 0;
    const int seams = igp_check_constraints(P, x1, rotated);
    igp_check_constraints(P, x2, rotated);
    // one pinned wedge per component (one here): at the origin whatever y is, singular on
    // the cube, on the boundary of the square
    int pinned = 0;
    for(int w = 0; w < P.u.number_of_wedges; ++w)
      if(x1(2 * w) == 0. && x1(2 * w + 1) == 0. && x2(2 * w) == 0. && x2(2 * w + 1) == 0.) {
        ++pinned;
        const int v = P.u.wedge_vertex[w];
        VERIFY(mesh == 0 ? bool(P.m.vertex_on_boundary[v]) : P.cm.index[v] != 0);
      }
    VERIFY(pinned == 1);
    std::cout << (mesh == 0 ? "square" : "cube") << ": " << P.u.number_of_wedges << " wedges, " << lines
              << " boundary lines, " << translations << " cut edges (" << seams << " seam constraints, "
              << rotated / 2 << " with a rotation), " << singular_wedges << " singular wedges, "
              << P.c.number_of_free_unknowns() << " free unknowns" << std::endl;
    if(mesh == 0) {
      VERIFY(lines == 4 * 8 && translations == 0 && singular_wedges == 0);
    } else {
      int singular = 0, total = 0;
      for(int i : P.cm.index) {
        singular += i != 0;
        total += i;
      }
      VERIFY(singular == 8 && total == 8); // the 8 corners, +1/4 each
      VERIFY(seams > 0 && rotated > 0 && lines == 0);
    }
  }
  return failures;
}

// the unknowns of y other than `integers`, solved directly with those held
static Eigen::VectorXd igp_minimizer_with_integers_fixed(const CCF::Sparse_matrix& K, const Eigen::VectorXd& rhs,
                                                         const std::vector<char>& is_integer, const Eigen::VectorXd& y)
{
  const int n = int(K.cols());
  std::vector<int> index(n, -1), free;
  for(int j = 0; j < n; ++j)
    if(!is_integer[j]) {
      index[j] = int(free.size());
      free.push_back(j);
    }
  std::vector<Eigen::Triplet<double> > t;
  Eigen::VectorXd b(free.size());
  for(std::size_t a = 0; a < free.size(); ++a) b(a) = rhs(free[a]);
  for(int j = 0; j < n; ++j)
    for(CCF::Sparse_matrix::InnerIterator it(K, j); it; ++it) {
      if(index[it.row()] < 0) continue;
      if(index[j] >= 0) t.emplace_back(index[it.row()], index[j], it.value());
      else b(index[it.row()]) -= it.value() * y(j);
    }
  CCF::Sparse_matrix Kc(free.size(), free.size());
  Kc.setFromTriplets(t.begin(), t.end());
  Eigen::SimplicialLDLT<CCF::Sparse_matrix> solver(Kc);
  const Eigen::VectorXd yc = solver.solve(b);
  Eigen::VectorXd out = y;
  for(std::size_t a = 0; a < free.size(); ++a) out(free[a]) = yc(a);
  return out;
}

// The greedy rounding fixes one integer unknown at a time and conditions C on it; the
// conditioning leaves residues of the order of 1e-16 at the unknowns fixed before, which the
// rounding overwrites with the values it chose: the integers come out exactly integral.
static bool igp_integral(double v) { return v == std::nearbyint(v); }

// the greedy rounding of K y = rhs through both ways to C: every integer integral, the others
// the minimizer with the integers fixed (to 1e-9), the same integers both ways
static void igp_check_rounding(const CCF::Sparse_matrix& K, const Eigen::VectorXd& rhs,
                               const std::vector<int>& integers, const std::vector<char>& is_integer,
                               const std::string& name)
{
  const int ni = int(integers.size());
  std::vector<Eigen::VectorXd> results;
  for(int path = 0; path < 2; ++path) {
    CI::Greedy_rounding_report report;
    int progress_calls = 0;
    const Eigen::VectorXd y =
        path == 0 ? CI::greedy_rounding<Igp_solver>(K, rhs, integers, report)
                  : CI::greedy_rounding<Igp_chunked_solver>(K, rhs, integers, report, [&](double t) {
                      VERIFY(t > 0. && t <= 0.5);
                      ++progress_calls;
                    });
    VERIFY(y.size() == K.cols() && y.allFinite());
    double off = 0.;
    for(int j : integers) {
      VERIFY(igp_integral(y(j)));
      off = (std::max)(off, std::abs(y(j) - std::nearbyint(y(j))));
    }
    VERIFY(report.steps == (ni > 0 ? 2 : 1));
    VERIFY(report.max_rounding_distance >= 0. && report.max_rounding_distance <= 0.5);
    if(path == 1) VERIFY(progress_calls == (ni + 63) / 64);
    // the continuous unknowns minimize the energy with the integers fixed
    const Eigen::VectorXd direct = igp_minimizer_with_integers_fixed(K, rhs, is_integer, y);
    const double error = (y - direct).cwiseAbs().maxCoeff();
    std::cout << name << ", " << (path == 0 ? "default solver" : "chunked solves") << ": " << ni
              << " integer unknowns, rounded by at most " << report.max_rounding_distance << ", integral to "
              << off << ", " << error << " from the direct minimizer" << std::endl;
    VERIFY(error <= 1e-9);
    results.push_back(y);
  }
  for(int j : integers) VERIFY(std::nearbyint(results[0](j)) == std::nearbyint(results[1](j)));
}

static int case_igp_rounding()
{
  std::mt19937 rng(11);
  for(int mesh = 0; mesh < 2; ++mesh) {
    Igp_problem P;
    if(mesh == 0) igp_square(P, 8, 0.2);
    else igp_cube(P, 6);
    const CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
    // the energy and its quadratic form agree: E(x) = x^T L x - 2 b^T x + const
    {
      CCF::Sparse_matrix L;
      Eigen::VectorXd b;
      energy.assemble(L, b);
      const Eigen::VectorXd x1 = P.c.parameters(igp_random_unknowns(P.c, rng));
      const Eigen::VectorXd x2 = P.c.parameters(igp_random_unknowns(P.c, rng));
      const double q1 = x1.dot(L * x1) - 2. * b.dot(x1), q2 = x2.dot(L * x2) - 2. * b.dot(x2);
      const double e1 = energy.energy(x1), e2 = energy.energy(x2);
      VERIFY(std::abs((e1 - e2) - (q1 - q2)) <= 1e-9 * (std::abs(e1) + std::abs(e2)));
    }
    CCF::Sparse_matrix K;
    Eigen::VectorXd rhs;
    energy.reduced_system(P.c.N, P.c.d, K, rhs);
    // the reduced system, assembled face by face, is N^T L N (+ 1e-12 I) and N^T (b - L d),
    // on all the faces and on a part of them, with the weights of a stiffening
    {
      CI::Grid_energy stiff = energy;
      std::uniform_real_distribution<double> G(0., 3.);
      std::vector<double> growth(P.m.number_of_faces());
      for(double& g : growth) g = G(rng);
      stiff.stiffen(growth);
      std::vector<char> part(P.m.number_of_faces(), 0);
      for(int f = 0; f < P.m.number_of_faces(); f += 3) part[f] = 1;
      for(int k = 0; k < 3; ++k) {
        const CI::Grid_energy& e = k == 0 ? energy : stiff;
        const std::vector<char>* faces = k == 2 ? &part : nullptr;
        CCF::Sparse_matrix L, K2;
        Eigen::VectorXd b, rhs2;
        e.assemble(L, b, faces);
        e.reduced_system(P.c.N, P.c.d, K2, rhs2, faces);
        const CCF::Sparse_matrix Nt = P.c.N.transpose();
        CCF::Sparse_matrix I(K2.rows(), K2.cols());
        I.setIdentity();
        const Eigen::MatrixXd expected = Eigen::MatrixXd(CCF::Sparse_matrix(Nt * L * P.c.N)) + 1e-12 * Eigen::MatrixXd(I);
        const Eigen::VectorXd expected_rhs = Nt * (b - L * P.c.d);
        VERIFY((Eigen::MatrixXd(K2) - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1. + expected.cwiseAbs().maxCoeff()));
        VERIFY((rhs2 - expected_rhs).cwiseAbs().maxCoeff() <= 1e-12 * (1. + expected_rhs.cwiseAbs().maxCoeff()));
      }
    }
    VERIFY(!P.c.integers.empty());
    igp_check_rounding(K, rhs, P.c.integers, P.c.is_integer, mesh == 0 ? "square" : "cube");
  }
  // a system with 150 integer unknowns (C in 3 chunks): a path graph's Laplacian plus a
  // diagonal, every other unknown integer
  {
    const int n = 300;
    std::uniform_real_distribution<double> U(-10., 10.), W(0.5, 2.);
    std::vector<Eigen::Triplet<double> > t;
    for(int j = 0; j < n; ++j) t.emplace_back(j, j, 0.01);
    for(int j = 0; j + 1 < n; ++j) {
      const double w = W(rng);
      t.emplace_back(j, j, w);
      t.emplace_back(j + 1, j + 1, w);
      t.emplace_back(j, j + 1, -w);
      t.emplace_back(j + 1, j, -w);
    }
    CCF::Sparse_matrix K(n, n);
    K.setFromTriplets(t.begin(), t.end());
    Eigen::VectorXd rhs(n);
    for(int j = 0; j < n; ++j) rhs(j) = U(rng);
    std::vector<int> integers;
    std::vector<char> is_integer(n, 0);
    for(int j = 0; j < n; j += 2) {
      integers.push_back(j);
      is_integer[j] = 1;
    }
    igp_check_rounding(K, rhs, integers, is_integer, "path graph");
    // no integer unknown: one solve, the plain minimizer
    CI::Greedy_rounding_report report;
    const Eigen::VectorXd y = CI::greedy_rounding<Igp_chunked_solver>(K, rhs, {}, report);
    VERIFY(report.steps == 1 && report.max_rounding_distance == 0.);
    VERIFY((K * y - rhs).cwiseAbs().maxCoeff() <= 1e-9);
  }
  return failures;
}

static int case_igp_degenerate()
{
  // 11 wedges, one free unknown per variable; wedges 0-5 and 9 integer, 6-8 continuous, the u
  // of wedge 5 also depends on the continuous unknown 12 (the u of wedge 6), and wedge 10 has
  // an integer u and a continuous v
  const int nw = 11;
  CI::Grid_constraints c;
  std::vector<Eigen::Triplet<double> > t;
  for(int j = 0; j < 2 * nw; ++j) t.emplace_back(j, j, 1.);
  t.emplace_back(10, 12, 1.);
  c.N.resize(2 * nw, 2 * nw);
  c.N.setFromTriplets(t.begin(), t.end());
  c.Nr = c.N;
  c.d = Eigen::VectorXd::Zero(2 * nw);
  c.is_integer.assign(2 * nw, 0);
  for(int j : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 18, 19, 20}) {
    c.is_integer[j] = 1;
    c.integers.push_back(j);
  }
  std::vector<UV> at(nw);
  at[0] = {2., 3.};
  at[1] = {2., 3.};        // wedges 0 and 1 on one grid point
  at[2] = {4., 3.};
  at[3] = {4. + 1e-7, 3.}; // within 1e-6 of wedge 2
  at[4] = {4., 3. + 2e-6}; // not within 1e-6 of wedge 2
  at[5] = {2., 3.};        // on wedge 0's point, but not held by the integers alone
  at[6] = {2., 3.};        // on wedge 0's point, continuous
  at[7] = {0.5, 0.5};
  at[8] = {1.5, 0.5};
  at[9] = {7., 3.};        // on the line v = 3 of wedges 0 and 2
  at[10] = {2., 5.};       // on the line u = 2 of wedges 0 and 1, by its u alone
  Eigen::VectorXd x(2 * nw);
  for(int w = 0; w < nw; ++w) {
    x(2 * w) = at[w][0];
    x(2 * w + 1) = at[w][1];
  }
  const std::vector<std::array<int, 3> > faces = {
    {0, 1, 7}, // two pinned corners on one point: degenerate
    {1, 7, 0}, // the same, across the edge from corner 2 to corner 0
    {2, 3, 8}, // 1e-7 apart: degenerate
    {2, 4, 8}, // 2e-6 apart: not
    {0, 5, 7}, // wedge 5 moves with a continuous unknown: not
    {0, 6, 7}, // wedge 6 is continuous: not
    {0, 2, 4}, // three pinned corners on three points, not on one line (2e-6 off): not
    {6, 7, 8},
    {0, 2, 9}, // three pinned corners on the line v = 3: degenerate (flat)
    {9, 0, 2}, // the same, the middle corner first
    {0, 4, 9}, // v = 3, 3 + 2e-6, 3: not
    {0, 10, 7}, // u pinned at 2 for two corners, the third off the line: not
    {0, 9, 10}}; // u = 2, 7, 2: not; v = 3, 3, 5: not
  const std::vector<char> expected = {1, 1, 1, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0};
  std::vector<int> wedge;
  for(const auto& f : faces) wedge.insert(wedge.end(), f.begin(), f.end());
  VERIFY(CI::degenerate_faces(wedge, nw, c, x) == expected);

  // on a cube of one square per side (every vertex a singular corner, so every wedge held by
  // the integers alone) with edge lengths of one to two sides, corners round onto one grid
  // point or one apart at least: the faces with two corners on one point are marked, and
  // their exact parameters coincide
  int marked = 0, unmarked = 0;
  for(double sides : {0.8, 1.3, 2.}) {
    Igp_problem P;
    P.m = arrays_of(cube_mesh(1, true));
    CCF::Face_frames frames(P.m);
    igp_setup(P,
              [&](int f) {
                const Eigen::Vector3d n = frames.normal(f);
                for(int a = 0; a < 3; ++a)
                  if(std::abs(n(a)) < 0.5) return Eigen::Vector3d(Eigen::Vector3d::Unit(a));
                return Eigen::Vector3d(1., 0., 0.);
              },
              sides / std::sqrt(6.));
    VERIFY(P.c.integers.size() == P.c.is_integer.size());
    const CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
    CCF::Sparse_matrix K;
    Eigen::VectorXd rhs;
    energy.reduced_system(P.c.N, P.c.d, K, rhs);
    CI::Greedy_rounding_report report;
    const Eigen::VectorXd y = CI::greedy_rounding<Igp_solver>(K, rhs, P.c.integers, report);
    const Eigen::VectorXd xc = P.c.parameters(y);
    const std::vector<char> degenerate = CI::degenerate_faces(P.cm.wedge, P.u.number_of_wedges, P.c, xc);
    CI::Exact_parametrization_report exact;
    const CCF::Seamless_parametrization p = CI::exact_parametrization(P.m, P.cm, xc, exact);
    int here = 0;
    for(int f = 0; f < P.m.number_of_faces(); ++f) {
      bool coincident = false;
      for(int i = 0; i < 3; ++i) {
        const int a = P.cm.wedge[3 * f + i], b = P.cm.wedge[3 * f + (i + 1) % 3];
        const double d = (std::max)(std::abs(xc(2 * a) - xc(2 * b)), std::abs(xc(2 * a + 1) - xc(2 * b + 1)));
        VERIFY(d <= 1e-9 || d >= 1. - 1e-9); // integer points
        coincident = coincident || d <= 1e-9;
      }
      VERIFY(bool(degenerate[f]) == coincident);
      if(degenerate[f]) VERIFY(p.doubled_parameter_area(f) == 0.);
      here += degenerate[f];
    }
    VERIFY(exact.degenerate_triangles >= here);
    marked += here;
    unmarked += P.m.number_of_faces() - here;
    std::cout << "cube of one square per side, edge length " << sides << " sides: " << here << " of "
              << P.m.number_of_faces() << " faces degenerate" << std::endl;
  }
  VERIFY(marked > 0 && unmarked > 0);
  return failures;
}

// The rings of the local re-solves on finer triangulations of one surface (ring_scale(),
// Grid_regions::scaled_rings()): the square of k x k cells at h = 1/5.3 keeps its rings up to
// k = 24 (mean edge at least h / 4), and beyond that the factor is h / (4 mean edge), twice as
// large where the cells are twice as small; a region grown by r scaled rings is the region of
// lround(r * factor) rings, the same unknowns in the same order
static int case_igp_ring_scale()
{
  auto mean_edge = [](const CCF::Triangle_mesh_arrays& m) {
    double sum = 0.;
    for(int f = 0; f < m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i) sum += m.edge(f, i).norm();
    return sum / (3. * m.number_of_faces());
  };
  std::vector<double> scales;
  for(int k : {10, 20, 40, 80}) {
    Igp_problem P;
    igp_square(P, k, 0.2);
    const double scale = CI::ring_scale(P.m, P.h);
    const double expected = (std::max)(1., P.h / (4. * mean_edge(P.m)));
    VERIFY(near(scale, expected, 1e-12) && scale >= 1.);
    scales.push_back(scale);
  }
  VERIFY(scales[0] == 1. && scales[1] == 1.); // the coarse grids keep their rings
  VERIFY(near(scales[3], 2. * scales[2], 1e-9)); // half the edge, twice the rings
  VERIFY(CI::ring_scale(CCF::Triangle_mesh_arrays(), 0.1) == 1.); // no edge: no scaling
  {
    Igp_problem P;
    igp_square(P, 40, 0.2);
    const int nf = P.m.number_of_faces();
    const double factor = CI::ring_scale(P.m, P.h);
    const CI::Grid_regions plain(P.m, P.cm, P.u, P.c), scaled(P.m, P.cm, P.u, P.c, factor);
    std::vector<char> one(nf, 0);
    one[nf / 2 + 7] = 1;
    for(int rings : {1, 2, 3}) {
      const int n = static_cast<int>(std::lround(rings * factor));
      VERIFY(scaled.scaled_rings(rings) == n && plain.scaled_rings(rings) == rings);
      const CI::Grid_region a = scaled.region(one, rings), b = plain.region(one, n);
      VERIFY(a.unknowns == b.unknowns && a.support == b.support);
      VERIFY(plain.region(one, rings).unknowns.size() < a.unknowns.size() || n == rings);
    }
  }
  return 0;
}

static int case_igp_stiffening()
{
  std::mt19937 rng(5);
  for(int mesh = 0; mesh < 2; ++mesh) {
    Igp_problem P;
    if(mesh == 0) igp_square(P, 10, 0.2);
    else igp_cube(P, 6);
    const int nf = P.m.number_of_faces();
    CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
    CCF::Sparse_matrix K;
    Eigen::VectorXd rhs;
    energy.reduced_system(P.c.N, P.c.d, K, rhs);
    CI::Greedy_rounding_report report;
    const Eigen::VectorXd y0 = CI::greedy_rounding<Igp_solver>(K, rhs, P.c.integers, report);
    const std::vector<char> none(nf, 0);
    const std::vector<char> degenerate =
        CI::degenerate_faces(P.cm.wedge, P.u.number_of_wedges, P.c, P.c.parameters(y0));
    VERIFY(degenerate == none);
    auto folds = [&](const Eigen::VectorXd& y) {
      std::vector<double> distortion;
      const int n = CI::fold_distortions(energy, P.cm.wedge, degenerate, P.c.parameters(y), P.h, distortion);
      std::vector<char> folded;
      VERIFY(CI::folded_faces(energy, P.cm.wedge, degenerate, P.c.parameters(y), folded) <= n);
      return n;
    };
    VERIFY(folds(y0) == 0);
    const CI::Grid_regions regions(P.m, P.cm, P.u, P.c);
    // a region: continuous unknowns only, numbered consistently, its faces in the support
    {
      std::vector<char> one(nf, 0);
      one[nf / 2] = 1;
      const CI::Grid_region r = regions.region(one, 1);
      VERIFY(!r.unknowns.empty() && r.support[nf / 2]);
      for(std::size_t k = 0; k < r.unknowns.size(); ++k)
        VERIFY(!P.c.is_integer[r.unknowns[k]] && r.local_index[r.unknowns[k]] == int(k));
    }
    // the continuous unknowns of the wedges around one vertex (and a few rings) shaken
    for(double amplitude : {0.8, 3.}) {
      std::vector<char> marked(nf, 0);
      marked[nf / 3] = 1;
      const CI::Grid_region shaken = regions.region(marked, 2);
      Eigen::VectorXd y = y0;
      std::normal_distribution<double> g(0., amplitude);
      for(int j : shaken.unknowns) y(j) += g(rng);
      const int given = folds(y);
      VERIFY(given > 0);
      // no round: nothing changes
      {
        CI::Grid_energy e2 = energy;
        Eigen::VectorXd z = y;
        int steps = 0;
        VERIFY(CI::stiffen_folds<Igp_solver>(P.m, P.cm, P.c, regions, degenerate, P.h, 0, e2, z, steps) == given);
        VERIFY(z == y && steps == 0);
      }
      for(int iterations : {1, 8}) {
        CI::Grid_energy e2 = energy;
        Eigen::VectorXd z = y;
        int steps = 0, calls = 0;
        const int left = CI::stiffen_folds<Igp_solver>(P.m, P.cm, P.c, regions, degenerate, P.h, iterations, e2, z,
                                                       steps, [&](double) { ++calls; });
        std::cout << (mesh == 0 ? "square" : "cube") << ", amplitude " << amplitude << ", " << iterations
                  << " round(s): " << given << " folds -> " << left << " (" << steps << " re-solves)" << std::endl;
        VERIFY(left <= given);
        VERIFY(left == folds(z)); // the count is that of the solution returned
        VERIFY(steps >= 1 && steps <= iterations && calls == steps);
        for(int j : P.c.integers) VERIFY(z(j) == y(j)); // the integers stay
        bool stiffer = false;
        for(int f = 0; f < nf; ++f) {
          VERIFY(e2.weight(f) >= 1.);
          stiffer = stiffer || e2.weight(f) > 1.;
        }
        VERIFY(stiffer);
        // the shaken region lies inside an exact minimizer: the local re-solves remove the folds
        if(amplitude < 1. && iterations == 8) VERIFY(left == 0);
      }
      // the untangling never adds folds, and holds the integers
      {
        Eigen::VectorXd z = y;
        const int left = CI::untangle_folds(energy, P.cm, P.c, regions, degenerate, P.h, z);
        std::cout << "  untangled: " << given << " folds -> " << left << std::endl;
        VERIFY(left <= given && left == folds(z));
        if(amplitude < 1.) VERIFY(left == 0);
        for(int j : P.c.integers) VERIFY(z(j) == y(j));
      }
    }
  }
  return failures;
}

// checks the exactness contract of a Seamless_parametrization of P; returns the largest
// distance of a corner to x
static double igp_check_exact(const Igp_problem& P, const CCF::Seamless_parametrization& p, const Eigen::VectorXd& x)
{
  const CI::Triangle_mesh_arrays& m = P.m;
  double distance = 0.;
  int transitions = 0;
  for(int f = 0; f < m.number_of_faces(); ++f)
    for(int i = 0; i < 3; ++i) {
      for(double v : p.uv[f][i]) {
        VERIFY(std::ldexp(v, 24) == std::nearbyint(std::ldexp(v, 24)) && std::abs(v) < std::ldexp(1., 28));
        if(p.vertex_is_singular[m.faces[f][i]]) VERIFY(v == std::nearbyint(v));
      }
      const int w = P.cm.wedge[3 * f + i];
      distance = (std::max)(distance, (std::max)(std::abs(p.uv[f][i][0] - x(2 * w)), std::abs(p.uv[f][i][1] - x(2 * w + 1))));
      const int g = m.neighbor[f][i];
      if(g < 0) continue;
      const int j = m.neighbor_edge[f][i], r = p.edge_rotation[f][i];
      VERIFY(r >= 0 && r < 4 && (r + p.edge_rotation[g][j]) % 4 == 0);
      // x_g = R^r x_f + t at both ends, t integer
      const auto ra = CCF::Seamless_parametrization::rotate(p.uv[f][i], r);
      const auto rb = CCF::Seamless_parametrization::rotate(p.uv[f][(i + 1) % 3], r);
      const UV& ga = p.uv[g][(j + 1) % 3];
      const UV& gb = p.uv[g][j];
      for(int a = 0; a < 2; ++a) {
        const double t = ga[a] - ra[a];
        VERIFY(t == std::nearbyint(t) && gb[a] - rb[a] == t);
      }
      ++transitions;
    }
  VERIFY(transitions > 0);
  return distance;
}

static int case_igp_exact()
{
  std::mt19937 rng(3);
  for(int mesh = 0; mesh < 2; ++mesh) {
    Igp_problem P;
    if(mesh == 0) igp_square(P, 8, 0.2);
    else igp_cube(P, 4);
    const CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
    CCF::Sparse_matrix K;
    Eigen::VectorXd rhs;
    energy.reduced_system(P.c.N, P.c.d, K, rhs);
    CI::Greedy_rounding_report report;
    const Eigen::VectorXd y = CI::greedy_rounding<Igp_solver>(K, rhs, P.c.integers, report);
    const Eigen::VectorXd x = P.c.parameters(y);
    // the rounded solution, then one whose seams are off by up to 1e-3 at every regular
    // vertex (the singular ones stay integer)
    std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
    Eigen::VectorXd noisy = x;
    for(int w = 0; w < P.u.number_of_wedges; ++w)
      if(P.cm.index[P.u.wedge_vertex[w]] == 0)
        for(int a = 0; a < 2; ++a) noisy(2 * w + a) += noise(rng);
    const std::array<const Eigen::VectorXd*, 2> inputs = {&x, &noisy};
    for(const Eigen::VectorXd* input : inputs) {
      CI::Exact_parametrization_report exact;
      exact.seam_mismatches = -1;
      const CCF::Seamless_parametrization p = CI::exact_parametrization(P.m, P.cm, *input, exact);
      VERIFY(p.number_of_faces() == P.m.number_of_faces());
      VERIFY(exact.seam_mismatches == 0);
      const double distance = igp_check_exact(P, p, *input);
      VERIFY(distance <= (input == &x ? 1e-6 : 2e-2));
      int flipped = 0;
      for(int f = 0; f < p.number_of_faces(); ++f) flipped += !(p.doubled_parameter_area(f) > 0.);
      VERIFY(exact.flipped_triangles + exact.degenerate_triangles == flipped);
      VERIFY(flipped == 0);
      for(int v = 0; v < P.m.number_of_vertices(); ++v) VERIFY(bool(p.vertex_is_singular[v]) == (P.cm.index[v] != 0));
      std::cout << (mesh == 0 ? "square" : "cube") << (input == &x ? "" : ", noisy") << ": exact within "
                << distance << " of the input" << std::endl;
    }
    // values off the dyadic grid are snapped: the snapped root is within 2^-25
    VERIFY(CI::snap_to_dyadic(0.1, 24) != 0.1 && std::abs(CI::snap_to_dyadic(0.1, 24) - 0.1) <= std::ldexp(1., -25));
  }
  return failures;
}

// curvature sizing (internal/Grid_sizing.h) and the winding of one-rings
// (winding_defects()): a flat square keeps the edge length everywhere; on a tube of radius
// r the quads ask for beta r (clamped to [min_ratio h, h]) away from its ends; the energy
// with sizes s asks for gradients 1/(s h); sizes made symmetric through a mirror map of the
// vertices are equal on mirror faces; and a vertex moved out of its ring winds wrongly
static int case_igp_sizing()
{
  {
    Igp_problem P;
    igp_square(P, 8, 0.2);
    const std::vector<double> s = CI::curvature_sizing(P.m, P.frames, P.h, 1., 0.25);
    for(double x : s) VERIFY(x == 1.);
    // no sizing asked: 1 everywhere
    for(double x : CI::curvature_sizing(P.m, P.frames, P.h, 0., 0.25)) VERIFY(x == 1.);
    // the continuous minimizer with every size 1/2 has twice the gradient: u spans twice
    // as many units across the square as with sizes 1
    CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
    double span[2];
    for(int pass = 0; pass < 2; ++pass) {
      if(pass == 1) energy.set_sizes(std::vector<double>(P.m.number_of_faces(), 0.5));
      CCF::Sparse_matrix K;
      Eigen::VectorXd rhs;
      energy.reduced_system(P.c.N, P.c.d, K, rhs);
      Igp_solver solver;
      solver.compute(K);
      VERIFY(solver.info() == Eigen::Success);
      // the integers (boundary lines) are left free here: the pure least-squares minimizer
      const Eigen::VectorXd x = P.c.parameters(solver.solve(rhs));
      double lo = 1e30, hi = -1e30;
      for(int w = 0; w < P.u.number_of_wedges; ++w) {
        lo = std::min(lo, x(2 * w));
        hi = std::max(hi, x(2 * w));
      }
      span[pass] = hi - lo;
    }
    std::cout << "square: u spans " << span[0] << " units with size 1, " << span[1] << " with size 1/2" << std::endl;
    VERIFY(std::abs(span[1] / span[0] - 2.) < 1e-6);
  }
  {
    // a tube of radius r and length 12 r, 32 segments around, 48 along
    const int n = 32, k = 48;
    const double r = 1.;
    CI::Triangle_mesh_arrays m;
    for(int j = 0; j <= k; ++j)
      for(int i = 0; i < n; ++i) {
        const double a = 2. * M_PI * i / n;
        m.points.emplace_back(r * std::cos(a), r * std::sin(a), 12. * r * j / k);
      }
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < n; ++i) {
        const int a = j * n + i, b = j * n + (i + 1) % n, c = a + n, d = b + n;
        m.faces.push_back({a, b, d});
        m.faces.push_back({a, d, c});
      }
    CI::finish_triangle_mesh_arrays(m);
    const CCF::Face_frames frames(m);
    const double rn = r * m.scale; // on the unit-area mesh
    for(const double h_over_r : {0.5, 2., 4., 8.}) {
      const double h = h_over_r * rn;
      const std::vector<double> s = CI::curvature_sizing(m, frames, h, 1., 0.25);
      const double expected = std::max(0.25, std::min(1., 1. / h_over_r));
      double lo = 1e30, hi = -1e30;
      for(int f = 0; f < m.number_of_faces(); ++f) {
        const double z = (m.corner(f, 0).z() + m.corner(f, 1).z() + m.corner(f, 2).z()) / (3. * m.scale);
        if(z < 3. * r || z > 9. * r) continue; // away from the ends
        lo = std::min(lo, s[f]);
        hi = std::max(hi, s[f]);
      }
      std::cout << "tube, h = " << h_over_r << " r: sizes in [" << lo << ", " << hi << "], expected " << expected
                << std::endl;
      VERIFY(lo >= 0.25 && hi <= 1.);
      VERIFY(std::abs(lo - expected) < 0.06 * expected && std::abs(hi - expected) < 0.06 * expected);
    }
  }
  {
    // symmetric sizes: a tube whose triangulation is mirror symmetric across x = 0 (the
    // diagonals of the two halves lean opposite ways), random sizes per face. The mirror map
    // of the vertices makes the sizes of every face and of its mirror face equal, and keeps
    // them within the range of the input
    const int n = 16, k = 8;
    CI::Triangle_mesh_arrays m;
    for(int j = 0; j <= k; ++j)
      for(int i = 0; i < n; ++i) {
        const double a = 2. * M_PI * i / n;
        m.points.emplace_back(std::cos(a), std::sin(a), 0.5 * j);
      }
    auto vertex = [&](int i, int j) { return j * n + ((i % n) + n) % n; };
    for(int j = 0; j < k; ++j)
      for(int i = 0; i < n; ++i) {
        const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i, j + 1), d = vertex(i + 1, j + 1);
        if(std::cos(2. * M_PI * (i + 0.5) / n) > 0.) {
          m.faces.push_back({a, b, d});
          m.faces.push_back({a, d, c});
        } else {
          m.faces.push_back({a, b, c});
          m.faces.push_back({b, d, c});
        }
      }
    CI::finish_triangle_mesh_arrays(m);
    const CCF::Face_frames frames(m);
    std::vector<int> mirror(m.number_of_vertices());
    for(int j = 0; j <= k; ++j)
      for(int i = 0; i < n; ++i) mirror[vertex(i, j)] = vertex(n / 2 - i, j);
    std::map<std::array<int, 3>, int> face_of;
    for(int f = 0; f < m.number_of_faces(); ++f) {
      std::array<int, 3> t = m.faces[f];
      std::sort(t.begin(), t.end());
      face_of[t] = f;
    }
    std::vector<int> mirror_face(m.number_of_faces(), -1);
    for(int f = 0; f < m.number_of_faces(); ++f) {
      std::array<int, 3> t = {mirror[m.faces[f][0]], mirror[m.faces[f][1]], mirror[m.faces[f][2]]};
      std::sort(t.begin(), t.end());
      const auto it = face_of.find(t);
      VERIFY(it != face_of.end()); // the triangulation is symmetric
      mirror_face[f] = it == face_of.end() ? f : it->second;
    }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uniform(0.25, 1.);
    std::vector<double> size(m.number_of_faces());
    for(double& x : size) x = uniform(rng);
    double before = 0., after = 0.;
    for(int f = 0; f < m.number_of_faces(); ++f) before = std::max(before, std::abs(size[f] - size[mirror_face[f]]));
    const double lo = *std::min_element(size.begin(), size.end()), hi = *std::max_element(size.begin(), size.end());
    CI::symmetrize_face_sizes(m, frames, mirror, size);
    for(int f = 0; f < m.number_of_faces(); ++f) {
      after = std::max(after, std::abs(size[f] - size[mirror_face[f]]));
      VERIFY(size[f] >= lo - 1e-12 && size[f] <= hi + 1e-12);
    }
    std::cout << "symmetric sizes: largest difference to the mirror face " << before << " -> " << after << std::endl;
    VERIFY(before > 0.1 && after < 1e-12);
    // a map of the wrong length changes nothing
    const std::vector<double> kept = size;
    CI::symmetrize_face_sizes(m, frames, std::vector<int>(3, 0), size);
    VERIFY(size == kept);
  }
  {
    // windings: the identity map of the square winds right everywhere; moving an interior
    // vertex out of its one-ring makes it (and only it, and its neighbors whose rings it
    // folds) wind wrongly
    Igp_problem P;
    igp_square(P, 6, 0.);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * P.u.number_of_wedges);
    for(int f = 0; f < P.m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i) {
        const Eigen::Vector3d& q = P.m.points[P.m.faces[f][i]];
        x(2 * P.cm.wedge[3 * f + i]) = 10. * q.x();
        x(2 * P.cm.wedge[3 * f + i] + 1) = 10. * q.y();
      }
    VERIFY(CI::winding_defects(P.m, P.cm, x).empty());
    const int center = 3 * 7 + 3; // the vertex (3, 3) of the 7 x 7 grid of vertices
    VERIFY(!P.m.vertex_on_boundary[center]);
    for(int f = 0; f < P.m.number_of_faces(); ++f)
      for(int i = 0; i < 3; ++i)
        if(P.m.faces[f][i] == center) x(2 * P.cm.wedge[3 * f + i]) += 30.; // far out of its ring
    const std::vector<int> defects = CI::winding_defects(P.m, P.cm, x);
    VERIFY(std::find(defects.begin(), defects.end(), center) != defects.end());
    std::cout << "square: " << defects.size() << " vertices wind wrongly once one is moved out of its ring" << std::endl;
  }
  return failures;
}


// ------------------------------------------------------------------------------------------
// feature lines (internal/Feature_lines.h and Parametrization_options::feature_angle)

// the number of feature edges (each counted once)
static int count_features(const std::vector<std::array<char, 3> >& feature)
{
  int n = 0;
  for(const auto& e : feature) n += e[0] + e[1] + e[2];
  return n / 2;
}

// a sheet folded at a right angle along y: the floor z = 0 for x in [0, a], the wall x = a
// for z in [0, b], y in [0, c]; triangles of side about `step`
static Mesh folded_sheet(double a, double b, double c, double step)
{
  Mesh m;
  const int na = int(std::lround(a / step)), nb = int(std::lround(b / step)), nc = int(std::lround(c / step));
  // the path across the fold, then y along
  std::vector<K::Point_3> path;
  for(int i = 0; i <= na; ++i) path.emplace_back(a * i / na, 0., 0.);
  for(int i = 1; i <= nb; ++i) path.emplace_back(a, 0., b * i / nb);
  std::vector<std::vector<Mesh::Vertex_index> > v(path.size());
  for(std::size_t i = 0; i < path.size(); ++i)
    for(int j = 0; j <= nc; ++j) v[i].push_back(m.add_vertex(K::Point_3(path[i].x(), c * j / nc, path[i].z())));
  for(std::size_t i = 0; i + 1 < path.size(); ++i)
    for(int j = 0; j < nc; ++j) {
      // alternate diagonals, so that no direction is favoured
      if((i + j) % 2 == 0) {
        m.add_face(v[i][j], v[i + 1][j], v[i + 1][j + 1]);
        m.add_face(v[i][j], v[i + 1][j + 1], v[i][j + 1]);
      } else {
        m.add_face(v[i][j], v[i + 1][j], v[i][j + 1]);
        m.add_face(v[i + 1][j], v[i + 1][j + 1], v[i][j + 1]);
      }
    }
  return m;
}

static int case_igp_features()
{
  {
    // a box 1 x 1 x t, 8 x 8 squares a side, the field along the axes
    for(const double t : {1., 0.1}) {
      Mesh box = cube_mesh(8, true);
      for(auto x : vertices(box)) box.point(x) = K::Point_3(box.point(x).x(), box.point(x).y(), t * box.point(x).z());
      const CI::Triangle_mesh_arrays m = arrays_of(box);
      const CCF::Face_frames frames(m);
      std::vector<CCF::Complex> crosses(m.number_of_faces());
      for(int f = 0; f < m.number_of_faces(); ++f) {
        const Eigen::Vector3d n = frames.normal(f);
        crosses[f] = frames.to_complex(f, std::abs(n.x()) < 0.5 ? Eigen::Vector3d(1., 0., 0.) : Eigen::Vector3d(0., 1., 0.));
      }
      const double h = 0.4 * m.scale; // world 0.4: the slab's sides (0.1) are thinner than half of it
      const std::vector<std::array<char, 3> > feature =
          CI::feature_edges(m, frames, crosses, 80. * M_PI / 180., 20. * M_PI / 180., h);
      // the crease edges per side of the box: which of its 12 edges they lie on
      std::map<std::array<int, 3>, int> per_edge;
      for(int f = 0; f < m.number_of_faces(); ++f)
        for(int i = 0; i < 3; ++i) {
          if(!feature[f][i]) continue;
          const Eigen::Vector3d p = m.to_world(0.5 * (m.corner(f, i) + m.corner(f, (i + 1) % 3)));
          const Eigen::Vector3d top(1., 1., t);
          std::array<int, 3> key;
          for(int k = 0; k < 3; ++k) key[k] = p(k) < 1e-9 ? 0 : (p(k) > top(k) - 1e-9 ? 1 : 2); // 2: along
          ++per_edge[key];
        }
      const int n = count_features(feature);
      std::cout << "box 1 x 1 x " << t << ": " << n << " feature edges on " << per_edge.size() << " of its 12 edges"
                << std::endl;
      if(t == 1.) {
        VERIFY(n == 12 * 8 && per_edge.size() == 12);
      } else {
        // the four vertical edges (8 pieces each, though shorter than h: they belong to
        // longer chains) and one of each pair of horizontal edges t apart
        int vertical = 0, top = 0, bottom = 0;
        for(const auto& [key, count] : per_edge) {
          VERIFY(count == 2 * 8); // both sides of each piece
          if(key[2] == 2) ++vertical;
          else (key[2] == 1 ? top : bottom) += 1;
        }
        VERIFY(vertical == 4 && top + bottom == 4 && n == 8 * 8);
        for(int x = 0; x < 2; ++x) // the horizontal edges at y = 0 and y = 1 along x
          VERIFY(per_edge.count({{2, x, 0}}) + per_edge.count({{2, x, 1}}) == 1);
      }
      // nothing at a larger angle than the box has, nothing where the field crosses at 45 degrees
      VERIFY(count_features(CI::feature_edges(m, frames, crosses, 95. * M_PI / 180., 20. * M_PI / 180., h)) == 0);
      std::vector<CCF::Complex> turned = crosses;
      for(CCF::Complex& z : turned) z *= std::polar(1., 0.25 * M_PI);
      VERIFY(count_features(CI::feature_edges(m, frames, turned, 80. * M_PI / 180., 20. * M_PI / 180., h)) == 0);
    }
  }
  {
    // separate_feature_lines() alone: long parallel segments overlapping side by side, their
    // midpoints far apart along them (many spacings), are found; perpendicular ones, the next
    // segment of the same line and a parallel one farther than the spacing are not
    auto segment = [](Eigen::Vector3d a, Eigen::Vector3d b, int va, int vb, double turn) {
      return CI::Feature_segment{0, 0, a, b, va, vb, turn, 0.1};
    };
    const std::vector<CI::Feature_segment> s = {
        segment({0., 0., 0.}, {1., 0., 0.}, 0, 1, 1.5),         // kept: the sharpest
        segment({0.6, 0.05, 0.}, {1.6, 0.05, 0.}, 2, 3, 1.4),   // 0.05 beside it, midpoints 0.6 apart: removed
        segment({1., 0., 0.}, {2., 0., 0.}, 1, 4, 1.3),         // the next segment of the first line: kept
        segment({0.5, -0.5, 0.}, {0.5, -0.05, 0.}, 5, 6, 1.2),  // perpendicular, 0.05 away: kept
        segment({0., 0.3, 0.}, {1., 0.3, 0.}, 7, 8, 1.1)};      // parallel, 0.3 away: kept
    std::vector<char> removed;
    CI::separate_feature_lines(s, removed);
    VERIFY((removed == std::vector<char>{0, 1, 0, 0, 0}));
  }
  {
    // a sheet folded at a right angle 2.7 edge lengths from one end: the crease is an
    // integer iso-line with feature lines, not without; no fold either way
    const double h = 0.25;
    const Mesh sheet = folded_sheet(0.675, 0.55, 1., 0.025);
    const CCF::Cross_field_shape shape(sheet);
    const CI::Triangle_mesh_arrays& m = shape.mesh();
    std::vector<CCF::Complex> crosses(m.number_of_faces());
    for(int f = 0; f < m.number_of_faces(); ++f) crosses[f] = shape.frames().to_complex(f, Eigen::Vector3d(0., 1., 0.));
    const std::vector<int> indices(m.number_of_vertices(), 0);
    int off_line[2];
    for(int pass = 0; pass < 2; ++pass) {
      CCF::Parametrization_options o;
      o.edge_length = h;
      o.feature_angle = pass == 0 ? 0. : 80.;
      CCF::Parametrization_report r;
      const CCF::Seamless_parametrization p = CCF::integer_grid_parametrization(shape, crosses, indices, o, r);
      VERIFY(r.flipped_triangles == 0 && r.seam_mismatches == 0 && r.inconsistent_constraints == 0);
      // the crease edges: both ends with one coordinate equal and integer, in both faces
      int crease = 0;
      off_line[pass] = 0;
      for(int f = 0; f < m.number_of_faces(); ++f)
        for(int i = 0; i < 3; ++i) {
          if(m.neighbor[f][i] < 0 || CI::dihedral_turn(m, shape.frames(), f, i) < 0.25 * M_PI) continue;
          ++crease;
          const auto& a = p.uv[f][i];
          const auto& b = p.uv[f][(i + 1) % 3];
          bool on_line = false;
          for(int k = 0; k < 2; ++k) on_line = on_line || (a[k] == b[k] && a[k] == std::nearbyint(a[k]));
          off_line[pass] += !on_line;
        }
      std::cout << "folded sheet, feature angle " << o.feature_angle << ": " << r.feature_edges << " feature edges, "
                << off_line[pass] << " of " << crease << " crease edge sides off an integer iso-line" << std::endl;
      VERIFY(crease == 2 * 40);
      VERIFY(r.feature_edges == (pass == 0 ? 0 : 40));
    }
    VERIFY(off_line[0] > 0 && off_line[1] == 0);
  }
  return failures;
}

// Ears (internal/Boundary_ears.h): a face with two boundary edges at 166 degrees, below the
// bottom edge of a flat square, lies flat on the boundary's integer line (its corners share
// their v). It is not a fold, and the quad vertices on its third edge lie on its boundary
// edges, on the input boundary: the quad mesh is valid. A flat ear with its tip outside the
// other two corners, two corners on one point or the corners on two lines is not flat.
static int case_igp_ears()
{
  {
    CI::Triangle_mesh_arrays m;
    // an ear below the edge from 0 to 1 of two triangles; 4 is the only interior vertex
    m.points = {Eigen::Vector3d(0., 0., 0.), Eigen::Vector3d(2., 0., 0.), Eigen::Vector3d(1., -0.1, 0.),
                Eigen::Vector3d(2., 2., 0.), Eigen::Vector3d(1., 0.6, 0.), Eigen::Vector3d(0., 2., 0.)};
    m.faces = {{0, 2, 1}, {0, 1, 4}, {1, 3, 4}, {3, 5, 4}, {5, 0, 4}};
    CI::finish_triangle_mesh_arrays(m);
    VERIFY(CI::ear_tip(m, 0) == 1);
    for(int f = 1; f < 5; ++f) VERIFY(CI::ear_tip(m, f) == -1);
    typedef std::array<std::array<double, 2>, 3> Chart;
    VERIFY(CI::is_flat_boundary_ear(m, Chart{{{0., 3.}, {1., 3.}, {2., 3.}}}, 0));
    VERIFY(CI::is_flat_boundary_ear(m, Chart{{{5., 2.}, {5., 1.5}, {5., 0.}}}, 0));
    VERIFY(!CI::is_flat_boundary_ear(m, Chart{{{0., 3.}, {3., 3.}, {2., 3.}}}, 0)); // tip outside
    VERIFY(!CI::is_flat_boundary_ear(m, Chart{{{0., 3.}, {0., 3.}, {2., 3.}}}, 0)); // on one point
    VERIFY(!CI::is_flat_boundary_ear(m, Chart{{{0., 3.}, {1., 3.5}, {2., 3.}}}, 0)); // not flat
    VERIFY(!CI::is_flat_boundary_ear(m, Chart{{{0., 3.}, {1., 3.}, {2., 3.}}}, 1)); // not an ear
  }
  const int k = 10;
  Mesh square = grid_mesh(k, k, [] { Grid_options o; o.triangles = true; return o; }());
  // the bottom edge from (0.4, 0) to (0.5, 0): the ear below it, its tip 0.012 under it
  Mesh::Vertex_index a, b;
  for(auto v : vertices(square)) {
    const K::Point_3& q = square.point(v);
    if(q.y() == 0. && std::abs(q.x() - 0.4) < 1e-12) a = v;
    if(q.y() == 0. && std::abs(q.x() - 0.5) < 1e-12) b = v;
  }
  const Mesh::Vertex_index tip = square.add_vertex(K::Point_3(0.45, -0.006, 0.));
  VERIFY(square.add_face(a, tip, b) != Mesh::null_face());
  const CCF::Cross_field_shape shape(square);
  const CI::Triangle_mesh_arrays& m = shape.mesh();
  int ears = 0;
  for(int f = 0; f < m.number_of_faces(); ++f) ears += CI::ear_tip(m, f) >= 0;
  VERIFY(ears == 3); // and the triangles at two corners of the square
  std::vector<CCF::Complex> crosses(m.number_of_faces());
  for(int f = 0; f < m.number_of_faces(); ++f) crosses[f] = shape.frames().to_complex(f, Eigen::Vector3d(1., 0., 0.));
  const std::vector<int> indices(m.number_of_vertices(), 0);
  // edge lengths that put integer lines of v across the ear's boundary edges
  for(const double h : {0.047, 0.1 / 3., 0.021}) {
    CCF::Parametrization_options o;
    o.edge_length = h;
    o.curvature_sizing = 0.;
    CCF::Parametrization_report r;
    const CCF::Seamless_parametrization p = CCF::integer_grid_parametrization(shape, crosses, indices, o, r);
    int flat = 0;
    for(int f = 0; f < m.number_of_faces(); ++f) flat += CI::is_flat_boundary_ear(m, p.uv[f], f);
    Mesh quads;
    std::vector<int> source;
    const CCF::Quad_extraction_report e = CCF::extract_quad_mesh(m, p, quads, &source);
    const CCF::Quad_mesh_quality q = CCF::quad_mesh_quality(quads, square, source, p.vertex_is_singular);
    std::cout << "square with an ear, h " << h << ": " << flat << " flat ear, " << r.flipped_triangles
              << " flipped, " << r.degenerate_triangles << " degenerate, " << e.quads << " quads, "
              << q.boundary_vertices_off_input_boundary << " boundary vertices off the input boundary; "
              << q.message() << std::endl;
    VERIFY(flat == 1 && r.flipped_triangles == 0 && r.degenerate_triangles == 1 && r.defect_vertices.empty());
    VERIFY(e.valid() && e.flipped_triangles == 0);
    VERIFY(q.boundary_vertices_off_input_boundary == 0 && q.topology_matches && q.non_quad_faces == 0);
  }
  return failures;
}

// ------------------------------------------------------------------------------------------
// the moves of the cones on the grid (internal/Cone_rerounding.h)

// On the cube (8 cones of +1/4): every cone but a pinned one has a move; each move, by any
// of the 8 unit steps, keeps the integers integral and every seam, boundary and pin
// constraint exact, moves one copy of the cone by exactly that step and every copy by an
// integer step (the seams' translations move with it).
static int case_igp_cone_moves()
{
  Igp_problem P;
  igp_cube(P, 3);
  std::mt19937 rng(11);
  const Eigen::VectorXd y = igp_random_unknowns(P.c, rng);
  const Eigen::VectorXd x = P.c.parameters(y);
  int cones = 0, movable = 0, checked = 0;
  for(int s = 0; s < P.m.number_of_vertices(); ++s) {
    if(P.cm.index[s] == 0) continue;
    ++cones;
    const std::vector<CI::Cone_move> moves = CI::cone_moves(P.u, P.c, s);
    if(moves.empty()) continue;
    ++movable;
    VERIFY(moves.size() <= 2);
    for(std::size_t k = 1; k < moves.size(); ++k) {
      VERIFY(moves[k - 1].touched <= moves[k].touched);
      VERIFY(moves[k - 1].unknown != moves[k].unknown); // each pair of unknowns once
    }
    for(const CI::Cone_move& move : moves)
      for(int du = -1; du <= 1; ++du)
        for(int dv = -1; dv <= 1; ++dv) {
          if(du == 0 && dv == 0) continue;
          Eigen::VectorXd z = y;
          move.apply(z, du, dv);
          for(int j = 0; j < z.size(); ++j)
            if(P.c.is_integer[j]) VERIFY(z(j) == std::nearbyint(z(j)));
          const Eigen::VectorXd xz = P.c.parameters(z);
          int rotated = 0;
          igp_check_constraints(P, xz, rotated);
          bool exact = false;
          for(int w = 0; w < P.u.number_of_wedges; ++w) {
            if(P.u.wedge_vertex[w] != s) continue;
            const double a = xz(2 * w) - x(2 * w), b = xz(2 * w + 1) - x(2 * w + 1);
            VERIFY(a == std::nearbyint(a) && b == std::nearbyint(b)); // every copy by a grid step
            exact = exact || (a == du && b == dv);
          }
          VERIFY(exact);
          ++checked;
        }
  }
  std::cout << "cube: " << movable << " of " << cones << " cones movable, " << checked << " moves checked" << std::endl;
  VERIFY(cones == 8 && movable >= 7 && checked >= 7 * 8);

  // the defects of a step judged where it changes the map (Local_defects) are those of the
  // whole map, on a random map with folds and windings all over: each step of each move,
  // with a few continuous unknowns changed as the local solve changes them
  const CI::Grid_energy energy(P.m, P.frames, P.cm, P.u.number_of_variables, P.h);
  const CI::Rerounded_map reference = CI::rerounded_map(P.m, P.cm, P.u, P.c, energy, y);
  const CI::Grid_regions regions(P.m, P.cm, P.u, P.c);
  CI::Local_defects local(P.m, energy, P.cm, P.u, P.c, regions);
  local.set_reference(y, reference.defects);
  std::vector<int> continuous;
  for(int j = 0; j < P.c.number_of_free_unknowns(); ++j)
    if(!P.c.is_integer[j]) continuous.push_back(j);
  std::uniform_int_distribution<std::size_t> pick(0, continuous.size() - 1);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  int compared = 0, differing_from_reference = 0;
  for(int s = 0; s < P.m.number_of_vertices(); ++s) {
    if(P.cm.index[s] == 0) continue;
    for(const CI::Cone_move& move : CI::cone_moves(P.u, P.c, s))
      for(int du = -1; du <= 1; ++du)
        for(int dv = -1; dv <= 1; ++dv) {
          if(du == 0 && dv == 0) continue;
          Eigen::VectorXd z = y;
          move.apply(z, du, dv);
          std::vector<int> changed(move.unknown.begin(), move.unknown.end());
          for(int k = 0; k < 4; ++k) {
            const int j = continuous[pick(rng)];
            z(j) += shift(rng);
            changed.push_back(j);
          }
          changed.push_back(continuous[pick(rng)]); // listed, unchanged
          const int whole = CI::rerounded_map(P.m, P.cm, P.u, P.c, energy, z).defects;
          VERIFY(local.defects(z, changed) == whole);
          differing_from_reference += whole != reference.defects;
          ++compared;
        }
  }
  std::cout << "cube: local defect counts of " << compared << " steps equal the whole map's (" << reference.defects
            << " defects before, " << differing_from_reference << " steps change the count)" << std::endl;
  VERIFY(compared >= 7 * 8 && differing_from_reference > 0 && reference.defects > 0);
  return failures;
}

// The grid of triangles behind the projector's searches from a nearby face (Triangle_grid):
// on a wavy sheet folded back over itself (two layers a tenth of a cell apart) with a few long
// slivers across it, every search answers the closest point of a brute-force scan over all
// triangles (the same distance exactly, the smallest index among equally close triangles),
// from any start face when the cells are not limited; it declines only when its box is large;
// the triangles meeting a box are those a scan finds; and the projector's
// search from a hint finds the point of its search from scratch.
static int case_triangle_grid()
{
  typedef CCF::internal::Triangle_grid::K GK;
  std::vector<GK::Triangle_3> triangles;
  std::vector<std::array<Eigen::Vector3d, 3> > corners;
  const int n = 24;
  auto sheet = [](double x, double y, int layer) {
    return Eigen::Vector3d(x, y, 0.1 * std::sin(6. * x) * std::cos(5. * y) + 0.004 * layer);
  };
  for(int layer = 0; layer < 2; ++layer)
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j) {
        const double a = double(i) / n, b = double(j) / n, d = 1. / n;
        corners.push_back({{sheet(a, b, layer), sheet(a + d, b, layer), sheet(a + d, b + d, layer)}});
        corners.push_back({{sheet(a, b, layer), sheet(a + d, b + d, layer), sheet(a, b + d, layer)}});
      }
  for(int k = 0; k < 4; ++k) // slivers across the whole sheet
    corners.push_back({{Eigen::Vector3d(0., 0.25 * k, 0.3), Eigen::Vector3d(1., 0.25 * k + 0.01, -0.3),
                        Eigen::Vector3d(1., 0.25 * k + 0.9, 0.3)}});
  for(const auto& t : corners)
    triangles.emplace_back(GK::Point_3(t[0].x(), t[0].y(), t[0].z()), GK::Point_3(t[1].x(), t[1].y(), t[1].z()),
                           GK::Point_3(t[2].x(), t[2].y(), t[2].z()));
  const CCF::internal::Triangle_grid grid(triangles);
  const GK::Construct_projected_point_3 project;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.1, 1.1), w(-0.2, 0.2), e(-0.01, 0.01);
  std::uniform_int_distribution<std::size_t> any(0, triangles.size() - 1);
  int declined = 0, answered = 0;
  for(int i = 0; i < 2000; ++i) {
    // half the points far from the sheet, half just off it
    const double x = u(rng), y = u(rng);
    const GK::Point_3 p(x, y, i % 2 ? w(rng) : sheet(x, y, 0).z() + e(rng));
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_face = 0;
    for(std::size_t t = 0; t < triangles.size(); ++t) {
      const double d = CGAL::squared_distance(p, project(triangles[t], p));
      if(d < best) {
        best = d;
        best_face = t;
      }
    }
    // from any face, unlimited: the brute-force answer
    GK::Point_3 c;
    std::size_t f = 0;
    VERIFY(grid.closest_point(p, any(rng), c, f, std::numeric_limits<std::size_t>::max()));
    VERIFY(f == best_face && CGAL::squared_distance(p, c) == best);
    // from a face near the answer, limited: answered, the same
    GK::Point_3 c2;
    std::size_t f2 = 0, near = best_face;
    if(near + 1 < triangles.size() && near % 2 == 0) ++near;
    if(grid.closest_point(p, near, c2, f2)) {
      ++answered;
      VERIFY(f2 == best_face && c2 == c);
    } else {
      ++declined;
      VERIFY(std::sqrt(CGAL::squared_distance(p, project(triangles[near], p))) > grid.cell_size());
    }
    // the triangles meeting a small box
    const double r = 0.02;
    const CGAL::Bbox_3 box(p.x() - r, p.y() - r, p.z() - r, p.x() + r, p.y() + r, p.z() + r);
    std::vector<std::size_t> hits, expected;
    for(std::size_t t = 0; t < triangles.size(); ++t)
      if(CGAL::do_intersect(triangles[t], box)) expected.push_back(t);
    VERIFY(grid.triangles_meeting(box, hits) && hits == expected);
  }
  std::cout << "searches from a nearby face: " << answered << " answered, " << declined << " declined" << std::endl;
  VERIFY(answered > 1000);
  // the projector: a search from a hint finds the point of a search from scratch
  const CCF::internal::Surface_projector surface(corners);
  for(int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), w(rng));
    std::size_t f = 0, g = 0;
    const auto a = surface.project(p, &f);
    const Eigen::Vector3d q = p + 0.01 * Eigen::Vector3d(w(rng), w(rng), w(rng));
    const auto b = surface.project(q, &g), c = surface.project(q, a.first, f);
    // the same point up to rounding: on an edge, the two faces through it give points a few
    // units in the last place apart
    VERIFY((b.first - c.first).norm() < 1e-15 && (b.second - c.second).norm() < 1e-15);
  }
  return failures;
}

int main(int argc, char** argv)
{
  const std::map<std::string, std::function<int()> > cases = {
    {"quad_plane", case_plane}, {"quad_torus", case_torus}, {"quad_cube", case_cube},
    {"quad_flip", case_flip}, {"quad_large", case_large},
    {"quad_aligned", case_aligned}, {"quad_cone", case_cone}, {"quad_fuzz", case_fuzz},
    {"quad_quality", case_quality}, {"quad_untangle", case_untangle},
    {"quad_degenerate", case_degenerate}, {"quad_holes", case_holes},
    {"quad_relax", case_relax}, {"quad_normal_under_point", case_normal_under_point},
    {"quad_corner_untangling", case_corner_untangling}, {"quad_doublets", case_doublets}, {"quad_fragments", case_fragments},
    {"igp_constraints", case_igp_constraints}, {"igp_rounding", case_igp_rounding},
    {"igp_degenerate", case_igp_degenerate}, {"igp_stiffening", case_igp_stiffening},
    {"igp_exact", case_igp_exact}, {"igp_sizing", case_igp_sizing}, {"igp_features", case_igp_features},
    {"igp_cone_moves", case_igp_cone_moves}, {"igp_ears", case_igp_ears},
    {"igp_ring_scale", case_igp_ring_scale}, {"quad_triangle_grid", case_triangle_grid}};
  if(argc < 2 || (cases.count(argv[1]) == 0 && std::string(argv[1]) != "all")) {
    std::cerr << "usage: " << argv[0] << " <case> [data directory]; cases: all";
    for(const auto& c : cases) std::cerr << " " << c.first;
    std::cerr << std::endl;
    return 2;
  }
  for(const auto& c : cases) {
    if(std::string(argv[1]) != "all" && c.first != argv[1]) continue;
    std::cout << c.first << std::endl;
    try {
      c.second();
    } catch(const std::exception& e) {
      ++failures;
      std::cerr << c.first << ": exception: " << e.what() << std::endl;
    }
  }
  if(failures) {
    std::cerr << failures << " check(s) failed" << std::endl;
    return 1;
  }
  std::cout << "all checks passed" << std::endl;
  return 0;
}
