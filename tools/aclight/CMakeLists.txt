# One file per subcommand; each registers itself (command.hpp).
file(GLOB ACLIGHT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(aclight_cli ${ACLIGHT_CLI_SOURCES})
set_target_properties(aclight_cli PROPERTIES OUTPUT_NAME aclight
  # Unity batches (command.hpp, ACLIGHT_FILE_LOCAL): CLI11 compiled 4 times instead of 25.
  UNITY_BUILD ${ACLIGHT_CLI_UNITY} UNITY_BUILD_BATCH_SIZE 7 UNITY_BUILD_UNIQUE_ID ACLIGHT_UNITY_ID)
target_compile_options(aclight_cli PRIVATE ${ACLIGHT_WARNINGS})
aclight_sanitizer_build_at_O0(aclight_cli)
target_compile_definitions(aclight_cli PRIVATE ACLIGHT_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(aclight_cli PRIVATE aclight nlohmann_json::nlohmann_json)
# `curves` draws with cairo and writes PNG through cairo's writer.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(aclight_cli PRIVATE PkgConfig::CAIRO)
if(TARGET aclight_gl)
  target_link_libraries(aclight_cli PRIVATE aclight_gl)
  target_compile_definitions(aclight_cli PRIVATE ACLIGHT_HAVE_GL=1)
endif()
install(TARGETS aclight_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `view` (docs/view.md): cpp-httplib (Debian libcpp-httplib-dev: httplib.h and libcpp-httplib,
# built with the defines its pkg-config file gives) and the page, web/view.html, embedded.
# view.cpp stays out of the unity batches (httplib.h brings the socket headers and macros).
if(TARGET aclight_gl)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  target_link_libraries(aclight_cli PRIVATE PkgConfig::HTTPLIB)
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/view.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_link_libraries(aclight_cli PRIVATE Threads::Threads ZLIB::ZLIB)  # view_png.cpp
  aclight_embed(aclight_cli view_html ${PROJECT_SOURCE_DIR}/web/view.html)
endif()
# `shaders --spirv/--hlsl/--msl` (docs/gpu.md "Exporting the shaders"): glslang's library for
# GLSL → SPIR-V (Debian glslang-dev, static archives with SPIRV-Tools') and SPIRV-Cross's C
# library for SPIR-V → HLSL/MSL (Debian libspirv-cross-c-shared-dev).
if(TARGET aclight_gl)
  find_package(glslang CONFIG REQUIRED)
  pkg_check_modules(SPIRV_CROSS REQUIRED IMPORTED_TARGET spirv-cross-c-shared)
  target_link_libraries(aclight_cli PRIVATE glslang::glslang glslang::SPIRV
                        glslang::glslang-default-resource-limits PkgConfig::SPIRV_CROSS)
endif()
