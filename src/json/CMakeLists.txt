target_sources(aclight PRIVATE text_codecs.cpp region_json_write.cpp region_json_read.cpp)
