// Consistent cross fields on a pair of meshes with a pointwise map, in the full (hat) basis.
// Mesh 2 is mesh 1 remeshed (other connectivity, about twice the vertices); the map from
// mesh 1 to mesh 2 is the closest point, the other direction is derived from it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/inverse_pointwise_map.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;
namespace CCF = CGAL::Consistent_cross_fields;
namespace PMP = CGAL::Polygon_mesh_processing;

// the image of every vertex of `from`: the closest point of `to`, as barycentric weights of
// the corners of its face
CCF::Pointwise_map closest_point_map(const Mesh& from, const Mesh& to, const Tree& tree)
{
  CCF::Pointwise_map phi;
  phi.number_of_target_vertices = int(num_vertices(to));
  for(auto v : vertices(from)) {
    const auto loc = PMP::locate_with_AABB_tree(from.point(v), tree, to);
    const auto h = halfedge(loc.first, to); // the weights refer to these three vertices
    CCF::Surface_point s;
    s.vertices = {{int(source(h, to)), int(target(h, to)), int(target(next(h, to), to))}};
    s.weights = {{loc.second[0], loc.second[1], loc.second[2]}};
    phi.images.push_back(s);
  }
  return phi;
}

int main(int argc, char** argv)
{
  Mesh m1;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], m1) || !CGAL::is_closed(m1)) {
    std::cerr << "usage: pair_pointwise_map closed_mesh.off" << std::endl;
    return 1;
  }
  // mesh 2: the same surface, remeshed with about twice the vertices
  double length = 0.;
  for(auto e : edges(m1)) length += std::sqrt(CGAL::squared_distance(m1.point(source(e, m1)), m1.point(target(e, m1))));
  Mesh m2 = m1;
  PMP::isotropic_remeshing(faces(m2), length / num_edges(m1) / std::sqrt(2.), m2);
  m2.collect_garbage();

  // 1. the map from mesh 1 to mesh 2 (closest points) and its inverse
  Tree tree1, tree2;
  PMP::build_AABB_tree(m1, tree1);
  PMP::build_AABB_tree(m2, tree2);
  const CCF::Pointwise_map map12 = closest_point_map(m1, m2, tree2);
  const CCF::Cross_field_shape s1(m1), s2(m2);
  const CCF::Pointwise_map map21 = CCF::inverse_pointwise_map(s1.mesh(), s2.mesh(), map12);

  // 2. the design in the full basis (basis_size = 0, the default)
  CCF::Design_report report;
  const std::array<CCF::Cross_field, 2> fields = CCF::design_consistent_cross_fields(
      s1, s2, map12, map21, CCF::parameters::basis_size(0).alpha_consistency(0.9), report);

  // 3. checks: Poincare-Hopf on each mesh (the indices, in quarters, sum to 4 chi), and the
  // crosses agree where the surfaces coincide: the cross of mesh 1 at the centroid of every
  // face of mesh 2 against the cross of that face, modulo 90 degrees
  bool ok = report.solve.success;
  const Mesh* meshes[2] = {&m1, &m2};
  for(int k = 0; k < 2; ++k) {
    const Mesh& m = *meshes[k];
    int sum = 0;
    for(int i : fields[k].indices) sum += i;
    const int chi = int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
    std::cout << "mesh " << k + 1 << ": " << num_vertices(m) << " vertices, " << report.singularities_per_shape[k]
              << " singularities, index sum " << sum / 4. << " (Euler characteristic " << chi << ")\n";
    ok = ok && sum == 4 * chi;
  }
  const CCF::Angle_error_summary error = CCF::pushforward_angle_error(s2, fields[1].crosses, [&](int g) {
    const auto h = halfedge(Mesh::Face_index(g), m2);
    const K::Point_3 c = CGAL::centroid(m2.point(source(h, m2)), m2.point(target(h, m2)), m2.point(target(next(h, m2), m2)));
    const int f = int(PMP::locate_with_AABB_tree(c, tree1, m1).first);
    return s1.frames().to_vector(f, fields[0].crosses[f]);
  });
  std::cout << "consistency energy " << report.consistency_energy << " (" << report.number_of_test_functions
            << " test functions); angle between the crosses of the two meshes: median " << error.median
            << " degrees, " << 100. * error.area_above_10 << "% of the area above 10 degrees" << std::endl;
  return ok && error.median < 5. ? 0 : 1;
}
