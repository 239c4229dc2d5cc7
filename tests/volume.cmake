# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_shell_checks test_shell_checks.cpp)
meshbrep_add_test(test_boundary test_boundary.cpp)
meshbrep_add_test(test_regions_known test_regions_known.cpp)
meshbrep_add_test(test_volume_report test_volume_report.cpp ${PROJECT_SOURCE_DIR}/src/cli/brep_report.cpp)
