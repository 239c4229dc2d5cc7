# The whole pipeline on surfaces and volumes, on meshes built in code and on real files; the
# in-memory API.
meshbrep_add_test(test_extract test_extract.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_extract_files test_extract_files.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_volume_extract test_volume_extract.cpp)
meshbrep_add_test(test_volume_real test_volume_real.cpp)
meshbrep_add_test(test_api test_api.cpp)
