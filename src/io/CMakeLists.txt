# Files in and out. cell_kinds.hpp (element kinds, the volume-mesh builder) is shared by both sides.
target_sources(meshbrep PRIVATE cell_kinds.hpp)
add_subdirectory(read)
add_subdirectory(write)
