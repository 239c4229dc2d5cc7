# Readers: whole-file loading (mapped, piped, gzip) and one parser per format, to a polygon soup or a tagged volume mesh.
target_sources(meshbrep PRIVATE
  file_bytes.cpp
  file_bytes.hpp
  read.cpp
  readers.hpp
  scanner.hpp
  parallel_lines.hpp
  vtk_cells.hpp
  stl.cpp
  obj.cpp
  off.cpp
  ply.cpp
  msh.cpp
  medit.cpp
  meshb.cpp
  mfem.cpp
  vtk.cpp
  vtu.cpp
  tetgen_files.cpp
  abaqus.cpp
)
