# Input stage: polygon soup -> SurfaceMesh (weld, triangulate), spatial order, volume boundary and interface faces.
target_sources(meshbrep PRIVATE
  surface_from_soup.cpp
  spatial_order.cpp
  boundary.cpp
  cell_faces.hpp
)
