# Whole-world relight (include/aclight/world.hpp, docs/relight-world.md).
target_sources(aclight PRIVATE relight_world.cpp world_lighting_file.cpp)
