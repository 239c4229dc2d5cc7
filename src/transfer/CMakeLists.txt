# Field transfer between tagged volume meshes: point location per region, node and cell fields
# carried, the conservative correction, the report.
target_sources(meshbrep PRIVATE
  tet_locator.cpp
  tet_locator.hpp
  tet_overlap.cpp
  node_transfer.cpp
  cell_transfer.cpp
  field_report.cpp
  transfer.cpp
  transfer_stages.hpp
)
