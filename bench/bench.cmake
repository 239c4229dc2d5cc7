# Floor programs of scripts/bench (issue 8; not part of the suite): the least any extractor does.
# They read as the CLI does: its heap set-up (src/cli/memory.cpp) and one thread.
add_executable(meshbrep_bench_surface bench/surface_floor.cpp src/cli/memory.cpp)
target_include_directories(meshbrep_bench_surface PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_bench_surface PRIVATE meshbrep meshbrep_build_flags)
# What first-touched memory costs here (4 KiB and huge pages): the background of the growth table.
add_executable(meshbrep_bench_first_touch bench/first_touch.cpp)
target_link_libraries(meshbrep_bench_first_touch PRIVATE meshbrep_build_flags)
