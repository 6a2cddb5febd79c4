// A Polyhedron_3 whose points live outside the mesh (here: the input scaled to a unit box,
// in a std::vector), read through a custom vertex point map. The package's parameters and
// CGAL's (the point map, the index maps) go in one chain, in any order.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <boost/property_map/property_map.hpp>
#include <boost/property_map/vector_property_map.hpp>

#include <algorithm>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Polyhedron;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Polyhedron p;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], p)) {
    std::cerr << "usage: polyhedron_point_map mesh.off" << std::endl;
    return 1;
  }
  CGAL::set_halfedgeds_items_id(p);
  auto vim = get(boost::vertex_index, p);
  auto fim = get(boost::face_index, p);

  // the points, scaled into the unit box, outside the polyhedron
  const CGAL::Bbox_3 box = CGAL::bbox_3(p.points_begin(), p.points_end());
  const double size = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  std::vector<K::Point_3> points(num_vertices(p));
  for(auto v : vertices(p)) {
    const K::Point_3& q = v->point();
    points[get(vim, v)] = K::Point_3((q.x() - box.xmin()) / size, (q.y() - box.ymin()) / size, (q.z() - box.zmin()) / size);
  }
  auto vpm = boost::make_iterator_property_map(points.begin(), vim);

  // the mirror symmetry and the design, every parameter in one chain
  const auto np = CCF::parameters::vertex_point_map(vpm).vertex_index_map(vim).face_index_map(fim)
                      .alpha_consistency(0.9).number_of_test_functions(20);
  const CCF::Reflection_plane plane = CCF::best_reflection_plane(p, np);
  const CCF::Pointwise_map self_map = CCF::reflection_symmetry_map(p, plane, np);
  auto cross = boost::make_vector_property_map<K::Vector_3>(fim);
  auto index = boost::make_vector_property_map<double>(vim);
  const CCF::Design_report report = CCF::design_symmetric_cross_field(p, self_map, cross, index, np);

  // Poincare-Hopf: on a closed mesh the indices sum to the Euler characteristic
  double sum = 0.;
  for(auto v : vertices(p)) sum += get(index, v);
  const int chi = int(num_vertices(p)) - int(num_edges(p)) + int(num_faces(p));
  std::cout << num_faces(p) << " faces, " << report.singularities << " singularities, index sum " << sum
            << " (Euler characteristic " << chi << "), " << report.solve.iterations << " CG iterations" << std::endl;
  return report.solve.success && (!CGAL::is_closed(p) || std::abs(sum - chi) < 1e-9) ? 0 : 1;
}
