// Makes a symmetric mesh whose triangulation is not: the faces on one side of the mesh's
// best mirror plane (`best_reflection_plane()`) are remeshed isotropically to a multiple of
// the mean edge length (CGAL's isotropic remeshing), the others kept. For the mirror sweep
// (mirror_sweep.py) and the paper's Fig. 9 experiment.
//
//     remesh_one_side in.off out.off FACTOR
//
// FACTOR < 1 refines that side, FACTOR > 1 coarsens it.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  Mesh m;
  double factor = 0.;
  if(argc != 4 || !CGAL::IO::read_polygon_mesh(argv[1], m) || !CGAL::is_triangle_mesh(m) ||
     !((factor = std::atof(argv[3])) > 0.)) {
    std::cerr << "usage: remesh_one_side in.off out.off FACTOR (a triangle mesh, FACTOR > 0)" << std::endl;
    return 2;
  }
  const CGAL::Consistent_cross_fields::Reflection_plane plane = CGAL::Consistent_cross_fields::best_reflection_plane(m);
  double mean = 0.;
  for(auto e : edges(m)) mean += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  mean /= double(num_edges(m));
  std::vector<Mesh::Face_index> side;
  for(auto f : faces(m)) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(auto v : vertices_around_face(halfedge(f, m), m)) c += Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z());
    if((c / 3. - plane.point).dot(plane.normal) > 0.) side.push_back(f);
  }
  CGAL::Polygon_mesh_processing::isotropic_remeshing(side, factor * mean, m,
                                                     CGAL::parameters::number_of_iterations(3).protect_constraints(false));
  m.collect_garbage();
  if(!CGAL::IO::write_polygon_mesh(argv[2], m, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << std::endl;
    return 1;
  }
  std::cout << argv[2] << ": " << num_vertices(m) << " vertices, " << num_faces(m) << " faces (one side at " << factor
            << " times the mean edge " << mean << ")" << std::endl;
  return 0;
}
