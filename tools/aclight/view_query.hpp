// `aclight view`'s query strings (docs/view.md): the parameters of /frame, /sky and /curves, read
// into the same structures the `render`, `sky` and `curves` options fill.
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <map>
#include <string>

#include "aclight/result.hpp"
#include "aclight/sky.hpp"
#include "render_frame.hpp"

namespace aclight::cli {

using Query = std::multimap<std::string, std::string>;

// The most pixels one /frame may ask for (a 3840 × 2160 frame; twice that wide with compare).
inline constexpr long long kMaxViewPixels = 3840LL * 2160LL;

// The files `aclight view` was started with: the only files a query can reach.
struct ViewSources {
  std::string region;  // REGION as typed (a portal dat there also gives terrain textures)
  std::string portal;  // --portal: sky objects, static objects, terrain textures
  std::string cell;    // --cell: the landblocks of terrain=cell
};

// /frame: t or time (exactly one), group, model, compare, terrain (builtin, flat, or cell: the
// --cell dat the server was started with), block, blocks, lod, albedo, view, eye, target, fov,
// size (WxH), fog, sky, objects (on|off). The frame reads --portal as `render --portal` does. An
// unknown or repeated name, a missing moment or a bad value is an error naming the parameter.
Result<FrameParams> frame_params(const Query& query, const ViewSources& sources);
// /sky: t or time (exactly one) and group.
Result<Moment> sky_moment(const Query& query);
// /curves: group, time and width (default 1400); the moment's group and server_seconds only.
struct CurvesQuery {
  Moment base;
  int width = 1400;
};
Result<CurvesQuery> curves_query(const Query& query);

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
