# Copyright (c) 2026 The Consistent_cross_fields authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Prepares the core of CGAL's Polyhedron demo for the plugin of this package, from the
# demo sources that Debian's libcgal-demo ships (CGAL 5.5).
#
# The whole demo has about a hundred plugins and takes hours to build on two cores. This
# file unpacks `demo/Polyhedron` of the archive under the build directory (never into the
# source tree) and rewrites its `Polyhedron/CMakeLists.txt` in that copy: the section that
# adds every `Plugins/*` directory, the implicit functions and the three extra executables
# (CGAL_Mesh_3, CGAL_PMP, CGAL_Classification) is replaced by the directory of the plugins
# of this package (the plugin, and a mesh loader that stands in for the demo's loaders).
#
# Everything else of the demo's CMake (its flags, the `polyhedron_demo_plugin` macro, the
# scene item libraries) is the demo's own. The copy is added with EXCLUDE_FROM_ALL, so that
# of the ~20 scene item libraries only those the plugins link with are built: the target
# `consistent_cross_fields_demo` (in ALL) builds the demo program and the two plugins. The
# demo program is `<build>/polyhedron_demo/Polyhedron_3`; it finds the plugins in
# `<build>/polyhedron_demo/Plugins/*/`.
#
# Included by the top-level CMakeLists.txt when CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN
# is ON. The archive is the cache variable CGAL_CONSISTENT_CROSS_FIELDS_DEMO_ARCHIVE.

set(CGAL_CONSISTENT_CROSS_FIELDS_DEMO_ARCHIVE /usr/share/doc/libcgal-dev/demo.tar.gz
    CACHE FILEPATH "The CGAL demo sources (Debian: libcgal-demo) the Polyhedron demo plugin is built against")
set(_archive "${CGAL_CONSISTENT_CROSS_FIELDS_DEMO_ARCHIVE}")
if(NOT EXISTS "${_archive}")
  message(FATAL_ERROR "${_archive} is missing: install the Debian package libcgal-demo, or set "
                      "CGAL_CONSISTENT_CROSS_FIELDS_DEMO_ARCHIVE to CGAL's demo.tar.gz, or turn "
                      "CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN off")
endif()

set(CCF_DEMO_PLUGIN_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}")
set(_root "${CMAKE_BINARY_DIR}/cgal_demo_sources")
set(CCF_POLYHEDRON_DEMO_SOURCE_DIR "${_root}/demo/Polyhedron")

# unpack once per archive (the stamp names the archive and its time stamp)
file(TIMESTAMP "${_archive}" _archive_time "%Y-%m-%dT%H:%M:%S" UTC)
set(_stamp_text "${_archive} ${_archive_time}")
set(_stamp "${_root}/unpacked.stamp")
set(_old_stamp_text "")
if(EXISTS "${_stamp}")
  file(READ "${_stamp}" _old_stamp_text)
endif()
if(NOT _old_stamp_text STREQUAL _stamp_text OR NOT EXISTS "${CCF_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt")
  message(STATUS "Unpacking the Polyhedron demo from ${_archive}")
  file(REMOVE_RECURSE "${_root}")
  file(MAKE_DIRECTORY "${_root}")
  execute_process(COMMAND tar xzf "${_archive}" -C "${_root}" demo/Polyhedron
                  RESULT_VARIABLE _tar ERROR_VARIABLE _tar_error)
  if(NOT _tar EQUAL 0)
    message(FATAL_ERROR "could not unpack demo/Polyhedron from ${_archive}: ${_tar_error}")
  endif()
  # the originals, read by every configuration (the patch is applied to them, never twice)
  file(RENAME "${CCF_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt"
              "${CCF_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt.orig")
  file(WRITE "${_stamp}" "${_stamp_text}")
endif()

# Writes `content` to `path` unless the file holds it already (an unchanged time stamp
# does not make the build system configure again).
function(_ccf_write_if_changed path content)
  if(EXISTS "${path}")
    file(READ "${path}" _old)
    if(_old STREQUAL content)
      return()
    endif()
  endif()
  file(WRITE "${path}" "${content}")
