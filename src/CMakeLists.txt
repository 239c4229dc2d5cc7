# The library's sources, one folder per part of the pipeline (docs/design.md has the map):
# input -> topology -> shells -> verify -> remesh -> transfer, with pipeline/ driving them, io/ at
# the edges and view/ drawing the BRep (PNG, HTML).
add_subdirectory(util)
add_subdirectory(input)
add_subdirectory(topology)
add_subdirectory(shells)
add_subdirectory(verify)
add_subdirectory(remesh)
add_subdirectory(transfer)
add_subdirectory(pipeline)
add_subdirectory(io)
add_subdirectory(view)
add_subdirectory(cli)
