// Tests of the cross field design (issue 2). Every check runs in every build type.
//
//   test_cross_fields <case> <data directory>
//
// Each case checks a property that a wrong implementation would break: Poincare-Hopf,
// invariance under a change of the face frames (Proposition 1), under rigid motion and
// scaling, convergence under refinement, known indices on a planar field, the assembled
// consistency Hessian against the energy evaluated term by term, two FaceGraph models
// giving the same field, the gain of consistency on a mirror-symmetric real mesh whose
// triangulation is not symmetric, and the field at the solver's default tolerance against
// the converged one.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include "test_support.h"

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>
#include <CGAL/Consistent_cross_fields/IO/field_files.h>
#include <CGAL/Consistent_cross_fields/IO/map_files.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>

namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;


static CCF::Cross_field design(const Mesh& m, const CCF::Pointwise_map& phi, double ac, double al,
                               CCF::Design_report& r)
{
  CCF::Cross_field_shape shape(m);
  CCF::Design_options o;
  o.alpha_consistency = ac;
  o.alpha_alignment = al;
  return CCF::design_symmetric_cross_field(shape, phi, o, r);
}

// world-space cross of every face
static std::vector<Eigen::Vector3d> world_crosses(const CCF::Cross_field_shape& s, const CCF::Cross_field& f)
{
  std::vector<Eigen::Vector3d> out(f.crosses.size());
  for(std::size_t i = 0; i < out.size(); ++i) out[i] = s.frames().to_vector(int(i), f.crosses[i]);
  return out;
}

// largest angle (degrees, modulo 90) between the crosses of two fields on the same mesh
static double max_cross_difference(const CCF::Cross_field_shape& s, const std::vector<Eigen::Vector3d>& a,
                                   const std::vector<Eigen::Vector3d>& b)
{
  double worst = 0.;
  for(int f = 0; f < s.number_of_faces(); ++f)
    worst = std::max(worst, CCF::cross_angle_degrees(s.frames().to_complex(f, a[f]), s.frames().to_complex(f, b[f])));
  return worst;
}

static void test_poincare_hopf()
{
  for(const std::string name : {"sphere966.off", "knot1.off", "eight.off"}) {
    const Mesh m = load(name);
    for(double al : {0.01, 0.}) {
      CCF::Design_report r;
      const CCF::Cross_field f = design(m, CCF::Pointwise_map(), 0., al, r);
      int sum = 0;
      for(int i : f.indices) sum += i;
      VERIFY(sum == 4 * euler_characteristic(m),
            name + " alpha_l=" + std::to_string(al) + ": index sum " + std::to_string(sum / 4.) +
                " = Euler characteristic " + std::to_string(euler_characteristic(m)));
      VERIFY(f.power.norm() > 0. && r.solve.success, name + ": the field is not zero");
      if(al == 0.) VERIFY(r.solve.homogeneous_blocks == 1, name + ": alpha_l = 0 solved as an eigenproblem");
    }
  }
  // with consistency on too (genus 2 and a symmetric sphere)
  const Mesh m = load("sphere966.off");
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 0));
  CCF::Design_report r;
  const CCF::Cross_field f = design(m, phi, 0.9, 0.01, r);
  int sum = 0;
  for(int i : f.indices) sum += i;
  VERIFY(sum == 8, "sphere with consistency: index sum 2");
}

// The index geometry shared by many index computations on one mesh
// (internal::index_geometry()): the angle defects sum to 2 pi times the Euler characteristic
// on closed meshes (Gauss-Bonnet), and the indices computed with it are those computed without
// it, bit for bit, for random fields with many singularities (which still sum to the Euler
// characteristic: Poincare-Hopf holds for any field), on closed meshes and with a boundary
static void test_index_geometry()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for(const std::string name : {"sphere966.off", "knot1.off", "eight.off", "mushroom.off"}) {
    const Mesh m = load(name);
    const CCF::Cross_field_shape s(m);
    const CCF::Triangle_mesh_arrays& a = s.mesh();
    const CCF::internal::Index_geometry g = CCF::internal::index_geometry(a, s.frames());
    bool closed = true;
    for(char b : a.vertex_on_boundary) closed = closed && !b;
    double defects = 0.;
    int known = 0;
    for(double d : g.fans.angle_defects)
      if(!std::isnan(d)) {
        defects += d;
        ++known;
      }
    if(closed)
      VERIFY(std::abs(defects - 2. * M_PI * euler_characteristic(m)) < 1e-9 && known == a.number_of_vertices(),
             name + ": the angle defects sum to 2 pi times the Euler characteristic");
    else
      VERIFY(known < a.number_of_vertices(), name + ": no angle defect on the boundary");
    std::vector<CCF::Complex> z(a.number_of_faces());
    for(CCF::Complex& c : z) c = std::polar(1., angle(rng));
    const std::vector<std::array<int, 3> > jumps = CCF::internal::nearest_period_jumps(a, s.frames(), z);
    VERIFY(jumps == CCF::internal::nearest_period_jumps(a, s.frames(), z, &g), name + ": the same period jumps");
    const std::vector<int> without = CCF::internal::quarter_indices_with_jumps(a, s.frames(), z, jumps);
    const std::vector<int> with = CCF::internal::quarter_indices_with_jumps(a, s.frames(), z, jumps, &g);
    int singular = 0, sum = 0;
    for(int i : with) {
      singular += i != 0;
      sum += i;
    }
    VERIFY(with == without && singular > 50,
           name + ": the same indices of a random field (" + std::to_string(singular) + " singularities)");
    if(closed) VERIFY(sum == 4 * euler_characteristic(m), name + ": the random field's indices sum to the Euler characteristic");
    // a new field on every third face and new period jumps on the edges of every fifth one:
    // computed again at the vertices of those faces only, the indices are those of the whole
    std::vector<CCF::Complex> z2 = z;
    std::vector<std::array<int, 3> > jumps2 = jumps;
    std::vector<char> changed(a.number_of_faces(), 0);
    for(int f = 0; f < a.number_of_faces(); f += 3) {
      z2[f] = std::polar(1., angle(rng));
      changed[f] = 1;
    }
    for(int f = 0; f < a.number_of_faces(); f += 5)
      for(int i = 0; i < 3; ++i) {
        const int h = a.neighbor[f][i];
        if(h < 0) continue;
        jumps2[f][i] = (jumps2[f][i] + 1) % 4; // both sides of the edge, one turn apart
        jumps2[h][a.neighbor_edge[f][i]] = (jumps2[h][a.neighbor_edge[f][i]] + 3) % 4;
        changed[f] = changed[h] = 1;
      }
    std::vector<int> updated = with;
    CCF::internal::update_quarter_indices_with_jumps(a, s.frames(), z2, jumps2,
                                                     CCF::internal::vertices_of_faces(a, changed, {}), g, updated);
    const std::vector<int> whole = CCF::internal::quarter_indices_with_jumps(a, s.frames(), z2, jumps2);
    VERIFY(updated == whole && updated != with, name + ": indices updated at the changed vertices are those of the whole");
  }
  // the angle of a relative to b without the division: arg(a / b), for far apart magnitudes too
  for(int k = 0; k < 1000; ++k) {
    const CCF::Complex a = std::polar(std::exp(20. * angle(rng)), angle(rng)), b = std::polar(std::exp(20. * angle(rng)), angle(rng));
    VERIFY(std::abs(CCF::internal::relative_angle(a, b) - std::arg(a / b)) < 1e-12, "relative_angle() is arg(a / b)");
  }
  VERIFY(CCF::internal::relative_angle(CCF::Complex(-1., 0.), CCF::Complex(1., 0.)) == M_PI &&
             CCF::internal::relative_angle(CCF::Complex(1e-200, 0.), CCF::Complex(0., 1e-200)) == -0.5 * M_PI,
         "relative_angle(): pi at the cut, and where the product underflows");
}

// A closed surface of 120 x 80 quads split in two (9482 vertices, beyond the sample of
// best_reflection_plane()): the ellipsoid of semi-axes 3, 2, 1 bent by z += 0.4 x + 0.3 y^2,
// a mirror symmetry across y = 0 and no other, moved by `rotation` and `shift`.
static Mesh bent_ellipsoid(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift)
{
  const int nu = 120, nv = 80;
  Mesh m;
  auto add = [&](double x, double y, double z) {
    const Eigen::Vector3d p(3. * x, 2. * y, z);
    const Eigen::Vector3d q = rotation * Eigen::Vector3d(p.x(), p.y(), p.z() + 0.4 * p.x() + 0.3 * p.y() * p.y()) + shift;
    return m.add_vertex(K::Point_3(q.x(), q.y(), q.z()));
  };
  const Mesh::Vertex_index south = add(0., 0., -1.), north = add(0., 0., 1.);
  std::vector<Mesh::Vertex_index> ring;
  for(int j = 1; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double theta = M_PI * j / nv - 0.5 * M_PI, phi = 2. * M_PI * i / nu;
      ring.push_back(add(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), std::sin(theta)));
    }
  auto at = [&](int j, int i) { return ring[(j - 1) * nu + (i % nu)]; };
  for(int i = 0; i < nu; ++i) {
    m.add_face(south, at(1, i + 1), at(1, i));
    m.add_face(north, at(nv - 1, i), at(nv - 1, i + 1));
    for(int j = 1; j + 1 < nv; ++j) {
      m.add_face(at(j, i), at(j, i + 1), at(j + 1, i + 1));
      m.add_face(at(j, i), at(j + 1, i + 1), at(j + 1, i));
    }
  }
  return m;
}

