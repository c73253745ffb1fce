// Which lights a draw gets: the static and dynamic light lists kept sorted by distance to the
// current cell (Render::insert_light, caps 40 / 7), the eight hardware slots with retail's cache
// rule (Render::reset_active_lights_state, add_active_light, enable_active_lights), the per-draw
// selections (useSunlightSet, minimize_object_lighting, minimize_envcell_lighting) and the
// device that remembers what SetLight last sent to each slot. docs/interior.md "Slots".
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "aclight/d3d_lighting.hpp"
#include "aclight/export.hpp"
#include "aclight/static_light.hpp"

namespace aclight {

// ---- Light lists ----

inline constexpr std::size_t kDefaultMaxStaticLights = 40;  // degrade range 20–60
inline constexpr std::size_t kDefaultMaxDynamicLights = 7;  // degrade range 5–10
inline constexpr std::size_t kMinStaticLights = 20, kMaxStaticLights = 60;
inline constexpr std::size_t kMinDynamicLights = 5, kMaxDynamicLights = 10;

struct ListedLight {
  std::uint32_t id = 0;  // the caller's stable index of the light (its slot identity)
  StaticLight light;     // in the cell's (or world) frame, the frame the objects are in
  float distance_sq = 0.0f;
};

// Render::insert_light: a list kept sorted by squared distance to the current cell's origin,
// nearest first, holding at most `capacity` lights. Directional lights have distance 0.
// A light at the same distance as lights already listed goes after them [inferred]; when the
// list is full the farthest is dropped, and a new light no nearer than every listed one is not
// taken.
class ACLIGHT_API LightList {
 public:
  explicit LightList(std::size_t capacity);
  // The retail lists with their default caps.
  static LightList statics() { return LightList(kDefaultMaxStaticLights); }
  static LightList dynamics() { return LightList(kDefaultMaxDynamicLights); }

  std::size_t capacity() const { return capacity_; }
  // Returns whether the light is in the list afterwards.
  bool insert(std::uint32_t id, const StaticLight& light, Vec3 cell_origin);
  void clear() { lights_.clear(); }
  const std::vector<ListedLight>& lights() const { return lights_; }

 private:
  std::size_t capacity_;
  std::vector<ListedLight> lights_;
};

// float((dz·dz + dy·dy) + dx·dx) in double for d = position − cell_origin; 0 for directional
// lights [inferred order].
ACLIGHT_API float light_distance_sq(const StaticLight& light, Vec3 cell_origin);

// ---- Hardware slots ----

enum class LightClass : std::uint8_t { kSun = 0, kStatic = 1, kDynamic = 2 };

struct SlotLight {
  LightClass light_class = LightClass::kSun;
  std::uint32_t id = 0;
  friend bool operator==(const SlotLight&, const SlotLight&) = default;
};

struct SlotEntry {
  SlotLight light;
  bool cached = false;  // back in the slot it held in the previous light state
  friend bool operator==(const SlotEntry&, const SlotEntry&) = default;
};

// What enable_active_lights does for one slot.
enum class SlotAction : std::uint8_t {
  kDisable,       // empty: LightEnable(false)
  kEnableCached,  // cached (and light caching on): LightEnable(true) without SetLight
  kSetAndEnable,  // SetLight(slot, the light's D3DLIGHT9), then LightEnable(true)
};
using SlotActions = std::array<SlotAction, kHardwareLightSlots>;

class ACLIGHT_API HardwareLightSlots {
 public:
  // lightCacheing (1 in retail): off, every occupied slot is sent with SetLight.
  bool light_caching = true;

  // reset_active_lights_state: the current slots become the previous ones; the current are
  // cleared.
  void reset();
  // add_active_light: back into the slot the light held in the previous state, marked cached
  // (an occupant of that slot moves to the first free slot), else the first free slot. With
  // every slot taken the light is silently dropped: returns the slot, or nullopt when dropped.
  std::optional<int> add(SlotLight light);
  // enable_active_lights.
  SlotActions enable() const;

  const std::array<std::optional<SlotEntry>, kHardwareLightSlots>& current() const {
    return current_;
  }
  const std::array<std::optional<SlotEntry>, kHardwareLightSlots>& previous() const {
    return previous_;
  }
  int occupied() const;

 private:
  std::array<std::optional<SlotEntry>, kHardwareLightSlots> current_{};
  std::array<std::optional<SlotEntry>, kHardwareLightSlots> previous_{};
};

// ---- Per-draw selection ----

// useSunlightSet(1) (outdoors, SmartBox::RenderNormalMode): reset, add the sun, enable.
ACLIGHT_API SlotActions use_sunlight_set(HardwareLightSlots& slots);

// Whether a light can reach an object of bounding sphere (center, radius): point lights only
// when |P − center| ≤ falloff + radius (squared, in double) [inferred: the comparison did not
// survive the decompile]; directional and spot lights always.
ACLIGHT_API bool light_reaches(const StaticLight& light, Vec3 center, float radius);

// minimize_object_lighting (indoors): reset, then every dynamic light that reaches the object,
// then the static lights that reach it, in list order, while fewer than 8 slots are taken; then
// enable.
ACLIGHT_API SlotActions minimize_object_lighting(HardwareLightSlots& slots,
                                                 const LightList& dynamic_lights,
                                                 const LightList& static_lights, Vec3 center,
                                                 float radius);
// minimize_envcell_lighting: reset, every dynamic light (still at most 8 slots), enable. The
// cell's static lights are in its baked vertex colours instead.
ACLIGHT_API SlotActions minimize_envcell_lighting(HardwareLightSlots& slots,
                                                  const LightList& dynamic_lights);

// ---- The device ----

// What the D3D device holds: the D3DLIGHT9 last sent to each slot and whether the slot is on.
// apply() carries out enable_active_lights: kSetAndEnable stores the light built now, kEnable-
// Cached keeps what the slot already holds (possibly stale: the retail quirk), kDisable turns
// the slot off.
class ACLIGHT_API HardwareLightDevice {
 public:
  using LightFor = std::function<HardwareLight(const SlotLight&)>;
  void apply(const HardwareLightSlots& slots, const SlotActions& actions,
             const LightFor& light_for);
  // The lights on, for D3DLightingState::lights.
  std::array<std::optional<HardwareLight>, kHardwareLightSlots> enabled_lights() const;
  D3DLightingState state(Color8 ambient) const;

 private:
  std::array<std::optional<HardwareLight>, kHardwareLightSlots> stored_{};
  std::array<bool, kHardwareLightSlots> enabled_{};
};

}  // namespace aclight
