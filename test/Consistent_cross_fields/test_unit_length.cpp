// Tests of the unit-length variant (Design_options::unit_length, Ceres): every power vector
// of the result has unit length; its blended energy, recomputed from the energies of the
// design report, is no higher than that of the normalized quadratic solution and moves by
// what the minimizer says; where the quadratic field shrinks, the symmetry error improves;
// the result does not depend on the face frames; the two minimizers agree; pairs in a
// reduced basis (dense consistency rows) work.
#include "test_support.h"

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace CCF = CGAL::Consistent_cross_fields;

// the blended energy (1 - a_l)[(1 - a_c) E_s + a_c E_c] + a_l E_l, up to a constant
static double blended(const CCF::Design_options& o, double es, double ec, double el)
{
  const double ac = o.alpha_consistency, al = o.alpha_alignment;
  return (1. - al) * ((1. - ac) * es + ac * ec) + al * el;
}

static double largest_length_error(const CCF::Cross_field& f)
{
  double worst = 0.;
  for(Eigen::Index i = 0; i < f.power.size() / 2; ++i)
    worst = std::max(worst, std::abs(std::hypot(f.power(2 * i), f.power(2 * i + 1)) - 1.));
  for(const CCF::Complex& c : f.crosses) worst = std::max(worst, std::abs(std::abs(c) - 1.));
  return worst;
}

static int index_sum(const CCF::Cross_field& f)
{
  int s = 0;
  for(int i : f.indices) s += i;
  return s;
}

// One shape with a mirror symmetry: the quadratic design, then the unit-length one; checks
// the unit length, the energy, and returns both fields for further checks.
struct Symmetric_run
{
  CCF::Cross_field quadratic, unit;
  CCF::Design_report quadratic_report, unit_report;
};

static Symmetric_run run_symmetric(const CCF::Cross_field_shape& shape, const CCF::Pointwise_map& phi,
                                   CCF::Design_options o, const std::string& what)
{
  Symmetric_run r;
  o.unit_length = false;
  r.quadratic = CCF::design_symmetric_cross_field(shape, phi, o, r.quadratic_report);
  o.unit_length = true;
  r.unit = CCF::design_symmetric_cross_field(shape, phi, o, r.unit_report);
  const CCF::Unit_length_report& u = r.unit_report.unit_length;
  VERIFY(u.ran && u.iterations > 0, what + ": the unit-length minimizer ran (" + u.method + ", " +
                                       std::to_string(u.iterations) + " iterations, " + u.termination + ")");
  VERIFY(largest_length_error(r.unit) < 1e-12, what + ": every power vector and cross has unit length");
  // the energies, from the report's terms: the normalized quadratic field against the result
  const Eigen::VectorXd normalized = CCF::internal::unit_power_field(r.quadratic.crosses);
  const double before = blended(o, r.quadratic_report.unit_smoothness_energy,
                                r.quadratic_report.unit_consistency_energy, shape.alignment().energy(normalized));
  const double after = blended(o, r.unit_report.smoothness_energy, r.unit_report.consistency_energy,
                               r.unit_report.alignment_energy);
  std::cout << what << ": blended energy " << before << " -> " << after << " (minimizer: " << u.initial_energy
            << " -> " << u.final_energy << ", " << u.seconds << " s)" << std::endl;
  VERIFY(after <= before + 1e-12 * std::abs(before), what + ": the energy is no higher than the normalized quadratic's");
  VERIFY(after < before - 1e-6 * std::abs(before), what + ": the minimizer lowers the energy");
  VERIFY(std::abs((after - before) - (u.final_energy - u.initial_energy)) < 1e-6 * (1. + std::abs(before)),
        what + ": the minimizer's energy is the design's blended energy (same change)");
  return r;
}

