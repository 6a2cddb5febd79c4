// A quad mesh that the mirror symmetry of the shape carries onto itself: the quads of one
// half (cut along the best mirror plane) and their mirror image, then how consistent the
// result is with the mirror (SPEC 6). Writes the quads as OBJ.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/mirror_symmetric_quad_mesh.h>
#include <CGAL/Consistent_cross_fields/quality_measures.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace CCF = CGAL::Consistent_cross_fields;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 3 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "usage: mirror_quad_mesh mesh.off quads.obj" << std::endl;
    return 1;
  }
  const CCF::Reflection_plane plane = CCF::best_reflection_plane(mesh);
  CCF::Mirror_quad_mesh_report report;
  Mesh quads;
  // the half with more vertices, quads of the default edge length (2% of the diagonal)
  CCF::mirror_symmetric_quad_mesh(mesh, plane, quads, CCF::parameters::mirror_side(0).curvature_sizing(0.5), report);
  if(!report.valid()) {
    std::cerr << "not valid: " << report.message() << std::endl;
    return 1;
  }
  // the mirror carries the quad mesh onto itself
  const CCF::Quad_mesh_consistency c =
      CCF::quad_mesh_consistency(quads, quads, [&](const Eigen::Vector3d& p) { return plane.reflect_point(p); });
  std::cout << num_faces(quads) << " quads, " << report.quality.irregular_interior_vertices << " irregular vertices, "
            << report.plane_vertices << " on the plane; " << 100. * c.landed_share
            << "% of the mirrored quad vertices within 0.1 edge of a quad vertex, "
            << 100. * c.matched_irregular_share << "% of the irregular vertices matched" << std::endl;
  if(!CGAL::IO::write_polygon_mesh(argv[2], quads, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << std::endl;
    return 1;
  }
  return 0;
}
