// The headless OpenGL renderer (library aclight_gl, docs/gpu.md), all of it: the context
// (gl_context.hpp), matrices and cameras (gl_camera.hpp), the embedded programs (gl_shaders.hpp),
// the terrain renderer (gl_renderer.hpp), objects and the sky pass (gl_objects.hpp,
// gl_scene.hpp) and labels and contact sheets (gl_sheet.hpp). Include
// the one you need; the test hooks are in gl_testing.hpp.
#pragma once

#include "aclight/gl_camera.hpp"
#include "aclight/gl_context.hpp"
#include "aclight/gl_objects.hpp"
#include "aclight/gl_renderer.hpp"
#include "aclight/gl_scene.hpp"
#include "aclight/gl_shaders.hpp"
#include "aclight/gl_sheet.hpp"
