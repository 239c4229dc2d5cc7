# scripts/bench (issue 8): tiny inputs, one run, no Gmsh; the JSON holds every stage (tests/cli/bench_smoke.py).
add_test(NAME bench_smoke COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_smoke.py
  ${PROJECT_SOURCE_DIR}/scripts/bench $<TARGET_FILE_DIR:meshbrep_cli> ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 60)
# The floor programs' counts against extract's (tests/cli/floor_counts.py).
add_test(NAME floor_counts COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/floor_counts.py
  $<TARGET_FILE_DIR:meshbrep_cli> ${CMAKE_CURRENT_SOURCE_DIR}/data/surface/hinge.stl
  ${CMAKE_CURRENT_SOURCE_DIR}/data/surface/abc5.stl ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/two_cubes/surface.stl
  ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/tube/surface.stl)
