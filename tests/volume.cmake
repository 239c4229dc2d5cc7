# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_shell_checks test_shell_checks.cpp)
meshbrep_add_test(test_boundary test_boundary.cpp)
meshbrep_add_test(test_regions_known test_regions_known.cpp)
meshbrep_add_test(test_volume_report test_volume_report.cpp ${PROJECT_SOURCE_DIR}/src/cli/brep_report.cpp)
meshbrep_add_test(test_volume_real test_volume_real.cpp)
# Every cad-truth case from volume.msh and volume.mesh passes check_brep.py --path volume.
foreach(case box_with_void cube cylinder tube two_cubes two_cubes_hex)
  foreach(input volume.msh volume.mesh)
    add_test(NAME test_volume_cad_truth_${case}_${input}
      COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/cad_truth.py ${MESHBREP_CLI_EXE}
        ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/${case} ${input} volume ${CMAKE_CURRENT_BINARY_DIR}/cad_truth)
  endforeach()
endforeach()
meshbrep_add_test(test_volume_extract test_volume_extract.cpp)
# `meshbrep info` prints the summary box: t5 has 6 regions and 11 shells (5 inclusions, each bounding
# its own region and the cube's).
add_test(NAME test_volume_info_box
  COMMAND sh -c "\"$1\" info \"$2\" | grep -q '^Totals: #tv .*, #ts 11, #tr 6$'" sh ${MESHBREP_CLI_EXE}
    ${CMAKE_CURRENT_SOURCE_DIR}/data/volume/t5.msh)
# Bad topology ends in one clear line naming the file, and a non-zero status.
add_test(NAME test_volume_bad_three_on_a_face
  COMMAND sh -c "! \"$1\" extract \"$2\" 2> \"$3\" && grep -q '^meshbrep: error: .*bad_three_tets_on_a_face.msh: 1 faces are shared by 3 or more cells' \"$3\""
    sh ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/volume-brep/bad_three_tets_on_a_face.msh
    ${CMAKE_CURRENT_BINARY_DIR}/volume-bad-three.err)
meshbrep_add_test(test_parallel test_parallel.cpp)
# The same bytes out for 1 and 2 threads (issue 8), on meshes that the threaded stages really split.
add_test(NAME test_volume_threads_identical
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/volume_threads.sh ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data
    ${CMAKE_CURRENT_BINARY_DIR}/volume_threads)
