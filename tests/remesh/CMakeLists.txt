# PLC tables and checks, the self-intersection filter, TetGen in a child process and the mapping back.
meshbrep_add_test(test_plc test_plc.cpp)
meshbrep_add_test(test_self_intersections test_self_intersections.cpp)
meshbrep_add_test(test_remesh test_remesh.cpp)
meshbrep_add_test(test_remesh_refine test_remesh_refine.cpp)
meshbrep_add_test(test_surface_remesh test_surface_remesh.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_remesh_guards test_remesh_guards.cpp)
meshbrep_add_test(test_improve test_improve.cpp)
meshbrep_add_test(test_surface_sizing test_surface_sizing.cpp ${MESHBREP_TEST_SUPPORT})
