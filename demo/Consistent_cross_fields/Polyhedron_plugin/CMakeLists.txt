# Copyright (c) 2026 The Consistent_cross_fields authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The plugin of CGAL's Polyhedron demo. This directory is added by the (patched) CMake of the
# demo itself (see Polyhedron_demo.cmake), so that the demo's flags, include directories and
# its `polyhedron_demo_plugin` macro apply as to the demo's own plugins.

# The computations, without Qt: a library of their own, which depends on nothing of the demo
# and so compiles while the demo does (the plugins wait for the demo program).
add_library(consistent_cross_fields_demo_jobs OBJECT Cross_field_job.cpp)
set_target_properties(consistent_cross_fields_demo_jobs PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
target_link_libraries(consistent_cross_fields_demo_jobs PUBLIC Consistent_cross_fields)

qt5_wrap_ui(ccf_plugin_ui_files Consistent_cross_fields_dock_widget.ui)
polyhedron_demo_plugin(consistent_cross_fields_plugin Consistent_cross_fields_plugin
                       Scene_cross_field_item.cpp ${ccf_plugin_ui_files})
# the Surface_mesh items, the spheres of the singularities, and the computations
target_link_libraries(consistent_cross_fields_plugin PUBLIC scene_surface_mesh_item scene_basic_objects
                                                            consistent_cross_fields_demo_jobs)

# the mesh loader of the trimmed demo (OFF, OBJ, PLY, STL into Surface_mesh items, in the
# order of the file), in place of the demo's loaders and the items they need
polyhedron_demo_plugin(consistent_cross_fields_mesh_io_plugin Surface_mesh_io_plugin)
target_link_libraries(consistent_cross_fields_mesh_io_plugin PUBLIC scene_surface_mesh_item)
