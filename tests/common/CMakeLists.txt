aclight_add_test(test_common result_test.cpp thread_pool_test.cpp parallel_test.cpp
                 file_io_test.cpp copy_probe_test.cpp common_layer_test.cpp)
