// The main job on one mesh: a cross field consistent with the mirror symmetry of the shape,
// then its quad mesh (seamless integer-grid parametrization and extraction of the integer
// iso-lines), written as OBJ.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/quad_mesh.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 3 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "usage: symmetric_quad_mesh mesh.off quads.obj [edge length]" << std::endl;
    return 1;
  }
  // 1. the shape, its symmetry and the symmetric cross field
  const CCF::Cross_field_shape shape(mesh);
  const CCF::Pointwise_map self_map = CCF::reflection_symmetry_map(mesh, CCF::best_reflection_plane(mesh));
  // 0 is the default edge length (2% of the bounding-box diagonal)
  const double h = argc > 3 ? std::stod(argv[3]) : 0.;
  CCF::Design_report design;
  const CCF::Cross_field field = CCF::design_symmetric_cross_field(
      shape, self_map, CCF::parameters::alpha_consistency(0.9).edge_length(h), design);

  // 2. its quad mesh, with the same chain style
  Mesh quads;
  const CCF::Quad_mesh_report report =
      CCF::quad_mesh(shape, field, quads, CCF::parameters::edge_length(h).refinement_rounds(1));

  std::cout << design.singularities << " singularities; " << num_faces(quads) << " quads of edge length "
            << report.edge_length << ", " << report.extraction.irregular_vertices << " irregular vertices; "
            << (report.valid() ? "valid" : "not valid: " + report.message()) << std::endl;
  if(!CGAL::IO::write_polygon_mesh(argv[2], quads, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << std::endl;
    return 1;
  }
  return report.valid() ? 0 : 1;
}
