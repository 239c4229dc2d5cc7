# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/msh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/medit.cpp
  ${CMAKE_CURRENT_LIST_DIR}/mfem.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtk.cpp
  ${CMAKE_CURRENT_LIST_DIR}/vtu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tetgen_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/abaqus.cpp)
