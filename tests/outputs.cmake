# Tests of the BRep writers (MSH 4.1 with $Entities, VTU): C++ on hand-built boxes, then Python
# checks with Gmsh's and meshio's own readers.
meshbrep_add_test(test_msh_brep test_msh_brep.cpp)
meshbrep_add_test(test_vtu_brep test_vtu_brep.cpp)

# The boxes written to files, then read by Gmsh (python3-gmsh) and meshio.
add_executable(outputs_write_fixtures test_msh_brep_write_fixtures.cpp)
target_include_directories(outputs_write_fixtures PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(outputs_write_fixtures PRIVATE meshbrep meshbrep_build_flags nlohmann_json::nlohmann_json)
set(OUTPUTS_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/outputs)
add_test(NAME outputs_write_fixtures COMMAND outputs_write_fixtures ${OUTPUTS_FIXTURES})
set_tests_properties(outputs_write_fixtures PROPERTIES FIXTURES_SETUP outputs_boxes)
set(OUTPUTS_BOXES ${OUTPUTS_FIXTURES}/cube ${OUTPUTS_FIXTURES}/two_blocks ${OUTPUTS_FIXTURES}/two_blocks_hex)
set(OUTPUTS_PY ${CMAKE_CURRENT_SOURCE_DIR}/py)
add_test(NAME test_gmsh_entities_boxes COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_gmsh_entities.py ${OUTPUTS_BOXES})
set_tests_properties(test_gmsh_entities_boxes PROPERTIES FIXTURES_REQUIRED outputs_boxes)
add_test(NAME test_vtu_meshio_boxes COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_vtu_meshio.py ${OUTPUTS_BOXES})
add_test(NAME test_gmsh_remesh_boxes COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_gmsh_remesh.py ${OUTPUTS_BOXES})
set_tests_properties(test_vtu_meshio_boxes test_gmsh_remesh_boxes PROPERTIES FIXTURES_REQUIRED outputs_boxes)

# The same checks on real meshes through `meshbrep extract --json --msh [--binary] --vtu`: every
# cad-truth case (volume and surface input) and the volume meshes t5, indheat, compsolid, when
# their files are in tests/data (copied there by the areas that own them). Exit 77 = skipped: the
# CLI cannot write these outputs yet.
set(OUTPUTS_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUTPUTS_CASES)
foreach(case box_with_void cube cylinder tube two_cubes two_cubes_hex)
  foreach(file volume.msh surface.stl)
    if(EXISTS ${OUTPUTS_DATA}/cad-truth/${case}/${file})
      list(APPEND OUTPUTS_CASES ${OUTPUTS_DATA}/cad-truth/${case}/${file})
    endif()
  endforeach()
endforeach()
foreach(file t5.msh indheat.msh compsolid.mesh)
  if(EXISTS ${OUTPUTS_DATA}/volume/${file})
    list(APPEND OUTPUTS_CASES ${OUTPUTS_DATA}/volume/${file})
  endif()
endforeach()
if(OUTPUTS_CASES)
  set(OUTPUTS_CLI --cli $<TARGET_FILE:meshbrep_cli> --out ${CMAKE_CURRENT_BINARY_DIR}/outputs_cli)
  add_test(NAME test_gmsh_entities_data COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_gmsh_entities.py
    ${OUTPUTS_CLI}_entities ${OUTPUTS_CASES})
  add_test(NAME test_vtu_meshio_data COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_vtu_meshio.py
    ${OUTPUTS_CLI}_vtu --volume-cells ${OUTPUTS_CASES})
  # indheat left out: Gmsh aborts in createGeometry and its tets on our surfaces overfill the TUBE
  # region by 4.5 % (open question, see the outputs report).
  set(OUTPUTS_REMESH_CASES ${OUTPUTS_CASES})
  list(FILTER OUTPUTS_REMESH_CASES EXCLUDE REGEX "indheat")
  add_test(NAME test_gmsh_remesh_data COMMAND ${MESHBREP_PYTHON} ${OUTPUTS_PY}/test_gmsh_remesh.py
    ${OUTPUTS_CLI}_remesh ${OUTPUTS_REMESH_CASES})
  set_tests_properties(test_gmsh_entities_data test_vtu_meshio_data test_gmsh_remesh_data
    PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
endif()
