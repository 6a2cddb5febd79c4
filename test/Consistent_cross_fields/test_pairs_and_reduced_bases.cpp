// Tests of functional maps in reduced bases and of pairs of shapes (issue 3).
//
//   test_pairs_and_reduced_bases <case> <data directory>
//
// Pairs are made from one real mesh: remeshed (different connectivity) and deformed by a
// known conformal map D (a Moebius inversion composed with a mirror), so that the map
// between the meshes and its differential are known exactly. The cross field of mesh 2 must
// then match the push-forward of mesh 1's field through dD, much better with consistency on.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <CGAL/Consistent_cross_fields/IO/map_files.h>
#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include "test_support.h"

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/map_quality.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <queue>
#include <random>
#include <sstream>
#include <string>

namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;

static Eigen::Vector3d E(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

static double mean_edge_length(const Mesh& m)
{
  double s = 0.;
  for(auto e : edges(m)) s += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  return s / num_edges(m);
}

/// the mesh remeshed to about `factor` times its vertex count (different connectivity)
static Mesh remeshed(const Mesh& in, double factor)
{
  Mesh m = in;
  PMP::isotropic_remeshing(faces(m), mean_edge_length(in) / std::sqrt(factor), m,
                           CGAL::parameters::number_of_iterations(3));
  m.collect_garbage();
  return m;
}

/// The known conformal map: a mirror across x = 0 after a Moebius inversion in the sphere
/// of centre c and radius rho (angles kept, sizes changed by rho^2 / |x - c|^2).
struct Conformal_map
{
  Eigen::Vector3d c;
  double rho;
  Eigen::Vector3d operator()(const Eigen::Vector3d& x) const
  {
    const Eigen::Vector3d d = x - c;
    Eigen::Vector3d y = c + rho * rho * d / d.squaredNorm();
    y.x() = -y.x();
    return y;
  }
  Eigen::Vector3d differential(const Eigen::Vector3d& x, const Eigen::Vector3d& v) const
  {
    const Eigen::Vector3d d = x - c;
    const double r2 = d.squaredNorm();
    Eigen::Vector3d w = rho * rho / r2 * (v - 2. * d.dot(v) / r2 * d);
    w.x() = -w.x();
    return w;
  }
};

/// A pair with known maps: mesh 1 is `m1`; mesh 2 is `r` (a remeshing of m1, same surface)
/// moved by D. The maps are closest points on the undeformed surfaces.
struct Pair
{
  Mesh m1, r, m2;
  Conformal_map D;
  CCF::Pointwise_map map12, map21;
};

static Pair make_pair_of(const Mesh& m1, const Mesh& r)
{
  Pair p;
  p.m1 = m1;
  p.r = r;
  // the inversion centre off the bounding box, so that the scale varies about 4x
  CGAL::Bbox_3 b = PMP::bbox(m1);
  const Eigen::Vector3d lo(b.xmin(), b.ymin(), b.zmin()), hi(b.xmax(), b.ymax(), b.zmax());
  const double diag = (hi - lo).norm();
  p.D.c = 0.5 * (lo + hi) + Eigen::Vector3d(0.3, 0.8, 0.2).normalized() * diag;
  p.D.rho = diag;
  p.m2 = r;
  for(auto v : vertices(p.m2)) {
    const Eigen::Vector3d y = p.D(E(r.point(v)));
    p.m2.point(v) = K::Point_3(y.x(), y.y(), y.z());
  }
  // the inversion reverses orientation, the mirror restores it: the faces keep their sense
  p.map12 = closest_point_map(m1, r); // vertices of 1 into the faces of r = faces of 2
  p.map21 = closest_point_map(r, m1);
  return p;
}

/// The push-forward error of SPEC 6 on mesh 2: the cross of mesh 1 at the preimage of each
/// face of mesh 2, pushed by dD, against the cross of mesh 2.
static CCF::Angle_error_summary pushforward_error(const Pair& p, const CCF::Cross_field_shape& s1,
                                                  const CCF::Cross_field& f1, const CCF::Cross_field_shape& s2,
                                                  const CCF::Cross_field& f2)
{
  CCF::internal::Closest_surface_point<Mesh, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> > cp(p.m1, p.m1.points());
  std::vector<Eigen::Vector3d> pushed(num_faces(p.r));
  for(auto g : faces(p.r)) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(auto v : vertices_around_face(halfedge(g, p.r), p.r)) c += E(p.r.point(v)) / 3.;
    Mesh::Face_index f;
    cp.query(c, get(boost::vertex_index, p.m1), nullptr, &f);
    const Eigen::Vector3d u = s1.frames().to_vector(int(f), f1.crosses[int(f)]);
    pushed[int(g)] = p.D.differential(c, u);
  }
  return CCF::pushforward_angle_error(s2, f2.crosses, [&](int g) { return pushed[g]; });
}

