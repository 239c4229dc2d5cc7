# Tests of the BRep writers (MSH 4.1 with $Entities, VTU): C++ on hand-built boxes, then Python
# checks with Gmsh's and meshio's own readers.
meshbrep_add_test(test_msh_brep test_msh_brep.cpp)
meshbrep_add_test(test_vtu_brep test_vtu_brep.cpp)

# The boxes written to files, then read by Gmsh (python3-gmsh) and meshio.
add_executable(outputs_write_fixtures test_msh_brep_write_fixtures.cpp)
target_include_directories(outputs_write_fixtures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(outputs_write_fixtures PRIVATE meshbrep meshbrep_build_flags nlohmann_json::nlohmann_json)
set(OUTPUTS_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/outputs)
add_test(NAME outputs_write_fixtures COMMAND outputs_write_fixtures ${OUTPUTS_FIXTURES})
set_tests_properties(outputs_write_fixtures PROPERTIES FIXTURES_SETUP outputs_boxes)
set(OUTPUTS_BOXES ${OUTPUTS_FIXTURES}/cube ${OUTPUTS_FIXTURES}/two_blocks ${OUTPUTS_FIXTURES}/two_blocks_hex)
set(OUTPUTS_PY ${CMAKE_CURRENT_SOURCE_DIR}/py)
add_test(NAME test_gmsh_entities_boxes COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_gmsh_entities.py ${OUTPUTS_BOXES})
set_tests_properties(test_gmsh_entities_boxes PROPERTIES FIXTURES_REQUIRED outputs_boxes)
