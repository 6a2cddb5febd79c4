// Must not compile (test compile_int_index_map_rejected): the indices of a cross field are
// multiples of 1/4, so an int-valued index map would receive them rounded to 0. The package
// refuses it with a static assertion that says why.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Consistent_cross_fields/design_cross_fields.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main()
{
  Mesh mesh;
  auto cross = mesh.add_property_map<Mesh::Face_index, K::Vector_3>("f:cross").first;
  auto index = mesh.add_property_map<Mesh::Vertex_index, int>("v:index").first;
  CGAL::Consistent_cross_fields::design_symmetric_cross_field(mesh, CGAL::Consistent_cross_fields::Pointwise_map(),
                                                              cross, index);
  return 0;
}
