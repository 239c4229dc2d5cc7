# Tests of this area: surface readers, polygon soup -> surface, `meshbrep info`.
meshbrep_add_test(test_soup test_soup.cpp)
meshbrep_add_test(test_surface_formats test_surface_formats_stl.cpp)
