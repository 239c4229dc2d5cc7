# The command-line tool `meshbrep` (info, extract, remesh, transfer): a thin layer over the library that maps
# its typed errors to one line and an exit status.
add_executable(meshbrep_cli
  main.cpp
  commands.hpp
  info.cpp
  extract.cpp
  features.cpp
  features.hpp
  remesh.cpp
  transfer.cpp
  field_transfer.cpp
  field_transfer.hpp
  sizing.cpp
  sizing.hpp
  brep_report.cpp
  brep_report.hpp
  memory.cpp
  pictures.cpp
  pictures.hpp
  memory.hpp
  signals.cpp
  signals.hpp
  usage.cpp
  usage.hpp
)
set_target_properties(meshbrep_cli PROPERTIES OUTPUT_NAME meshbrep RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(meshbrep_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(meshbrep_cli PRIVATE meshbrep meshbrep_build_flags CLI11::CLI11 nlohmann_json::nlohmann_json)