static int index_sum(const CCF::Cross_field& f)
{
  int s = 0;
  for(int i : f.indices) s += i;
  return s;
}


struct Pair_result
{
  CCF::Angle_error_summary on, off;
};

/// designs on the pair with and without consistency, checks Poincare-Hopf on both meshes,
/// and returns the push-forward errors
static Pair_result run_pair(const Pair& p, int basis_size, const std::string& name)
{
  const CCF::Cross_field_shape s1(p.m1), s2(p.m2);
  CCF::Design_options on, off;
  on.basis_size = basis_size;
  off.alpha_consistency = 0.;
  CCF::Design_report r_on, r_off;
  const auto f_on = CCF::design_consistent_cross_fields(s1, s2, p.map12, p.map21, on, r_on);
  const auto f_off = CCF::design_consistent_cross_fields(s1, s2, p.map12, p.map21, off, r_off);
  VERIFY(index_sum(f_on[0]) == 4 * euler_characteristic(p.m1) && index_sum(f_on[1]) == 4 * euler_characteristic(p.m2),
        name + ": Poincare-Hopf on both meshes");
  Pair_result res;
  res.on = pushforward_error(p, s1, f_on[0], s2, f_on[1]);
  res.off = pushforward_error(p, s1, f_off[0], s2, f_off[1]);
  std::cout << name << " (" << num_vertices(p.m1) << " and " << num_vertices(p.m2) << " vertices, basis "
            << (basis_size ? std::to_string(basis_size) : std::string("full")) << "): push-forward median "
            << res.on.median << " vs " << res.off.median << " deg with alpha_c = 0; above 10 deg " << res.on.area_above_10
            << " vs " << res.off.area_above_10 << "; " << r_on.solve.iterations << " CG iterations" << std::endl;
  return res;
}

// ---------------------------------------------------------------------------------------

static void test_conformal_pair()
{
  const Mesh m1 = load("cow.off");
  const Pair p = make_pair_of(m1, remeshed(m1, 1.));
  const Pair_result r = run_pair(p, 0, "cow pair");
  VERIFY(r.on.median < 0.5 * r.off.median, "consistency halves the median push-forward error at least");
  VERIFY(r.on.area_above_10 < 0.5 * r.off.area_above_10, "consistency halves the area above 10 degrees at least");
  // in a reduced basis the gain rests on the eigenfunctions corresponding, which a map that
  // changes sizes 4x only partly keeps
  const Pair_result q = run_pair(p, 100, "cow pair");
  VERIFY(q.on.median < 0.8 * q.off.median, "reduced basis: consistency lowers the median push-forward error");
}

static void test_genus_one_pair()
{
  const Mesh m1 = load("knot1.off");
  const Pair p = make_pair_of(m1, remeshed(m1, 1.));
  const Pair_result r = run_pair(p, 0, "knot pair (genus 1)");
  VERIFY(r.on.median < 0.7 * r.off.median, "genus 1: consistency lowers the median push-forward error by 30% at least");
  VERIFY(r.on.area_above_10 <= r.off.area_above_10, "genus 1: no more area above 10 degrees");
}

static void test_vertex_counts_differ_by_three()
{
  const Mesh m1 = load("cow.off");
  const Pair p = make_pair_of(m1, remeshed(m1, 3.));
  VERIFY(num_vertices(p.m2) > 2.5 * num_vertices(p.m1), "mesh 2 has about three times the vertices of mesh 1");
  const Pair_result r = run_pair(p, 0, "cow pair 1:3");
  VERIFY(r.on.median < 0.5 * r.off.median, "1:3: consistency halves the median push-forward error at least");
}

/// The reduced basis approaches the full basis as it grows (the paper's Fig. 14): the
/// symmetry error of the cow with one side remeshed finer, k = 10, 50, 100, 200.
static void test_reduced_basis_convergence()
{
  const Mesh m = asymmetric_cow(0.6 * mean_edge_length(load("cow.off")));
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 2);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, plane);
  const CCF::Cross_field_shape s(m);
  auto error = [&](double ac, int k) {
    CCF::Design_options o;
    o.alpha_consistency = ac;
    o.basis_size = k;
    CCF::Design_report r;
    const CCF::Cross_field f = CCF::design_symmetric_cross_field(s, phi, o, r);
    const CCF::Angle_error_summary e = CCF::symmetry_angle_error(s, f.crosses, plane);
    std::cout << "cow (" << num_vertices(m) << " vertices), basis " << (k ? std::to_string(k) : std::string("full"))
              << ", alpha_c " << ac << ": median " << e.median << " deg, above 10 deg " << e.area_above_10 << ", "
              << r.solve.iterations << " CG iterations, residual " << r.solve.residual << std::endl;
    return e.median;
  };
  const double off = error(0., 0), full = error(0.9, 0);
  std::vector<double> e;
  for(int k : {10, 50, 100, 200}) e.push_back(error(0.9, k));
  VERIFY(e[0] < off, "k = 10 already beats alpha_c = 0");
  for(std::size_t i = 1; i < e.size(); ++i) VERIFY(e[i] < e[i - 1] * 1.05, "the error does not grow with k");
  VERIFY(e.back() < 0.75 * e.front(), "k = 200 is well below k = 10");
  VERIFY(std::abs(e.back() - full) < 0.35 * (off - full), "k = 200 is close to the full basis");
}

