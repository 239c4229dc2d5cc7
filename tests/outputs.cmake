# Tests of the BRep writers (MSH 4.1 with $Entities, VTU): C++ on hand-built boxes, then Python
# checks with Gmsh's and meshio's own readers.
meshbrep_add_test(test_msh_brep test_msh_brep.cpp)
meshbrep_add_test(test_vtu_brep test_vtu_brep.cpp)
