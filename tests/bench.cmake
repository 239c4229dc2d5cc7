# scripts/bench (issue 8): tiny inputs, one run, no Gmsh; the JSON holds every stage (tests/cli/bench_smoke.py).
add_test(NAME bench_smoke COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_smoke.py
  ${PROJECT_SOURCE_DIR}/scripts/bench $<TARGET_FILE_DIR:meshbrep_cli> ${CMAKE_CURRENT_BINARY_DIR}/bench_smoke)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 60)
