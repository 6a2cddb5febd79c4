// What the test programs share: the CHECK macro, the data directory, reading a mesh, and
// the command line `<program> <case> <data directory>`.
#ifndef CONSISTENT_CROSS_FIELDS_TEST_SUPPORT_H
#define CONSISTENT_CROSS_FIELDS_TEST_SUPPORT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

static int failures = 0;
#define CHECK(cond, what)                                                                \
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
