# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/msh.cpp)
