aclight_add_test(test_ubo ubo_test.cpp)
