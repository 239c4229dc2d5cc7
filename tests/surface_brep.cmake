# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
add_library(meshbrep_test_support OBJECT test_support.cpp)
target_link_libraries(meshbrep_test_support PUBLIC meshbrep meshbrep_build_flags)
target_compile_definitions(meshbrep_test_support PRIVATE MESHBREP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

meshbrep_add_test(test_edges test_edges.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_orient test_orient.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_faces test_faces.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_loops test_loops.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_verify test_verify.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_extract test_extract.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
