# Fuzz regression (issue 9): tests/data/regress/HARNESS/* through the harness bodies of fuzz/.
meshbrep_add_test(test_fuzz_regress test_fuzz_regress.cpp)
target_include_directories(test_fuzz_regress PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