// best_reflection_plane() on a mesh larger than its sample: the plane of the symmetry, the
// best of the six candidates measured on every vertex, its mirror images on the surface; the
// same plane, moved with the mesh, after a rigid motion.
static void test_best_reflection_plane()
{
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Eigen::Matrix3d rotation = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  for(const bool moved : {false, true}) {
    const Eigen::Matrix3d r = moved ? rotation : Eigen::Matrix3d::Identity();
    const Mesh m = bent_ellipsoid(r, moved ? Eigen::Vector3d(5., -2., 1.) : Eigen::Vector3d::Zero());
    VERIFY(num_vertices(m) > 8192 && CGAL::is_closed(m), "a closed mesh beyond the sample");
    const CCF::Reflection_plane best = CCF::best_reflection_plane(m);
    const Eigen::Vector3d y = r * Eigen::Vector3d::UnitY();
    VERIFY(std::abs(best.normal.dot(y)) > 1. - 1e-9,
           std::string(moved ? "moved: " : "") + "the plane is the mirror plane y = 0 of the mesh");
    double d_best = 0.;
    CCF::reflection_symmetry_map(m, best, CGAL::parameters::default_values(), &d_best);
    // (through the centroid and along a principal axis when moved: both computed in floating point)
    std::ostringstream d_text;
    d_text << d_best;
    VERIFY(d_best < 1e-6, "its mirror images lie on the surface (mean distance " + d_text.str() + ", semi-axes 3, 2, 1)");
    // the other candidates, measured on every vertex, are not better
    const CCF::Reflection_plane base = CCF::axis_reflection_plane(m, 0);
    for(int a = 0; a < 3; ++a) {
      CCF::Reflection_plane c = base;
      c.normal = Eigen::Vector3d::Unit(a);
      double d = 0.;
      CCF::reflection_symmetry_map(m, c, CGAL::parameters::default_values(), &d);
      VERIFY(d >= d_best, "axis candidate " + std::to_string(a) + " is not better");
    }
  }
}

static void test_known_indices()
{
  // a planar disk, fan of 12 triangles around the origin, with the power field z (a +1/4
  // cross singularity at the center) and conj(z) (-1/4)
  Mesh m;
  std::vector<Mesh::Vertex_index> ring;
  const Mesh::Vertex_index c = m.add_vertex(K::Point_3(0, 0, 0));
  const int n = 12;
  for(int i = 0; i < n; ++i) ring.push_back(m.add_vertex(K::Point_3(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n), 0)));
  for(int i = 0; i < n; ++i) m.add_face(c, ring[i], ring[(i + 1) % n]);
  CCF::Cross_field_shape s(m);
  for(int sign : {1, -1}) {
    std::vector<CCF::Complex> u(s.number_of_faces());
    for(int f = 0; f < s.number_of_faces(); ++f) {
      const auto& M = s.mesh();
      const Eigen::Vector3d centroid = (M.corner(f, 0) + M.corner(f, 1) + M.corner(f, 2)) / 3.;
      // power vector of angle sign * polar angle, in world coordinates, then in the frame
      const double phi = sign * std::atan2(centroid.y(), centroid.x());
      const CCF::Complex frame_x = s.frames().to_complex(f, Eigen::Vector3d::UnitX());
      u[f] = std::polar(1., phi) * std::pow(frame_x / std::abs(frame_x), 4);
    }
    const std::vector<int> idx = CCF::singularity_indices(s.mesh(), s.transports(), u);
    VERIFY(idx[0] == sign, "planar field: center index " + std::to_string(idx[0] / 4.) + " expected " + std::to_string(sign / 4.));
  }
}

// The same design with the default face frames and with a random frame per face (its
// reference direction drawn at random): world crosses, indices and reports of both
struct Two_frame_designs
{
  std::vector<Eigen::Vector3d> crosses[2];
  std::vector<int> indices[2];
  CCF::Design_report reports[2];
  double frames_moved = 0.; // mean |first axis . second axis| between the two frames
  double largest_difference = 0.; // degrees, modulo 90
};

static Two_frame_designs design_in_two_frames(Mesh& m, const CCF::Pointwise_map& phi, const CCF::Design_options& o,
                                              unsigned seed)
{
  Two_frame_designs d;
  const CCF::Cross_field_shape s1(m);
  const CCF::Cross_field f1 = CCF::design_symmetric_cross_field(s1, phi, o, d.reports[0]);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  auto ref = m.add_property_map<Mesh::Face_index, K::Vector_3>("f:ref").first;
  for(auto f : faces(m)) ref[f] = K::Vector_3(g(rng), g(rng), g(rng));
  const CCF::Cross_field_shape s2(m, CCF::parameters::face_reference_direction_map(ref));
  const CCF::Cross_field f2 = CCF::design_symmetric_cross_field(s2, phi, o, d.reports[1]);
  for(int f = 0; f < s1.number_of_faces(); ++f)
    d.frames_moved += std::abs(s1.frames().first_axis(f).dot(s2.frames().second_axis(f))) / s1.number_of_faces();
  d.crosses[0] = world_crosses(s1, f1);
  d.crosses[1] = world_crosses(s2, f2);
  d.indices[0] = f1.indices;
  d.indices[1] = f2.indices;
  d.largest_difference = max_cross_difference(s1, d.crosses[0], d.crosses[1]);
  m.remove_property_map(ref);
  return d;
}

static void test_frame_invariance()
{
  Mesh m = load("cow.off");
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  CCF::Design_options o;
  o.solver_tolerance = 1e-11; // Proposition 1 is about the minimizer, not about where CG stops
  const Two_frame_designs d = design_in_two_frames(m, phi, o, 7);
  VERIFY(d.frames_moved > 0.3, "the random frames differ from the default ones");
  VERIFY(d.largest_difference < 1e-5,
         "random face frames: largest change of a cross " + std::to_string(d.largest_difference) + " degrees");
  VERIFY(d.indices[0] == d.indices[1], "random face frames: same singularities");
  VERIFY(std::abs(d.reports[0].consistency_energy - d.reports[1].consistency_energy) <
             1e-8 * (1. + d.reports[0].consistency_energy),
         "random face frames: same consistency energy");
}

static void test_rigid_motion_and_scaling()
{
  Mesh m = load("cow.off");
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 2);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, plane);
  CCF::Design_options o;
  o.solver_tolerance = 1e-11; // the invariance is of the minimizer, not of where CG stops
  CCF::Design_report r1, r2;
  const CCF::Cross_field_shape s1(m);
  const CCF::Cross_field f1 = CCF::design_symmetric_cross_field(s1, phi, o, r1);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Vector3d T(10., -3., 4.);
  const double scale = 37.;
  Mesh m2 = m;
  for(auto v : vertices(m2)) {
    const K::Point_3& p = m2.point(v);
    const Eigen::Vector3d q = scale * (R * Eigen::Vector3d(p.x(), p.y(), p.z())) + T;
    m2.point(v) = K::Point_3(q.x(), q.y(), q.z());
  }
  CCF::Reflection_plane plane2;
  plane2.point = scale * (R * plane.point) + T;
  plane2.normal = R * plane.normal;
  const CCF::Pointwise_map phi2 = CCF::reflection_symmetry_map(m2, plane2);
  const CCF::Cross_field_shape s2(m2);
  const CCF::Cross_field f2 = CCF::design_symmetric_cross_field(s2, phi2, o, r2);
  std::vector<Eigen::Vector3d> a = world_crosses(s1, f1), b = world_crosses(s2, f2);
  for(auto& x : a) x = R * x;
  const double d = max_cross_difference(s2, a, b);
  VERIFY(d < 1e-4, "rigid motion and scaling: largest change of a cross " + std::to_string(d) + " degrees");
  VERIFY(f1.indices == f2.indices, "rigid motion and scaling: same singularities");
  VERIFY(std::abs(r1.unit_smoothness_energy - r2.unit_smoothness_energy) < 1e-6 * r1.unit_smoothness_energy,
        "rigid motion and scaling: same smoothness energy");
}

// a torus of radii R = 1, r = 0.4 sampled on an n x (n/2) grid, diagonals alternating
static Mesh make_torus(int n)
{
  Mesh m;
  const int nu = n, nv = n / 2;
  std::vector<Mesh::Vertex_index> v(nu * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v[i * nv + j] = m.add_vertex(K::Point_3((1 + 0.4 * std::cos(b)) * std::cos(a), (1 + 0.4 * std::cos(b)) * std::sin(a), 0.4 * std::sin(b)));
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const auto a = v[i * nv + j], b = v[((i + 1) % nu) * nv + j], c = v[((i + 1) % nu) * nv + (j + 1) % nv], d = v[i * nv + (j + 1) % nv];
      if((i + j) % 2) { m.add_face(a, b, c); m.add_face(a, c, d); }
      else { m.add_face(a, b, d); m.add_face(b, c, d); }
    }
  return m;
}

static void test_refinement()
{
  // E_s of the unit field at 30 degrees to the parallels converges as the torus is refined;
  // its exact value does not depend on the sampling
  std::vector<double> e;
  for(int n : {40, 80, 160}) {
    const Mesh m = make_torus(n);
    CCF::Cross_field_shape s(m);
    Eigen::VectorXd y(2 * s.number_of_faces());
    for(int f = 0; f < s.number_of_faces(); ++f) {
      const auto& M = s.mesh();
      const Eigen::Vector3d c = (M.corner(f, 0) + M.corner(f, 1) + M.corner(f, 2)) / 3.;
      const Eigen::Vector3d par = Eigen::Vector3d(-c.y(), c.x(), 0.).normalized();
      const Eigen::Vector3d d = std::cos(0.5) * par + std::sin(0.5) * s.frames().normal(f).cross(par);
      const CCF::Complex p = CCF::power_vector(s.frames().to_complex(f, d));
      y(2 * f) = p.real() / std::abs(p);
      y(2 * f + 1) = p.imag() / std::abs(p);
    }
    e.push_back(s.smoothness_energy(y));
    std::cout << "torus n=" << n << " E_s=" << e.back() << std::endl;
  }
  VERIFY(e[0] > 1., "torus: the field is not parallel, E_s > 0");
  VERIFY(std::abs(e[2] - e[1]) < 0.5 * std::abs(e[1] - e[0]) + 1e-3 * e[2], "torus: E_s converges under refinement");
  VERIFY(std::abs(e[2] - e[1]) < 0.03 * e[2], "torus: E_s stable (3%) from n=80 to n=160");
}

