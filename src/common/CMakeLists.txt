target_sources(aclight PRIVATE error.cpp)
