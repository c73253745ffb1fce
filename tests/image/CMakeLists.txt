aclight_add_test(test_image delta_e2000_test.cpp image_diff_test.cpp)
target_link_libraries(test_image PRIVATE PNG::PNG)