static void test_consistency_hessian()
{
  // the assembled Hessian and the energy evaluated term by term agree: E(y) = 1/2 y^T H y
  const Mesh m = load("sphere966.off");
  CCF::Cross_field_shape s(m);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 1));
  Eigen::MatrixXd F;
  Eigen::VectorXd w;
  double strength;
  CCF::internal::test_functions(s, 10, F, w, strength);
  const CCF::Consistency_shape cs{&s.mesh(), &s.frames(), &s.interpolation(), &s.vertex_mass(), 0};
  CCF::Full_basis_consistency_term term(cs, cs, CCF::pull_back_matrix(phi), F, w, strength);
  std::vector<Eigen::Triplet<double> > t;
  term.add_hessian(1., t);
  CCF::Sparse_matrix H(2 * s.number_of_faces(), 2 * s.number_of_faces());
  H.setFromTriplets(t.begin(), t.end());
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Eigen::VectorXd y(H.rows());
  for(int i = 0; i < y.size(); ++i) y(i) = g(rng);
  const double e1 = term.energy_from_residuals(y), e2 = 0.5 * y.dot(H * y);
  VERIFY(std::abs(e1 - e2) < 1e-9 * std::abs(e1), "consistency Hessian matches the energy");
  VERIFY(std::abs(term.energy(y) - e1) < 1e-9 * std::abs(e1), "energy() (by the product) matches the definition");
  VERIFY((CCF::Sparse_matrix(H.transpose()) - H).norm() < 1e-12 * H.norm(), "consistency Hessian is symmetric");
  // the matrix-free product of the solver is the same operator
  Eigen::VectorXd Hy = Eigen::VectorXd::Zero(y.size());
  term.apply(1., y, Hy);
  VERIFY((Hy - H * y).norm() < 1e-10 * (H * y).norm(), "matrix-free product matches the assembled Hessian");
}

static void test_threads()
{
  // the products of the solve on 1, 2 and 3 threads (Design_options::threads): the same field
  // to the last bit, in the full basis and in a reduced one, on the symmetric design of a
  // mesh large enough that every product is cut into several blocks
  const Mesh m = load("camel.off");
  CCF::Cross_field_shape shape(m);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::best_reflection_plane(m));
  VERIFY(shape.number_of_faces() > 4 * 2048, "camel: more faces than four blocks of the products");
  for(int basis : {0, 30}) {
    const std::string name = basis == 0 ? "full basis" : "reduced basis (k = 30)";
    std::vector<CCF::Cross_field> fields;
    std::vector<int> iterations;
    for(int threads : {1, 2, 3}) {
      CCF::Design_options o;
      o.basis_size = basis;
      o.threads = threads;
      CCF::Design_report r;
      fields.push_back(CCF::design_symmetric_cross_field(shape, phi, o, r));
      iterations.push_back(r.solve.iterations);
    }
    for(std::size_t k = 1; k < fields.size(); ++k) {
      bool same = fields[k].crosses.size() == fields[0].crosses.size();
      for(std::size_t f = 0; same && f < fields[0].crosses.size(); ++f) same = fields[k].crosses[f] == fields[0].crosses[f];
      VERIFY(same && iterations[k] == iterations[0],
             name + ": " + std::to_string(k + 1) + " threads give the field of one, bit for bit (" +
                 std::to_string(iterations[k]) + " and " + std::to_string(iterations[0]) + " iterations)");
    }
  }
  CCF::Design_options bad;
  bad.threads = -1;
  CCF::Design_report r;
  bool thrown = false;
  try {
    CCF::design_symmetric_cross_field(shape, phi, bad, r);
  } catch(const std::invalid_argument& e) {
    thrown = std::string(e.what()).find("threads") != std::string::npos;
  }
  VERIFY(thrown, "threads = -1 is refused, naming the option");
}

static void test_polyhedron_model()
{
  typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
  Mesh m = load("knot1.off");
  Polyhedron p;
  CGAL::copy_face_graph(m, p);
  CGAL::set_halfedgeds_items_id(p);
  auto cross_p = boost::make_vector_property_map<K::Vector_3>(get(boost::face_index, p));
  auto index_p = boost::make_vector_property_map<double>(get(boost::vertex_index, p));
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(p, CCF::axis_reflection_plane(p, 2));
  CCF::design_symmetric_cross_field(p, phi, cross_p, index_p);
  auto cross_m = m.add_property_map<Mesh::Face_index, K::Vector_3>("f:cross").first;
  auto index_m = m.add_property_map<Mesh::Vertex_index, double>("v:index").first;
  const CCF::Pointwise_map phi_m = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  CCF::design_symmetric_cross_field(m, phi_m, cross_m, index_m);
  // copy_face_graph keeps the order of faces and vertices
  double worst = 0.;
  int fi = 0;
  std::vector<K::Vector_3> pc;
  for(auto f : faces(p)) pc.push_back(get(cross_p, f));
  CCF::Cross_field_shape s(m);
  for(auto f : faces(m)) {
    const K::Vector_3 a = cross_m[f], b = pc[fi];
    worst = std::max(worst, CCF::cross_angle_degrees(s.frames().to_complex(fi, Eigen::Vector3d(a.x(), a.y(), a.z())),
                                                     s.frames().to_complex(fi, Eigen::Vector3d(b.x(), b.y(), b.z()))));
    ++fi;
  }
  // the two models start their faces at different corners, so their default frames differ:
  // the fields agree to the round-off of the solve, amplified near the singularities, as
  // in the rigid-motion test
  VERIFY(worst < 1e-4, "Polyhedron_3 and Surface_mesh give the same field (largest difference " + std::to_string(worst) + " degrees)");
  double sum = 0.;
  for(auto v : vertices(p)) sum += get(index_p, v);
  VERIFY(std::abs(sum - 0.) < 1e-9, "Polyhedron_3: genus-1 index sum 0");
}

// ---- one chain of named parameters (issue 15) ----

// a vertex point map of a Polyhedron_3 that reads its points scaled by 2 and moved
struct Scaled_point_map
{
  typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
  typedef boost::graph_traits<Polyhedron>::vertex_descriptor key_type;
  typedef K::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;
  friend value_type get(const Scaled_point_map&, key_type v)
  {
    const K::Point_3& p = v->point();
    return K::Point_3(2. * p.x() + 1., 2. * p.y() - 3., 2. * p.z() + 0.5);
  }
};

static void test_named_parameters()
{
  typedef Scaled_point_map::Polyhedron Polyhedron;
  static_assert(CCF::is_named_parameters<decltype(CGAL::parameters::vertex_point_map(0))>::value, "CGAL's chain");
  static_assert(CCF::is_named_parameters<decltype(CCF::parameters::alpha_consistency(0.5).geom_traits(K()))>::value,
                "the package's chain");
  static_assert(!CCF::is_named_parameters<CCF::Design_options>::value, "an options structure is no chain");

  // every design option read from one chain, in any order, CGAL's parameters among them
  const std::function<void(const std::string&, double)> progress = [](const std::string&, double) {};
  const CCF::Design_options o =
      CCF::design_options(CCF::parameters::number_of_threads(1).alpha_alignment(0.02).geom_traits(K())
                              .alpha_consistency(0.5).number_of_test_functions(12).basis_size(30)
                              .solver_tolerance(1e-8).unit_length(true).unit_length_iterations(7)
                              .unit_length_solver(CCF::Unit_length_solver::lbfgs).edge_length(0.25)
                              .cancellation_distance(2.5).progress_callback(progress));
  VERIFY(o.threads == 1 && o.alpha_alignment == 0.02 && o.alpha_consistency == 0.5 &&
             o.number_of_test_functions == 12 && o.basis_size == 30 && o.solver_tolerance == 1e-8 && o.unit_length &&
             o.unit_length_iterations == 7 && o.unit_length_solver == CCF::Unit_length_solver::lbfgs &&
             o.edge_length == 0.25 && o.cancellation_distance == 2.5 && bool(o.progress),
         "design_options() reads every design parameter of the chain");
  const CCF::Design_options d = CCF::design_options(CGAL::parameters::default_values());
  VERIFY(d.alpha_consistency == CCF::Design_options().alpha_consistency && d.threads == 0 && !d.progress,
         "an empty chain leaves the defaults");

  // a Polyhedron_3 read through a custom vertex point map: the same field in either order of
  // the chain, and the same as the Surface_mesh of the moved points with the options structure
  Mesh m = load("knot1.off");
  Polyhedron p;
  CGAL::copy_face_graph(m, p);
  CGAL::set_halfedgeds_items_id(p);
  const Scaled_point_map vpm;
  for(auto v : vertices(m)) {
    const K::Point_3 q = m.point(v);
    m.point(v) = K::Point_3(2. * q.x() + 1., 2. * q.y() - 3., 2. * q.z() + 0.5);
  }
  // the map's barycentric weights follow each model's corner order: one map per model, the
  // polyhedron's through the chain
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  const CCF::Pointwise_map phi_p = CCF::reflection_symmetry_map(
      p, CCF::axis_reflection_plane(p, 2, CCF::parameters::vertex_point_map(vpm)),
      CCF::parameters::alpha_alignment(0.5).vertex_point_map(vpm));
  auto run = [&](const auto& np) {
    auto cross = boost::make_vector_property_map<K::Vector_3>(get(boost::face_index, p));
    auto index = boost::make_vector_property_map<double>(get(boost::vertex_index, p));
    CCF::design_symmetric_cross_field(p, phi_p, cross, index, np);
    std::vector<K::Vector_3> crosses;
    for(auto f : faces(p)) crosses.push_back(get(cross, f));
    return crosses;
  };
  const std::vector<K::Vector_3> a =
      run(CCF::parameters::vertex_point_map(vpm).alpha_consistency(0.5).number_of_threads(1));
  const std::vector<K::Vector_3> b =
      run(CCF::parameters::number_of_threads(1).alpha_consistency(0.5).vertex_point_map(vpm));
  const std::vector<K::Vector_3> c = run(CCF::parameters::alpha_consistency(
      0.5, CCF::parameters::number_of_threads(1, CGAL::parameters::vertex_point_map(vpm))));
  VERIFY(a == b && a == c, "the order of the chain, and the nested form, do not change the field");
  CCF::Cross_field_shape s(m);
  CCF::Design_options oc;
  oc.alpha_consistency = 0.5;
  oc.threads = 1;
  CCF::Design_report r;
  const CCF::Cross_field f = CCF::design_symmetric_cross_field(s, phi, oc, r);
  const std::vector<Eigen::Vector3d> fw = world_crosses(s, f);
  double worst = 0.;
  for(std::size_t i = 0; i < a.size(); ++i) {
    const Eigen::Vector3d w(a[i].x(), a[i].y(), a[i].z());
    worst = std::max(worst, CCF::cross_angle_degrees(s.frames().to_complex(int(i), w), s.frames().to_complex(int(i), fw[i])));
  }
  VERIFY(worst < 1e-4, "the chain's vertex point map and alpha are the ones used (largest difference " +
                           std::to_string(worst) + " degrees)");
  const CCF::Cross_field g = CCF::design_symmetric_cross_field(s, phi, CCF::parameters::alpha_consistency(0.5)
                                                                          .number_of_threads(1), r);
  VERIFY(g.crosses == f.crosses, "a chain in place of Design_options gives the same field");
  const CCF::Cross_field_shape sp(p, CGAL::parameters::vertex_point_map(vpm));
  VERIFY(sp.number_of_faces() == s.number_of_faces() && std::abs(sp.mesh().scale - s.mesh().scale) < 1e-12 * s.mesh().scale,
         "a plain CGAL chain is taken as it is");

  // CGAL's functions take the package's chain
  const double area = PMP::area(p, CCF::parameters::alpha_consistency(0.5).vertex_point_map(vpm));
  VERIFY(std::abs(area - PMP::area(m)) < 1e-9 * area, "CGAL::Polygon_mesh_processing::area() reads the chain's point map");

  // the scale in the chain: the simplification at the scale of the quads runs
  CCF::Design_report rs;
  CCF::design_symmetric_cross_field(s, phi, CCF::parameters::edge_length(0.1 * std::sqrt(area)), rs);
  VERIFY(rs.simplification.size() == 1, "edge_length() in the chain simplifies the singularities at that scale");
}

