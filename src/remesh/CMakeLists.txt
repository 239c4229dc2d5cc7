# Remeshing: BRep -> PLC, checks of the PLC, TetGen in a child process, the tagged tet mesh back.
target_sources(meshbrep PRIVATE
  plc.cpp
  plc_check.cpp
  self_intersections.hpp
  tetgen_run.cpp
  tetgen_run.hpp
  improve.cpp
  improve.hpp
  remesh.cpp
  patch_mesh.hpp
  refine_to_sizes.cpp
  refine_to_sizes.hpp
  surface_remesh.cpp
  keep_volumes.cpp
  surface_sizing.cpp
)
