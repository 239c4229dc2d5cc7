# Library sources of this area: target_sources(meshbrep PRIVATE ...)
# CGAL is included only by radial_order.cpp and containment.cpp.
target_sources(meshbrep PRIVATE src/radial_order.cpp src/shells_from_surface.cpp src/containment.cpp
  src/regions_from_surface.cpp)
