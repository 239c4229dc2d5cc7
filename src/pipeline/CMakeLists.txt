# The whole pipeline (extract: input -> verified BRep) and the in-memory API for embedding.
target_sources(meshbrep PRIVATE
  extract.cpp
  api.cpp
  resurface.cpp
  lend_features.cpp
  interfaces.cpp
)
