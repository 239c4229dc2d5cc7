# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_volume_formats test_volume_formats.cpp test_volume_formats_bad.cpp)
