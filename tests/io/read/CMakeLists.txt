# Readers: whole-file loading, every surface and volume format on real and malformed files.
meshbrep_add_test(test_file_bytes test_file_bytes.cpp ${PROJECT_SOURCE_DIR}/src/cli/signals.cpp)
target_link_libraries(test_file_bytes PRIVATE ZLIB::ZLIB)
meshbrep_add_test(test_surface_formats test_surface_formats_stl.cpp test_surface_formats_polygons.cpp
  test_surface_formats_bad.cpp)
meshbrep_add_test(test_volume_formats test_volume_formats.cpp test_volume_formats_bad.cpp test_msh_threads.cpp)