// ---- the library checks its input (issue 15) ----

// whether f throws Invalid_input with a message containing `words`
template <class F>
static bool refuses(F f, const std::string& words)
{
  try {
    f();
  } catch(const CCF::Invalid_input& e) {
    const bool named = std::string(e.what()).find(words) != std::string::npos;
    if(!named) std::cout << "message: " << e.what() << std::endl;
    return named;
  }
  return false;
}

static void test_preconditions()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape s(m);
  const int n = s.number_of_vertices();
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 0));
  CCF::Design_report r;
  auto design = [&](const CCF::Pointwise_map& map, const CCF::Design_options& o) {
    return [&s, map, o, &r] { CCF::design_symmetric_cross_field(s, map, o, r); };
  };
  const CCF::Design_options defaults;

  // maps: a vertex index out of range (a crash before), negative and non-summing weights
  CCF::Pointwise_map bad = phi;
  bad.images[17].vertices[1] = n + 5;
  VERIFY(refuses(design(bad, defaults), "image of vertex 17 refers to vertex " + std::to_string(n + 5)),
         "an image out of range is refused, naming the vertex");
  bad = phi;
  bad.images[3].weights = {{1.5, -0.5, 0.}};
  VERIFY(refuses(design(bad, defaults), "image of vertex 3 has the weight -0.5"), "a negative weight is refused");
  bad = phi;
  bad.images[5].weights = {{0.2, 0.2, 0.2}};
  VERIFY(refuses(design(bad, defaults), "summing to 0.6"), "weights that do not sum to 1 are refused");
  bad = phi;
  bad.images.pop_back();
  VERIFY(refuses(design(bad, defaults), "one per source vertex"), "a map of the wrong size is refused");
  bad = phi;
  bad.images[0].weights[0] = std::nan("");
  VERIFY(refuses([&] { CCF::pull_back_matrix(bad); }, "image of vertex 0 has the weight nan"),
         "pull_back_matrix() checks its map");

  // parameters out of range
  CCF::Design_options o;
  o.number_of_test_functions = 0;
  VERIFY(refuses(design(phi, o), "number_of_test_functions must be at least 1"), "number_of_test_functions(0) is refused");
  VERIFY(refuses([&] { CCF::design_symmetric_cross_field(s, phi, CCF::parameters::number_of_test_functions(0), r); },
                 "number_of_test_functions"),
         "number_of_test_functions(0) in a chain is refused");
  o = CCF::Design_options();
  o.solver_tolerance = 0.;
  VERIFY(refuses(design(phi, o), "solver_tolerance"), "a zero tolerance is refused");
  o = CCF::Design_options();
  o.basis_size = -3;
  VERIFY(refuses(design(phi, o), "basis_size"), "a negative basis size is refused");
  VERIFY(refuses([&] { CCF::axis_reflection_plane(m, 7); }, "0 (x), 1 (y) or 2 (z), not 7"), "axis 7 is refused");
  CCF::Reflection_plane tilted = CCF::axis_reflection_plane(m, 0);
  tilted.normal *= 3.;
  VERIFY(refuses([&] { CCF::reflection_symmetry_map(m, tilted); }, "unit normal"), "a plane without a unit normal is refused");

  // two coincident vertices joined by an edge: refused (the index sum came out 3, not 2)
  Mesh c = m;
  const Mesh::Halfedge_index h0 = halfedge(*faces(c).begin(), c);
  c.point(target(h0, c)) = c.point(source(h0, c));
  VERIFY(refuses([&] { CCF::Cross_field_shape cs(c); }, "coincide"), "coincident vertices joined by an edge are refused");

  // a Surface_mesh with removed elements not collected: said so, not called non-manifold
  Mesh g = m;
  CGAL::Euler::remove_face(halfedge(*faces(g).begin(), g), g);
  VERIFY(g.has_garbage(), "the test mesh has removed elements");
  VERIFY(refuses([&] { CCF::Cross_field_shape gs(g); }, "collect_garbage()"),
         "a Surface_mesh with garbage is refused with the advice to collect it");
  g.collect_garbage();
  const CCF::Cross_field_shape gs(g);
  VERIFY(gs.number_of_faces() == s.number_of_faces() - 1, "after collect_garbage() the mesh is taken");
}

static void test_symmetric_gain()
{
  const Mesh m = asymmetric_cow(0.012);
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 2);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, plane);
  CCF::Cross_field_shape s(m);
  CCF::Design_options on, off;
  off.alpha_consistency = 0.;
  CCF::Design_report r_on, r_off;
  const CCF::Cross_field f_on = CCF::design_symmetric_cross_field(s, phi, on, r_on);
  const CCF::Cross_field f_off = CCF::design_symmetric_cross_field(s, phi, off, r_off);
  const CCF::Angle_error_summary e_on = CCF::symmetry_angle_error(s, f_on.crosses, plane);
  const CCF::Angle_error_summary e_off = CCF::symmetry_angle_error(s, f_off.crosses, plane);
  std::cout << "asymmetric cow (" << num_vertices(m) << " vertices): median " << e_on.median << " vs " << e_off.median
            << " degrees; above 10 degrees " << e_on.area_above_10 << " vs " << e_off.area_above_10 << std::endl;
  VERIFY(e_on.median < 0.5 * e_off.median, "consistency halves the median symmetry error at least");
  VERIFY(e_on.median < 1., "median symmetry error below 1 degree");
  VERIFY(e_on.area_above_10 < 0.05, "less than 5% of the area above 10 degrees");
  VERIFY(r_on.unit_smoothness_energy < 1.25 * r_off.unit_smoothness_energy, "consistency costs less than 25% of smoothness");
}


// ---- the simplification at the scale of the quads (issue 12) ----

static double bounding_box_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// opposite singularities of a field closer than `radius` (mesh units), along the edges
static int close_opposite_pairs(const CCF::Cross_field_shape& s, const std::vector<int>& idx, double radius)
{
  const CCF::internal::Vertex_graph graph(s.mesh());
  CCF::internal::Bounded_dijkstra search(graph);
  int pairs = 0;
  for(int v = 0; v < s.number_of_vertices(); ++v) {
    if(idx[v] == 0) continue;
    for(int w : search.run(v, radius * s.mesh().scale, [&](int x) { return !s.mesh().vertex_on_boundary[x]; }))
      if(w > v && idx[w] * idx[v] < 0) ++pairs;
  }
  return pairs;
}

static int index_sum(const std::vector<int>& idx)
{
  int sum = 0;
  for(int i : idx) sum += i;
  return sum;
}

// the design of a shape without a map (alpha_c = 0), the other parameters by default
static CCF::Cross_field design_without_map(const CCF::Cross_field_shape& s)
{
  CCF::Design_options o;
  o.alpha_consistency = 0.;
  CCF::Design_report r;
  return CCF::design_symmetric_cross_field(s, CCF::Pointwise_map(), o, r);
}

