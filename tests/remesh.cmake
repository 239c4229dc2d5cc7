# Tests of the remesh area: PLC tables and checks, TetGen in a child process, remesh verification,
# writers (read back by Gmsh's own reader), and the CLI end to end.
meshbrep_add_test(test_plc test_plc.cpp)
meshbrep_add_test(test_self_intersections test_self_intersections.cpp)
meshbrep_add_test(test_remesh test_remesh.cpp)
meshbrep_add_test(test_writers test_writers.cpp)
target_compile_definitions(test_writers PRIVATE MESHBREP_PYTHON="${MESHBREP_PYTHON}"
  MESHBREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# CLI end to end: every cad-truth volume and the real multi-material meshes, read back by Gmsh,
# the remeshing loop, surface inputs; bad inputs get one clear error line.
add_test(NAME remesh_e2e COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/remesh_e2e.py
  ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/remesh_e2e)
add_test(NAME remesh_bad COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/remesh_bad.py
  ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_BINARY_DIR}/remesh_bad)
# The .poly of a cad-truth case, meshed by the tetgen program: region attributes = input tags.
add_test(NAME poly_tetgen COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/poly_tetgen.py
  ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/poly_tetgen)
set_tests_properties(poly_tetgen PROPERTIES SKIP_RETURN_CODE 77)
