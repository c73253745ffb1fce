// `aclight synth assets` (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"): the
// region with the synthetic sky, the builtin landscape with a tree and a house on one block, and
// the two dats written from the asset groups.
#include "aclight/synthetic_assets.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <system_error>

#include "aclight/builtin_terrain.hpp"
#include "aclight/file_io.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/record_id.hpp"
#include "aclight/synthetic_terrain_textures.hpp"
#include "synthetic/asset_builder.hpp"

namespace aclight {

namespace {

// A quaternion turning by `deg` about +z.
Quaternion about_z(float deg) {
  const double h = deg * std::numbers::pi / 360.0;
  return Quaternion{static_cast<float>(std::cos(h)), 0.0f, 0.0f, static_cast<float>(std::sin(h))};
}

}  // namespace

Region synthetic_sky_region(const Region& base) {
  Region r = base;
  if (r.sky) {
    for (DayGroup& g : r.sky->day_groups) {
      for (std::size_t i = 0; i < g.sky_objects.size(); ++i) {
        g.sky_objects[i].default_gfx_object_id = kSynthSkyObjects[i % kSynthSkyObjects.size()];
      }
    }
  }
  return r;
}

DatWriterOptions synthetic_portal_dat_options() {
  DatWriterOptions o;
  o.block_size = 1024;
  o.data_set = 1;  // portal (docs/dat.md "Header checks")
  o.engine_version = 22;
  return o;
}

DatWriterOptions synthetic_cell_dat_options() {
  DatWriterOptions o;
  o.block_size = 256;
  o.data_set = 2;  // cell
  o.data_subset = 1;
  o.engine_version = 22;
  return o;
}

void add_synthetic_terrain_textures(DatWriter& portal, const Region& region,
                                    const SyntheticAssetsOptions& options) {
  if (!region.terrain) return;
  for (DatWriteRecord& r : synthetic_terrain_texture_records(region.terrain->land_surf.tex_merge,
                                                             region.terrain->terrain_types)) {
    synthetic::add_record(portal, r.id, std::move(r.bytes), options);
  }
}

Status add_synthetic_landscape(DatWriter& cell, const Region& region,
                               const SyntheticAssetsOptions& options) {
  const std::array<float, 256> table = terrain_height_table(region);
  ACLIGHT_TRY_ASSIGN(auto blocks, builtin_terrain(builtin_terrain_area(), table));
  const std::uint32_t outdoor_id = (kSynthOutdoorBlock << 16) | 0xFFFFu;
  const Landblock* outdoor = nullptr;
  for (Landblock& b : blocks) {
    if (b.id == outdoor_id) {
      b.has_objects = 1;
      outdoor = &b;
    }
  }
  if (!outdoor) {
    return Error{ErrorCode::kBadValue, "synthetic assets: landblock " +
                                           format_record_id(outdoor_id) +
                                           " is outside the builtin terrain area"};
  }
  // Objects stand on landblock vertices (24 m apart), at the vertex height.
  auto on_ground = [&](std::uint32_t id, int vx, int vy, float heading) {
    StaticObject o;
    o.id = id;
    o.frame.origin = Vec3{24.0f * vx, 24.0f * vy, table[outdoor->height[Landblock::index(vx, vy)]]};
    o.frame.orientation = about_z(heading);
    return o;
  };
  LandBlockInfo info;
  info.id = kSynthOutdoorLandBlockInfo;
  info.objects = {on_ground(kSynthTreeSetup, 2, 6, 0.0f), on_ground(kSynthTreeSetup, 5, 2, 40.0f),
                  on_ground(kSynthTreeSetup, 6, 6, 200.0f)};
  BuildInfo house;
  const StaticObject placed = on_ground(kSynthHouseSetup, 3, 3, 30.0f);
  house.model_id = placed.id;
  house.frame = placed.frame;
  info.buildings = {house};
  for (const Landblock& b : blocks) synthetic::add_record(cell, b.id, encode_landblock(b), options);
  synthetic::add_record(cell, info.id, encode_landblock_info(info), options);
  return {};
}

Result<SyntheticAssetDats> build_synthetic_assets(const Region& region,
                                                  const SyntheticAssetsOptions& options) {
  DatWriter portal(synthetic_portal_dat_options());
  DatWriter cell(synthetic_cell_dat_options());
  add_synthetic_textures(portal, options);
  add_synthetic_terrain_textures(portal, region, options);
  add_synthetic_sky(portal, options);
  add_synthetic_objects(portal, options);
  add_synthetic_dungeon(portal, cell, options);
  const Region sky_region = synthetic_sky_region(region);
  synthetic::add_record(portal, sky_region.id, encode_region(sky_region), options);
  ACLIGHT_TRY(add_synthetic_landscape(cell, region, options));
  SyntheticAssetDats dats;
  ACLIGHT_TRY_ASSIGN(dats.portal, portal.build());
  ACLIGHT_TRY_ASSIGN(dats.cell, cell.build());
  return dats;
}

Status write_synthetic_assets(const std::string& dir, const Region& region,
                              const SyntheticAssetsOptions& options) {
  ACLIGHT_TRY_ASSIGN(SyntheticAssetDats dats, build_synthetic_assets(region, options));
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error{ErrorCode::kIo, dir + ": cannot create the directory: " + ec.message()};
  const std::filesystem::path base(dir);
  ACLIGHT_TRY(write_file_atomic((base / "client_portal.dat").string(), dats.portal));
  ACLIGHT_TRY(write_file_atomic((base / "client_cell_1.dat").string(), dats.cell));
  return {};
}

}  // namespace aclight
