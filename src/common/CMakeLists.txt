target_sources(aclight PRIVATE check.cpp error.cpp record_id.cpp)
