target_sources(aclight PRIVATE error.cpp record_id.cpp)
