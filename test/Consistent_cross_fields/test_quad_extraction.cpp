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
//               iso-lines, and with garbage parameters: reported, output still manifold
//   quad_aligned  planes and cubes whose vertices and edges lie on the iso-lines
//   quad_cone   a disk around a cone vertex of valence 3, 5, 6 (and 4)
//   quad_fuzz   random planes, cubes and cones (valid), and random folded planes (invalid)
//   quad_large  a plane with about 100k triangles and 25k quads (timing)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include <CGAL/Consistent_cross_fields/quad_extraction.h>

#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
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
  CCF::internal::Triangle_mesh_arrays m;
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
    VERIFY(res.r.quads < n * n);
    VERIFY(res.r.quads >= n * n - 12);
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

int main(int argc, char** argv)
{
  const std::map<std::string, std::function<int()> > cases = {
    {"quad_plane", case_plane}, {"quad_torus", case_torus}, {"quad_cube", case_cube},
    {"quad_flip", case_flip}, {"quad_large", case_large},
    {"quad_aligned", case_aligned}, {"quad_cone", case_cone}, {"quad_fuzz", case_fuzz}};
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
