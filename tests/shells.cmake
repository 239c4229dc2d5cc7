# Tests of this area: meshbrep_add_test(test_NAME files...) and add_test(...) for CLI scripts
meshbrep_add_test(test_radial_order test_radial_order.cpp)
meshbrep_add_test(test_shells_surface test_shells_surface.cpp)
meshbrep_add_test(test_shells_real test_shells_real.cpp)
meshbrep_add_test(test_containment test_containment.cpp)

# CAD truth from a surface alone (both STLs of every case): faces, edges, regions, shells, volumes.
foreach(case box_with_void cube cylinder tube two_cubes two_cubes_hex)
  foreach(stl surface surface_oriented)
    set(dir ${CMAKE_CURRENT_SOURCE_DIR}/data/cad-truth/${case})
    if(EXISTS ${dir}/${stl}.stl AND EXISTS ${dir}/truth.json)
      add_test(NAME cad_truth_regions_${case}_${stl} COMMAND ${MESHBREP_PYTHON}
        ${CMAKE_CURRENT_SOURCE_DIR}/cli/cad_truth.py ${MESHBREP_CLI_EXE}
        ${dir} ${stl}.stl surface ${CMAKE_CURRENT_BINARY_DIR}/cad_truth)
    endif()
  endforeach()
endforeach()
