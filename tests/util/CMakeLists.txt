# Typed ids and tables, the union-find, the thread helpers.
meshbrep_add_test(test_core test_ids.cpp)
meshbrep_add_test(test_union_find test_union_find.cpp)
meshbrep_add_test(test_parallel test_parallel.cpp)
