# Tests of this area: surface readers, polygon soup -> surface, `meshbrep info`.
meshbrep_add_test(test_soup test_soup.cpp)
meshbrep_add_test(test_surface_formats test_surface_formats_stl.cpp test_surface_formats_polygons.cpp
  test_surface_formats_bad.cpp)
add_test(NAME test_surface_formats_cli
  COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_surface_formats_cli.py ${MESHBREP_CLI_EXE}
    ${CMAKE_CURRENT_SOURCE_DIR}/data)
# Whole-file loading (mapped or read) and the CLI's guard for a mapped file that shrinks.
meshbrep_add_test(test_file_bytes test_file_bytes.cpp ${PROJECT_SOURCE_DIR}/src/cli/signals.cpp)
target_link_libraries(test_file_bytes PRIVATE ZLIB::ZLIB)
