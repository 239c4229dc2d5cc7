# Library sources of this area: writers of the BRep for Gmsh (MSH 4.1) and ParaView (VTU).
target_sources(meshbrep PRIVATE src/io/brep_output_common.cpp src/io/msh_brep_writer.cpp
  src/io/vtu_brep_writer.cpp)
