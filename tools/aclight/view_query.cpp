// Query strings of `aclight view` (see view_query.hpp).
#ifdef ACLIGHT_HAVE_GL

#include "view_query.hpp"

#include <initializer_list>
#include <set>

namespace aclight::cli {
inline namespace ACLIGHT_FILE_LOCAL {

Error bad(const std::string& message) {
  return Error{ErrorCode::kBadValue, message};
}

// Every name known and given at most once.
Status check_names(const Query& query, std::initializer_list<const char*> known) {
  const std::set<std::string> names(known.begin(), known.end());
  for (auto it = query.begin(); it != query.end(); it = query.upper_bound(it->first)) {
    if (!names.contains(it->first)) return bad("unknown parameter \"" + it->first + "\"");
    if (query.count(it->first) > 1) return bad("parameter \"" + it->first + "\" given twice");
  }
  return {};
}

void take(const Query& query, const char* name, std::string& out) {
  if (auto it = query.find(name); it != query.end()) out = it->second;
}

Result<MomentArgs> moment_args(const Query& query) {
  MomentArgs m;
  take(query, "t", m.t);
  take(query, "time", m.time);
  take(query, "group", m.group);
  const bool t = query.contains("t"), time = query.contains("time");
  if (t == time) return bad("give exactly one of t (day fraction) and time (server seconds)");
  if (t && m.t.empty()) return bad("t: empty");
  if (time && m.time.empty()) return bad("time: empty");
  if (query.contains("group") && m.group.empty()) return bad("group: empty");
  return m;
}

}  // namespace ACLIGHT_FILE_LOCAL

Result<FrameParams> frame_params(const Query& query, const ViewSources& sources) {
  ACLIGHT_TRY(check_names(
      query, {"t", "time", "group", "model", "compare", "terrain", "block", "blocks", "lod",
              "albedo", "view", "eye", "target", "fov", "size", "fog", "sky", "objects"}));
  const std::string& cell_dat = sources.cell;
  FrameParams p;
  p.region_arg = sources.region;
  p.scene.portal = sources.portal;
  ACLIGHT_TRY_ASSIGN(p.moment, moment_args(query));
  take(query, "model", p.model);
  take(query, "compare", p.compare);
  take(query, "terrain", p.terrain.terrain);
  if (p.terrain.terrain == "cell") {
    if (cell_dat.empty()) return bad("terrain=cell: the server was started without --cell C.dat");
    p.terrain.terrain = cell_dat;
  } else if (p.terrain.terrain != "builtin" && p.terrain.terrain != "flat") {
    return bad("terrain: builtin, flat or cell, got \"" + p.terrain.terrain + "\"");
  }
  take(query, "block", p.terrain.block);
  if (auto it = query.find("blocks"); it != query.end()) {
    const std::optional<double> v = parse_double(it->second);
    if (!v || *v != static_cast<int>(*v) || *v < 1 || *v > 255)
      return bad("blocks: a whole number of landblocks 1..255, got \"" + it->second + "\"");
    p.terrain.blocks = static_cast<int>(*v);
  }
  take(query, "lod", p.terrain.lod);
  take(query, "albedo", p.albedo.albedo);
  take(query, "view", p.view);
  take(query, "eye", p.camera.eye);
  take(query, "target", p.camera.target);
  if (auto it = query.find("fov"); it != query.end()) {
    const std::optional<double> v = parse_double(it->second);
    if (!v) return bad("fov: '" + it->second + "' is not a finite number");
    p.camera.fov = *v;
  }
  take(query, "size", p.size);
  if (!p.size.empty()) {
    ACLIGHT_TRY_ASSIGN(auto wh, parse_size(p.size));
    if (static_cast<long long>(wh.first) * wh.second > kMaxViewPixels)
      return bad("size: at most 3840 x 2160 pixels a frame, got \"" + p.size + "\"");
  }
  take(query, "fog", p.fog);
  take(query, "sky", p.scene.sky);
  if (auto it = query.find("objects"); it != query.end()) {
    if (it->second != "on" && it->second != "off")
      return bad("objects: on or off, got \"" + it->second + "\"");
    if (it->second == "on" && sources.portal.empty())
      return bad("objects=on: the server was started without --portal P.dat");
    p.scene.objects = it->second == "on";
  }
  return p;
}

Result<Moment> sky_moment(const Query& query) {
  ACLIGHT_TRY(check_names(query, {"t", "time", "group"}));
  ACLIGHT_TRY_ASSIGN(MomentArgs m, moment_args(query));
  return to_moment(m);
}

Result<CurvesQuery> curves_query(const Query& query) {
  ACLIGHT_TRY(check_names(query, {"group", "time", "width"}));
  CurvesQuery c;
  MomentArgs m;
  m.t = "0";
  take(query, "group", m.group);
  ACLIGHT_TRY_ASSIGN(Moment moment, to_moment(m));
  c.base.group = moment.group;
  if (auto it = query.find("time"); it != query.end()) {
    const std::optional<double> s = parse_double(it->second);
    if (!s) return bad("time: '" + it->second + "' is not a finite number");
    c.base.server_seconds = *s;
  }
  if (auto it = query.find("width"); it != query.end()) {
    const std::optional<double> w = parse_double(it->second);
    if (!w || *w != static_cast<int>(*w) || *w < 600 || *w > 8000)
      return bad("width: whole pixels in [600, 8000], got \"" + it->second + "\"");
    c.width = static_cast<int>(*w);
  }
  return c;
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
