# The command line end to end: scripts drive the built `meshbrep` on tests/data and check what it
# writes, with the project's own checks, CAD truth and independent readers; bad input gets one line.
set(DATA ${MESHBREP_TEST_DATA_DIR})
set(CLI ${MESHBREP_CLI_EXE})
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# The §10.4 summary box of `meshbrep info` (src/cli/brep_report.cpp) on a hand-made BRep.
meshbrep_add_test(test_volume_report test_brep_report.cpp ${PROJECT_SOURCE_DIR}/src/cli/brep_report.cpp)

# extract, surface readers, remesh, bad input.
add_test(NAME cli_extract COMMAND bash ${HERE}/extract_cli.sh ${CLI} ${DATA} ${OUT}/cli_extract)
add_test(NAME test_surface_formats_cli COMMAND ${MESHBREP_PYTHON} ${HERE}/surface_formats_cli.py ${CLI} ${DATA})
add_test(NAME remesh_e2e COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_e2e.py ${CLI} ${DATA} ${OUT}/remesh_e2e)
# `info` lists the fields of a file (name, per node or cell, components, range).
add_test(NAME info_fields COMMAND ${MESHBREP_PYTHON} ${HERE}/info_fields.py ${CLI} ${DATA})
add_test(NAME meshb_read COMMAND ${MESHBREP_PYTHON} ${HERE}/meshb_read.py ${CLI} ${DATA} ${OUT}/meshb_read)
add_test(NAME interfaces_cli COMMAND ${MESHBREP_PYTHON} ${HERE}/interfaces_cli.py ${CLI} ${DATA} ${OUT}/interfaces_cli)
add_test(NAME cli_usage COMMAND ${MESHBREP_PYTHON} ${HERE}/cli_usage.py ${CLI} ${DATA} ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME stable_numbering COMMAND ${MESHBREP_PYTHON} ${HERE}/stable_numbering.py ${CLI} ${DATA} ${OUT}/stable_numbering)
add_test(NAME loop_fields COMMAND ${MESHBREP_PYTHON} ${HERE}/loop_fields.py ${CLI} ${DATA} ${OUT}/loop_fields)
add_test(NAME progress_tty COMMAND ${MESHBREP_PYTHON} ${HERE}/progress_tty.py ${CLI} ${DATA} ${OUT}/progress_tty)
add_test(NAME remesh_bad COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_bad.py ${CLI} ${OUT}/remesh_bad)
# Option values TetGen cannot meet, --max-tets before / during / after TetGen, unknown region tags,
# a void named, and no output left by a run that fails its verification.
add_test(NAME remesh_guards COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_guards.py ${CLI} ${DATA} ${OUT}/remesh_guards)
if(MESHBREP_SANITIZE)
  set_tests_properties(remesh_guards PROPERTIES ENVIRONMENT MESHBREP_SANITIZED=1)
endif()
# Sizing of the surface remeshing, measured on the written mesh: --region-size per TF, the tets'
# volume bound, --hausdorff on a cylinder of known radius, bad values.
add_test(NAME remesh_sizing COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_sizing.py ${CLI} ${DATA} ${OUT}/remesh_sizing)
add_test(NAME remesh_size_field COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_size_field.py ${CLI} ${DATA} ${OUT}/remesh_size_field)
add_test(NAME robust_cli COMMAND bash ${HERE}/robust_cli.sh ${CLI} ${DATA} ${OUT}/robust_cli)
# The .poly of a cad-truth case, meshed by the tetgen program: region attributes = input tags.
add_test(NAME poly_tetgen COMMAND ${MESHBREP_PYTHON} ${HERE}/poly_tetgen.py ${CLI} ${DATA} ${OUT}/poly_tetgen)
set_tests_properties(poly_tetgen PROPERTIES SKIP_RETURN_CODE 77)
# The .inp deck of a two-material bar in CalculiX (ccx): tension against the analytic extension.
add_test(NAME remesh_calculix_bar COMMAND ${MESHBREP_PYTHON} ${HERE}/calculix_bar.py ${CLI} ${OUT}/calculix_bar)
set_tests_properties(remesh_calculix_bar PROPERTIES SKIP_RETURN_CODE 77)

# CAD truth (tests/tools/check_brep.py): every case from both surface STLs (faces and edges at the
# case's crease angle; regions, shells, volumes; the same in Morton order) and from both volume files.
foreach(case box_with_void cube cylinder tube two_cubes two_cubes_hex)
  set(dir ${DATA}/cad-truth/${case})
  foreach(stl surface surface_oriented)
    add_test(NAME cad_truth_faces_${case}_${stl} COMMAND ${MESHBREP_PYTHON} ${HERE}/cad_truth.py
      ${CLI} ${dir} ${stl}.stl surface ${OUT}/cad_truth --only faces)
    add_test(NAME cad_truth_morton_${case}_${stl} COMMAND ${MESHBREP_PYTHON} ${HERE}/cad_truth.py
      ${CLI} ${dir} ${stl}.stl surface ${OUT}/cad_truth -- --order morton)
    add_test(NAME cad_truth_regions_${case}_${stl} COMMAND ${MESHBREP_PYTHON} ${HERE}/cad_truth.py
      ${CLI} ${dir} ${stl}.stl surface ${OUT}/cad_truth)
  endforeach()
  foreach(input volume.msh volume.mesh)
    add_test(NAME test_volume_cad_truth_${case}_${input} COMMAND ${MESHBREP_PYTHON} ${HERE}/cad_truth.py
      ${CLI} ${dir} ${input} volume ${OUT}/cad_truth)
  endforeach()
endforeach()

