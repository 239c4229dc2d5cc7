# Embedding (issue 10): the in-memory API, and the installed package used by a consumer project.
meshbrep_add_test(test_api test_api.cpp)

if(MESHBREP_SANITIZE)
  return()  # the consumer is built without the sanitizer runtime the installed library needs
endif()
# cmake --install into a temporary prefix, configure + build tests/consumer against it, run it.
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
  -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
