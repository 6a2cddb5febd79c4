add_executable(consistent_cross_fields consistent_cross_fields.cpp)
target_link_libraries(consistent_cross_fields PRIVATE Consistent_cross_fields)
set_target_properties(consistent_cross_fields PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# render_mesh: PNG screenshots (libpng) of polygon meshes with a software rasterizer, no display needed.
find_package(PNG REQUIRED)
add_executable(render_mesh render_mesh.cpp)
target_link_libraries(render_mesh PRIVATE CGAL::CGAL PNG::PNG)
set_target_properties(render_mesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
