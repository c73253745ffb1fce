# The std140 scene lighting block (aclight/ubo.hpp, docs/gpu.md): plain data, part of the core
# library and usable without GL.
target_sources(aclight PRIVATE ubo.cpp)