// The mushroom (libcgal-demo), a disk with a mirror symmetry: its quadratic field shrinks
// to almost nothing in places (smallest / median |u_f| about 0.002); the unit-length field
// is more symmetric there.
static void test_shrunken_symmetric()
{
  const Mesh m = load("mushroom.off");
  const CCF::Cross_field_shape shape(m);
  const CCF::Reflection_plane plane = CCF::best_reflection_plane(m);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, plane);
  CCF::Design_options o;
  const Symmetric_run r = run_symmetric(shape, phi, o, "mushroom");
  const double ratio = r.unit_report.unit_length.shrink_ratio;
  std::vector<double> length(shape.number_of_faces());
  for(int f = 0; f < shape.number_of_faces(); ++f)
    length[f] = std::hypot(r.quadratic.power(2 * f), r.quadratic.power(2 * f + 1));
  std::vector<double> sorted = length;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  VERIFY(std::abs(ratio - sorted.front() / median) < 1e-12, "the report's shrink ratio is smallest / median |u_f|");
  VERIFY(ratio < 0.05, "the quadratic field shrinks: smallest / median |u_f| = " + std::to_string(ratio));
  const CCF::Angle_error_summary eq = CCF::symmetry_angle_error(shape, r.quadratic.crosses, plane);
  const CCF::Angle_error_summary eu = CCF::symmetry_angle_error(shape, r.unit.crosses, plane);
  const std::vector<double>& area = shape.frames().areas();
  for(double t : {0.1, 0.25}) {
    double a = 0., sq = 0., su = 0.;
    int n = 0;
    for(int f = 0; f < shape.number_of_faces(); ++f)
      if(length[f] < t * median) {
        a += area[f];
        sq += area[f] * eq.per_face[f];
        su += area[f] * eu.per_face[f];
        ++n;
      }
    VERIFY(n >= 20, "faces where |u_f| < " + std::to_string(t) + " median: " + std::to_string(n));
    std::cout << "  mean symmetry error there: quadratic " << sq / a << " deg, unit length " << su / a << " deg"
              << std::endl;
    VERIFY(su < 0.75 * sq, "where the quadratic field shrank (|u_f| < " + std::to_string(t) +
                              " median), the unit-length field is more symmetric");
  }
  VERIFY(eu.median < 1.5 * eq.median + 0.1, "the unit-length field stays symmetric elsewhere: median " +
                                               std::to_string(eu.median) + " deg against " + std::to_string(eq.median));
  VERIFY(r.unit_report.singularities == r.quadratic_report.singularities,
        "the singularities are those of the quadratic field (" + std::to_string(r.unit_report.singularities) + ")");
}

// Proposition 1 for the unit-length variant: the angles of a face move with its frame, and
// the minimizer's steps do not depend on that shift. (On the cow: on a sphere the quadratic
// design is the smoothest field, whose eigenspace is degenerate.)
static void test_frame_invariance()
{
  const Mesh m = load("cow.off");
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 2));
  CCF::Design_options o;
  o.unit_length = true;
  o.solver_tolerance = 1e-11;
  const CCF::Cross_field_shape s1(m);
  Mesh mr = m;
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  auto ref = mr.add_property_map<Mesh::Face_index, K::Vector_3>("f:ref").first;
  for(auto f : faces(mr)) ref[f] = K::Vector_3(g(rng), g(rng), g(rng));
  const CCF::Cross_field_shape s2(mr, CCF::parameters::face_reference_direction_map(ref));
  for(CCF::Unit_length_solver solver : {CCF::Unit_length_solver::lbfgs, CCF::Unit_length_solver::sparse_least_squares}) {
    o.unit_length_solver = solver;
    o.unit_length_iterations = solver == CCF::Unit_length_solver::lbfgs ? 3000 : 20;
    CCF::Design_report r1, r2;
    const CCF::Cross_field f1 = CCF::design_symmetric_cross_field(s1, phi, o, r1);
    const CCF::Cross_field f2 = CCF::design_symmetric_cross_field(s2, phi, o, r2);
    double worst = 0.;
    for(int f = 0; f < s1.number_of_faces(); ++f) {
      const Eigen::Vector3d a = s1.frames().to_vector(f, f1.crosses[f]), b = s2.frames().to_vector(f, f2.crosses[f]);
      const double d = CCF::cross_angle_degrees(s1.frames().to_complex(f, a), s1.frames().to_complex(f, b));
      worst = std::max(worst, d);
    }
    // Levenberg-Marquardt takes the same steps in both frames; L-BFGS stops where the cost
    // changes by less than 1e-10 (relative), in a valley flat enough that rounding leaves
    // the angles determined to about 0.01 degree (measured 0.011 on the cow)
    const bool lm = solver == CCF::Unit_length_solver::sparse_least_squares;
    const double angle_tolerance = lm ? 1e-6 : 0.05;
    VERIFY(worst < angle_tolerance, r1.unit_length.method + ", random face frames: largest change of a cross " +
                                        std::to_string(worst) + " degrees");
    VERIFY(std::abs(r1.unit_length.final_energy - r2.unit_length.final_energy) <
               1e-8 * std::abs(r1.unit_length.final_energy),
           r1.unit_length.method + ", random face frames: the same energy");
    VERIFY(f1.indices == f2.indices, r1.unit_length.method + ", random face frames: same singularities");
    VERIFY(index_sum(f1) == 4 * euler_characteristic(m), r1.unit_length.method + ": Poincare-Hopf");
  }
}

