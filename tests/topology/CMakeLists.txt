# Mesh edges and ORIENT (§3), MAKE_TF (§4), MAKE_TE and TVs (§5), MAKE_TL (§6).
meshbrep_add_test(test_orient test_orient.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_faces test_faces.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_edges test_edges.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_loops test_loops.cpp ${MESHBREP_TEST_SUPPORT})
