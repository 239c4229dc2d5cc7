# Floor programs of scripts/bench (issue 8; not part of the suite): the least any extractor does.
add_executable(meshbrep_bench_surface bench/surface_floor.cpp)
target_link_libraries(meshbrep_bench_surface PRIVATE meshbrep meshbrep_build_flags)
