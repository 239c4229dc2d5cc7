# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_volume_formats test_volume_formats.cpp test_volume_formats_bad.cpp test_msh_threads.cpp)
# Read-speed benchmark, run by hand: build/tests/bench_volume_read FILE [REPEATS]
add_executable(bench_volume_read bench_volume_read.cpp)
target_include_directories(bench_volume_read PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_volume_read PRIVATE meshbrep meshbrep_build_flags)
