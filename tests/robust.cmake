# Robustness (issue 9): property tests on hostile topology with fixed seeds, conservation of every
# triangle, cell and volume, and every malformed fixture failing fast through the CLI.
meshbrep_add_test(test_robust test_robust_surface.cpp test_robust_volume.cpp test_robust_conservation.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
add_test(NAME robust_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/robust_cli.sh ${MESHBREP_CLI_EXE}
  ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/robust_cli)