// A dipole put into the smooth field f of the sphere by hand: a quarter of index moved along
// a path of a few edges (0.08 to 0.1 long, from `start` to `end`), the field re-solved around
// it.
static std::vector<CCF::Complex> sphere_dipole(const CCF::Cross_field_shape& s, const CCF::Cross_field& f,
                                               int& start, int& end)
{
  const CCF::internal::Combed_cross_field combed =
      CCF::internal::comb_cross_field(s.mesh(), s.frames(), s.transports(), f.crosses);
  // a regular vertex far from the singularities, and a path of 3 edges from it
  const CCF::internal::Vertex_graph graph(s.mesh());
  CCF::internal::Bounded_dijkstra search(graph);
  // two vertices about 0.1 apart, both farther than that from the singularities
  std::vector<char> far(s.number_of_vertices(), 0);
  for(int v = 0; v < s.number_of_vertices(); ++v) {
    bool clear = true;
    for(int w : search.run(v, 0.12, [](int) { return true; })) clear = clear && f.indices[w] == 0;
    far[v] = clear;
  }
  start = -1;
  end = -1;
  for(int v = 0; v < s.number_of_vertices() && end < 0; ++v) {
    if(!far[v]) continue;
    for(int w : search.run(v, 0.1, [](int) { return true; }))
      if(far[w] && search.distance(w) > 0.08) {
        start = v;
        end = w;
        break;
      }
  }
  VERIFY(end >= 0, "the sphere has room for a dipole away from its singularities");
  search.run(start, 0.1, [](int) { return true; });
  const std::vector<int> path = search.path_to(end);
  VERIFY(path.size() >= 3, "a path of a few edges");
  const CCF::internal::Index_geometry geometry = CCF::internal::index_geometry(s.mesh(), s.frames());
  CCF::internal::Period_jump_field field(s.mesh(), geometry, s.transports(), combed);
  field.move_index_along(graph, path, 1);
  const std::vector<int> planned = field.planned_quarter_indices();
  VERIFY(planned[path.front()] == 1 && planned[path.back()] == -1, "the path carries a quarter of index");
  std::vector<char> marked(s.number_of_faces(), 0);
  CCF::internal::mark_faces_near(s.mesh(), graph, path, 0.25, marked);
  field.relax(CCF::internal::marked_faces(marked));
  const std::vector<CCF::Complex> dipole = field.crosses();
  std::vector<CCF::Complex> u(dipole.size());
  for(std::size_t g = 0; g < u.size(); ++g) u[g] = CCF::power_vector(dipole[g]);
  const std::vector<int> with_dipole = CCF::singularity_indices(s.mesh(), s.transports(), u);
  VERIFY(with_dipole == planned, "the relaxed field has the planned indices");
  VERIFY(index_sum(with_dipole) == 8, "the dipole keeps Poincare-Hopf");
  return dipole;
}

// The dipole is found and removed: the simplified field has the singularities of the
// original field, and keeps it away from the dipole.
static void test_simplification_dipole()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape s(m);
  const CCF::Cross_field f = design_without_map(s);
  int start = -1, end = -1;
  const std::vector<CCF::Complex> dipole = sphere_dipole(s, f, start, end);
  std::vector<CCF::Complex> u(dipole.size());
  CCF::Singularity_simplification_options so;
  so.edge_length = 0.1 * bounding_box_diagonal(m);
  CCF::Singularity_simplification_report sr;
  const std::vector<CCF::Complex> z = CCF::simplify_singularities(s, dipole, so, sr);
  for(std::size_t g = 0; g < u.size(); ++g) u[g] = CCF::power_vector(z[g]);
  const std::vector<int> after = CCF::singularity_indices(s.mesh(), s.transports(), u);
  VERIFY(after == f.indices, "the dipole is removed, the other singularities stay where they were (pairs " + std::to_string(sr.cancelled_pairs) + ", rounds " + std::to_string(sr.rounds) + ", mismatches " + std::to_string(sr.index_mismatches) + ")");
  VERIFY(sr.cancelled_pairs == 1 && sr.singularities_before == sr.singularities_after + 2 &&
             sr.index_mismatches == 0,
         "one pair cancelled (" + std::to_string(sr.cancelled_pairs) + "), counts " +
             std::to_string(sr.singularities_before) + " -> " + std::to_string(sr.singularities_after));
  // away from the dipole (beyond the relaxed faces) nothing moved
  int unchanged = 0;
  for(std::size_t g = 0; g < z.size(); ++g)
    unchanged += CCF::cross_angle_degrees(z[g], dipole[g]) < 1e-9;
  VERIFY(unchanged == s.number_of_faces() - sr.relaxed_faces,
         "only the relaxed faces change: " + std::to_string(s.number_of_faces() - unchanged) + " changed, " +
             std::to_string(sr.relaxed_faces) + " relaxed");
}

// The focus of a repair (`focus_vertices`): a dipole longer than the cancellation distance
// stays, unless one of its ends is within an edge length of a focus vertex and the other
// within the focus distance; a focus vertex far from it changes nothing.
static void test_simplification_focus()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape s(m);
  const CCF::Cross_field f = design_without_map(s);
  int start = -1, end = -1;
  const std::vector<CCF::Complex> dipole = sphere_dipole(s, f, start, end);
  const double scale = s.mesh().scale;
  auto indices_of = [&](const std::vector<CCF::Complex>& z) { return CCF::internal::indices_of_crosses(s, z); };
  const std::vector<int> with_dipole = indices_of(dipole);
  CCF::Singularity_simplification_options so;
  so.edge_length = 0.04 / scale; // the dipole is 2 to 2.5 edge lengths long
  so.cancellation_distance = 1.;
  so.split_high_indices = false;
  CCF::Singularity_simplification_report sr;
  VERIFY(CCF::simplify_singularities(s, dipole, so, sr) == dipole && sr.cancelled_pairs == 0,
         "a dipole longer than the cancellation distance stays");
  // a focus vertex far from the dipole and from the other singularities
  const CCF::internal::Vertex_graph graph(s.mesh());
  CCF::internal::Bounded_dijkstra search(graph);
  int far = -1;
  for(int v = 0; v < s.number_of_vertices() && far < 0; ++v) {
    bool clear = true;
    for(int w : search.run(v, 2. * 0.04, [](int) { return true; })) clear = clear && with_dipole[w] == 0;
    if(clear) far = v;
  }
  VERIFY(far >= 0, "a vertex two edge lengths from every singularity");
  if(far < 0) return;
  so.focus_vertices = {far};
  VERIFY(CCF::simplify_singularities(s, dipole, so, sr) == dipole && sr.cancelled_pairs == 0,
         "a focus vertex far from the dipole changes nothing");
  so.focus_vertices = {end};
  so.focus_distance = 3.;
  const std::vector<CCF::Complex> repaired = CCF::simplify_singularities(s, dipole, so, sr);
  VERIFY(sr.cancelled_pairs == 1 && indices_of(repaired) == f.indices,
         "a focus vertex at the dipole cancels it (pairs " + std::to_string(sr.cancelled_pairs) + ")");
  so.focus_distance = 1.5;
  VERIFY(CCF::simplify_singularities(s, dipole, so, sr) == dipole && sr.cancelled_pairs == 0,
         "but not beyond the focus distance");
}

// cube-meshed.off, and the moves that the repair near focus vertices alone plans on it
// (`plan_index_moves()` without cancellation distance, splits or symmetry)
struct Meshed_cube
{
  const Mesh m = load("cube-meshed.off");
  const CCF::Cross_field_shape s{m};
  const CCF::Triangle_mesh_arrays& tm = s.mesh();
  const int nv = s.number_of_vertices();
  const CCF::internal::Vertex_graph graph{tm};
  const CCF::internal::Admissible_indices admissible{tm};

  /// the moves for the quarter indices `q` and the marks `focus`, merges within `merge_radius`
  std::vector<CCF::internal::Index_move> plan(const std::vector<int>& q, const std::vector<char>& focus,
                                              double merge_radius, CCF::Singularity_simplification_report& r) const
  {
    return CCF::internal::plan_index_moves(tm, graph, q, 0., 0., std::vector<int>(), 0., std::vector<char>(nv, 0),
                                           focus, 0., merge_radius, false, r);
  }
};

// The merge of a repair: near a focus vertex, a quarter singularity one edge from another
// of the same sign moves onto it if that vertex admits the sum (a corner of a cube, of angle
// defect pi/2, admits +1/2; its neighbours on the edges admit 0), in either order; not beyond
// the merge distance, not with an opposite sign, not without a focus.
static void test_simplification_merge()
{
  const Meshed_cube cube;
  const CCF::Triangle_mesh_arrays& tm = cube.tm;
  const int nv = cube.nv;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : tm.points) center += p / double(nv);
  int corner = 0;
  for(int v = 0; v < nv; ++v)
    if((tm.points[v] - center).norm() > (tm.points[corner] - center).norm()) corner = v;
  CCF::internal::Bounded_dijkstra search(cube.graph);
  int next = -1;
  for(const auto& e : cube.graph.out(corner)) next = e.target; // a vertex on an edge of the cube
  search.run(corner, 1., [](int) { return true; });
  const double d = search.distance(next);
  auto plan = [&](int a, int b, int qb, double radius, bool focused, CCF::Singularity_simplification_report& r) {
    std::vector<int> q(nv, 0);
    q[a] = 1;
    q[b] = qb;
    std::vector<char> focus(nv, 0);
    if(focused) focus[a] = 1;
    return cube.plan(q, focus, radius, r);
  };
  for(const auto& [a, b] : {std::make_pair(corner, next), std::make_pair(next, corner)}) {
    CCF::Singularity_simplification_report r;
    const std::vector<CCF::internal::Index_move> moves = plan(a, b, 1, 1.5 * d, true, r);
    VERIFY(r.merged_singularities == 1 && moves.size() == 1 && moves[0].path.front() == corner &&
               moves[0].path.back() == next && moves[0].delta == 1,
           "two +1/4 one edge apart merge onto the cube's corner (focus at vertex " + std::to_string(a) + ")");
  }
  CCF::Singularity_simplification_report r;
  VERIFY(plan(corner, next, 1, 0.5 * d, true, r).empty() && r.merged_singularities == 0,
         "no merge beyond the merge distance");
  VERIFY(plan(corner, next, -1, 1.5 * d, true, r).empty(), "no merge of opposite signs");
  VERIFY(plan(corner, next, 1, 1.5 * d, false, r).empty(), "no merge without a focus");
}

