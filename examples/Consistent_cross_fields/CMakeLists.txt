add_executable(symmetric_cross_field symmetric_cross_field.cpp)
target_link_libraries(symmetric_cross_field PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_symmetric_cross_field
           COMMAND symmetric_cross_field ${CMAKE_BINARY_DIR}/test_data/cow.off)
endif()

add_executable(pair_cross_fields pair_cross_fields.cpp)
target_link_libraries(pair_cross_fields PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_pair_cross_fields COMMAND pair_cross_fields ${CMAKE_BINARY_DIR}/test_data/cow.off)
endif()

add_executable(symmetric_quad_mesh symmetric_quad_mesh.cpp)
target_link_libraries(symmetric_quad_mesh PRIVATE Consistent_cross_fields)
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  add_test(NAME example_symmetric_quad_mesh
           COMMAND symmetric_quad_mesh ${CMAKE_BINARY_DIR}/test_data/mushroom.off
                   ${CMAKE_BINARY_DIR}/examples/Consistent_cross_fields/mushroom_quads.obj)
endif()
