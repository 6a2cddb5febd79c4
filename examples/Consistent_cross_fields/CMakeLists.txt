add_executable(symmetric_cross_field symmetric_cross_field.cpp)
target_link_libraries(symmetric_cross_field PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_symmetric_cross_field
           COMMAND symmetric_cross_field ${CMAKE_BINARY_DIR}/test_data/cow.off)
endif()

add_executable(pair_pointwise_map pair_pointwise_map.cpp)
target_link_libraries(pair_pointwise_map PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_pair_pointwise_map COMMAND pair_pointwise_map ${CMAKE_BINARY_DIR}/test_data/cow.off)
endif()

add_executable(pair_functional_map pair_functional_map.cpp)
target_link_libraries(pair_functional_map PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_pair_functional_map COMMAND pair_functional_map ${CMAKE_BINARY_DIR}/test_data/cow.off)
endif()

add_executable(symmetric_quad_mesh symmetric_quad_mesh.cpp)
target_link_libraries(symmetric_quad_mesh PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_symmetric_quad_mesh
           COMMAND symmetric_quad_mesh ${CMAKE_BINARY_DIR}/test_data/mushroom.off
                   ${CMAKE_BINARY_DIR}/examples/Consistent_cross_fields/mushroom_quads.obj)
endif()

if(TARGET Ceres::ceres)
  add_executable(unit_length_cross_field unit_length_cross_field.cpp)
  target_link_libraries(unit_length_cross_field PRIVATE Consistent_cross_fields)
  if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
    add_test(NAME example_unit_length_cross_field
             COMMAND unit_length_cross_field ${CMAKE_BINARY_DIR}/test_data/mushroom.off)
  endif()
endif()

add_executable(mirror_quad_mesh mirror_quad_mesh.cpp)
target_link_libraries(mirror_quad_mesh PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_mirror_quad_mesh
           COMMAND mirror_quad_mesh ${CMAKE_BINARY_DIR}/test_data/mushroom.off
                   ${CMAKE_BINARY_DIR}/examples/Consistent_cross_fields/mushroom_mirror_quads.obj)
endif()

add_executable(polyhedron_point_map polyhedron_point_map.cpp)
target_link_libraries(polyhedron_point_map PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_polyhedron_point_map COMMAND polyhedron_point_map ${CMAKE_BINARY_DIR}/test_data/knot1.off)
endif()
