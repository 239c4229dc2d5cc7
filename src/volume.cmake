# Library sources of this area: target_sources(meshbrep PRIVATE ...)
target_sources(meshbrep PRIVATE src/shell_checks.cpp)
