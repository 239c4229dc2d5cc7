# Shells and regions (§7): known sides (MAKE_TR/MAKE_TS), radial order, MAKE_TS_G, containment.
meshbrep_add_test(test_regions_known test_regions_known.cpp)
meshbrep_add_test(test_radial_order test_radial_order.cpp)
meshbrep_add_test(test_shells_surface test_shells_surface.cpp)
meshbrep_add_test(test_shells_real test_shells_real.cpp)
meshbrep_add_test(test_containment test_containment.cpp)
