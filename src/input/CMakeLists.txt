# Input stage: polygon soup -> SurfaceMesh (weld, triangulate), spatial order, volume boundary and
# interface faces, and features given by node ids (a file's entities, a reference mesh).
target_sources(meshbrep PRIVATE
  features.cpp
  surface_from_soup.cpp
  spatial_order.cpp
  boundary.cpp
  cell_faces.hpp
)
