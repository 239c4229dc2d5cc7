# The verifier (§9) and the per-shell checks.
meshbrep_add_test(test_verify test_verify.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_shell_checks test_shell_checks.cpp)
meshbrep_add_test(test_surface_distance test_surface_distance.cpp ${MESHBREP_TEST_SUPPORT})
