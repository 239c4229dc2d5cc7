# libFuzzer harnesses, built with -DMESHBREP_FUZZ=ON and clang (scripts/fuzz). The library
# objects carry -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt); the harnesses link
# libFuzzer. Target meshbrep_fuzzers builds them all.
set(MESHBREP_FUZZ_HARNESSES stl obj off ply msh medit meshb mfem vtk vtu abaqus tetgen extract)
add_custom_target(meshbrep_fuzzers)
foreach(h IN LISTS MESHBREP_FUZZ_HARNESSES)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_include_directories(fuzz_${h} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${h} PRIVATE meshbrep meshbrep_build_flags)
  target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  add_dependencies(meshbrep_fuzzers fuzz_${h})
endforeach()