// The spread of a repair: two +1/4 one edge apart in the middle of a flat face of the cube,
// where no vertex admits +1/2 (a flat vertex of fewer than 8 triangles), do not merge: the
// one near the focus vertex moves to a regular vertex within the merge distance that is
// farther from the other, by at least a quarter of that distance; nothing moves without
// a focus or beyond the merge distance.
static void test_simplification_spread()
{
  const Meshed_cube cube;
  const CCF::Triangle_mesh_arrays& tm = cube.tm;
  const int nv = cube.nv;
  const CCF::internal::Vertex_graph& graph = cube.graph;
  const CCF::internal::Admissible_indices& admissible = cube.admissible;
  // a flat vertex whose neighbours are flat too, and one of them, neither admitting +1/2
  int a = -1, b = -1;
  for(int v = 0; v < nv && a < 0; ++v) {
    if(admissible(v, 2) || !admissible(v, 0) || !admissible(v, 1)) continue;
    bool flat = true;
    for(const auto& e : graph.out(v)) flat = flat && !admissible(e.target, 2) && admissible(e.target, 1);
    if(!flat) continue;
    a = v;
    b = graph.out(v).front().target;
  }
  VERIFY(a >= 0, "a flat vertex that does not admit +1/2, with flat neighbours");
  if(a < 0) return;
  CCF::internal::Bounded_dijkstra search(graph);
  search.run(a, 1., [](int) { return true; });
  const double d = search.distance(b);
  auto plan = [&](double radius, bool focused, CCF::Singularity_simplification_report& r) {
    std::vector<int> q(nv, 0);
    q[a] = q[b] = 1;
    std::vector<char> focus(nv, 0);
    if(focused) focus[a] = 1;
    return cube.plan(q, focus, radius, r);
  };
  CCF::Singularity_simplification_report r;
  const std::vector<CCF::internal::Index_move> moves = plan(1.5 * d, true, r);
  VERIFY(r.merged_singularities == 0 && r.spread_singularities == 1 && moves.size() == 1,
         "no merge, one spread (" + std::to_string(r.merged_singularities) + " merged, " +
             std::to_string(r.spread_singularities) + " spread)");
  if(moves.size() == 1) {
    const int to = moves[0].path.front();
    const double before = (tm.points[a] - tm.points[b]).norm(), after = (tm.points[to] - tm.points[b]).norm();
    std::cout << "spread: +1/4 moved from " << a << " to " << to << ", " << before / d << " -> " << after / d
              << " edges from the other" << std::endl;
    VERIFY(moves[0].path.back() == a && moves[0].delta == 1 && to != b && admissible(to, 1),
           "the focused +1/4 moves, whole, to a vertex that admits it");
    VERIFY(after >= before + 0.25 * 1.5 * d - 1e-12, "farther from the other by a quarter of the merge distance");
  }
  VERIFY(plan(1.5 * d, false, r).empty(), "no spread without a focus");
  VERIFY(plan(0.5 * d, true, r).empty(), "no spread beyond the merge distance");
}

// The move onto a defect: a +1/4 alone (nothing of its sign within the merge distance, no
// opposite one to cancel) whose neighbour is a regular defect vertex moves onto it, the
// nearest of two such; not without a regular defect vertex, not beyond the merge distance,
// not without a focus on the singularity.
static void test_simplification_move_onto_defect()
{
  const Meshed_cube cube;
  const int nv = cube.nv;
  const CCF::internal::Vertex_graph& graph = cube.graph;
  const CCF::internal::Admissible_indices& admissible = cube.admissible;
  // a flat vertex with flat neighbours that admit +1/4
  int a = -1;
  for(int v = 0; v < nv && a < 0; ++v) {
    if(!admissible(v, 0) || !admissible(v, 1)) continue;
    bool flat = graph.out(v).size() >= 2;
    for(const auto& e : graph.out(v)) flat = flat && admissible(e.target, 1) && admissible(e.target, 0);
    if(flat) a = v;
  }
  VERIFY(a >= 0, "a flat vertex with flat neighbours");
  if(a < 0) return;
  CCF::internal::Bounded_dijkstra search(graph);
  search.run(a, 10., [](int) { return true; });
  int near = -1, far = -1; // the nearest and the farthest neighbour
  for(const auto& e : graph.out(a)) {
    if(near < 0 || search.distance(e.target) < search.distance(near)) near = e.target;
    if(far < 0 || search.distance(e.target) > search.distance(far)) far = e.target;
  }
  VERIFY(search.distance(near) < search.distance(far), "neighbours at two distances");
  const double d = search.distance(far);
  auto plan = [&](std::vector<int> defects, double radius, bool focused, CCF::Singularity_simplification_report& r) {
    std::vector<int> q(nv, 0);
    q[a] = 1;
    std::vector<char> focus(nv, 0);
    if(focused) focus[a] = 1;
    for(int v : defects) focus[v] |= 2;
    return cube.plan(q, focus, radius, r);
  };
  CCF::Singularity_simplification_report r;
  const std::vector<CCF::internal::Index_move> moves = plan({far, near}, 1.5 * d, true, r);
  VERIFY(r.moved_onto_defects == 1 && r.merged_singularities == 0 && r.spread_singularities == 0 &&
             r.cancelled_pairs == 0 && moves.size() == 1,
         "one move onto a defect (" + std::to_string(r.moved_onto_defects) + ")");
  if(moves.size() == 1)
    VERIFY(moves[0].path.front() == near && moves[0].path.back() == a && moves[0].delta == 1,
           "the +1/4 moves, whole, onto the nearer regular defect vertex");
  VERIFY(plan({}, 1.5 * d, true, r).empty(), "no move without a regular defect vertex");
  VERIFY(plan({far}, 0.5 * search.distance(near), true, r).empty(), "no move beyond the merge distance");
  VERIFY(plan({far, near}, 1.5 * d, false, r).empty(), "no move without a focus on the singularity");
}

// A field without close pairs is left as it is.
static void test_simplification_no_op()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape s(m);
  const CCF::Cross_field f = design_without_map(s);
  CCF::Singularity_simplification_options so;
  so.edge_length = 0.02 * bounding_box_diagonal(m);
  CCF::Singularity_simplification_report sr;
  VERIFY(close_opposite_pairs(s, f.indices, so.cancellation_distance * so.edge_length) == 0,
         "the sphere's field has no close opposite pair");
  const std::vector<CCF::Complex> z = CCF::simplify_singularities(s, f.crosses, so, sr);
  VERIFY(z == f.crosses && sr.cancelled_pairs == 0 && sr.rounds == 0 && sr.singularities_after == 8,
         "no change on a field without close pairs");
}

// On the cow (mirror symmetric, triangulation not): the design at the scale of the quads
// keeps Poincare-Hopf, leaves no opposite pair closer than the cancellation distance, has
// far fewer singularities, reports them, and keeps the symmetry of the field: the median
// symmetry error within 10% of the field as solved.
static void test_simplification_symmetric_cow()
{
  const Mesh m = load("cow.off");
  const CCF::Reflection_plane plane = CCF::axis_reflection_plane(m, 2);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, plane);
  const CCF::Cross_field_shape s(m);
  CCF::Design_options o;
  CCF::Design_report r0, r1;
  const CCF::Cross_field f0 = CCF::design_symmetric_cross_field(s, phi, o, r0);
  o.edge_length = 0.02 * bounding_box_diagonal(m);
  const CCF::Cross_field f1 = CCF::design_symmetric_cross_field(s, phi, o, r1);
  VERIFY(r1.simplification.size() == 1, "the report has the simplification");
  const CCF::Singularity_simplification_report& sr = r1.simplification[0];
  VERIFY(sr.singularities_before == r0.singularities && sr.singularities_after == r1.singularities,
         "counts before and after in the report");
  VERIFY(index_sum(f1.indices) == 8, "Poincare-Hopf after the simplification");
  VERIFY(r1.singularities < 0.75 * r0.singularities,
         "far fewer singularities: " + std::to_string(r0.singularities) + " -> " + std::to_string(r1.singularities));
  const int close = close_opposite_pairs(s, f1.indices, o.cancellation_distance * o.edge_length);
  VERIFY(close == sr.close_pairs_after, "the report counts the close pairs left: " + std::to_string(close));
  VERIFY(sr.close_pairs_before > 20 && 5 * close <= sr.close_pairs_before,
         "close opposite pairs " + std::to_string(sr.close_pairs_before) + " -> " + std::to_string(close));
  VERIFY(sr.index_mismatches == 0, "every index is the planned one");
  // the tips of the horns carry +3/4 as solved (a quad vertex of valence 1): split, always
  const int highest0 = *std::max_element(f0.indices.begin(), f0.indices.end());
  const int highest1 = *std::max_element(f1.indices.begin(), f1.indices.end());
  VERIFY(highest0 >= 3 && highest1 <= 2, "largest index " + std::to_string(highest0) + "/4 -> " +
                                             std::to_string(highest1) + "/4");
  // also where the split distance is shorter than the mesh's edges at the tips (edge length
  // 1% of the diagonal): the quarters go to the nearest free vertices farther away
  {
    CCF::Design_options fine = o;
    fine.edge_length = 0.01 * bounding_box_diagonal(m);
    CCF::Design_report rf;
    const CCF::Cross_field ff = CCF::design_symmetric_cross_field(s, phi, fine, rf);
    const int highest = *std::max_element(ff.indices.begin(), ff.indices.end());
    VERIFY(highest <= 2 && index_sum(ff.indices) == 8,
           "at 1%: largest index " + std::to_string(highest) + "/4, Poincare-Hopf");
  }
  const CCF::Angle_error_summary e0 = CCF::symmetry_angle_error(s, f0.crosses, plane);
  const CCF::Angle_error_summary e1 = CCF::symmetry_angle_error(s, f1.crosses, plane);
  VERIFY(e1.median <= 1.1 * e0.median, "median symmetry error " + std::to_string(e0.median) + " -> " +
                                           std::to_string(e1.median) + " degrees");
  std::cerr << "cow: singularities " << r0.singularities << " -> " << r1.singularities << ", symmetry median "
            << e0.median << " -> " << e1.median << " deg, area above 10 deg " << e0.area_above_10 << " -> "
            << e1.area_above_10 << ", singularities without a mirror image " << sr.singularities_without_mirror
            << " -> " << sr.singularities_without_mirror_after << "\n";
}