endfunction()

# Polyhedron/CMakeLists.txt: replace the section from "# PLUGINS #" to "# Exporting"
file(READ "${CCF_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt.orig" _demo)
set(_begin_marker "  ###########\n  # PLUGINS #\n  ###########\n")
set(_end_marker "  #\n  # Exporting\n  #\n")
string(FIND "${_demo}" "${_begin_marker}" _begin)
string(FIND "${_demo}" "${_end_marker}" _end)
if(_begin LESS 0 OR _end LESS _begin)
  message(FATAL_ERROR "${_archive}: the Polyhedron demo's CMakeLists.txt does not have the layout of "
                      "CGAL 5.5 (no '# PLUGINS #' ... '# Exporting' section); the plugin cannot be built "
                      "against it")
endif()
string(SUBSTRING "${_demo}" 0 ${_begin} _head)
string(SUBSTRING "${_demo}" ${_end} -1 _tail)
set(_plugins "  ###########\n  # PLUGINS #\n  ###########\n"
             "  # Patched by Consistent_cross_fields (Polyhedron_demo.cmake): of the plugins, only those of\n"
             "  # the package; no implicit functions, no extra programs. The compilation of the plugins\n"
             "  # is no test of the package: no compilation_of__* tests.\n"
             "  function(cgal_add_compilation_test exe_name)\n"
             "  endfunction()\n"
             "  add_subdirectory(\"${CCF_DEMO_PLUGIN_SOURCE_DIR}\"\n"
             "                   \"\${CMAKE_CURRENT_BINARY_DIR}/Plugins/Consistent_cross_fields\")\n\n")
string(CONCAT _patched "${_head}" ${_plugins} "${_tail}")
_ccf_write_if_changed("${CCF_POLYHEDRON_DEMO_SOURCE_DIR}/CMakeLists.txt" "${_patched}")

add_subdirectory("${CCF_POLYHEDRON_DEMO_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/polyhedron_demo" EXCLUDE_FROM_ALL)
if(NOT TARGET Polyhedron_3 OR NOT TARGET consistent_cross_fields_plugin)
  # the demo's CMake skips itself with a notice when a dependency is missing
  message(FATAL_ERROR "The Polyhedron demo cannot be built: it needs Qt5 (Debian: qtbase5-dev libqt5opengl5-dev "
                      "libqt5svg5-dev qtscript5-dev) and CGAL's Qt5 support (libcgal-qt5-dev); see its notices above, "
                      "or turn CGAL_CONSISTENT_CROSS_FIELDS_BUILD_DEMO_PLUGIN off")
endif()
add_custom_target(consistent_cross_fields_demo ALL)
add_dependencies(consistent_cross_fields_demo Polyhedron_3 consistent_cross_fields_plugin
                                              consistent_cross_fields_mesh_io_plugin)

# The tests: the demo in a window under Xvfb (Mesa's software OpenGL) loads a mesh, runs the
# plugin's two actions from a Qt Script, saves screenshots and checks them and the results.
# The mushroom (with a boundary) is the mesh of the manual's pictures; the cow is closed
# (Poincare-Hopf) and has singularities of several indices.
if(CGAL_CONSISTENT_CROSS_FIELDS_BUILD_TESTS)
  foreach(mesh mushroom cow)
    if(mesh STREQUAL "mushroom")
      set(_view 0.3 -1 -0.6 1.3)
    else()
      set(_view 0 0 -1 1.5)
    endif()
    add_test(NAME demo_plugin_${mesh}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/Consistent_cross_fields/demo_plugin_test.sh
                     $<TARGET_FILE:Polyhedron_3> ${CMAKE_BINARY_DIR}/test_data/${mesh}.off
                     ${CMAKE_BINARY_DIR}/demo_plugin_test/${mesh} ${_view})
    set_tests_properties(demo_plugin_${mesh} PROPERTIES TIMEOUT 600)
  endforeach()
endif()
