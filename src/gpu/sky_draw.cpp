// sky_draws: GameSky's live objects of both passes as ObjectDraws (GameSky::Draw's object loop,
// CPhysicsObj's parts through makeObject's Setup). docs/gpu.md "Sky pass".
#include "aclight/gl_objects.hpp"

namespace aclight {

namespace {

Status add_pass(const SkyPass& pass, const AssetCache& assets, float dx, float dy, double now,
                std::vector<ObjectDraw>& out) {
  for (const SkyObjectInstance* o : pass.objects) {
    if (o->hidden()) continue;  // CPhysicsPart::SetTranslucency(1.0) hides the parts
    Frame f = o->frame;
    f.origin.x += dx;
    f.origin.y += dy;
    ACLIGHT_TRY_ASSIGN(const std::vector<ScenePart> parts, object_parts(assets, o->gfx_id, f));
    for (const ScenePart& p : parts) {
      ObjectDraw d;
      d.gfx_id = p.gfx_id;
      d.frame = p.frame;
      d.scale = p.scale;
      d.luminosity = o->luminosity;
      d.diffuse = o->diffuse;
      d.translucency = o->translucency;
      d.uv_offset = o->uv_offset(now);
      out.push_back(d);
    }
  }
  return {};
}

}  // namespace

Result<SkyDraws> sky_draws(const GameSkyObjects& sky, const AssetCache& assets,
                           const SkyPassContext& context, int viewer_block_x, int viewer_block_y,
                           float scene_origin_x, float scene_origin_y, double now) {
  SkyDraws out;
  out.before = sky.pass(false, context);
  out.after = sky.pass(true, context);
  // Sky frames are in the viewer landblock's coordinates (its SW corner at z = 0).
  const float dx = static_cast<float>(viewer_block_x) * 192.0f - scene_origin_x;
  const float dy = static_cast<float>(viewer_block_y) * 192.0f - scene_origin_y;
  ACLIGHT_TRY(add_pass(out.before, assets, dx, dy, now, out.before_draws));
  if (out.after.drawn) ACLIGHT_TRY(add_pass(out.after, assets, dx, dy, now, out.after_draws));
  return out;
}

}  // namespace aclight
