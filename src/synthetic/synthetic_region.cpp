// A synthetic Dereth-like region (see aclight/synthetic.hpp). The calendar names are Dereth's
// (GameTime::UnPack, docs/dat.md "Records"); the sky values are made up
// but plausible.
#include <cmath>
#include <string>

#include "aclight/synthetic.hpp"

namespace aclight {

namespace {

// xorshift32: small, deterministic, good enough for test data.
struct Rng {
  std::uint32_t s;
  explicit Rng(std::uint32_t seed) : s(seed ? seed : 0x9E3779B9u) {}
  std::uint32_t next() {
    s ^= s << 13;
    s ^= s >> 17;
    s ^= s << 5;
    return s;
  }
  // A float in [lo, hi) with only 1/1024 steps, so values are short in JSON.
  float uniform(float lo, float hi) {
    return lo + (hi - lo) * static_cast<float>(next() % 1024u) / 1024.0f;
  }
  std::uint32_t below(std::uint32_t n) { return next() % n; }
};

const char* const kHours[16] = {"Darktide", "Darktide-and-Half", "Foredawn", "Foredawn-and-Half",
                                "Dawnsong", "Dawnsong-and-Half", "Morntide", "Morntide-and-Half",
                                "Midsong",  "Midsong-and-Half",  "Warmtide", "Warmtide-and-Half",
                                "Evensong", "Evensong-and-Half", "Gloaming", "Gloaming-and-Half"};
const char* const kDays[6] = {"FirstDay", "StarDay", "EarthDay", "MoonsDay", "ElderDay", "Freeday"};
const char* const kMonths[12] = {"Morningthaw", "Solclaim",    "Seedsow",     "Leafdawning",
                                 "Verdantine",  "Thistledown", "HarvestGain", "Leafcull",
                                 "Frostfell",   "Snowreap",    "Coldeve",     "Wintersebb"};
const char* const kWeather[4] = {"Sunny", "Clear", "Cloudy", "Rainy"};

std::uint32_t argb(std::uint32_t a, std::uint32_t r, std::uint32_t g, std::uint32_t b) {
  return (a << 24) | (r << 16) | (g << 8) | b;
}

}  // namespace

std::array<float, 256> synthetic_height_table() {
  // Gentle at the bottom, steeper towards the top, ending at 800 (sky height - max obj height).
  std::array<float, 256> t{};
  for (int i = 0; i < 256; ++i) {
    double x = i / 255.0;
    t[i] = static_cast<float>(std::round((x * 400.0 + x * x * 400.0) * 4.0) / 4.0);
  }
  return t;
}

Region synthetic_region(int day_groups, std::uint32_t seed) {
  Rng rng(seed);
  Region r;
  r.id = kRegionRecordId;
  r.number = 1;
  r.version = 3;
  r.name = "Dereth";
  r.land_defs.land_height_table = synthetic_height_table();
  GameTime& g = r.game_time;
  g.zero_time_of_year = 3600.0;
  g.zero_year = 10;
  g.day_length = 7620.0f;
  g.days_per_year = 360;
  g.year_spec = "P.Y.";
  for (int k = 0; k < 16; ++k) {
    g.times_of_day.push_back(
        TimeOfDay{static_cast<float>(k) / 16.0f, (k <= 3 || k >= 14) ? 1u : 0u, kHours[k]});
  }
  for (const char* d : kDays) g.days_of_the_week.emplace_back(d);
  for (int m = 0; m < 12; ++m) g.seasons.push_back(Season{30 * m, kMonths[m]});
  r.parts_mask = kRegionPartSky | 0x200u;
  SkyDesc& sky = r.sky.emplace();
  sky.tick_size = 3.0;
  sky.light_tick_size = 20.0;
  for (int gi = 0; gi < day_groups; ++gi) {
    DayGroup& dg = sky.day_groups.emplace_back();
    dg.chance_of_occur = 5.0f;
    dg.name = kWeather[gi % 4];
    int nobj = 1 + static_cast<int>(rng.below(4));
    for (int o = 0; o < nobj; ++o) {
      SkyObject so;
      bool always = o == 0;  // the dome: begin == end means always visible
      so.begin_time = always ? 0.0f : rng.uniform(0.1f, 0.3f);
      so.end_time = always ? 0.0f : rng.uniform(0.7f, 0.95f);
      so.begin_angle = always ? 0.0f : rng.uniform(-30.0f, 0.0f);
      so.end_angle = always ? 0.0f : rng.uniform(180.0f, 210.0f);
      so.tex_velocity_x = o == 1 ? rng.uniform(-0.01f, 0.01f) : 0.0f;
      so.tex_velocity_y = 0.0f;
      so.default_gfx_object_id = 0x01000000u | (0x1000u + static_cast<std::uint32_t>(o) +
                                                static_cast<std::uint32_t>(gi) * 8u);
      so.default_pes_object_id = 0;
      so.properties = rng.below(8);
      dg.sky_objects.push_back(so);
    }
    int ntimes = 4 + static_cast<int>(rng.below(10));
    for (int t = 0; t < ntimes; ++t) {
      SkyTimeOfDay k;
      k.begin = static_cast<float>(t) / static_cast<float>(ntimes);
      float day = std::sin(3.14159265f * k.begin);  // 0 at midnight, 1 at noon
      k.dir_bright = 0.1f + 0.9f * day * rng.uniform(0.8f, 1.0f);
      k.dir_heading = rng.uniform(0.0f, 360.0f);
      k.dir_pitch = rng.uniform(-10.0f, 80.0f) * day;
      k.dir_color = argb(0xFF, 200 + rng.below(56), 180 + rng.below(76), 150 + rng.below(106));
      k.amb_bright = 0.2f + 0.4f * day;
      k.amb_color = argb(0xFF, 100 + rng.below(156), 100 + rng.below(156), 150 + rng.below(106));
      k.min_world_fog = rng.uniform(0.0f, 50.0f);
      k.max_world_fog = 300.0f + rng.uniform(0.0f, 1700.0f);
      k.world_fog_color = argb(0xFF, rng.below(80), rng.below(80), 40 + rng.below(80));
      k.world_fog = static_cast<std::int32_t>(rng.below(2));
      int nrep = static_cast<int>(rng.below(3));
      for (int q = 0; q < nrep; ++q) {
        SkyObjectReplace rep;
        rep.object_index = rng.below(static_cast<std::uint32_t>(nobj));
        rep.gfx_obj_id = rng.below(2) ? 0x01002000u + rng.below(16) : 0u;
        rep.rotate = rng.below(2) ? rng.uniform(0.0f, 360.0f) : 0.0f;
        rep.transparent = rng.below(2) ? rng.uniform(0.0f, 100.0f) : -1.0f;
        rep.luminosity = rng.below(2) ? rng.uniform(0.0f, 100.0f) : 0.0f;
        rep.max_bright = rng.below(2) ? rng.uniform(0.0f, 100.0f) : 0.0f;
        k.sky_obj_replace.push_back(rep);
      }
      dg.sky_times.push_back(std::move(k));
    }
  }
  // SoundDesc, SceneDesc and a TexMerge TerrainDesc shaped like Dereth's (CSoundDesc::UnPack,
  // CSceneType::unpack, docs/terrain-texture.md "Region parts"), with made-up ids.
  r.parts_mask |= kRegionPartSound | kRegionPartScene;
  SoundDesc& sound = r.sound.emplace();
  const std::uint32_t nstb = 1 + rng.below(3);
  for (std::uint32_t i = 0; i < nstb; ++i) {
    AmbientSTBDesc& d = sound.stb_desc.emplace_back();
    d.stb_id = 0x20000000u + rng.below(256);
    const std::uint32_t nsounds = rng.below(3);
    for (std::uint32_t k = 0; k < nsounds; ++k) {
      d.ambient_sounds.push_back(AmbientSoundDesc{
          rng.below(64), rng.uniform(0.0f, 1.0f), k == 0 ? 0.0f : rng.uniform(0.0f, 0.5f),
          rng.uniform(1.0f, 5.0f), rng.uniform(5.0f, 20.0f)});
    }
  }
  SceneDesc& scene = r.scene.emplace();
  const std::uint32_t nscene = 2 + rng.below(3);
  for (std::uint32_t i = 0; i < nscene; ++i) {
    SceneType& t = scene.scene_types.emplace_back();
    t.stb_index = rng.below(2) ? rng.below(nstb) : 0xFFFFFFFFu;
    const std::uint32_t n = 1 + rng.below(3);
    for (std::uint32_t k = 0; k < n; ++k) t.scenes.push_back(0x12000000u + rng.below(4096));
  }
  TerrainDesc& terrain = r.terrain.emplace();
  for (std::uint32_t type = 0; type < 32; ++type) {
    TerrainType& tt = terrain.terrain_types.emplace_back();
    tt.name = "Type" + std::to_string(type);
    tt.color = argb(0xFF, rng.below(256), rng.below(256), rng.below(256));
    const std::uint32_t n = rng.below(3);
    for (std::uint32_t k = 0; k < n; ++k) {
      tt.scene_types.push_back(rng.below(4) ? rng.below(nscene) : 0xFFFFFFFFu);
    }
  }
  TexMerge& m = terrain.land_surf.tex_merge;
  m.base_tex_size = 1024;
  for (std::uint32_t i = 0; i < 4; ++i) m.corner_terrain_maps.push_back({8, 0x05F00100u + i});
  m.side_terrain_maps.push_back({9, 0x05F00110u});
  m.road_maps = {{9, 0x05F00120u}, {10, 0x05F00121u}, {8, 0x05F00122u}};
  for (std::uint32_t type = 0; type <= kRoadTerrainType; ++type) {
    TMTerrainDesc& d = m.terrain_desc.emplace_back();
    d.terrain_type = type;
    d.tex.tex_gid = 0x05F00000u + type;
    d.tex.tex_tiling = 2;
    d.tex.max_vert_bright = rng.below(256);
    d.tex.min_vert_bright = rng.below(256);
    d.tex.detail_tex_tiling = 4;
    d.tex.detail_tex_gid = type < 2 ? 0x05F00200u + type : kInvalidDataId;
  }
  // RegionMisc (parts_mask 0x200, 6 x u32), left opaque: the end-of-retail values read by
  // CRegionDesc::UnPack (docs/dat.md "Records").
  for (std::uint32_t v : {1u, 0x0600127Du, 0x06000261u, 4u, 0x01000FDEu, 0x01001612u}) {
    for (int b = 0; b < 4; ++b) r.tail.push_back(static_cast<std::uint8_t>(v >> (8 * b)));
  }
  return r;
}

}  // namespace aclight
