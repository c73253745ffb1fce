# aclight_gl: the headless EGL/OpenGL renderer (docs/gpu.md).
if(ACLIGHT_BUILD_GL)
  find_package(OpenGL REQUIRED COMPONENTS EGL OpenGL)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
  add_library(aclight_gl
    context.cpp shaders.cpp matrix.cpp camera.cpp scene.cpp capture.cpp terrain_renderer.cpp
    sheet.cpp interior_renderer.cpp interior_capture.cpp cell_renderer.cpp object_renderer.cpp
    object_load.cpp object_lighting.cpp sky_draw.cpp retail_scene.cpp)
  add_library(aclight::aclight_gl ALIAS aclight_gl)
  target_include_directories(aclight_gl PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(aclight_gl PRIVATE ${ACLIGHT_WARNINGS})
  target_link_libraries(aclight_gl PUBLIC aclight PRIVATE OpenGL::EGL OpenGL::OpenGL PkgConfig::CAIRO)
  # Every shader file, embedded at build time (cmake/Embed.cmake); names in shaders.cpp.
  set(ACLIGHT_SHADERS lighting.glsl vertex_common.glsl surface.glsl vertex_color.frag terrain.vert
      terrain.frag mesh.vert mesh_instanced.vert sky.vert sky.frag
      d3d_lighting.glsl interior.vert interior.frag object.vert object.frag)
  set(ACLIGHT_SHADERS ${ACLIGHT_SHADERS} PARENT_SCOPE)
  foreach(file IN LISTS ACLIGHT_SHADERS)
    string(MAKE_C_IDENTIFIER "shader_${file}" symbol)
    aclight_embed(aclight_gl ${symbol} ${PROJECT_SOURCE_DIR}/shaders/${file})
  endforeach()
endif()
