# The test suite, laid out like src/: one folder per part of the pipeline with its Catch2 programs,
# cli/ for the command line end to end, py/ for the Python module and the checks by Gmsh and meshio,
# support/ for the meshes built in code that every folder shares, data/ for the files (SOURCES.md
# in each folder says where each came from).
find_package(Catch2 2 REQUIRED)
if(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's python3 owns python3-gmsh/meshio/numpy
endif()
find_package(Python3 COMPONENTS Interpreter)

set(MESHBREP_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(MESHBREP_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(MESHBREP_CLI_EXE $<TARGET_FILE:meshbrep_cli>)
set(MESHBREP_PYTHON ${Python3_EXECUTABLE})

add_library(meshbrep_catch_main OBJECT support/catch_main.cpp)
target_link_libraries(meshbrep_catch_main PUBLIC Catch2::Catch2 meshbrep_build_flags)
add_library(meshbrep_test_support OBJECT support/test_support.cpp)
target_link_libraries(meshbrep_test_support PUBLIC meshbrep meshbrep_build_flags)
target_include_directories(meshbrep_test_support PRIVATE ${PROJECT_SOURCE_DIR}/src ${MESHBREP_TESTS_DIR}/support)
target_compile_definitions(meshbrep_test_support PRIVATE MESHBREP_TEST_DATA="${MESHBREP_TEST_DATA_DIR}")

# meshbrep_add_test(NAME SOURCES...): one Catch2 program, registered with CTest under NAME.
function(meshbrep_add_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:meshbrep_catch_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${MESHBREP_TESTS_DIR}/support)
  target_link_libraries(${name} PRIVATE meshbrep meshbrep_build_flags Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE MESHBREP_TEST_DATA="${MESHBREP_TEST_DATA_DIR}"
    MESHBREP_CLI="$<TARGET_FILE:meshbrep_cli>" MESHBREP_TEST_OUT="${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
endfunction()
set(MESHBREP_TEST_SUPPORT $<TARGET_OBJECTS:meshbrep_test_support>)

add_subdirectory(util)
add_subdirectory(input)
add_subdirectory(topology)
add_subdirectory(shells)
add_subdirectory(verify)
add_subdirectory(remesh)
add_subdirectory(transfer)
add_subdirectory(pipeline)
add_subdirectory(io)
add_subdirectory(view)
add_subdirectory(robust)
add_subdirectory(cli)
add_subdirectory(py)

# The installed package used by a consumer project: cmake --install into a temporary prefix,
# configure and build tests/consumer against it, run it. Not under the sanitizer: the consumer is
# built without the runtime the instrumented library needs.
if(NOT MESHBREP_SANITIZE)
  add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${MESHBREP_TESTS_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DDATA=${MESHBREP_TEST_DATA_DIR}
    -P ${MESHBREP_TESTS_DIR}/consumer/run_consumer_test.cmake)
endif()
