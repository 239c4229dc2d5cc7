# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_radial_order test_radial_order.cpp)
meshbrep_add_test(test_shells_surface test_shells_surface.cpp)
meshbrep_add_test(test_shells_real test_shells_real.cpp)
meshbrep_add_test(test_containment test_containment.cpp)
