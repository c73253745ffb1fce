target_sources(aclight PRIVATE check.cpp error.cpp record_id.cpp file_io.cpp copy_probe.cpp thread_pool.cpp spelling.cpp)
