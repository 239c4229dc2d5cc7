# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE src/shell_checks.cpp src/boundary.cpp src/regions_known.cpp)
# Speed of the volume front end against its floor (not part of the suite).
add_executable(meshbrep_bench_volume bench/volume_floor.cpp)
target_link_libraries(meshbrep_bench_volume PRIVATE meshbrep meshbrep_build_flags)
