# Consistent_cross_fields: consistent cross fields and quad remeshing, a CGAL-style package.
cmake_minimum_required(VERSION 3.16)
project(Consistent_cross_fields CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGAL_CONSISTENT_CROSS_FIELDS_WITH_CHOLMOD "Use CHOLMOD for the sparse factorizations where it is installed" ON)
option(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS "Build the tests" ON)
option(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_EXAMPLES "Build the examples" ON)
option(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_BENCHMARKS "Build the benchmarks" ON)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(spectra CONFIG REQUIRED PATHS /usr/share/spectra/cmake)

# The header-only package as an interface target: `Consistent_cross_fields` in this tree,
# `CGAL::Consistent_cross_fields` once installed (`cmake --install`, then
# `find_package(Consistent_cross_fields)`; see cmake/Consistent_cross_fieldsConfig.cmake.in).
add_library(Consistent_cross_fields INTERFACE)
add_library(CGAL::Consistent_cross_fields ALIAS Consistent_cross_fields)
target_include_directories(Consistent_cross_fields INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                             $<INSTALL_INTERFACE:include>)
find_package(Threads REQUIRED)
target_link_libraries(Consistent_cross_fields INTERFACE CGAL::CGAL CGAL::Eigen3_support Spectra::Spectra Threads::Threads)

# The reduced-basis consistency products are dense matrix products: AVX2 and FMA make them
# about twice as fast. On by default where the building machine runs them.
option(CGAL_CONSISTENT_CROSS_FIELDS_WITH_AVX2 "Compile with -mavx2 -mfma where the host CPU supports them" ON)
if(CGAL_CONSISTENT_CROSS_FIELDS_WITH_AVX2 AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  include(CheckCXXSourceRuns)
  set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
                        CGAL_CONSISTENT_CROSS_FIELDS_HOST_HAS_AVX2)
  unset(CMAKE_REQUIRED_FLAGS)
  if(CGAL_CONSISTENT_CROSS_FIELDS_HOST_HAS_AVX2)
    target_compile_options(Consistent_cross_fields INTERFACE -mavx2 -mfma)
  endif()
endif()

# The same input gives the same quads in every program built on the package (the command-line
# program, the demo plugin, a user's program): by default GCC contracts a * b + c into fused
# multiply-adds wherever its inlining puts them side by side, differently in each translation
# unit, and the quad stage, whose relaxation follows the last bit of its corner measures, ends
# differently. Measured (benchmark README, "The same quads from every build"): no loss of speed.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(Consistent_cross_fields INTERFACE -ffp-contract=off)
endif()

if(CGAL_CONSISTENT_CROSS_FIELDS_WITH_CHOLMOD)
  find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(CHOLMOD_LIBRARY cholmod)
  if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
    message(STATUS "CHOLMOD found: ${CHOLMOD_LIBRARY}")
    target_include_directories(Consistent_cross_fields INTERFACE ${CHOLMOD_INCLUDE_DIR})
    target_link_libraries(Consistent_cross_fields INTERFACE ${CHOLMOD_LIBRARY})
    target_compile_definitions(Consistent_cross_fields INTERFACE CGAL_CONSISTENT_CROSS_FIELDS_USE_CHOLMOD)
  else()
    message(STATUS "CHOLMOD not found: Eigen's SimplicialLDLT is the solver")
  endif()
endif()

# The unit-length variant (Design_options::unit_length, --unit-length) minimizes with Ceres'
# L-BFGS; without Ceres the package builds and says so when the variant is asked for.
option(CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES "Build the unit-length variant with Ceres where it is installed" ON)
if(CGAL_CONSISTENT_CROSS_FIELDS_WITH_CERES)
  find_package(Ceres QUIET)
  if(Ceres_FOUND)
    message(STATUS "Ceres found (${Ceres_VERSION}): the unit-length variant is available")
    target_link_libraries(Consistent_cross_fields INTERFACE Ceres::ceres)
    target_compile_definitions(Consistent_cross_fields INTERFACE CGAL_CONSISTENT_CROSS_FIELDS_USE_CERES)
  else()
    message(STATUS "Ceres not found: the unit-length variant is not available")
  endif()
endif()

# ---- the installed package ---------------------------------------------------------------
# `cmake --install build --prefix P` puts the headers in P/include and a CMake package in
# P/lib/cmake/Consistent_cross_fields exporting the INTERFACE target
# CGAL::Consistent_cross_fields, with the dependencies and defines found here (CGAL, Eigen,
# Spectra, CHOLMOD and Ceres where found, AVX2 where chosen). A user's CMakeLists needs only
#   find_package(Consistent_cross_fields REQUIRED)
#   target_link_libraries(my_program PRIVATE CGAL::Consistent_cross_fields)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(CCF_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Consistent_cross_fields)
set_target_properties(Consistent_cross_fields PROPERTIES EXPORT_NAME Consistent_cross_fields)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Consistent_cross_fields EXPORT Consistent_cross_fields_targets)
install(EXPORT Consistent_cross_fields_targets NAMESPACE CGAL:: FILE Consistent_cross_fieldsTargets.cmake
        DESTINATION ${CCF_INSTALL_CMAKEDIR})
if(TARGET Ceres::ceres)
  set(CCF_WITH_CERES ON)
else()
  set(CCF_WITH_CERES OFF)
endif()
configure_package_config_file(cmake/Consistent_cross_fieldsConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/Consistent_cross_fieldsConfig.cmake
                              INSTALL_DESTINATION ${CCF_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Consistent_cross_fieldsConfigVersion.cmake
                                 VERSION 1.0 COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Consistent_cross_fieldsConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Consistent_cross_fieldsConfigVersion.cmake
        DESTINATION ${CCF_INSTALL_CMAKEDIR})

if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  enable_testing()
endif()

# The command-line program lands at the top of the build tree.
add_subdirectory(demo/Consistent_cross_fields)

if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_EXAMPLES)
  add_subdirectory(examples/Consistent_cross_fields)
endif()
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_subdirectory(test/Consistent_cross_fields)
endif()
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Consistent_cross_fields)
endif()

# ---- Polyhedron demo plugin (issue 6) --------------------------------------------------------
# A plugin of CGAL's Qt5 Polyhedron demo, built with the core of the demo (the sources of
# Debian's libcgal-demo, unpacked under the build directory): see
# demo/Consistent_cross_fields/Polyhedron_plugin/. Needs Qt5 (Widgets, OpenGL, Script, Svg)
# and libcgal-qt5-dev; its test needs xvfb-run. Off by default: it adds several minutes of build.
option(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN
       "Build the Polyhedron demo plugin with the core of CGAL's Polyhedron demo (Qt5)" OFF)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN)
  include(demo/Consistent_cross_fields/Polyhedron_plugin/Polyhedron_demo.cmake)
endif()
# ---- end of the Polyhedron demo plugin --------------------------------------------------------
