find_package(Catch2 2 REQUIRED)
if(NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's python3 owns python3-gmsh/meshio/numpy
endif()
find_package(Python3 COMPONENTS Interpreter)

add_library(meshbrep_catch_main OBJECT catch_main.cpp)
target_link_libraries(meshbrep_catch_main PUBLIC Catch2::Catch2 meshbrep_build_flags)

# meshbrep_add_test(NAME SOURCES...): one Catch2 executable per area, registered with CTest.
function(meshbrep_add_test name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:meshbrep_catch_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE meshbrep meshbrep_build_flags Catch2::Catch2 nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE MESHBREP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    MESHBREP_CLI="$<TARGET_FILE:meshbrep_cli>")
  add_test(NAME ${name} COMMAND ${name})
endfunction()

# cli tests: shell/python scripts driving the built binary.
set(MESHBREP_CLI_EXE $<TARGET_FILE:meshbrep_cli>)
set(MESHBREP_PYTHON ${Python3_EXECUTABLE})

meshbrep_add_test(test_core test_core.cpp)

include(surface_formats.cmake)
include(volume_formats.cmake)
include(surface_brep.cmake)
include(volume.cmake)
include(shells.cmake)
include(remesh.cmake)
include(outputs.cmake)
include(embed.cmake)
include(robust.cmake)
include(bench.cmake)
include(fuzz.cmake)
