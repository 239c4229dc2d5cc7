# Robustness (issue 9): property tests on hostile topology with fixed seeds, conservation of every
# triangle, cell and volume, and every malformed fixture failing fast through the CLI.
meshbrep_add_test(test_robust test_robust_surface.cpp test_robust_volume.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