// Proposition 1 for the simplified field: a random frame per face changes nothing.
static void test_simplification_frame_invariance()
{
  Mesh m = load("cow.off");
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  CCF::Design_options o;
  o.solver_tolerance = 1e-11;
  o.edge_length = 0.02 * bounding_box_diagonal(m);
  const Two_frame_designs d = design_in_two_frames(m, phi, o, 11);
  VERIFY(d.largest_difference < 1e-4,
         "random face frames: largest change of a simplified cross " + std::to_string(d.largest_difference) + " degrees");
  VERIFY(d.indices[0] == d.indices[1], "random face frames: same simplified singularities");
  VERIFY(d.reports[0].simplification[0].cancelled_pairs == d.reports[1].simplification[0].cancelled_pairs &&
             d.reports[0].simplification[0].cancelled_pairs > 0,
         "same cancellations");
}

// On a crumpled sphere (every vertex moved along its normal by up to 40% of the mean edge
// length) the field as solved has dozens of singularities at vertices of large angle
// defect. At the scale of quads three edges long the sphere needs eight quarter
// singularities. The simplification of a `Cross_field` keeps its period jumps and gets
// there: Poincare-Hopf, no close pair left, indices that are those of its jumps, and the
// parametrization sees the same singularities. The crosses alone, read with their nearest
// rotations, cannot cancel the pairs whose re-solved field turns by more than 45 degrees
// across an edge.
static void test_simplification_noisy()
{
  const Mesh m = crumpled(load("sphere966.off"), 0.4, 7);
  const CCF::Cross_field_shape s(m);
  const CCF::Cross_field f = design_without_map(s);
  const int raw = static_cast<int>(f.indices.size() - std::count(f.indices.begin(), f.indices.end(), 0));
  VERIFY(raw >= 40, "the crumpled sphere's field as solved has many singularities: " + std::to_string(raw));

  // the nearest rotations as period jumps comb to the same field as none
  const CCF::internal::Combed_cross_field c0 =
      CCF::internal::comb_cross_field(s.mesh(), s.frames(), s.transports(), f.crosses);
  const CCF::internal::Combed_cross_field c1 = CCF::internal::comb_cross_field(
      s.mesh(), s.frames(), s.transports(), f.crosses, CCF::internal::nearest_period_jumps(s.mesh(), s.frames(), f.crosses));
  VERIFY(c0.matching == c1.matching && c0.index == c1.index && c0.combed == c1.combed,
         "nearest rotations given as period jumps: the same combing");

  CCF::Singularity_simplification_options so;
  so.edge_length = 0.1 * bounding_box_diagonal(m);
  CCF::Singularity_simplification_report r_crosses, r_jumps;
  const std::vector<CCF::Complex> z = CCF::simplify_singularities(s, f.crosses, so, r_crosses);
  const CCF::Cross_field g = CCF::simplify_singularities(s, f, so, r_jumps);
  const int after = static_cast<int>(g.indices.size() - std::count(g.indices.begin(), g.indices.end(), 0));
  VERIFY(index_sum(g.indices) == 8, "Poincare-Hopf with the period jumps");
  VERIFY(g.indices == CCF::internal::quarter_indices_with_jumps(s.mesh(), s.frames(), g.crosses, g.period_jumps),
         "the indices are those of the period jumps");
  bool opposite = true;
  for(int h = 0; h < s.number_of_faces(); ++h)
    for(int i = 0; i < 3; ++i) {
      const int n = s.mesh().neighbor[h][i];
      if(n >= 0) opposite = opposite && (g.period_jumps[h][i] + g.period_jumps[n][s.mesh().neighbor_edge[h][i]]) % 4 == 0;
    }
  VERIFY(opposite, "the period jumps of the two sides of every edge are opposite");
  VERIFY(after == r_jumps.singularities_after && after <= 12 && r_jumps.close_pairs_after == 0 &&
             r_jumps.index_mismatches == 0,
         "the sphere's eight quarters at the scale of the quads: " + std::to_string(raw) + " -> " +
             std::to_string(after) + " singularities, " + std::to_string(r_jumps.close_pairs_after) + " close pairs left");
  VERIFY(r_crosses.singularities_after >= 3 * after && r_crosses.close_pairs_after > 0,
         "the crosses alone keep " + std::to_string(r_crosses.singularities_after) + " singularities, " +
             std::to_string(r_crosses.close_pairs_after) + " close pairs");
  // a random frame per face changes neither the crosses nor the singularities (Proposition 1),
  // although every representative and period jump does
  Mesh moved = m;
  CCF::Design_options o;
  o.alpha_consistency = 0.;
  o.solver_tolerance = 1e-11;
  o.edge_length = so.edge_length;
  const Two_frame_designs d = design_in_two_frames(moved, CCF::Pointwise_map(), o, 5);
  VERIFY(d.indices[0] == d.indices[1] && d.indices[0] == g.indices && d.largest_difference < 1e-4,
         "random face frames: the same simplified field (largest change " + std::to_string(d.largest_difference) +
             " degrees)");
}

/// What `read` throws: the Read_error's line and what(), or line -1 and an empty message when
/// it does not throw.
template <typename Read>
static std::pair<long, std::string> read_error_of(const Read& read)
{
  try {
    read();
  } catch(const CCF::IO::Read_error& e) {
    return std::make_pair(long(e.line_number()), std::string(e.what()));
  }
  return std::make_pair(-1L, std::string());
}