/// vertices within r rings of v, and their ring distances
static std::vector<int> ring(const std::vector<std::vector<int> >& adj, int v, int r, std::vector<double>* distance)
{
  std::vector<int> out{v};
  std::map<int, int> depth{{v, 0}};
  std::queue<int> q;
  q.push(v);
  while(!q.empty()) {
    const int a = q.front();
    q.pop();
    if(depth[a] == r) continue;
    for(int b : adj[a])
      if(!depth.count(b)) {
        depth[b] = depth[a] + 1;
        out.push_back(b);
        q.push(b);
      }
  }
  distance->clear();
  for(int x : out) distance->push_back(depth[x]);
  return out;
}

/// `exact` with noise: every vertex goes to a random vertex within `rings` rings of the
/// nearest vertex of its true image (Gaussian weights in the ring distance, sigma = rings / 2)
static CCF::Pointwise_map noisy_vertex_map(const Mesh& m, const CCF::Pointwise_map& exact, int rings, std::mt19937& rng)
{
  std::vector<std::vector<int> > adj(num_vertices(m));
  for(auto e : edges(m)) {
    const int a = int(source(e, m)), b = int(target(e, m));
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  CCF::Pointwise_map phi;
  phi.number_of_target_vertices = exact.number_of_target_vertices;
  for(const CCF::Surface_point& s : exact.images) {
    int best = 0;
    for(int i = 1; i < 3; ++i)
      if(s.weights[i] > s.weights[best]) best = i;
    std::vector<double> weight;
    const std::vector<int> r = ring(adj, s.vertices[best], rings, &weight);
    for(double& x : weight) x = std::exp(-x * x / (0.5 * rings * rings));
    phi.images.push_back(CCF::Surface_point::at_vertex(r[std::discrete_distribution<int>(weight.begin(), weight.end())(rng)]));
  }
  return phi;
}

/// Noisy symmetry maps (the paper's Fig. 15): every vertex goes to a random vertex within
/// 2 or 4 rings of its true image (Gaussian weights in the ring distance). The reduced
/// basis keeps much of the gain of the exact map where the full basis, which trusts every
/// vertex, loses it.
static void test_noisy_maps()
{
  const Mesh m = asymmetric_cow(0.6 * mean_edge_length(load("cow.off")));
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 2);
  const CCF::Pointwise_map exact = CCF::reflection_symmetry_map(m, plane);
  std::mt19937 rng(7);
  auto noisy = [&](int rings) { return noisy_vertex_map(m, exact, rings, rng); };
  const CCF::Cross_field_shape s(m);
  auto error = [&](const CCF::Pointwise_map& phi, double ac, int k, const std::string& name) {
    CCF::Design_options o;
    o.alpha_consistency = ac;
    o.basis_size = k;
    CCF::Design_report r;
    const CCF::Angle_error_summary e =
        CCF::symmetry_angle_error(s, CCF::design_symmetric_cross_field(s, phi, o, r).crosses, plane);
    std::cout << name << ", basis " << (k ? std::to_string(k) : std::string("full")) << ", alpha_c " << ac << ": median "
              << e.median << " deg, above 10 deg " << e.area_above_10 << std::endl;
    return e;
  };
  const int k = 100;
  const CCF::Angle_error_summary off = error(exact, 0., 0, "no map");
  const CCF::Angle_error_summary e0 = error(exact, 0.9, k, "exact map");
  // the 2-ring noise on three draws, their mean median error: one draw decides the share of
  // the gain kept to within about 0.1 (the remeshed side of the cow, and so its noise, change
  // with the last bits of the build)
  double e2 = 0.;
  for(int draw = 0; draw < 3; ++draw) e2 += error(noisy(2), 0.9, k, "2-ring noise, draw " + std::to_string(draw)).median / 3.;
  const CCF::Pointwise_map n4 = noisy(4);
  const CCF::Angle_error_summary e4 = error(n4, 0.9, k, "4-ring noise");
  const CCF::Angle_error_summary f4 = error(n4, 0.9, 0, "4-ring noise");
  std::cout << "2-ring noise keeps " << (off.median - e2) / (off.median - e0.median) << " of the gain" << std::endl;
  VERIFY(e0.median < off.median, "the exact map gains in the reduced basis");
  VERIFY(e2 < e0.median + 0.6 * (off.median - e0.median), "2-ring noise keeps 40% of the gain (reduced basis)");
  VERIFY(e2 < off.median, "2-ring noise still beats alpha_c = 0 (reduced basis)");
  VERIFY(e4.median < 0.5 * f4.median, "with 4-ring noise the reduced basis halves the error of the full basis");
}

