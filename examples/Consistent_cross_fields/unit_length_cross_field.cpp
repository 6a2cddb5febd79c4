// The unit-length variant: the symmetric design of one mesh, then the same energy minimized
// with every cross of unit length (Ceres, started from the quadratic solution). The
// quadratic field shrinks where smoothness, alignment and symmetry fight; the unit-length
// field cannot, and says how far its energy went down.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "usage: unit_length_cross_field mesh.off" << std::endl;
    return 1;
  }
  if(!CCF::has_unit_length_variant()) {
    std::cerr << "this build has no unit-length variant (configure with Ceres)" << std::endl;
    return 1;
  }
  const CCF::Cross_field_shape shape(mesh);
  const CCF::Reflection_plane plane = CCF::best_reflection_plane(mesh);
  const CCF::Pointwise_map self_map = CCF::reflection_symmetry_map(mesh, plane);

  // L-BFGS by default; Unit_length_solver::sparse_least_squares in the full basis
  CCF::Design_report report;
  const CCF::Cross_field field = CCF::design_symmetric_cross_field(
      shape, self_map, CCF::parameters::unit_length(true).unit_length_iterations(1000), report);

  const CCF::Unit_length_report& u = report.unit_length;
  std::cout << "quadratic field: smallest / median |u_f| = " << u.shrink_ratio << "\n"
            << u.method << ": " << u.iterations << " iterations in " << u.seconds << " s, energy "
            << u.initial_energy << " -> " << u.final_energy << " (" << u.termination << ")\n";
  const CCF::Angle_error_summary e = CCF::symmetry_angle_error(shape, field.crosses, plane);
  std::cout << report.singularities << " singularities; symmetry error median " << e.median << " deg\n";

  double worst = 0.; // every power vector has unit length
  for(int f = 0; f < shape.number_of_faces(); ++f)
    worst = std::max(worst, std::abs(std::hypot(field.power(2 * f), field.power(2 * f + 1)) - 1.));
  return u.ran && worst < 1e-12 && u.final_energy <= u.initial_energy ? 0 : 1;
}
