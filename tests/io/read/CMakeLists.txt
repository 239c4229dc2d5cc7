# Readers: whole-file loading, every surface and volume format on real and malformed files.
meshbrep_add_test(test_file_bytes test_file_bytes.cpp ${PROJECT_SOURCE_DIR}/src/cli/signals.cpp)
target_link_libraries(test_file_bytes PRIVATE ZLIB::ZLIB)
meshbrep_add_test(test_surface_formats test_surface_formats_stl.cpp test_surface_formats_polygons.cpp
  test_surface_formats_bad.cpp)
meshbrep_add_test(test_volume_formats test_volume_formats.cpp test_volume_formats_bad.cpp test_msh_threads.cpp)
# Fields: the meshio files are written at test time (fields_meshio_files) and read by test_fields_meshio.
meshbrep_add_test(test_fields test_fields.cpp)
add_test(NAME fields_meshio_files
  COMMAND ${MESHBREP_PYTHON} ${MESHBREP_TEST_DATA_DIR}/fields/make_fields.py ${CMAKE_CURRENT_BINARY_DIR}/fields)
set_tests_properties(fields_meshio_files PROPERTIES FIXTURES_SETUP fields_meshio)
add_test(NAME test_fields_meshio COMMAND test_fields "[.meshio]")
set_tests_properties(test_fields_meshio PROPERTIES FIXTURES_REQUIRED fields_meshio
  ENVIRONMENT MESHBREP_FIELDS_DIR=${CMAKE_CURRENT_BINARY_DIR}/fields)
