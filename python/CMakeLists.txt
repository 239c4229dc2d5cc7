# Python bindings: module `meshbrep` built against /usr/bin/python3 (Debian's, which has
# numpy/meshio/pytest) when pybind11 is found; skipped with a message otherwise.
if(NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python_FOUND)
  message(STATUS "meshbrep: pybind11 or ${Python_EXECUTABLE} not found, Python bindings not built")
  return()
endif()
pybind11_add_module(meshbrep_python MODULE NO_EXTRAS meshbrep_py.cpp)  # no LTO: quiet, fast link
set_target_properties(meshbrep_python PROPERTIES OUTPUT_NAME meshbrep
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(meshbrep_python PRIVATE meshbrep meshbrep_build_flags)
set(MESHBREP_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the built module is")
if(MESHBREP_TESTS)
  add_test(NAME python_bindings
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/py/test_bindings.py
    ${PROJECT_SOURCE_DIR}/tests/py/test_remesh_loop.py ${PROJECT_SOURCE_DIR}/tests/py/test_fields_py.py
    ${PROJECT_SOURCE_DIR}/tests/py/test_stubs.py ${PROJECT_SOURCE_DIR}/tests/py/test_python_mesh.py)
  # `pip install .` into a fresh virtual environment, reusing this build folder
  add_test(NAME pip_install COMMAND bash ${PROJECT_SOURCE_DIR}/tests/py/pip_install.sh ${PROJECT_SOURCE_DIR}
    ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/pip_install)
  set_tests_properties(pip_install PROPERTIES RUN_SERIAL TRUE)
  set_tests_properties(python_bindings PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;MESHBREP_CLI=$<TARGET_FILE:meshbrep_cli>;MESHBREP_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endif()
