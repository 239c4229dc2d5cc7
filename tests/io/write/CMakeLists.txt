# Writers: the MSH 4.1 and VTU BRep writers on hand-built boxes, the tet-mesh writers read back by
# Gmsh's own reader. outputs_write_fixtures writes the boxes for the Python checks of tests/py.
meshbrep_add_test(test_msh_brep test_msh_brep.cpp)
meshbrep_add_test(test_vtu_brep test_vtu_brep.cpp)
meshbrep_add_test(test_writers test_writers.cpp)
target_compile_definitions(test_writers PRIVATE MESHBREP_PYTHON="${MESHBREP_PYTHON}"
  MESHBREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(outputs_write_fixtures test_msh_brep_write_fixtures.cpp)
target_include_directories(outputs_write_fixtures PRIVATE ${MESHBREP_TESTS_DIR}/support)
target_link_libraries(outputs_write_fixtures PRIVATE meshbrep meshbrep_build_flags nlohmann_json::nlohmann_json)
meshbrep_add_test(test_fields_write test_fields_write.cpp)
target_compile_definitions(test_fields_write PRIVATE MESHBREP_PYTHON="${MESHBREP_PYTHON}"
  MESHBREP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
