# Shells TS and regions TR (paper §7): regions known from a volume mesh (§7.1), radial order, shells and regions from a surface alone, containment (§7.2). CGAL only in radial_order.cpp and containment.cpp.
target_sources(meshbrep PRIVATE
  regions_known.cpp
  radial_order.cpp
  shells_from_surface.cpp
  regions_from_surface.cpp
  containment.cpp
)
