aclight_add_test(test_common result_test.cpp thread_pool_test.cpp)