/// Functional maps: the reduction of the identity is the identity, the file round trip
/// keeps the map and its bases, the spectral nearest neighbour recovers the identity, and
/// the inverse pointwise map of the identity is the identity.
static void test_functional_maps()
{
  const Mesh m = load("cow.off");
  const CCF::Cross_field_shape s(m);
  const int n = int(num_vertices(m)), k = 30;
  CCF::Pointwise_map id;
  id.number_of_target_vertices = n;
  for(int v = 0; v < n; ++v) id.images.push_back(CCF::Surface_point::at_vertex(v));
  const auto B = std::make_shared<const CCF::Laplace_beltrami_basis>(s.laplace_beltrami_basis(k).first(k));
  const CCF::Functional_map fm = CCF::reduced_functional_map(CCF::pull_back_matrix(id), B, B);
  VERIFY((fm.C - Eigen::MatrixXd::Identity(k, k)).cwiseAbs().maxCoeff() < 1e-8, "the identity reduces to the identity");
  std::stringstream io;
  CCF::IO::write_functional_map(io, fm);
  CCF::Functional_map back;
  std::string error;
  try {
    back = CCF::IO::read_functional_map(io, "identity.fmap", s.vertex_mass(), s.vertex_mass());
  } catch(const CCF::IO::Read_error& e) {
    error = e.what();
  }
  VERIFY(error.empty() && back.source_basis && back.target_basis, "the file reads back: " + error);
  VERIFY(error.empty() && (back.C - fm.C).norm() < 1e-12 &&
             (back.source_basis->eigenfunctions() - B->eigenfunctions()).norm() < 1e-10,
         "the file keeps the map and the basis");
  // cut after 5 characters of line `cut` (1 header line, k rows of C, then the source basis)
  const std::string text = io.str();
  const std::size_t cut = std::size_t(k) + 11;
  std::size_t cut_at = 0;
  for(std::size_t l = 1; l < cut; ++l) cut_at = text.find('\n', cut_at) + 1;
  std::stringstream broken(text.substr(0, cut_at + 5) + "\n");
  std::size_t line = 0;
  try {
    CCF::IO::read_functional_map(broken, "broken.fmap", s.vertex_mass(), s.vertex_mass());
  } catch(const CCF::IO::Read_error& e) {
    line = e.line_number();
    error = e.what();
  }
  VERIFY(line == cut && error.find("broken.fmap:" + std::to_string(cut) + ": ") == 0,
         "a truncated file is refused with its line: " + error);
  const CCF::Pointwise_map nn = CCF::pointwise_map_from_functional_map(fm);
  int same = 0;
  for(int v = 0; v < n; ++v) same += (nn.images[v].vertices[0] == v);
  VERIFY(same > 0.95 * n, "the spectral nearest neighbour of the identity is the identity (" + std::to_string(same) +
                             " of " + std::to_string(n) + ")");
  const CCF::Pointwise_map inv = CCF::inverse_pointwise_map(s.mesh(), s.mesh(), id);
  double worst = 0.;
  for(int v = 0; v < n; ++v) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    for(int i = 0; i < 3; ++i) x += inv.images[v].weights[i] * s.mesh().points[inv.images[v].vertices[i]];
    worst = (std::max)(worst, (x - s.mesh().points[v]).norm());
  }
  VERIFY(worst < 1e-9, "the inverse of the identity is the identity");
  // the pseudo-inverse of an orthogonal map is its transpose
  CCF::Functional_map rot = fm;
  rot.C = Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(k, k)).householderQ();
  VERIFY((CCF::inverse_functional_map(rot).C - rot.C.transpose()).norm() < 1e-10, "inverse of an orthogonal map");
}

