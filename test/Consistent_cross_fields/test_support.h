// What the test programs share: the VERIFY macro (not CHECK: glog, which Ceres includes, defines that), the data directory, reading a mesh, and
// the command line `<program> <case> <data directory>`.
#ifndef CONSISTENT_CROSS_FIELDS_TEST_SUPPORT_H
#define CONSISTENT_CROSS_FIELDS_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <CGAL/Consistent_cross_fields/Pointwise_map.h>
#include <CGAL/Consistent_cross_fields/symmetry_map.h>

#include <random>
#include <vector>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static int failures = 0;
#define VERIFY(cond, what)                                                                \
  do {                                                                                   \
    if(!(cond)) {                                                                        \
      ++failures;                                                                        \
      std::cerr << "FAILED: " << what << " (" #cond ") at line " << __LINE__ << std::endl; \
    } else {                                                                             \
      std::cout << "ok: " << what << std::endl;                                          \
    }                                                                                    \
  } while(false)

static std::string data_dir;

static Mesh load(const std::string& name)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(data_dir + "/" + name, m) || num_faces(m) == 0) {
    std::cerr << "cannot read " << data_dir + "/" + name << std::endl;
    std::exit(2);
  }
  return m;
}

static int euler_characteristic(const Mesh& m)
{
  return int(num_vertices(m)) - int(num_edges(m)) + int(num_faces(m));
}

/// `m` with every vertex moved along its normal by a random amount of at most `amplitude`
/// times the mean edge length (a fixed seed): a noisy scan of the same shape, with large
/// angle defects at many vertices
static Mesh crumpled(Mesh m, double amplitude, unsigned seed)
{
  double mean = 0.;
  for(auto e : edges(m)) mean += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  mean /= double(num_edges(m));
  std::vector<K::Vector_3> normal;
  for(auto v : vertices(m)) normal.push_back(CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-amplitude * mean, amplitude * mean);
  for(auto v : vertices(m)) m.point(v) = m.point(v) + offset(rng) * normal[v.idx()];
  return m;
}

/// The cow of libcgal-demo's data, mirror-symmetric across z, with the faces on one side
/// of its vertex centroid remeshed to `edge_length`: a symmetric surface whose
/// triangulation is not.
static Mesh asymmetric_cow(double edge_length)
{
  Mesh m = load("cow.off");
  double c = 0.;
  for(auto v : vertices(m)) c += m.point(v).z();
  c /= num_vertices(m);
  std::vector<Mesh::Face_index> side;
  for(auto f : faces(m)) {
    double z = 0.;
    for(auto v : vertices_around_face(halfedge(f, m), m)) z += m.point(v).z();
    if(z / 3. > c) side.push_back(f);
  }
  CGAL::Polygon_mesh_processing::isotropic_remeshing(side, edge_length, m, CGAL::parameters::number_of_iterations(3));
  m.collect_garbage();
  return m;
}

/// The map sending every vertex of `from` to its closest point on `onto` (the surfaces of
/// both are the same shape in the pairs of the tests)
inline CGAL::Consistent_cross_fields::Pointwise_map closest_point_map(const Mesh& from, const Mesh& onto)
{
  CGAL::Consistent_cross_fields::internal::Closest_surface_point<Mesh, Mesh::Property_map<Mesh::Vertex_index, K::Point_3> >
      cp(onto, onto.points());
  CGAL::Consistent_cross_fields::Pointwise_map phi;
  phi.number_of_target_vertices = int(num_vertices(onto));
  for(auto v : vertices(from)) {
    const K::Point_3& p = from.point(v);
    phi.images.push_back(cp.query(Eigen::Vector3d(p.x(), p.y(), p.z()), get(boost::vertex_index, onto)));
  }
  return phi;
}

/// runs the case named by argv[1] with the data directory argv[2]
static int run_test_case(int argc, char** argv, const std::map<std::string, std::function<void()> >& cases)
{
  if(argc < 3) {
    std::cerr << "usage: " << argv[0] << " <case> <data directory>" << std::endl;
    return 2;
  }
  data_dir = argv[2];
  const auto it = cases.find(argv[1]);
  if(it == cases.end()) {
    std::cerr << "unknown case " << argv[1] << std::endl;
    return 2;
  }
  it->second();
  std::cout << (failures ? "FAILED" : "PASSED") << std::endl;
  return failures ? 1 : 0;
}

#endif
