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
