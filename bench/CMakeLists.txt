# Google Benchmark programs; each area adds its own bench_<area>.cpp.
file(GLOB ACLIGHT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src IN LISTS ACLIGHT_BENCH_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE aclight benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
endforeach()
# bench_gpu measures the GL renderer when it is built.
if(TARGET bench_gpu AND TARGET aclight_gl)
  target_link_libraries(bench_gpu PRIVATE aclight_gl)
  target_compile_definitions(bench_gpu PRIVATE ACLIGHT_HAVE_GL=1)
endif()
# bench_view times the function `aclight view` serves /frame with (tools/aclight/render_frame.cpp
# and the CLI helpers it uses, compiled in).
if(TARGET bench_view AND TARGET aclight_gl)
  set(tools ${PROJECT_SOURCE_DIR}/tools/aclight)
  target_sources(bench_view PRIVATE ${tools}/render_frame.cpp ${tools}/render_common.cpp
                                    ${tools}/render_textures.cpp ${tools}/moment.cpp
                                    ${tools}/sky_settings.cpp
                                    ${tools}/view_png.cpp)
  target_include_directories(bench_view PRIVATE ${tools})
  target_link_libraries(bench_view PRIVATE aclight_gl ZLIB::ZLIB)
  target_compile_definitions(bench_view PRIVATE ACLIGHT_HAVE_GL=1)
endif()
