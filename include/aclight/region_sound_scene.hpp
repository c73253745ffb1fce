// The Region's SoundDesc (parts_mask 0x01) and SceneDesc (parts_mask 0x02), CSoundDesc::UnPack,
// CSceneType::unpack (docs/terrain-texture.md "Region parts"): plain u32/f32 records, decoded so
// that the TerrainDesc after them can be reached (CRegionDesc::UnPack reads them in this order;
// docs/terrain-texture.md "Region parts").
#pragma once

#include <cstdint>
#include <vector>

namespace aclight {

inline constexpr std::uint32_t kRegionPartSound = 0x01u;  // parts_mask bit gating SoundDesc
inline constexpr std::uint32_t kRegionPartScene = 0x02u;  // parts_mask bit gating SceneDesc

// AmbientSoundDesc (20 bytes). Retail derives is_continuous = (base_chance == 0) on unpack.
struct AmbientSoundDesc {
  std::uint32_t stype = 0;
  float volume = 0.0f;
  float base_chance = 0.0f;
  float min_rate = 0.0f;
  float max_rate = 0.0f;
  friend bool operator==(const AmbientSoundDesc&, const AmbientSoundDesc&) = default;
};

struct AmbientSTBDesc {
  std::uint32_t stb_id = 0;  // SoundTable DID (0x20xxxxxx)
  std::vector<AmbientSoundDesc> ambient_sounds;
  friend bool operator==(const AmbientSTBDesc&, const AmbientSTBDesc&) = default;
};

// CSoundDesc: the list position is the "STB index" a SceneType names.
struct SoundDesc {
  std::vector<AmbientSTBDesc> stb_desc;
  friend bool operator==(const SoundDesc&, const SoundDesc&) = default;
};

struct SceneType {
  std::uint32_t stb_index = 0xFFFFFFFFu;  // into SoundDesc::stb_desc; 0xFFFFFFFF = none
  std::vector<std::uint32_t> scenes;      // Scene DIDs (0x12xxxxxx)
  friend bool operator==(const SceneType&, const SceneType&) = default;
};

// The list position is the index a TerrainType's scene_types entry names.
struct SceneDesc {
  std::vector<SceneType> scene_types;
  friend bool operator==(const SceneDesc&, const SceneDesc&) = default;
};

}  // namespace aclight
