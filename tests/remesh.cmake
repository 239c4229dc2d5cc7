# Tests of the remesh area: PLC tables and checks, TetGen in a child process, remesh verification,
# writers (read back by Gmsh's own reader), and the CLI end to end.
meshbrep_add_test(test_plc test_plc.cpp)
meshbrep_add_test(test_remesh test_remesh.cpp)
meshbrep_add_test(test_writers test_writers.cpp)
target_compile_definitions(test_writers PRIVATE MESHBREP_PYTHON="${MESHBREP_PYTHON}"
  MESHBREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