// The two minimizers (L-BFGS and sparse least squares) reach the same energy from the same
// start on a problem whose residuals are sparse.
static void test_minimizers_agree()
{
  const Mesh m = load("sphere966.off");
  const CCF::Cross_field_shape shape(m);
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::axis_reflection_plane(m, 0));
  CCF::Design_options o;
  o.unit_length_iterations = 3000;
  o.unit_length_solver = CCF::Unit_length_solver::lbfgs;
  const Symmetric_run a = run_symmetric(shape, phi, o, "sphere966, L-BFGS");
  o.unit_length_solver = CCF::Unit_length_solver::sparse_least_squares;
  const Symmetric_run b = run_symmetric(shape, phi, o, "sphere966, sparse least squares");
  const CCF::Unit_length_report &ua = a.unit_report.unit_length, &ub = b.unit_report.unit_length;
  VERIFY(ua.method == "L-BFGS" && ub.method == "sparse least squares" && ub.residual_blocks > 0,
        "the two minimizers ran (" + std::to_string(ub.residual_blocks) + " residual blocks)");
  VERIFY(std::abs(ua.initial_energy - ub.initial_energy) < 1e-12 * (1. + std::abs(ua.initial_energy)), "the same start");
  const double drop = ua.initial_energy - std::min(ua.final_energy, ub.final_energy);
  VERIFY(std::abs(ua.final_energy - ub.final_energy) < 0.01 * drop,
        "the same minimum: " + std::to_string(ua.final_energy) + " and " + std::to_string(ub.final_energy));
}

