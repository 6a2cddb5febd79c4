# A user's project against the installed package (test installed_package): it finds
# Consistent_cross_fields by its CMake config alone, and builds one example of the manual
# (CCF_EXAMPLE, the path of its source) with the target CGAL::Consistent_cross_fields.
cmake_minimum_required(VERSION 3.16)
project(Consistent_cross_fields_user CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Consistent_cross_fields 1.0 REQUIRED)
if(NOT CCF_EXAMPLE)
  message(FATAL_ERROR "give -DCCF_EXAMPLE=<the source of an example>")
endif()
add_executable(user_program ${CCF_EXAMPLE})
target_link_libraries(user_program PRIVATE CGAL::Consistent_cross_fields)