/// The reduced term on a pair: its matrix-free product is symmetric and gives its energy;
/// the homogeneous problem (alpha_l = 0) gives a nonzero field with the right index sum.
static void test_reduced_term()
{
  const Mesh m1 = load("eight.off");
  const Pair p = make_pair_of(m1, remeshed(m1, 2.));
  const CCF::Cross_field_shape s1(p.m1), s2(p.m2);
  const int k = 20;
  const auto B1 = std::make_shared<const CCF::Laplace_beltrami_basis>(s1.laplace_beltrami_basis(k).first(k));
  const auto B2 = std::make_shared<const CCF::Laplace_beltrami_basis>(s2.laplace_beltrami_basis(k).first(k));
  const CCF::Functional_map C12 = CCF::reduced_functional_map(CCF::pull_back_matrix(p.map21), B1, B2);
  Eigen::MatrixXd F;
  Eigen::VectorXd w;
  double strength;
  CCF::internal::reduced_test_functions(*B1, k, F, w, strength);
  const int n1 = s1.number_of_faces(), n2 = s2.number_of_faces();
  const CCF::Consistency_shape c1{&s1.mesh(), &s1.frames(), &s1.interpolation(), &s1.vertex_mass(), 0};
  const CCF::Consistency_shape c2{&s2.mesh(), &s2.frames(), &s2.interpolation(), &s2.vertex_mass(), 2 * n1};
  const CCF::Reduced_basis_consistency_term term(c1, c2, C12.C, B1->eigenfunctions(), B2->eigenfunctions(), F, w, strength);
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  Eigen::VectorXd x(2 * (n1 + n2)), y(2 * (n1 + n2));
  for(int i = 0; i < x.size(); ++i) {
    x(i) = g(rng);
    y(i) = g(rng);
  }
  Eigen::VectorXd Hx = Eigen::VectorXd::Zero(x.size()), Hy = Eigen::VectorXd::Zero(x.size());
  term.apply(1., x, Hx);
  term.apply(1., y, Hy);
  VERIFY(std::abs(y.dot(Hx) - x.dot(Hy)) < 1e-9 * std::abs(y.dot(Hx)), "the reduced Hessian product is symmetric");
  VERIFY(std::abs(0.5 * x.dot(Hx) - term.energy(x)) < 1e-9 * term.energy(x), "the reduced product gives the energy");
  // the isotropic diagonal is half the trace of the diagonal blocks: check one face
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n1 + n2);
  term.add_isotropic_diagonal(1., d);
  for(int f : {0, n1 / 2, n1 + 3}) {
    double trace = 0.;
    for(int c = 0; c < 2; ++c) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(x.size()), He = Eigen::VectorXd::Zero(x.size());
      e(2 * f + c) = 1.;
      term.apply(1., e, He);
      trace += He(2 * f + c);
    }
    VERIFY(std::abs(0.5 * trace - d(f)) < 1e-9 * std::abs(trace), "isotropic diagonal of face " + std::to_string(f));
  }
  // with (almost) the whole basis the reduced energy is the full one, for the same test
  // functions: eight.off has 315 vertices, the basis keeps 314 of the 315 eigenfunctions
  {
    const int n = s1.number_of_vertices(), kk = n - 1, mt = 10;
    const auto Bk = std::make_shared<const CCF::Laplace_beltrami_basis>(s1.laplace_beltrami_basis(kk).first(kk));
    const CCF::Pointwise_map mirror = CCF::reflection_symmetry_map(p.m1, CCF::axis_reflection_plane(p.m1, 0));
    const CCF::Sparse_matrix Cf = CCF::pull_back_matrix(mirror);
    const CCF::Functional_map Cr = CCF::reduced_functional_map(Cf, Bk, Bk);
    Eigen::MatrixXd Ff = Bk->eigenfunctions().middleCols(1, mt), Fr = Eigen::MatrixXd::Zero(kk, mt);
    Eigen::VectorXd wt(mt);
    for(int i = 0; i < mt; ++i) {
      Fr(i + 1, i) = 1.;
      wt(i) = 1. / Bk->eigenvalues()(i + 1);
    }
    const CCF::Consistency_shape c0{&s1.mesh(), &s1.frames(), &s1.interpolation(), &s1.vertex_mass(), 0};
    const CCF::Full_basis_consistency_term full(c0, c0, Cf, Ff, wt, 1.);
    const CCF::Reduced_basis_consistency_term reduced(c0, c0, Cr.C, Bk->eigenfunctions(), Bk->eigenfunctions(), Fr, wt, 1.);
    Eigen::VectorXd z(2 * n1);
    for(int i = 0; i < z.size(); ++i) z(i) = g(rng);
    const double ef = full.energy(z), er = reduced.energy(z);
    std::cout << "full energy " << ef << ", reduced energy with " << kk << " of " << n << " functions " << er << std::endl;
    VERIFY(std::abs(ef - er) < 0.02 * ef, "the reduced energy tends to the full energy as the basis grows");
  }
  CCF::Design_options o;
  o.alpha_alignment = 0.;
  o.basis_size = k;
  CCF::Design_report r;
  const auto f = CCF::design_consistent_cross_fields(s1, s2, p.map12, p.map21, o, r);
  VERIFY(r.solve.homogeneous_blocks == 1 && f[0].power.norm() > 0. && f[1].power.norm() > 0.,
        "alpha_l = 0: the smallest eigenvector on the pair, not the zero field");
  VERIFY(index_sum(f[0]) == 4 * euler_characteristic(p.m1) && index_sum(f[1]) == 4 * euler_characteristic(p.m2),
        "alpha_l = 0: Poincare-Hopf on both meshes (genus 2)");
}

