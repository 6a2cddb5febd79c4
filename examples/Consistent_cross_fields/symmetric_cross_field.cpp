// Symmetric cross field design on one mesh: the reflection across the best mirror plane is
// the self-map; the crosses and singularities are written into property maps.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "usage: symmetric_cross_field mesh.off" << std::endl;
    return 1;
  }
  // 1. the symmetry: reflection across the best plane, projected on the surface
  const CCF::Reflection_plane plane = CCF::best_reflection_plane(mesh);
  const CCF::Pointwise_map self_map = CCF::reflection_symmetry_map(mesh, plane);

  // 2. the design, written into property maps
  auto cross = mesh.add_property_map<Mesh::Face_index, K::Vector_3>("f:cross").first;
  auto index = mesh.add_property_map<Mesh::Vertex_index, double>("v:index").first;
  const CCF::Design_report report = CCF::design_symmetric_cross_field(
      mesh, self_map, cross, index,
      CCF::parameters::vertex_point_map(mesh.points()).alpha_consistency(0.9).number_of_threads(0));

  // 3. check: on a closed mesh the indices sum to the Euler characteristic (Poincare-Hopf)
  double sum = 0.;
  int singular = 0;
  for(auto v : vertices(mesh)) {
    sum += index[v];
    singular += (index[v] != 0.);
  }
  const int chi = int(num_vertices(mesh)) - int(num_edges(mesh)) + int(num_faces(mesh));
  std::cout << num_faces(mesh) << " faces, mirror plane normal (" << plane.normal.transpose() << ")\n"
            << singular << " singularities, index sum " << sum << " (Euler characteristic " << chi << ")\n"
            << "energies: smoothness " << report.smoothness_energy << ", consistency " << report.consistency_energy
            << " (" << report.number_of_test_functions << " test functions), alignment " << report.alignment_energy
            << std::endl;
  const bool poincare_hopf = !CGAL::is_closed(mesh) || std::abs(sum - chi) < 1e-9;
  return report.solve.success && poincare_hopf ? 0 : 1;
}
