target_sources(aclight PRIVATE synthetic_region.cpp synthetic_landblock.cpp synthetic_world.cpp)
