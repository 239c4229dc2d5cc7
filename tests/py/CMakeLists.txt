# What other programs see of our outputs: Gmsh's own reader (python3-gmsh) on the MSH 4.1 BRep and
# the remesh output, meshio on the VTU; first on the hand-built boxes of io/write, then through
# `meshbrep extract`/`remesh` on every cad-truth case and the real multi-material volume meshes.
# The Python module's own test is registered beside the module (python/CMakeLists.txt).
set(OUTPUTS_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/outputs)
add_test(NAME outputs_write_fixtures COMMAND outputs_write_fixtures ${OUTPUTS_FIXTURES})
set_tests_properties(outputs_write_fixtures PROPERTIES FIXTURES_SETUP outputs_boxes)
set(OUTPUTS_BOXES ${OUTPUTS_FIXTURES}/cube ${OUTPUTS_FIXTURES}/two_blocks ${OUTPUTS_FIXTURES}/two_blocks_hex)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME test_gmsh_entities_boxes COMMAND ${MESHBREP_PYTHON} ${HERE}/test_gmsh_entities.py ${OUTPUTS_BOXES})
add_test(NAME test_vtu_meshio_boxes COMMAND ${MESHBREP_PYTHON} ${HERE}/test_vtu_meshio.py ${OUTPUTS_BOXES})
add_test(NAME test_gmsh_remesh_boxes COMMAND ${MESHBREP_PYTHON} ${HERE}/test_gmsh_remesh.py ${OUTPUTS_BOXES})
set_tests_properties(test_gmsh_entities_boxes test_vtu_meshio_boxes test_gmsh_remesh_boxes
  PROPERTIES FIXTURES_REQUIRED outputs_boxes)

set(OUTPUTS_CASES)
foreach(case box_with_void cube cylinder tube two_cubes two_cubes_hex)
  list(APPEND OUTPUTS_CASES ${MESHBREP_TEST_DATA_DIR}/cad-truth/${case}/volume.msh
    ${MESHBREP_TEST_DATA_DIR}/cad-truth/${case}/surface.stl)
endforeach()
foreach(file t5.msh indheat.msh compsolid.mesh)
  list(APPEND OUTPUTS_CASES ${MESHBREP_TEST_DATA_DIR}/volume/${file})
endforeach()
set(OUTPUTS_CLI --cli ${MESHBREP_CLI_EXE} --out ${CMAKE_CURRENT_BINARY_DIR}/outputs_cli)
add_test(NAME test_gmsh_entities_data COMMAND ${MESHBREP_PYTHON} ${HERE}/test_gmsh_entities.py
  ${OUTPUTS_CLI}_entities ${OUTPUTS_CASES})
add_test(NAME test_vtu_meshio_data COMMAND ${MESHBREP_PYTHON} ${HERE}/test_vtu_meshio.py
  ${OUTPUTS_CLI}_vtu --volume-cells ${OUTPUTS_CASES})
# indheat left out: Gmsh aborts in createGeometry on it, and its tets on our surfaces overfill the
# TUBE region by 4.5 %.
set(OUTPUTS_REMESH_CASES ${OUTPUTS_CASES})
list(FILTER OUTPUTS_REMESH_CASES EXCLUDE REGEX "indheat")
add_test(NAME test_gmsh_remesh_data COMMAND ${MESHBREP_PYTHON} ${HERE}/test_gmsh_remesh.py
  ${OUTPUTS_CLI}_remesh ${OUTPUTS_REMESH_CASES})
set_tests_properties(test_gmsh_entities_data test_vtu_meshio_data test_gmsh_remesh_data
  PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)

# The surface tags and the BRep in every output format of `meshbrep remesh`, against the input
# read with Gmsh: a multi-region mesh without surface tags, a cad-truth case, and one with them.
add_test(NAME test_remesh_tags COMMAND ${MESHBREP_PYTHON} ${HERE}/test_remesh_tags.py
  --cli ${MESHBREP_CLI_EXE} --out ${CMAKE_CURRENT_BINARY_DIR}/outputs_cli_remesh_tags
  ${MESHBREP_TEST_DATA_DIR}/volume/t5.msh ${MESHBREP_TEST_DATA_DIR}/cad-truth/two_cubes/volume.msh
  ${MESHBREP_TEST_DATA_DIR}/volume/indheat.msh)
set_tests_properties(test_remesh_tags PROPERTIES TIMEOUT 900)
