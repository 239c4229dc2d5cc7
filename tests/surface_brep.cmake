# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
add_library(meshbrep_test_support OBJECT test_support.cpp)
target_link_libraries(meshbrep_test_support PUBLIC meshbrep meshbrep_build_flags)
target_compile_definitions(meshbrep_test_support PRIVATE MESHBREP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

meshbrep_add_test(test_edges test_edges.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_orient test_orient.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_union_find test_union_find.cpp)
meshbrep_add_test(test_faces test_faces.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_loops test_loops.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_verify test_verify.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_extract test_extract.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_spatial_order test_spatial_order.cpp $<TARGET_OBJECTS:meshbrep_test_support>)
meshbrep_add_test(test_extract_files test_extract_files.cpp $<TARGET_OBJECTS:meshbrep_test_support>)

# meshbrep extract end to end.
add_test(NAME cli_extract COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/extract_cli.sh ${MESHBREP_CLI_EXE}
  ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/cli_extract)

# CAD truth: faces and edges of every case from both surface STLs, at the case's crease angle.
file(GLOB cad_truth_cases LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth
  ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/*)
foreach(case IN LISTS cad_truth_cases)
  foreach(stl surface surface_oriented)
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/${case})
    if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/${stl}.stl AND EXISTS ${dir}/truth.json)
      add_test(NAME cad_truth_faces_${case}_${stl} COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/cad_truth.py
        ${MESHBREP_CLI_EXE} ${dir} ${stl}.stl surface ${CMAKE_CURRENT_BINARY_DIR}/cad_truth --only faces)
      add_test(NAME cad_truth_morton_${case}_${stl} COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/cad_truth.py
        ${MESHBREP_CLI_EXE} ${dir} ${stl}.stl surface ${CMAKE_CURRENT_BINARY_DIR}/cad_truth -- --order morton)
    endif()
  endforeach()
endforeach()
# --threads 1, 2 and 3 write the same JSON, MSH and VTU bytes on a surface large enough that the
# threaded stages (exact weld, normals, crease test) split.
add_test(NAME test_threads_identical_surface
  COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/threads_identical.py ${MESHBREP_CLI_EXE}
    ${CMAKE_CURRENT_BINARY_DIR}/threads_identical)

# --order morton against --order input: the same BRep, each triangle mapped back to its polygon,
# and for STL the Morton order worked out in Python from the file.
foreach(input brep/fandisk.off brep/kleine.ply brep/truck_pinched_slits.obj robust/cow.obj remesh/hinge.stl
        remesh/t5_surfaces.stl cad-truth/box_with_void/surface.stl cad-truth/two_cubes/surface_oriented.stl)
  string(MAKE_C_IDENTIFIER ${input} name)
  add_test(NAME cli_order_morton_${name} COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/order_morton.py
    ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/${input} ${CMAKE_CURRENT_BINARY_DIR}/order_morton)
endforeach()
add_test(NAME cli_order_morton_duplicates COMMAND ${MESHBREP_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/order_morton.py
  ${MESHBREP_CLI_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/remesh/hinge.stl ${CMAKE_CURRENT_BINARY_DIR}/order_morton --duplicates 40)
