cmake_minimum_required(VERSION 3.20)
project(meshbrep VERSION 0.1.0 DESCRIPTION "Boundary representation from meshes, handed to TetGen" LANGUAGES CXX)

option(MESHBREP_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(MESHBREP_TESTS "Build the test suite" ON)
option(MESHBREP_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; scripts/fuzz)" OFF)
option(MESHBREP_BENCH_MESH3 "Build bench/mesh3_compare.cpp (CGAL Mesh_3 beside remesh; scripts/bench-loop --mesh3)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(ZLIB REQUIRED)
find_package(CGAL REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)
add_library(TetGen::tet UNKNOWN IMPORTED)
set_target_properties(TetGen::tet PROPERTIES IMPORTED_LOCATION "${TETGEN_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}" INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)

# Warnings and the sanitizer configuration, applied per target.
add_library(meshbrep_build_flags INTERFACE)
target_compile_options(meshbrep_build_flags INTERFACE -Wall -Wextra)
if(MESHBREP_SANITIZE)
  target_compile_options(meshbrep_build_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)  # GCC false positives under ASan instrumentation
  target_link_options(meshbrep_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(MESHBREP_FUZZ)  # coverage for libFuzzer in every object; the harnesses add -fsanitize=fuzzer
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MESHBREP_FUZZ needs clang++ (CXX=clang++); scripts/fuzz sets it")
  endif()
  target_compile_options(meshbrep_build_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(meshbrep_build_flags INTERFACE -fsanitize=address,undefined)
endif()

add_library(meshbrep SHARED)  # SHARED: see the install block at the end of this file
add_library(meshbrep::meshbrep ALIAS meshbrep)
target_compile_features(meshbrep PUBLIC cxx_std_20)
target_include_directories(meshbrep
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(meshbrep PRIVATE meshbrep_build_flags ZLIB::ZLIB CGAL::CGAL TetGen::tet nlohmann_json::nlohmann_json)
add_subdirectory(src)
add_subdirectory(bench)

if(MESHBREP_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHBREP_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- embedding: installable CMake package, example, Python bindings ----
# meshbrep is a SHARED library: CGAL (with GMP/MPFR), TetGen and zlib are PRIVATE dependencies linked
# into libmeshbrep.so, and no public header includes them. A static archive would carry them as
# link-time dependencies of every consumer, so the exported package would have to find CGAL, TetGen
# and zlib again (and export the build-flags target); shared, a consumer needs only the headers and
# the .so: find_package(meshbrep) + target_link_libraries(sim PRIVATE meshbrep::meshbrep).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(meshbrep PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  EXPORT_NAME meshbrep)
# The CLI finds libmeshbrep beside it in the build tree and in ../lib installed: one RUNPATH for
# both, so that CMake does not pad a build RPATH with ':' for the install to overwrite (an empty
# entry is the current directory to the loader).
set_target_properties(meshbrep_cli PROPERTIES BUILD_WITH_INSTALL_RPATH ON
  INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS meshbrep EXPORT meshbrepTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS meshbrep_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/meshbrep DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(EXPORT meshbrepTargets NAMESPACE meshbrep:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshbrep)
configure_package_config_file(cmake/meshbrepConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/meshbrepConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshbrep)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/meshbrepConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/meshbrepConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/meshbrepConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshbrep)
add_subdirectory(examples)
option(MESHBREP_PYTHON "Build the Python bindings (pybind11, /usr/bin/python3)" ON)
if(MESHBREP_PYTHON AND NOT MESHBREP_SANITIZE)  # an ASan .so cannot be loaded into a plain python3
  add_subdirectory(python)
endif()
