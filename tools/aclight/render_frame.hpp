// The parameters → settings → image path of `aclight render` (docs/gpu.md "Command line"), shared
// by `render` (one frame to a file) and `view` (frames served over HTTP, docs/view.md), so that a
// frame `/frame` serves has exactly the pixels `render` writes for the same parameters.
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <memory>
#include <string>

#include "aclight/gl.hpp"
#include "aclight/image.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"
#include "moment.hpp"
#include "render_common.hpp"
#include "sky_settings.hpp"

namespace aclight::cli {

// `render`'s options, as typed (everything but REGION and -o).
struct FrameParams {
  TerrainArgs terrain;
  std::string view = "top";
  std::string size;  // "WxH"; empty: 768x768 for the top view, 1280x720 otherwise
  MomentArgs moment;
  std::string model = "retail-terrain";
  std::string compare;  // a second model drawn beside the first; empty: none
  AlbedoArgs albedo;    // --albedo retail|palette|white, --resampled-lod
  CameraArgs camera;
  std::string fog = "on";
  SceneArgs scene;         // --portal, --sky, --objects: the sky pass and static objects
  std::string region_arg;  // REGION as typed: a portal dat there also gives terrain textures
  SettingsArgs settings;   // --environs, --always-daylight, --enclosed-cell
  ModelParamArgs params;  // --ndotl-floor, --sun-ambient-scale, --red-only-ambient, --baked-ambient
};

// One GL context, created on first use on the calling thread and kept for every later frame
// (all calls must come from that thread), and the last scene uploaded with its renderer, reused
// while the terrain, viewer block and size stay the same (and the perspective view's viewer
// block, found once for the terrain and size).
class FrameSession {
 public:
  FrameSession();
  ~FrameSession();
  FrameSession(const FrameSession&) = delete;
  FrameSession& operator=(const FrameSession&) = delete;
  struct Cache;
  struct Probe;

 private:
  friend Result<RgbaImage> render_frame(const Region&, const FrameParams&, FrameSession&,
                                        AtmosphereSnapshot*);
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Cache> cache_;
  std::unique_ptr<Probe> probe_;
};

// The checks of render_frame that need only the arguments (moment, models, --view, --fog, --sky,
// --albedo, --size, --block, --lod, --eye/--target/--fov): `render` runs them before loading
// anything, so that a bad option is a usage error (exit 2) and nothing is read or written.
Status check_frame_args(const FrameParams& params);

// The image `render` writes: the frame lit at the moment, or with `compare` the two frames side by
// side under their model names and a title. Errors: a bad parameter (kParse/kBadValue, naming
// the option), a terrain that cannot load, a GL failure (kGl). `used` (may be null) receives the
// snapshot the frame was lit with (its day group, t).
Result<RgbaImage> render_frame(const Region& region, const FrameParams& params,
                               FrameSession& session, AtmosphereSnapshot* used = nullptr);

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
