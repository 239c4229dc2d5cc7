# Floor programs of scripts/bench (not part of the suite): the least any extractor does. They read
# as the CLI does (its heap set-up, src/cli/memory.cpp), on one thread. Built into the build root,
# beside `meshbrep`, where scripts/bench looks for them.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(meshbrep_bench_surface surface_floor.cpp floor_input.hpp ${PROJECT_SOURCE_DIR}/src/cli/memory.cpp)
add_executable(meshbrep_bench_volume volume_floor.cpp floor_input.hpp ${PROJECT_SOURCE_DIR}/src/cli/memory.cpp)
foreach(t meshbrep_bench_surface meshbrep_bench_volume)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${t} PRIVATE meshbrep meshbrep_build_flags)
endforeach()
# What first-touched memory costs here (4 KiB and huge pages): the background of the growth table.
add_executable(meshbrep_bench_first_touch first_touch.cpp)
target_include_directories(meshbrep_bench_first_touch PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_bench_first_touch PRIVATE meshbrep_build_flags)
# Read speed of the volume readers: meshbrep_bench_volume_read FILE [REPEATS].
add_executable(bench_volume_read volume_read.cpp)
target_include_directories(bench_volume_read PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bench_volume_read PRIVATE meshbrep meshbrep_build_flags)
# CGAL Mesh_3 on the surface remesh hands TetGen (scripts/bench-loop --mesh3): off by default, as
# Mesh_3's templates take a minute or more to compile. -DMESHBREP_BENCH_MESH3=ON.
if(MESHBREP_BENCH_MESH3)
  add_executable(meshbrep_bench_mesh3 mesh3_compare.cpp)
  target_compile_features(meshbrep_bench_mesh3 PRIVATE cxx_std_17)
  target_link_libraries(meshbrep_bench_mesh3 PRIVATE CGAL::CGAL meshbrep_build_flags)
endif()
# Field transfer: meshbrep_bench_transfer OLD NEW [RUNS] [THREADS] (scripts/bench-transfer).
add_executable(meshbrep_bench_transfer transfer_bench.cpp)
target_include_directories(meshbrep_bench_transfer PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_bench_transfer PRIVATE meshbrep meshbrep_build_flags)
# Surface remeshing alone: meshbrep_bench_surface_remesh MESH H[,H...] [RUNS] (scripts/bench-loop).
add_executable(meshbrep_bench_surface_remesh surface_remesh_bench.cpp)
target_include_directories(meshbrep_bench_surface_remesh PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_bench_surface_remesh PRIVATE meshbrep meshbrep_build_flags)