// A pair in a reduced basis: the consistency rows are dense, L-BFGS runs matrix-free; the
// sparse least squares refuses it.
static void test_reduced_pair()
{
  const Mesh m1 = load("cow.off");
  Mesh m2 = m1;
  double length = 0.;
  for(auto e : edges(m1)) length += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(m2), 1.2 * length / num_edges(m1), m2);
  m2.collect_garbage();
  const CCF::Cross_field_shape s1(m1), s2(m2);
  const CCF::Pointwise_map map12 = closest_point_map(m1, m2), map21 = closest_point_map(m2, m1);
  CCF::Design_options o;
  o.basis_size = 40;
  CCF::Design_report rq, ru;
  const auto q = CCF::design_consistent_cross_fields(s1, s2, map12, map21, o, rq);
  o.unit_length = true;
  const auto u = CCF::design_consistent_cross_fields(s1, s2, map12, map21, o, ru);
  VERIFY(ru.unit_length.method == "L-BFGS", "reduced basis: L-BFGS");
  VERIFY(largest_length_error(u[0]) < 1e-12 && largest_length_error(u[1]) < 1e-12, "reduced pair: unit length");
  VERIFY(ru.unit_length.final_energy < ru.unit_length.initial_energy, "reduced pair: the energy decreases (" +
                                                                         std::to_string(ru.unit_length.initial_energy) +
                                                                         " -> " + std::to_string(ru.unit_length.final_energy) + ")");
  const double before = blended(o, rq.unit_smoothness_energy, rq.unit_consistency_energy,
                                s1.alignment().energy(CCF::internal::unit_power_field(q[0].crosses)) +
                                    s2.alignment().energy(CCF::internal::unit_power_field(q[1].crosses)));
  const double after = blended(o, ru.smoothness_energy, ru.consistency_energy, ru.alignment_energy);
  VERIFY(std::abs((after - before) - (ru.unit_length.final_energy - ru.unit_length.initial_energy)) <
            1e-6 * (1. + std::abs(before)),
        "reduced pair: the minimizer's energy is the design's blended energy");
  VERIFY(index_sum(u[0]) == 4 * euler_characteristic(m1) && index_sum(u[1]) == 4 * euler_characteristic(m2),
        "reduced pair: Poincare-Hopf on both meshes");
  o.unit_length_solver = CCF::Unit_length_solver::sparse_least_squares;
  bool refused = false;
  try {
    CCF::design_consistent_cross_fields(s1, s2, map12, map21, o, ru);
  } catch(const std::invalid_argument& e) {
    refused = std::string(e.what()).find("full basis") != std::string::npos;
  }
  VERIFY(refused, "sparse least squares in a reduced basis is refused with a clear message");
  o.unit_length_solver = CCF::Unit_length_solver::automatic;
  o.unit_length_iterations = 0;
  refused = false;
  try {
    CCF::design_consistent_cross_fields(s1, s2, map12, map21, o, ru);
  } catch(const std::invalid_argument&) {
    refused = true;
  }
  VERIFY(refused, "0 unit-length iterations are refused");
}

// The one-call entry point on a FaceGraph with the named parameters unit_length and
// progress_callback gives the crosses of the Cross_field_shape overload.
static void test_face_graph_entry()
{
  const Mesh m = load("mushroom.off");
  const CCF::Pointwise_map phi = CCF::reflection_symmetry_map(m, CCF::best_reflection_plane(m));
  Mesh mm = m;
  auto cross = mm.add_property_map<Mesh::Face_index, K::Vector_3>("f:cross").first;
  auto index = mm.add_property_map<Mesh::Vertex_index, double>("v:index").first;
  int calls = 0;
  double last = -1.;
  const CCF::Design_report r = CCF::design_symmetric_cross_field(
      mm, phi, cross, index,
      CCF::parameters::unit_length(true, CCF::parameters::progress_callback([&](const std::string& s, double x) {
        ++calls;
        if(s == "unit length") last = x;
      })));
  VERIFY(r.unit_length.ran && r.unit_length.final_energy <= r.unit_length.initial_energy,
         "FaceGraph entry: the unit-length variant ran");
  VERIFY(calls > 3 && last > 0., "FaceGraph entry: progress reported (" + std::to_string(calls) + " calls)");
  const CCF::Cross_field_shape shape(m);
  CCF::Design_options o;
  o.unit_length = true;
  CCF::Design_report r2;
  const CCF::Cross_field f = CCF::design_symmetric_cross_field(shape, phi, o, r2);
  double worst = 0.;
  for(auto fd : faces(mm)) {
    const int i = int(fd);
    const K::Vector_3 c = cross[fd];
    worst = std::max(worst, CCF::cross_angle_degrees(shape.frames().to_complex(i, Eigen::Vector3d(c.x(), c.y(), c.z())),
                                                     f.crosses[i]));
  }
  VERIFY(worst < 1e-9, "FaceGraph entry: the crosses of the Cross_field_shape overload");
}

int main(int argc, char** argv)
{
  return run_test_case(argc, argv,
                       {{"shrunken_symmetric", test_shrunken_symmetric},
                        {"frame_invariance", test_frame_invariance},
                        {"minimizers_agree", test_minimizers_agree},
                        {"reduced_pair", test_reduced_pair},
                        {"face_graph_entry", test_face_graph_entry}});
}
