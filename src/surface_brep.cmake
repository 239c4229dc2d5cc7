# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE
  src/mesh_edges.cpp src/orient.cpp src/faces.cpp src/edges.cpp src/loops.cpp src/verify.cpp
  src/extract.cpp src/io/json_writer.cpp)
# Until the io-surface branch lands surface_from_soup, link a stand-in that throws "pending".
if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/surface_from_soup.cpp)
  target_sources(meshbrep PRIVATE src/soup_pending.cpp)
endif()
