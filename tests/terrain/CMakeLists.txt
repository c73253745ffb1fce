aclight_add_test(test_terrain terrain_test.cpp)