/// The FaceGraph entry point of a pair (issue 15): a Surface_mesh and a Polyhedron_3, crosses
/// as Vector_3 per face and indices per vertex, the same field as the entry on shapes; an
/// empty map from 2 to 1 is derived by inverse_pointwise_map().
static void test_face_graph_pair()
{
  typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
  const Mesh m1 = load("knot1.off");
  const Pair p = make_pair_of(m1, remeshed(m1, 1.));
  Polyhedron q;
  CGAL::copy_face_graph(p.m2, q);
  CGAL::set_halfedgeds_items_id(q);
  // the map into q: closest points on r, whose vertices q has in the same order
  const CCF::Cross_field_shape s1(p.m1), sq(q);
  const CCF::Pointwise_map& map1q = p.map12;
  Mesh m1d = p.m1;
  auto c1 = m1d.add_property_map<Mesh::Face_index, K::Vector_3>("f:c").first;
  auto i1 = m1d.add_property_map<Mesh::Vertex_index, double>("v:i").first;
  auto c2 = boost::make_vector_property_map<K::Vector_3>(get(boost::face_index, q));
  auto i2 = boost::make_vector_property_map<double>(get(boost::vertex_index, q));
  Mesh m1c = p.m1;
  auto c1c = m1c.add_property_map<Mesh::Face_index, K::Vector_3>("f:c").first;
  auto i1c = m1c.add_property_map<Mesh::Vertex_index, double>("v:i").first;
  // 1. explicit maps, both directions, against the entry on shapes
  const CCF::Pointwise_map mapq1 = CCF::inverse_pointwise_map(s1.mesh(), sq.mesh(), map1q);
  const CCF::Design_report r = CCF::design_consistent_cross_fields(
      m1c, q, map1q, mapq1, c1c, i1c, c2, i2, CCF::parameters::number_of_threads(1).alpha_consistency(0.9));
  CCF::Design_report rs;
  const auto f = CCF::design_consistent_cross_fields(s1, sq, map1q, mapq1,
                                                     CCF::parameters::number_of_threads(1).alpha_consistency(0.9), rs);
  double worst = 0., sum1 = 0., sum2 = 0.;
  int fi = 0;
  for(auto fd : faces(m1c)) {
    const K::Vector_3 a = c1c[fd];
    const Eigen::Vector3d b = s1.frames().to_vector(fi, f[0].crosses[fi]);
    worst = std::max(worst, CCF::cross_angle_degrees(s1.frames().to_complex(fi, E(CGAL::ORIGIN + a)),
                                                     s1.frames().to_complex(fi, b)));
    ++fi;
  }
  fi = 0;
  for(auto fd : faces(q)) {
    const K::Vector_3 a = get(c2, fd);
    const Eigen::Vector3d b = sq.frames().to_vector(fi, f[1].crosses[fi]);
    worst = std::max(worst, CCF::cross_angle_degrees(sq.frames().to_complex(fi, E(CGAL::ORIGIN + a)),
                                                     sq.frames().to_complex(fi, b)));
    ++fi;
  }
  for(auto v : vertices(m1c)) sum1 += i1c[v];
  for(auto v : vertices(q)) sum2 += get(i2, v);
  VERIFY(worst < 1e-9, "the FaceGraph pair entry writes the field of the entry on shapes (largest difference " +
                           std::to_string(worst) + " degrees)");
  VERIFY(std::abs(sum1) < 1e-12 && std::abs(sum2) < 1e-12, "Poincare-Hopf on both meshes (genus 1: index sums 0)");
  VERIFY(r.solve.iterations == rs.solve.iterations, "the same solve");
  // 2. no map from 2 to 1: derived from the map from 1 to 2, the same field
  const CCF::Design_report r2 = CCF::design_consistent_cross_fields(
      m1d, q, map1q, CCF::Pointwise_map(), c1, i1, c2, i2, CCF::parameters::alpha_consistency(0.9).number_of_threads(1));
  bool same = true;
  for(auto fd : faces(m1d)) same = same && c1[fd] == c1c[fd];
  VERIFY(same && r2.solve.iterations == r.solve.iterations, "an empty map from 2 to 1 is derived by inverse_pointwise_map()");
  // 3. the kernel's Plane_3 at the interface of the reflection plane
  const CCF::Reflection_plane plane(K::Plane_3(K::Point_3(1., 2., 3.), K::Vector_3(0., 0., 2.)));
  VERIFY((plane.normal - Eigen::Vector3d::UnitZ()).norm() < 1e-15 && std::abs(plane.point.z() - 3.) < 1e-15,
         "a Reflection_plane from a Plane_3");
  const K::Plane_3 back = plane.plane_3<K>();
  VERIFY(back.has_on(K::Point_3(5., -7., 3.)) && back.orthogonal_vector() == K::Vector_3(0., 0., 1.),
         "a Reflection_plane as a Plane_3");
  const CCF::Reflection_plane axis = CCF::axis_reflection_plane(m1d, 2);
  const K::Plane_3 kernel_plane(K::Point_3(axis.point.x(), axis.point.y(), axis.point.z()), K::Vector_3(0., 0., 1.));
  const CCF::Pointwise_map by_plane_3 = CCF::reflection_symmetry_map(m1d, kernel_plane);
  const CCF::Pointwise_map by_reflection_plane = CCF::reflection_symmetry_map(m1d, axis);
  bool same_map = by_plane_3.images.size() == num_vertices(m1d) && axis.normal == Eigen::Vector3d::UnitZ();
  for(std::size_t v = 0; same_map && v < by_plane_3.images.size(); ++v)
    same_map = by_plane_3.images[v].vertices == by_reflection_plane.images[v].vertices &&
               (Eigen::Vector3d(by_plane_3.images[v].weights.data()) -
                Eigen::Vector3d(by_reflection_plane.images[v].weights.data())).norm() < 1e-12;
  VERIFY(same_map, "reflection_symmetry_map() takes the kernel's Plane_3 as it is");
}

