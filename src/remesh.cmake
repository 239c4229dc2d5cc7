# Library sources of this area: target_sources(meshbrep PRIVATE ...)
