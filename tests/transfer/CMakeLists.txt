# Field transfer between tagged volume meshes: cubes built in code with known answers.
meshbrep_add_test(test_transfer test_transfer.cpp)
