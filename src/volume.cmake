# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE src/shell_checks.cpp src/boundary.cpp src/regions_known.cpp)
# Speed of the volume front end against its floor (not part of the suite).
add_executable(meshbrep_bench_volume bench/volume_floor.cpp src/cli/memory.cpp)
target_include_directories(meshbrep_bench_volume PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_bench_volume PRIVATE meshbrep meshbrep_build_flags)
# The summary box of `meshbrep info` (src/cli/brep_report.cpp) joins the CLI once it is defined.
cmake_language(DEFER CALL target_sources meshbrep_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/brep_report.cpp)
