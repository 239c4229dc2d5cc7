# The pictures of the BRep: the rasterizer and the PNG on a cube built in code (zlib decodes it).
meshbrep_add_test(test_view test_view.cpp ${MESHBREP_TEST_SUPPORT})
target_link_libraries(test_view PRIVATE ZLIB::ZLIB)
