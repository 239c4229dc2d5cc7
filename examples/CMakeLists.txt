# Examples of the in-memory API. remesh_loop: the remeshing loop of a solver.
add_executable(remesh_loop remesh_loop.cpp)
target_link_libraries(remesh_loop PRIVATE meshbrep meshbrep_build_flags)
if(MESHBREP_TESTS)
  # The example checks its own numbers (volumes, tags, patches) and exits non-zero on a failure.
  add_test(NAME example_remesh_loop COMMAND remesh_loop 4 6)
  set_tests_properties(example_remesh_loop PROPERTIES FAIL_REGULAR_EXPRESSION "check [a-z_]+ FAIL")
endif()
