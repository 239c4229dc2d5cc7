# In-memory API for embedding (issue 10): meshes from arrays, extract/remesh wrappers, queries.
target_sources(meshbrep PRIVATE src/api.cpp)
