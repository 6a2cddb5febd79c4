# Test data: real meshes from libcgal-demo's data, unpacked at configure time.
set(CCF_DATA_ARCHIVE /usr/share/doc/libcgal-dev/data.tar.gz)
set(CCF_TEST_DATA ${CMAKE_BINARY_DIR}/test_data)
set(CCF_TEST_MESHES cow.off sphere966.off knot1.off eight.off femur.off mesh_with_border.off camel.off elephant.off
                    ellipsoid.off mushroom.off cylinder.off fandisk.off joint.off cube-meshed.off rotor.off)
if(NOT EXISTS ${CCF_DATA_ARCHIVE})
  message(FATAL_ERROR "${CCF_DATA_ARCHIVE} is missing: install the Debian package libcgal-demo")
endif()
set(_members "")
foreach(m ${CCF_TEST_MESHES})
  list(APPEND _members data/meshes/${m})
endforeach()
file(MAKE_DIRECTORY ${CCF_TEST_DATA})
execute_process(COMMAND tar xzf ${CCF_DATA_ARCHIVE} -C ${CCF_TEST_DATA} --strip-components=2 ${_members}
                RESULT_VARIABLE _tar)
if(NOT _tar EQUAL 0)
  message(FATAL_ERROR "could not unpack the test meshes from ${CCF_DATA_ARCHIVE}")
endif()

add_executable(test_cross_fields test_cross_fields.cpp)
target_link_libraries(test_cross_fields PRIVATE Consistent_cross_fields)
foreach(case poincare_hopf index_geometry known_indices frame_invariance rigid_motion_scaling refinement
             consistency_hessian polyhedron_model symmetric_gain
             simplification_dipole simplification_focus simplification_merge simplification_spread simplification_move_onto_defect symmetry_best_plane simplification_no_op simplification_symmetric_cow simplification_frame_invariance simplification_noisy
             io_files threads solve_accuracy named_parameters preconditions)
  add_test(NAME cross_fields_${case} COMMAND test_cross_fields ${case} ${CCF_TEST_DATA})
endforeach()

add_executable(test_pairs_and_reduced_bases test_pairs_and_reduced_bases.cpp)
target_link_libraries(test_pairs_and_reduced_bases PRIVATE Consistent_cross_fields)
foreach(case conformal_pair genus_one_pair vertex_counts_differ_by_three reduced_basis_convergence noisy_maps face_graph_pair map_quality
             functional_maps reduced_term)
  add_test(NAME pairs_${case} COMMAND test_pairs_and_reduced_bases ${case} ${CCF_TEST_DATA})
endforeach()

add_executable(test_quad_extraction test_quad_extraction.cpp)
target_link_libraries(test_quad_extraction PRIVATE Consistent_cross_fields)
foreach(case quad_plane quad_torus quad_cube quad_flip quad_aligned quad_cone quad_fuzz quad_large quad_untangle quad_quality
             quad_degenerate quad_holes quad_relax quad_normal_under_point quad_triangle_grid quad_corner_untangling quad_doublets quad_fragments
             igp_constraints igp_rounding igp_degenerate igp_stiffening igp_exact igp_sizing igp_features igp_cone_moves igp_ears igp_ring_scale)
  add_test(NAME extraction_${case} COMMAND test_quad_extraction ${case} ${CCF_TEST_DATA})
endforeach()

add_executable(test_quad_meshes test_quad_meshes.cpp)
target_link_libraries(test_quad_meshes PRIVATE Consistent_cross_fields)
foreach(case quads_closed quads_organic quads_boundary quads_symmetric quads_pair quads_invariance quads_bad_input quads_features quads_noisy quads_mirror_parts quads_mirror quads_transfer quads_rerounding quads_refinement quads_small_handles quads_named_parameters)
  add_test(NAME quads_${case} COMMAND test_quad_meshes ${case} ${CCF_TEST_DATA})
endforeach()

# an int-valued index map does not compile: the build of this target must fail, and say why
add_executable(int_index_map_rejected EXCLUDE_FROM_ALL int_index_map_rejected.cpp)
target_link_libraries(int_index_map_rejected PRIVATE Consistent_cross_fields)
add_test(NAME compile_int_index_map_rejected
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target int_index_map_rejected)
set_tests_properties(compile_int_index_map_rejected PROPERTIES
                     PASS_REGULAR_EXPRESSION "the index map must hold a floating-point type")

add_test(NAME cli_bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input_test.sh
                 $<TARGET_FILE:consistent_cross_fields> ${CMAKE_CURRENT_BINARY_DIR}/cli_scratch ${CCF_TEST_DATA})

# the installed package: cmake --install into a fresh prefix, a user's project built against it
add_test(NAME installed_package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_package_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 ${CCF_TEST_DATA}/cow.off)
set_tests_properties(installed_package PROPERTIES TIMEOUT 900)

# the unit-length variant, where the package has it (Ceres)
if(TARGET Ceres::ceres)
  add_executable(test_unit_length test_unit_length.cpp)
  target_link_libraries(test_unit_length PRIVATE Consistent_cross_fields)
  foreach(case shrunken_symmetric frame_invariance minimizers_agree reduced_pair face_graph_entry)
    add_test(NAME unit_length_${case} COMMAND test_unit_length ${case} ${CCF_TEST_DATA})
  endforeach()
endif()
