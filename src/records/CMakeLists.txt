# Record codecs (docs/dat.md): the Region and landblock records and the SkyKeyframe view.
target_sources(aclight PRIVATE region_codec.cpp region_parts_codec.cpp landblock_codec.cpp sky_keyframe.cpp)
