# Writers: the BRep (JSON, MSH 4.1 with $Entities, VTU) and tet meshes (MSH, Medit, VTU, Abaqus
# .inp, TetGen .poly) with their fields,
# the remesh output with its BRep as MSH 4.1 $Entities.
target_sources(meshbrep PRIVATE
  abaqus_writer.cpp
  abaqus_writer.hpp
  base64.hpp
  interfaces_writer.cpp
  json_writer.cpp
  msh_brep_writer.cpp
  vtu_brep_writer.cpp
  brep_output_common.cpp
  brep_output_common.hpp
  mesh_fields.cpp
  mesh_fields.hpp
  mesh_writers.cpp
  msh_remesh_writer.cpp
  msh_remesh_writer.hpp
  poly_writer.cpp
  text_out.hpp
)
