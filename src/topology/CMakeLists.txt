# Topology stages on a SurfaceMesh (paper §3-6): mesh edges, orientation, faces TF, edges TE and vertices TV, loops TL.
target_sources(meshbrep PRIVATE
  mesh_edges.cpp
  orient.cpp
  faces.cpp
  edges.cpp
  loops.cpp
  surface_brep_util.hpp
)