/// The files of the IO headers: a designed field and its singularities through the writers
/// and the readers, the field in Directional's .rawfield form, a pointwise map with vertex
/// and barycentric lines through its reader and writer, and every kind of bad line refused
/// with its line number.
static void test_io_files()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape shape(m);
  CCF::Design_report r;
  const CCF::Cross_field field = design(m, CCF::Pointwise_map(), 0., 0.01, r);
  const int nf = shape.number_of_faces(), nv = shape.number_of_vertices();

  // the field: one unit world vector per face, back to the same crosses (9 digits)
  std::stringstream field_text;
  CCF::IO::write_field(field_text, shape, field);
  const std::vector<Eigen::Vector3d> back = CCF::IO::read_field(field_text, "sphere.field", std::size_t(nf));
  double worst = 0., worst_normal = 0.;
  for(int f = 0; f < nf; ++f) {
    worst = std::max(worst, std::abs(shape.frames().to_complex(f, back[f]) - field.crosses[f]));
    worst_normal = std::max(worst_normal, std::abs(back[f].dot(shape.frames().normal(f))));
  }
  VERIFY(back.size() == std::size_t(nf) && worst < 1e-7 && worst_normal < 1e-7,
         "the field reads back to the same tangent crosses (largest difference " + std::to_string(worst) + ")");

  // the singularities: the same indices, one line per singular vertex, summing to chi
  std::stringstream sing_text;
  CCF::IO::write_singularities(sing_text, field.indices);
  int singular = 0, sum = 0;
  for(int i : field.indices) {
    singular += (i != 0);
    sum += i;
  }
  const std::string sing_string = sing_text.str();
  VERIFY(singular > 0 && std::count(sing_string.begin(), sing_string.end(), '\n') == singular,
         "one line per singular vertex (" + std::to_string(singular) + ")");
  const std::vector<int> indices = CCF::IO::read_singularities(sing_text, "sphere.sing", std::size_t(nv), "sphere");
  VERIFY(indices == field.indices && sum == 8, "the singularities read back to the same indices (sum 2)");

  // Directional's .rawfield: "4 F", then 4 unit vectors per face, each the previous one
  // turned by 90 degrees about the normal
  std::stringstream raw;
  CCF::IO::write_raw_field(raw, shape, field);
  int n = 0, faces = 0;
  raw >> n >> faces;
  bool rotations = (n == 4 && faces == nf);
  for(int f = 0; f < nf && rotations; ++f) {
    std::array<Eigen::Vector3d, 4> d;
    for(int k = 0; k < 4; ++k) raw >> d[k].x() >> d[k].y() >> d[k].z();
    rotations = bool(raw) && (d[0] - back[f]).norm() < 1e-7;
    for(int k = 0; k < 4 && rotations; ++k)
      rotations = (d[(k + 1) % 4] - shape.frames().normal(f).cross(d[k])).norm() < 1e-6;
  }
  std::string rest;
  VERIFY(rotations && !(raw >> rest), ".rawfield: '4 F' and the four turns of every cross, nothing more");

  // a pointwise map on a tetrahedron: vertex and barycentric lines, blank lines at the end
  Mesh tet;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0), K::Point_3(0, 0, 1), tet);
  std::vector<std::array<std::size_t, 3> > tet_faces;
  for(Mesh::Face_index f : tet.faces()) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(tet.halfedge(f), tet)) t[k++] = std::size_t(v);
    tet_faces.push_back(t);
  }
  const std::string good = "3\n2 0.25 0.25 0.5\n1\r\n0 0.5 0.5 0\n\n  \n";
  std::istringstream good_in(good);
  const CCF::Pointwise_map phi = CCF::IO::read_pointwise_map(good_in, "good.map", tet, tet, "tet", "tet");
  const CCF::Surface_point& p = phi.images[1];
  VERIFY(phi.images.size() == 4 && phi.number_of_target_vertices == 4 && phi.images[0].vertices[0] == 3 &&
             phi.images[0].weights[0] == 1. && phi.images[2].vertices[0] == 1,
         "map: vertex lines (with a '\\r') read as vertices");
  VERIFY(p.vertices[0] == int(tet_faces[2][0]) && p.vertices[1] == int(tet_faces[2][1]) &&
             p.vertices[2] == int(tet_faces[2][2]) && p.weights[0] == 0.25 && p.weights[1] == 0.25 &&
             p.weights[2] == 0.5,
         "map: a face line reads as the face's vertices, in its order, with its weights");
  // the same file read against a Polyhedron_3 (its index maps initialized by the reader)
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron ptet;
  CGAL::make_tetrahedron(K::Point_3(0, 0, 0), K::Point_3(1, 0, 0), K::Point_3(0, 1, 0), K::Point_3(0, 0, 1), ptet);
  std::istringstream good_again(good);
  const CCF::Pointwise_map pphi = CCF::IO::read_pointwise_map(good_again, "good.map", ptet, ptet, "tet", "tet");
  bool same_model = pphi.images.size() == phi.images.size();
  for(std::size_t i = 0; same_model && i < phi.images.size(); ++i)
    same_model = pphi.images[i].vertices == phi.images[i].vertices && pphi.images[i].weights == phi.images[i].weights;
  VERIFY(same_model, "map: Polyhedron_3 and Surface_mesh read the same images");
  std::stringstream map_text;
  CCF::IO::write_pointwise_map(map_text, phi, tet_faces);
  const CCF::Pointwise_map again =
      CCF::IO::read_pointwise_map(map_text, "again.map", 4, 4, tet_faces, "tet", "tet");
  bool same = again.images.size() == phi.images.size();
  for(std::size_t i = 0; same && i < phi.images.size(); ++i)
    same = again.images[i].vertices == phi.images[i].vertices && again.images[i].weights == phi.images[i].weights;
  VERIFY(same, "map: written and read back, the same images (" + map_text.str() + ")");

  // each kind of bad line: the line, "file:line: " and the reason
  struct Bad { std::string text; long line; std::string reason; };
  const std::vector<Bad> bad_maps = {
      {"0\n1\n2\n", 0, "expected 4 lines (one per vertex of 'tet'), found 3"},
      {"0\n1\n2\n3\n0\n", 0, "expected 4 lines"},
      {"0\n1 2\n2\n3\n", 2, "2 fields, expected 1"},
      {"0\n1\n2.5\n3\n", 3, "the index '2.5' is not an integer"},
      {"0\n1\n2\nthree\n", 4, "the index 'three' is not a number"},
      {"4\n1\n2\n3\n", 1, "vertex index 4 is out of range (the mesh 'tet' has 4 vertices, 0..3)"},
      {"0\n-1\n2\n3\n", 2, "vertex index -1 is out of range"},
      {"0\n1\n4 0.2 0.3 0.5\n3\n", 3, "face index 4 is out of range (the mesh 'tet' has 4 faces, 0..3)"},
      {"0\n1\n2\n0 0.2 x 0.5\n", 4, "weight b1 = 'x' is not a number"},
      {"0\n1 nan 0.5 0.5\n2\n3\n", 2, "weight b0 is NaN"},
      {"0\n1\n2 inf 0 0\n3\n", 3, "weight b0 is not finite"},
      {"0 1.5 -0.5 0\n1\n2\n3\n", 1, "weight b1 = -0.5 is negative"},
      {"0\n1\n2\n0 0.2 0.2 0.2\n", 4, "the weights sum to 0.6, not 1 (tolerance 1e-6)"}};
  for(const Bad& b : bad_maps) {
    std::istringstream in(b.text);
    const auto e = read_error_of([&] { CCF::IO::read_pointwise_map(in, "bad.map", tet, tet, "tet", "tet"); });
    const std::string head = b.line > 0 ? "bad.map:" + std::to_string(b.line) + ": " : "bad.map: ";
    VERIFY(e.first == b.line && e.second.compare(0, head.size(), head) == 0 && e.second.find(b.reason) != std::string::npos,
           "map refused at line " + std::to_string(b.line) + ": '" + e.second + "'");
  }
  const std::vector<Bad> bad_fields = {
      {"1 0 0\n", 0, "expected 4 lines (one per face), found 1"},
      {"1 0 0\n0 1\n1 0 0\n1 0 0\n", 2, "2 fields, expected 3"},
      {"1 0 0\n0 1 0\n1 zero 0\n1 0 0\n", 3, "y = 'zero' is not a number"},
      {"1 0 0\n0 1 0\n1 0 0\n0 0 nan\n", 4, "z = nan is not finite"},
      {"1 0 0\n0 2 0\n1 0 0\n1 0 0\n", 2, "the vector has length 2, not 1"}};
  for(const Bad& b : bad_fields) {
    std::istringstream in(b.text);
    const auto e = read_error_of([&] { CCF::IO::read_field(in, "bad.field", 4); });
    VERIFY(e.first == b.line && e.second.find(b.reason) != std::string::npos,
           "field refused at line " + std::to_string(b.line) + ": '" + e.second + "'");
  }
  const std::vector<Bad> bad_singularities = {
      {"0 0.25\n1\n", 2, "1 fields, expected 2"},
      {"0 0.25\n\n4 -0.25\n", 3, "vertex index 4 is out of range"},
      {"0 0.25\n1 0.3\n", 2, "the index 0.3 is not a multiple of 1/4"},
      {"0 0.25\n1 0\n", 2, "the index is 0"},
      {"0 0.25\n2 0.5\n0 0.25\n", 3, "vertex 0 is listed twice (first on line 1)"},
      {"0 a\n", 1, "the index 'a' is not a number"}};
  for(const Bad& b : bad_singularities) {
    std::istringstream in(b.text);
    const auto e = read_error_of([&] { CCF::IO::read_singularities(in, "bad.sing", 4, "tet"); });
    VERIFY(e.first == b.line && e.second.find(b.reason) != std::string::npos,
           "singularities refused at line " + std::to_string(b.line) + ": '" + e.second + "'");
  }
}

// The solve at the default tolerance against the converged field. On the mushroom, whose
// quadratic field nearly vanishes in places (where the angle of a cross is most sensitive),
// every cross is within 1 degree of the field solved to a residual of 1e-11 (0.71 degree at
// most). The former preconditioner, which held the isotropic diagonal of the consistency
// Hessian, left crosses 12.5 degrees off at the same residual, in 19 iterations where the
// preconditioner of smoothness and alignment alone takes 11.
static void test_solve_accuracy()
{
  const Mesh m = load("mushroom.off");
  const CCF::Cross_field_shape s(m);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 1));
  CCF::Design_options o;
  CCF::Design_report r0, r1;
  const CCF::Cross_field f0 = CCF::design_symmetric_cross_field(s, phi, o, r0);
  o.solver_tolerance = 1e-11;
  const CCF::Cross_field f1 = CCF::design_symmetric_cross_field(s, phi, o, r1);
  VERIFY(r1.solve.residual <= 1e-11, "the converged solve reaches its residual");
  double worst = 0.;
  for(std::size_t f = 0; f < f0.crosses.size(); ++f)
    worst = (std::max)(worst, CCF::cross_angle_degrees(f0.crosses[f], f1.crosses[f]));
  std::cout << "mushroom: " << r0.solve.iterations << " iterations to 1e-6, " << r1.solve.iterations
            << " to 1e-11; largest angle between the two fields " << worst << " degrees" << std::endl;
  VERIFY(worst < 1., "every cross within 1 degree of the converged field at the default tolerance");
  VERIFY(r0.solve.iterations < r1.solve.iterations, "the default tolerance stops earlier");
}

int main(int argc, char** argv)
{
  const std::map<std::string, std::function<void()> > cases = {
      {"poincare_hopf", test_poincare_hopf},       {"index_geometry", test_index_geometry},       {"known_indices", test_known_indices},
      {"frame_invariance", test_frame_invariance}, {"rigid_motion_scaling", test_rigid_motion_and_scaling},
      {"refinement", test_refinement},             {"consistency_hessian", test_consistency_hessian},
      {"polyhedron_model", test_polyhedron_model}, {"symmetric_gain", test_symmetric_gain},
      {"simplification_dipole", test_simplification_dipole}, {"simplification_focus", test_simplification_focus},
      {"simplification_merge", test_simplification_merge},
      {"simplification_spread", test_simplification_spread},
      {"symmetry_best_plane", test_best_reflection_plane},
      {"simplification_move_onto_defect", test_simplification_move_onto_defect},
      {"simplification_no_op", test_simplification_no_op},
      {"simplification_symmetric_cow", test_simplification_symmetric_cow},
      {"simplification_frame_invariance", test_simplification_frame_invariance},
      {"simplification_noisy", test_simplification_noisy},
      {"io_files", test_io_files},                 {"threads", test_threads},
      {"solve_accuracy", test_solve_accuracy},
      {"named_parameters", test_named_parameters},
      {"preconditions", test_preconditions}};
  return run_test_case(argc, argv, cases);
}
