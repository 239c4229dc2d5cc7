# Library sources of this area: surface readers, polygon soup -> surface.
target_sources(meshbrep PRIVATE src/io/stl.cpp src/io/obj.cpp src/io/off.cpp src/io/ply.cpp src/surface_from_soup.cpp)
