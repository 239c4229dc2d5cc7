# Property tests on hostile topology with fixed seeds, conservation of every triangle, cell and
# volume, and the fuzz regression corpus (tests/data/regress/HARNESS/*) through the harness bodies.
meshbrep_add_test(test_robust test_robust_surface.cpp test_robust_volume.cpp test_robust_conservation.cpp
  ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_fuzz_regress test_fuzz_regress.cpp)
target_include_directories(test_fuzz_regress PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
