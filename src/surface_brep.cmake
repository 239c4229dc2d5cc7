# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE
  src/mesh_edges.cpp src/orient.cpp src/faces.cpp src/edges.cpp src/loops.cpp src/verify.cpp
  src/extract.cpp src/conservation.cpp src/spatial_order.cpp src/io/json_writer.cpp)
