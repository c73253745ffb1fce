target_sources(aclight PRIVATE region_codec.cpp landblock_codec.cpp sky_keyframe.cpp load_region.cpp)
