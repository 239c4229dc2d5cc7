# Polygon soup -> SurfaceMesh, the Morton order, boundary and interface faces of a volume mesh,
# features given by node ids.
meshbrep_add_test(test_soup test_soup.cpp)
meshbrep_add_test(test_spatial_order test_spatial_order.cpp ${MESHBREP_TEST_SUPPORT})
meshbrep_add_test(test_boundary test_boundary.cpp)
meshbrep_add_test(test_features test_features.cpp)
