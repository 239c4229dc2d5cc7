# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
