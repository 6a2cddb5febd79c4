// Consistent cross fields on a pair of meshes with a functional map in a reduced basis of 50
// Laplace-Beltrami eigenfunctions per mesh. Mesh 2 is mesh 1 remeshed; the functional map is
// built from the closest-point map (any functional-map pipeline could give it instead), the
// other direction is its pseudo-inverse.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/Functional_map.h>
#include <CGAL/Consistent_cross_fields/design_cross_fields.h>

#include <iostream>
#include <memory>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;
namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  Mesh m1;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], m1) || !CGAL::is_closed(m1)) {
    std::cerr << "usage: pair_functional_map closed_mesh.off" << std::endl;
    return 1;
  }
  // mesh 2: the same surface, remeshed with about twice the vertices
  double length = 0.;
  for(auto e : edges(m1)) length += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  Mesh m2 = m1;
  PMP::isotropic_remeshing(faces(m2), length / num_edges(m1) / std::sqrt(2.), m2);
  m2.collect_garbage();
  const CCF::Cross_field_shape s1(m1), s2(m2);

  // 1. a pointwise map from mesh 2 to mesh 1 (closest points), whose pull-back takes
  // functions on mesh 1 to functions on mesh 2
  Tree tree;
  PMP::build_AABB_tree(m1, tree);
  CCF::Pointwise_map map21;
  map21.number_of_target_vertices = int(num_vertices(m1));
  for(auto v : vertices(m2)) {
    const auto loc = PMP::locate_with_AABB_tree(m2.point(v), tree, m1);
    const auto h = halfedge(loc.first, m1); // the weights refer to these three vertices
    CCF::Surface_point s;
    s.vertices = {{int(source(h, m1)), int(target(h, m1)), int(target(next(h, m1), m1))}};
    s.weights = {{loc.second[0], loc.second[1], loc.second[2]}};
    map21.images.push_back(s);
  }

  // 2. the functional map C12 = B2^+ C B1 in the bases of the first 50 eigenfunctions, and
  // C21 its pseudo-inverse
  const int k = 50;
  const auto B1 = std::make_shared<const CCF::Laplace_beltrami_basis>(s1.laplace_beltrami_basis(k));
  const auto B2 = std::make_shared<const CCF::Laplace_beltrami_basis>(s2.laplace_beltrami_basis(k));
  const CCF::Functional_map C12 = CCF::reduced_functional_map(CCF::pull_back_matrix(map21), B1, B2);
  const CCF::Functional_map C21 = CCF::inverse_functional_map(C12);
  // the map of two bases of one surface is nearly orthogonal (area-preserving)
  const double orthogonality = (C12.C.transpose() * C12.C - Eigen::MatrixXd::Identity(k, k)).norm() / std::sqrt(double(k));

  // 3. the design in the reduced bases of the functional maps
  CCF::Design_report report;
  const std::array<CCF::Cross_field, 2> fields =
      CCF::design_consistent_cross_fields(s1, s2, C12, C21, CCF::parameters::default_values(), report);

  // 4. checks: Poincare-Hopf on each mesh (the indices, in quarters, sum to 4 chi)
  bool ok = report.solve.success;
  const Mesh* meshes[2] = {&m1, &m2};
  for(int i = 0; i < 2; ++i) {
    const Mesh& m = *meshes[i];
    int sum = 0;
    for(int index : fields[i].indices) sum += index;
    const int chi = int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
    std::cout << "mesh " << i + 1 << ": " << num_vertices(m) << " vertices, " << report.singularities_per_shape[i]
              << " singularities, index sum " << sum / 4. << " (Euler characteristic " << chi << ")\n";
    ok = ok && sum == 4 * chi;
  }
  std::cout << "functional map " << C12.target_size() << " x " << C12.source_size() << ", |C^T C - I| / sqrt(k) = "
            << orthogonality << "; consistency energy " << report.consistency_energy << " ("
            << report.number_of_test_functions << " test functions), " << report.solve.iterations
            << " CG iterations to the relative residual " << report.solve.residual << std::endl;
  return ok && report.solve.residual <= report.solve.tolerance ? 0 : 1;
}
