# Field transfer between tagged volume meshes: cubes built in code with known answers, and the
# deformed loop meshes onto a remesh of them.
meshbrep_add_test(test_transfer test_transfer.cpp)
meshbrep_add_test(test_transfer_loop test_transfer_loop.cpp)
# It runs the command line to make the remeshed mesh.
add_dependencies(test_transfer_loop meshbrep_cli)
