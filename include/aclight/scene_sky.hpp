// The CPU side of retail's sky pass (GameSky, docs/gpu.md "Sky pass"): which sky objects exist,
// where they stand and how they are turned, their sticky luminosity, brightness and translucency,
// their texture scroll, and the device state and object list of the before and after passes.
// The meshes themselves come from the portal assets (GfxObj, Surface) and are drawn by the
// renderer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aclight/asset_geometry.hpp"
#include "aclight/export.hpp"
#include "aclight/sky.hpp"
#include "aclight/types.hpp"

namespace aclight {

// Sky object properties bits (GameSky; docs/gpu.md "Sky pass").
inline constexpr std::uint32_t kSkyAfterPass = 0x1;  // after_sky_cell, drawn after the terrain
inline constexpr std::uint32_t kSkyOverrideHide =
    0x2;                                           // hidden under an environs override with fog
inline constexpr std::uint32_t kSkyWeather = 0x4;  // weather: at the viewer, needs weather on
inline constexpr std::uint32_t kSkyWeatherKeepZ = 0x8;  // weather keeps the viewer's z (not −120)
inline constexpr float kSkyWeatherZ = -120.0f;          // GameSky::UpdatePosition
inline constexpr float kSkyFarScale = 4.0f;             // GameSky::Draw: zfar × 4

// GameSky::CalcFrame: R_y(−rotation°)·R_z(−heading°), built as retail builds it (set_heading
// through set_vector_heading, then grotate about world +Y, both renormalised in double).
ACLIGHT_API Quaternion sky_orientation(float heading_degrees, float rotation_degrees);

// One live sky object (a CPhysicsObj of GameSky), after UseTime and UpdatePosition.
struct ACLIGHT_API SkyObjectInstance {
  std::size_t index = 0;  // into the day group's sky objects (and the SkyObjectState list)
  std::uint32_t gfx_id = 0;
  std::uint32_t properties = 0;
  // Origin in the coordinates of the viewer's landblock (non-weather: its SW corner at z = 0);
  // orientation sky_orientation(heading, rotation).
  Frame frame;
  std::uint32_t cell_id = 0;  // the viewer's cell (set_cell_id)
  // Sticky values (SetLuminosity, SetDiffusion, SetTranslucency): unset until a frame specifies
  // them, never reset by a later "−1"; only recreating the object clears them.
  std::optional<float> luminosity;    // emissive = lum/100
  std::optional<float> diffuse;       // material diffuse = max_bright/100
  std::optional<float> translucency;  // transparent/100; 1 hides the object
  Vec3 tex_velocity;                  // SetTextureVelocity (UV units per second)
  double created_at = 0.0;            // seconds (the `now` of the use_time that made it)

  // The texture offset at `now`: tex_velocity·(now − created_at), each component wrapped into
  // [0, 1) (a repeat-wrapped texture shows the same; the wrap keeps large times exact enough).
  Uv uv_offset(double now) const;
  bool hidden() const { return translucency && *translucency >= 1.0f; }
};

// The device state GameSky::Draw sets for both passes.
struct SkyPassState {
  bool depth_test_always = true;  // D3DCMP_ALWAYS
  bool depth_write = false;
  float far_scale = kSkyFarScale;
  bool fog_enable = false;  // = m_override_enabled (through SetFFFogEnable's gates)
};

// What the environment tells the sky pass.
struct SkyPassContext {
  bool outdoors = true;              // viewer cell & 0xFFFF < 0x100
  bool weather_enabled = true;       // LScape::weather_enabled
  bool override_enabled = false;     // an environs override is active
  bool fog_user_disabled = false;    // the player's "Disable distance fog"
  bool fog_system_disabled = false;  // SmartBox::DisableFogging
};

struct SkyPass {
  bool drawn = false;  // the after pass runs only outdoors with weather on
  SkyPassState state;
  std::vector<const SkyObjectInstance*> objects;  // in index order
};

// GameSky's object list, kept across frames as retail keeps its CPhysicsObjs.
class ACLIGHT_API GameSkyObjects {
 public:
  // GameSky::UseTime after GetSky: CreateDeletePhysicsObjects (keep an object while its gfx id
  // and properties are unchanged and, for weather objects, weather was not toggled), then each
  // live object's frame and sticky values. `now` is Timer::cur_time in seconds.
  void use_time(std::span<const SkyObjectState> positions, bool weather_enabled, double now);
  // GameSky::UpdatePosition: weather objects to the viewer's x, y and z (z = −120 unless bit
  // 0x8), the others keep their origin; every object takes the viewer's cell id. `viewer` is in
  // the viewer landblock's coordinates.
  void update_position(Vec3 viewer, std::uint32_t viewer_cell_id);
  // GameSky::Draw(after): the device state and the objects the pass draws.
  SkyPass pass(bool after, const SkyPassContext& context) const;

  // One slot per sky object of the day group; empty where no object exists.
  const std::vector<std::optional<SkyObjectInstance>>& objects() const { return objects_; }

 private:
  std::vector<std::optional<SkyObjectInstance>> objects_;
  std::vector<std::uint32_t> property_array_;
  std::optional<bool> weather_enabled_;  // s_weatherEnabled of the previous call
};

}  // namespace aclight
