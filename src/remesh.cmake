# Library sources of this area (remesh: BRep -> PLC -> TetGen -> tagged tet mesh; writers)
target_sources(meshbrep PRIVATE
  src/plc.cpp
  src/plc_check.cpp
  src/tetgen_run.cpp
  src/remesh.cpp
  src/io/mesh_writers.cpp
  src/io/poly_writer.cpp)