/// pointwise_map_quality(): the identity is conformal (Dirichlet ratio 1, nothing distorted
/// or folded, round trip 0); the known conformal pair stays near that although its scale
/// varies about 4x, and so does the mirror self-map; a map of 4-ring noise, a map torn along
/// a plane and a map that folds one half onto the other do not; the measures do not change
/// under a rigid motion and a scaling of a mesh.
static void test_map_quality()
{
  const Mesh m1 = load("cow.off");
  const CCF::Cross_field_shape s1(m1);
  const int n = int(num_vertices(m1));
  auto print = [](const std::string& name, const CCF::Pointwise_map_quality& q) {
    std::cout << name << ": Dirichlet ratio " << q.dirichlet_ratio << ", distorted area " << q.distorted_area
              << ", folded area " << q.folded_area << ", median stretch " << q.median_stretch << ", round trip "
              << q.round_trip_distance << std::endl;
  };
  CCF::Pointwise_map id;
  id.number_of_target_vertices = n;
  for(int v = 0; v < n; ++v) id.images.push_back(CCF::Surface_point::at_vertex(v));
  const CCF::Pointwise_map_quality qi = CCF::pointwise_map_quality(s1.mesh(), s1.mesh(), id, &id);
  print("identity", qi);
  VERIFY(std::abs(qi.dirichlet_ratio - 1.) < 1e-9 && qi.distorted_area == 0. && qi.folded_area == 0. &&
             qi.round_trip_distance < 1e-15 && std::abs(qi.median_stretch - 1.) < 1e-12,
         "the identity is a conformal bijection");

  const Pair p = make_pair_of(m1, remeshed(m1, 1.));
  const CCF::Cross_field_shape s2(p.m2);
  const CCF::Pointwise_map_quality q12 = CCF::pointwise_map_quality(s1.mesh(), s2.mesh(), p.map12, &p.map21);
  const CCF::Pointwise_map_quality q21 = CCF::pointwise_map_quality(s2.mesh(), s1.mesh(), p.map21, &p.map12);
  print("conformal pair, 1 to 2", q12);
  print("conformal pair, 2 to 1", q21);
  VERIFY(q12.dirichlet_ratio < 1.2 && q21.dirichlet_ratio < 1.2 && q12.dirichlet_ratio > 0.9 && q21.dirichlet_ratio > 0.9,
         "the conformal pair has a Dirichlet ratio near 1 both ways");
  VERIFY(q12.distorted_area < 0.01 && q21.distorted_area < 0.01 && q12.folded_area < 0.01 && q21.folded_area < 0.01,
         "and under 1% of distorted and of folded area");
  VERIFY(q12.round_trip_distance < 0.005 && q21.round_trip_distance < 0.005,
         "and round trips within 0.005 of the root of the area");

  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m1, 2);
  const CCF::Pointwise_map mirror = CCF::reflection_symmetry_map(m1, plane);
  const CCF::Pointwise_map_quality qs = CCF::pointwise_map_quality(s1.mesh(), s1.mesh(), mirror, &mirror);
  print("mirror", qs);
  VERIFY(qs.dirichlet_ratio < 1.1 && qs.distorted_area < 0.01 && qs.folded_area < 0.01 && qs.round_trip_distance < 0.005,
         "the mirror self-map of the cow: reversing every face is not a fold");

  std::mt19937 rng(11);
  const CCF::Pointwise_map_quality qn = CCF::pointwise_map_quality(s1.mesh(), s1.mesh(), noisy_vertex_map(m1, id, 4, rng));
  print("4-ring noise", qn);
  VERIFY(qn.dirichlet_ratio > 4. && qn.distorted_area > 0.1 && qn.round_trip_distance == -1.,
         "a map of 4-ring noise: a Dirichlet ratio above 4 and a tenth of the area distorted");

  // torn: the side z > 0 turned by 20 degrees about the normal of the plane, the other kept
  Mesh turned = m1;
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(-20. * CGAL_PI / 180., plane.normal).toRotationMatrix();
  for(auto v : vertices(turned)) {
    const Eigen::Vector3d y = plane.point + turn * (E(turned.point(v)) - plane.point);
    turned.point(v) = K::Point_3(y.x(), y.y(), y.z());
  }
  const CCF::Pointwise_map along = closest_point_map(m1, turned); // x -> the point of m1 turned by 20 degrees
  CCF::Pointwise_map torn = id, folded = id;
  for(int v = 0; v < n; ++v)
    if((E(m1.point(Mesh::Vertex_index(v))) - plane.point).dot(plane.normal) > 0.) {
      torn.images[v] = along.images[v];
      folded.images[v] = mirror.images[v];
    }
  const CCF::Pointwise_map_quality qt = CCF::pointwise_map_quality(s1.mesh(), s1.mesh(), torn);
  const CCF::Pointwise_map_quality qf = CCF::pointwise_map_quality(s1.mesh(), s1.mesh(), folded);
  print("torn", qt);
  print("folded", qf);
  VERIFY(qt.distorted_area > 0.005 && qt.distorted_area < 0.2 && qt.dirichlet_ratio > 1.2,
         "a map torn along a plane: the faces across the tear are distorted");
  VERIFY(qf.folded_area > 0.4 && qf.distorted_area < 0.01,
         "a map that folds one half onto the other: about half the area folded, little distorted");

  // a rigid motion and a scaling of mesh 2
  Mesh moved = p.m2;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1., 2., 3.).normalized()).toRotationMatrix();
  for(auto v : vertices(moved)) {
    const Eigen::Vector3d y = 3.5 * (rotation * E(moved.point(v))) + Eigen::Vector3d(1., -2., 5.);
    moved.point(v) = K::Point_3(y.x(), y.y(), y.z());
  }
  const CCF::Cross_field_shape s2m(moved);
  const CCF::Pointwise_map_quality qm12 = CCF::pointwise_map_quality(s1.mesh(), s2m.mesh(), p.map12, &p.map21);
  const CCF::Pointwise_map_quality qm21 = CCF::pointwise_map_quality(s2m.mesh(), s1.mesh(), p.map21, &p.map12);
  auto same = [](const CCF::Pointwise_map_quality& a, const CCF::Pointwise_map_quality& b) {
    auto close = [](double x, double y) { return std::abs(x - y) <= 1e-9 * std::max(1., std::abs(y)); };
    return close(a.dirichlet_ratio, b.dirichlet_ratio) && close(a.distorted_area, b.distorted_area) &&
           close(a.folded_area, b.folded_area) && close(a.median_stretch, b.median_stretch) &&
           close(a.round_trip_distance, b.round_trip_distance);
  };
  print("conformal pair, 1 to 2, mesh 2 moved", qm12);
  print("conformal pair, 2 to 1, mesh 2 moved", qm21);
  VERIFY(same(qm12, q12) && same(qm21, q21), "the measures do not change under a rigid motion and a scaling of a mesh");

  bool refused = false;
  try {
    CCF::pointwise_map_quality(s2.mesh(), s1.mesh(), p.map12);
  } catch(const CCF::Invalid_input& e) {
    refused = std::string(e.what()).find("pointwise_map_quality(): the map") != std::string::npos;
  }
  VERIFY(refused, "a map that does not fit the meshes is refused");
}

int main(int argc, char** argv)
{
  const std::map<std::string, std::function<void()> > cases = {
      {"conformal_pair", test_conformal_pair},
      {"genus_one_pair", test_genus_one_pair},
      {"vertex_counts_differ_by_three", test_vertex_counts_differ_by_three},
      {"reduced_basis_convergence", test_reduced_basis_convergence},
      {"noisy_maps", test_noisy_maps},
      {"functional_maps", test_functional_maps},
      {"reduced_term", test_reduced_term},
      {"face_graph_pair", test_face_graph_pair},
      {"map_quality", test_map_quality}};
  return run_test_case(argc, argv, cases);
}