# --order morton against --order input: the same BRep, each triangle mapped back to its polygon,
# and for STL the Morton order worked out in Python from the file.
foreach(input surface/fandisk.off surface/kleine.ply surface/truck_pinched_slits.obj surface/cow.obj
        surface/hinge.stl surface/t5_surfaces.stl cad-truth/box_with_void/surface.stl
        cad-truth/two_cubes/surface_oriented.stl)
  string(MAKE_C_IDENTIFIER ${input} name)
  add_test(NAME cli_order_morton_${name} COMMAND ${MESHBREP_PYTHON} ${HERE}/order_morton.py
    ${CLI} ${DATA}/${input} ${OUT}/order_morton)
endforeach()
add_test(NAME cli_order_morton_duplicates COMMAND ${MESHBREP_PYTHON} ${HERE}/order_morton.py
  ${CLI} ${DATA}/surface/hinge.stl ${OUT}/order_morton --duplicates 40)

# Features that travel with the mesh: --features-from and MSH 4.1 entities on deformed meshes.
add_test(NAME features_cli COMMAND ${MESHBREP_PYTHON} ${HERE}/features_cli.py ${CLI} ${DATA} ${OUT}/features_cli)
# Two cycles of the remeshing loop on every deformed case of tests/data/loop, measured with meshio:
# the undeformed BRep, volumes, surface tags and areas, and the smallest dihedral angle (MIN_DIHEDRAL,
# default 10 degrees; set it in the environment of ctest to try another bound). Under the
# sanitizers (several times slower) on two cases: one curved with two materials, one flat.
if(MESHBREP_SANITIZE)
  set(loop_cases bar_twisted_bent two_cubes_sheared_bent)
else()
  set(loop_cases)
endif()
add_test(NAME loop_cycles COMMAND ${MESHBREP_PYTHON} ${HERE}/loop_cycles.py ${CLI} ${DATA} ${OUT}/loop_cycles ${loop_cases})
set_tests_properties(loop_cycles PROPERTIES TIMEOUT 600)

# Any thread count writes the same JSON, MSH and VTU bytes, on inputs the threaded stages split.
add_test(NAME test_threads_identical_surface COMMAND ${MESHBREP_PYTHON} ${HERE}/threads_identical.py
  ${CLI} ${OUT}/threads_identical)
add_test(NAME test_volume_threads_identical COMMAND ${HERE}/volume_threads.sh ${CLI} ${DATA} ${OUT}/volume_threads)

# `meshbrep info` prints the summary box: t5 has 6 regions and 11 shells (5 inclusions, each bounding
# its own region and the cube's).
add_test(NAME test_volume_info_box
  COMMAND sh -c "\"$1\" info \"$2\" | grep -q '^Totals: #tv .*, #ts 11, #tr 6$'" sh ${CLI} ${DATA}/volume/t5.msh)
# Bad topology ends in one clear line naming the file, and a non-zero status.
add_test(NAME test_volume_bad_three_on_a_face
  COMMAND sh -c "! \"$1\" extract \"$2\" 2> \"$3\" && grep -q '^meshbrep: error: .*bad_three_tets_on_a_face.msh: 1 faces are shared by 3 or more cells' \"$3\""
    sh ${CLI} ${DATA}/volume-brep/bad_three_tets_on_a_face.msh ${OUT}/volume-bad-three.err)

# scripts/bench on tiny inputs, one run, no Gmsh: the JSON holds every stage.
add_test(NAME bench_smoke COMMAND ${MESHBREP_PYTHON} ${HERE}/bench_smoke.py
  ${PROJECT_SOURCE_DIR}/scripts/bench $<TARGET_FILE_DIR:meshbrep_cli> ${OUT}/bench_smoke)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 60)
# The floor programs' counts against extract's.
add_test(NAME floor_counts COMMAND ${MESHBREP_PYTHON} ${HERE}/floor_counts.py $<TARGET_FILE_DIR:meshbrep_cli>
  ${DATA}/surface/hinge.stl ${DATA}/surface/abc5.stl ${DATA}/cad-truth/two_cubes/surface.stl
  ${DATA}/cad-truth/tube/surface.stl)
# `transfer` and remesh's --fields / --no-fields / --transfer on a deformed loop mesh, from the report.
add_test(NAME transfer_cli COMMAND ${MESHBREP_PYTHON} ${HERE}/transfer_cli.py ${CLI} ${DATA} ${OUT}/transfer_cli)
# extract --png: the PNG read back here (zlib), the same bytes for any --threads, every --view.
add_test(NAME view_png COMMAND ${MESHBREP_PYTHON} ${HERE}/view_png.py ${CLI} ${PROJECT_SOURCE_DIR}/examples ${OUT}/view_png)
# extract --html in headless Chromium (no network): loads clean, picks the TF a ray hits, palette hues.
add_test(NAME view_html COMMAND ${MESHBREP_PYTHON} ${HERE}/view_html.py ${CLI} ${PROJECT_SOURCE_DIR}/examples ${DATA} ${OUT}/view_html)
set_tests_properties(view_html PROPERTIES SKIP_RETURN_CODE 77)
# remesh --png: a picture of the output's boundary, the same bytes for any thread count.
add_test(NAME remesh_png COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_png.py ${CLI} ${PROJECT_SOURCE_DIR}/examples ${OUT}/remesh_png)
# remesh --report in headless Chromium: histograms, regions and worst tets against numpy on OUT and IN.
add_test(NAME remesh_report COMMAND ${MESHBREP_PYTHON} ${HERE}/remesh_report.py ${CLI} ${PROJECT_SOURCE_DIR}/examples ${DATA} ${OUT}/remesh_report)
set_tests_properties(remesh_report PROPERTIES SKIP_RETURN_CODE 77)
