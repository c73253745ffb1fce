// Setup record (CSetup::UnPack, CSetup::pack_size, AnimFrame::UnPack; docs/assets.md "Setup").
// Every field has a fixed width except the hooks of the placement frames; under the retail hook
// rule each hook and the record end are aligned to 4 with zero bytes.
#include <string>

#include "aclight/setup.hpp"
#include "assets/asset_bytes.hpp"

namespace aclight {

using detail::ByteReader;
using detail::ByteWriter;

namespace {

constexpr std::size_t kLocationSize = 8 + detail::kFrameSize;
constexpr std::size_t kLightSize = 48;

void read_locations(ByteReader& r, std::vector<LocationFrame>& out, const char* field) {
  out.resize(r.count(field, kLocationSize));
  for (LocationFrame& l : out) {
    l.key = r.i32(field);
    l.part_id = r.i32(field);
    l.frame = detail::read_frame(r, field);
  }
}

void read_hooks(ByteReader& r, std::vector<AnimHook>& out, AnimHookRule rule) {
  out.resize(r.count("anim_frame.hooks", 8));
  for (AnimHook& h : out) {
    const std::size_t at = r.offset();
    h.type = r.u32("hook.type");
    h.direction = r.u32("hook.direction");
    if (r.failed()) return;
    const int size = anim_hook_payload_size(h.type, r.rest(), rule);
    if (size < 0) {
      if (h.type > kMaxHookType) {
        r.fail(ErrorCode::kBadValue, "animation hook" + detail::at_offset(at) + " has type " +
                                         std::to_string(h.type) + ", which has no known size");
      } else {
        r.need(r.remaining() + 1, "hook.payload");  // too short to hold the packed DID
      }
      return;
    }
    if (!r.need(static_cast<std::size_t>(size), "hook.payload")) return;
    const auto bytes = r.rest().first(static_cast<std::size_t>(size));
    h.payload.assign(bytes.begin(), bytes.end());
    for (int i = 0; i < size; ++i) r.u8("hook.payload");
    if (rule == AnimHookRule::kRetail) detail::align4_zero(r, "hook");
  }
}

}  // namespace

Result<Setup> decode_setup(std::span<const std::uint8_t> record) {
  return decode_setup(record, SetupCodecOptions{});
}

Result<Setup> decode_setup(std::span<const std::uint8_t> record, const SetupCodecOptions& options) {
  ByteReader r(record, "setup");
  Setup s;
  s.id = r.u32("id");
  s.flags = r.u32("flags");
  const std::uint32_t np = r.count("parts", 4);
  s.parts.resize(np);
  for (std::uint32_t& p : s.parts) p = r.u32("parts");
  if ((s.flags & kSetupHasParent) && r.need(std::size_t{np} * 4, "parent_index")) {
    s.parent_index.resize(np);
    for (std::uint32_t& p : s.parent_index) p = r.u32("parent_index");
  }
  if ((s.flags & kSetupHasDefaultScale) && r.need(std::size_t{np} * 12, "default_scale")) {
    s.default_scale.resize(np);
    for (Vec3& v : s.default_scale) v = detail::read_vec3(r, "default_scale");
  }
  read_locations(r, s.holding_locations, "holding_locations");
  read_locations(r, s.connection_points, "connection_points");
  s.placement_frames.resize(
      detail::u32_count(r, "placement_frames", 8 + detail::kFrameSize * std::size_t{np}));
  for (PlacementFrame& pf : s.placement_frames) {
    pf.key = r.u32("placement_frame.key");
    if (!r.need(detail::kFrameSize * std::size_t{np}, "anim_frame.frames")) break;
    pf.frame.frames.resize(np);
    for (Frame& f : pf.frame.frames) f = detail::read_frame(r, "anim_frame.frames");
    read_hooks(r, pf.frame.hooks, options.hook_rule);
    if (r.failed()) break;
  }
  s.cylspheres.resize(r.count("cylspheres", 20));
  for (CylSphere& c : s.cylspheres) c = detail::read_cylsphere(r, "cylspheres");
  s.spheres.resize(r.count("spheres", 16));
  for (Sphere& sp : s.spheres) sp = detail::read_sphere(r, "spheres");
  s.height = r.f32("height");
  s.radius = r.f32("radius");
  s.step_up_height = r.f32("step_up_height");
  s.step_down_height = r.f32("step_down_height");
  s.sorting_sphere = detail::read_sphere(r, "sorting_sphere");
  s.selection_sphere = detail::read_sphere(r, "selection_sphere");
  s.lights.resize(r.count("lights", kLightSize));
  for (LightInfo& l : s.lights) {
    l.key = r.u32("light.key");
    l.offset = detail::read_frame(r, "light.offset");
    l.color = r.u32("light.color");
    l.intensity = r.f32("light.intensity");
    l.falloff = r.f32("light.falloff");
    l.cone_angle = r.f32("light.cone_angle");
  }
  s.default_animation = r.u32("default_animation");
  s.default_script = r.u32("default_script");
  s.default_motion_table = r.u32("default_motion_table");
  s.default_sound_table = r.u32("default_sound_table");
  s.default_script_table = r.u32("default_script_table");
  if (options.hook_rule == AnimHookRule::kRetail) detail::align4_zero(r, "end of record");
  ACLIGHT_TRY(detail::finish(r));
  return s;
}

std::vector<std::uint8_t> encode_setup(const Setup& s) {
  return encode_setup(s, {});
}

std::vector<std::uint8_t> encode_setup(const Setup& s, const SetupCodecOptions& options) {
  const std::size_t np = s.parts.size();
  const bool parents = (s.flags & kSetupHasParent) || !s.parent_index.empty();
  const bool scales = (s.flags & kSetupHasDefaultScale) || !s.default_scale.empty();
  ACLIGHT_CHECK(!parents || s.parent_index.size() == np, "parent_index needs one entry per part");
  ACLIGHT_CHECK(!scales || s.default_scale.size() == np, "default_scale needs one entry per part");
  std::uint32_t flags = s.flags;
  if (parents) flags |= kSetupHasParent;
  if (scales) flags |= kSetupHasDefaultScale;

  ByteWriter w;
  w.u32(s.id);
  w.u32(flags);
  w.u32(static_cast<std::uint32_t>(np));
  for (std::uint32_t p : s.parts) w.u32(p);
  if (parents)
    for (std::uint32_t p : s.parent_index) w.u32(p);
  if (scales)
    for (const Vec3& v : s.default_scale) detail::write_vec3(w, v);
  for (const auto* list : {&s.holding_locations, &s.connection_points}) {
    w.u32(static_cast<std::uint32_t>(list->size()));
    for (const LocationFrame& l : *list) {
      w.i32(l.key);
      w.i32(l.part_id);
      detail::write_frame(w, l.frame);
    }
  }
  w.u32(static_cast<std::uint32_t>(s.placement_frames.size()));
  for (const PlacementFrame& pf : s.placement_frames) {
    ACLIGHT_CHECK(pf.frame.frames.size() == np, "a placement frame needs one frame per part");
    w.u32(pf.key);
    for (const Frame& f : pf.frame.frames) detail::write_frame(w, f);
    w.u32(static_cast<std::uint32_t>(pf.frame.hooks.size()));
    for (const AnimHook& h : pf.frame.hooks) {
      const int size = anim_hook_payload_size(h.type, h.payload, options.hook_rule);
      ACLIGHT_CHECK(size >= 0 && static_cast<std::size_t>(size) == h.payload.size(),
                    "a hook payload must have its type's size");
      w.u32(h.type);
      w.u32(h.direction);
      w.raw(h.payload);
      if (options.hook_rule == AnimHookRule::kRetail) w.align4();
    }
  }
  w.u32(static_cast<std::uint32_t>(s.cylspheres.size()));
  for (const CylSphere& c : s.cylspheres) detail::write_cylsphere(w, c);
  w.u32(static_cast<std::uint32_t>(s.spheres.size()));
  for (const Sphere& sp : s.spheres) detail::write_sphere(w, sp);
  w.f32(s.height);
  w.f32(s.radius);
  w.f32(s.step_up_height);
  w.f32(s.step_down_height);
  detail::write_sphere(w, s.sorting_sphere);
  detail::write_sphere(w, s.selection_sphere);
  w.u32(static_cast<std::uint32_t>(s.lights.size()));
  for (const LightInfo& l : s.lights) {
    w.u32(l.key);
    detail::write_frame(w, l.offset);
    w.u32(l.color);
    w.f32(l.intensity);
    w.f32(l.falloff);
    w.f32(l.cone_angle);
  }
  w.u32(s.default_animation);
  w.u32(s.default_script);
  w.u32(s.default_motion_table);
  w.u32(s.default_sound_table);
  w.u32(s.default_script_table);
  if (options.hook_rule == AnimHookRule::kRetail) w.align4();
  return std::move(w.bytes());
}

}  // namespace aclight
