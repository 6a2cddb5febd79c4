// Consistent cross fields on two meshes of one shape with different connectivity: the map
// from mesh 1 to mesh 2 is the closest point; the other direction is derived; the design
// runs in a reduced basis of 50 Laplace-Beltrami eigenfunctions.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Mesh m1;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], m1)) {
    std::cerr << "usage: pair_cross_fields mesh.off" << std::endl;
    return 1;
  }
  // mesh 2: the same surface, remeshed with about twice the vertices
  Mesh m2 = m1;
  double length = 0.;
  for(auto e : edges(m1)) length += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(m2), length / num_edges(m1) / std::sqrt(2.), m2);
  m2.collect_garbage();

  // 1. the map from mesh 1 to mesh 2 (closest points), and its inverse
  CCF::internal::Closest_surface_point<Mesh, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> > closest(m2, m2.points());
  CCF::Pointwise_map map12;
  map12.number_of_target_vertices = int(num_vertices(m2));
  for(auto v : vertices(m1)) {
    const K::Point_3& p = m1.point(v);
    map12.images.push_back(closest.query(Eigen::Vector3d(p.x(), p.y(), p.z()), get(boost::vertex_index, m2)));
  }
  const CCF::Cross_field_shape s1(m1), s2(m2);
  const CCF::Pointwise_map map21 = CCF::inverse_pointwise_map(s1.mesh(), s2.mesh(), map12);

  // 2. the design in a reduced basis of 50 functions
  CCF::Design_options options;
  options.basis_size = 50;
  CCF::Design_report report;
  const std::array<CCF::Cross_field, 2> fields =
      CCF::design_consistent_cross_fields(s1, s2, map12, map21, options, report);

  std::cout << "mesh 1: " << num_vertices(m1) << " vertices, " << report.singularities_per_shape[0]
            << " singularities; mesh 2: " << num_vertices(m2) << " vertices, " << report.singularities_per_shape[1]
            << " singularities; " << report.solve.iterations << " CG iterations, residual " << report.solve.residual
            << std::endl;
  // Poincare-Hopf on each mesh: the indices (in quarters) sum to 4 times the Euler characteristic
  bool ok = report.solve.success;
  const Mesh* meshes[2] = {&m1, &m2};
  for(int k = 0; k < 2; ++k) {
    int sum = 0;
    for(int i : fields[k].indices) sum += i;
    const Mesh& m = *meshes[k];
    ok = ok && sum == 4 * (int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m)));
  }
  return ok ? 0 : 1;
}
