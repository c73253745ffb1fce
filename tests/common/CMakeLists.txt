aclight_add_test(test_common result_test.cpp)
