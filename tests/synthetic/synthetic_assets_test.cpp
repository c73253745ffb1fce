// `synth assets` (aclight/synthetic_assets.hpp, docs/assets.md "Synthetic assets"): the two dats
// are the same bytes on every run, every record decodes and re-encodes byte for byte, and the
// content is what the generator documents — counts and ids, geometry facing the right way,
// portals that meet, and texels worked out by hand from the formulas in docs/assets.md.
#include "aclight/synthetic_assets.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>

#include "aclight/asset_type.hpp"
#include "aclight/builtin_terrain.hpp"
#include "aclight/env_cell.hpp"
#include "aclight/environment.hpp"
#include "aclight/gfxobj.hpp"
#include "aclight/landblock.hpp"
#include "aclight/landblock_info.hpp"
#include "aclight/landtex.hpp"
#include "aclight/landtex_merge.hpp"
#include "aclight/load_region.hpp"
#include "aclight/setup.hpp"
#include "aclight/surface.hpp"
#include "support/temp_dir.hpp"

namespace aclight {
namespace ACLIGHT_TEST_LOCAL {

// FNV-1a, 64 bits.
std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const std::uint8_t b : bytes) h = (h ^ b) * 0x100000001B3ull;
  return h;
}

class SyntheticAssets : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // Written once for the suite (TempDir needs a running test, so the path is made here, one
    // per process: ctest runs each case in its own process, in parallel).
    dir_ = new std::filesystem::path(std::filesystem::path(ACLIGHT_BINARY_DIR) / "test-tmp" /
                                     ("SyntheticAssets.suite." + std::to_string(::getpid())));
    std::filesystem::remove_all(*dir_);
    ASSERT_TRUE(write_synthetic_assets(dir_->string(), builtin_region()).ok());
    auto p = DatFile::open((*dir_ / "client_portal.dat").string());
    auto c = DatFile::open((*dir_ / "client_cell_1.dat").string());
    ASSERT_TRUE(p.ok() && c.ok());
    portal_ = new DatFile(*p);
    cell_ = new DatFile(*c);
  }
  static void TearDownTestSuite() {
    delete portal_;
    delete cell_;
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }

  static std::vector<std::uint8_t> read(const DatFile& dat, std::uint32_t id) {
    auto b = dat.read(id);
    EXPECT_TRUE(b.ok()) << format_record_id(id);
    return b.ok() ? *b : std::vector<std::uint8_t>{};
  }
  static GfxObj gfxobj(std::uint32_t id) { return *decode_gfxobj(read(*portal_, id)); }
  static aclight::Setup setup(std::uint32_t id) { return *decode_setup(read(*portal_, id)); }
  static EnvCell env_cell(std::uint32_t id) { return *decode_env_cell(read(*cell_, id)); }

  // A Surface as retail loads it, with the dat as the record source.
  static LoadedSurface loaded(std::uint32_t surface_id) {
    auto s = decode_surface(read(*portal_, surface_id), surface_id);
    EXPECT_TRUE(s.ok());
    LoadedSurface l = load_surface(*s, [](std::uint32_t id) { return portal_->read(id); });
    EXPECT_FALSE(l.texture_error.has_value()) << l.texture_error->message;
    return l;
  }
  static std::array<int, 4> texel(const RgbaImage& img, int x, int y) {
    const std::size_t i = 4 * (static_cast<std::size_t>(y) * img.width + x);
    return {img.rgba[i], img.rgba[i + 1], img.rgba[i + 2], img.rgba[i + 3]};
  }
  static std::array<int, 4> texel(std::uint32_t tex, int x, int y) {
    return texel(loaded(synth_surface(tex)).image, x, y);
  }

  static std::filesystem::path* dir_;
  static DatFile* portal_;
  static DatFile* cell_;
};
std::filesystem::path* SyntheticAssets::dir_ = nullptr;
DatFile* SyntheticAssets::portal_ = nullptr;
DatFile* SyntheticAssets::cell_ = nullptr;

using Px = std::array<int, 4>;

TEST_F(SyntheticAssets, SameBytesOnEveryRun) {
  test::TempDir other;
  ASSERT_TRUE(write_synthetic_assets(other.path().string(), builtin_region()).ok());
  for (const char* name : {"client_portal.dat", "client_cell_1.dat"}) {
    const auto a = test::read_bytes((*dir_ / name).string());
    const auto b = test::read_bytes(other.file(name));
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(fnv1a(a), fnv1a(b)) << name;
    EXPECT_EQ(a, b) << name;
  }
}

TEST_F(SyntheticAssets, DatHeadersAreEndOfRetailPortalAndCell) {
  EXPECT_EQ(portal_->header().data_set, 1u);
  EXPECT_EQ(portal_->header().block_size, 1024);
  EXPECT_EQ(cell_->header().data_set, 2u);
  EXPECT_EQ(cell_->header().block_size, 256);
}

TEST_F(SyntheticAssets, EveryTypeIsPresentWithTheDocumentedCounts) {
  std::map<AssetType, int> count;
  for (const DatFile* dat : {portal_, cell_}) {
    const DatKind kind = dat_kind_of_data_set(dat->header().data_set);
    const auto entries = *dat->entries();
    for (const DatEntry& e : entries) ++count[asset_type_of(e.id, kind)];
  }
  // 17 textures × (RenderSurface, SurfaceTexture, Surface) + 2 solid Surfaces; 7 sky meshes +
  // trunk, low trunk, crown, house, torch; stars, tree, house and torch Setups. The builtin
  // region's TexMerge adds 41 terrain images × (RenderSurface, SurfaceTexture), no Surface: 33
  // TMTerrainDescs (types 0..32, each its own tex_gid), 4 corner maps, 1 side map, 3 road maps.
  EXPECT_EQ(count[AssetType::kPalette], 1);
  EXPECT_EQ(count[AssetType::kRenderSurface], 17 + 41);
  EXPECT_EQ(count[AssetType::kSurfaceTexture], 17 + 41);
  EXPECT_EQ(count[AssetType::kSurface], 19);
  EXPECT_EQ(count[AssetType::kGfxObj], 13);
  EXPECT_EQ(count[AssetType::kGfxObjDegrade], 1);
  EXPECT_EQ(count[AssetType::kSetup], 4);
  EXPECT_EQ(count[AssetType::kEnvironment], 1);
  EXPECT_EQ(count[AssetType::kRegion], 1);
  // 16 builtin landblocks + the dungeon's, 2 LandBlockInfos, 3 EnvCells.
  EXPECT_EQ(count[AssetType::kLandblock], 17);
  EXPECT_EQ(count[AssetType::kLandblockInfo], 2);
  EXPECT_EQ(count[AssetType::kEnvCell], 3);
  EXPECT_EQ(count[AssetType::kUnknown], 0);
}

TEST_F(SyntheticAssets, EveryRecordDecodesAndReencodesByteForByte) {
  for (const DatFile* dat : {portal_, cell_}) {
    const DatKind kind = dat_kind_of_data_set(dat->header().data_set);
    const auto entries = *dat->entries();
    for (const DatEntry& e : entries) {
      const auto b = read(*dat, e.id);
      const std::string at = format_record_id(e.id);
      switch (asset_type_of(e.id, kind)) {
        case AssetType::kGfxObj:
          EXPECT_EQ(encode_gfxobj(*decode_gfxobj(b)), b) << at;
          break;
        case AssetType::kGfxObjDegrade:
          EXPECT_EQ(encode_gfxobj_degrade(*decode_gfxobj_degrade(b)), b) << at;
          break;
        case AssetType::kSetup:
          EXPECT_EQ(encode_setup(*decode_setup(b)), b) << at;
          break;
        case AssetType::kPalette:
          EXPECT_EQ(encode_palette(*decode_palette(b)), b) << at;
          break;
        case AssetType::kSurfaceTexture:
          EXPECT_EQ(encode_surface_texture(*decode_surface_texture(b)), b) << at;
          break;
        case AssetType::kRenderSurface:
          EXPECT_EQ(encode_render_surface(*decode_render_surface(b)), b) << at;
          break;
        case AssetType::kSurface:
          EXPECT_EQ(encode_surface(*decode_surface(b, e.id)), b) << at;
          break;
        case AssetType::kEnvironment:
          EXPECT_EQ(encode_environment(*decode_environment(b)), b) << at;
          break;
        case AssetType::kRegion:
          EXPECT_EQ(encode_region(*decode_region(b)), b) << at;
          break;
        case AssetType::kLandblock:
          EXPECT_EQ(encode_landblock(*decode_landblock(b)), b) << at;
          break;
        case AssetType::kLandblockInfo:
          EXPECT_EQ(encode_landblock_info(*decode_landblock_info(b)), b) << at;
          break;
        case AssetType::kEnvCell:
          EXPECT_EQ(encode_env_cell(*decode_env_cell(b)), b) << at;
          break;
        default:
          ADD_FAILURE() << at << " has no type";
      }
    }
  }
}

TEST_F(SyntheticAssets, RegionIsTheBuiltinRegionWhoseSkyObjectsAreAllWritten) {
  auto region = decode_region(read(*portal_, 0x13000000u));
  ASSERT_TRUE(region.ok());
  // The builtin region already names the synthetic sky ids, so it is unchanged.
  EXPECT_EQ(*region, builtin_region());
  ASSERT_TRUE(region->sky.has_value());
  for (const DayGroup& g : region->sky->day_groups) {
    ASSERT_EQ(g.sky_objects.size(), 7u);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_EQ(g.sky_objects[i].default_gfx_object_id, kSynthSkyObjects[i]);
      EXPECT_TRUE(portal_->find(kSynthSkyObjects[i]).ok());
    }
  }
  EXPECT_EQ(kSynthSkyObjects[0], 0x01001348u);  // the sun of docs/sky.md
  EXPECT_EQ(kSynthSkyObjects[5], 0x01004C36u);  // the cloud band
}

TEST_F(SyntheticAssets, SkyRegionMapsAnyRegionsObjectsByPosition) {
  Region r = builtin_region();
  r.sky->day_groups[0].sky_objects[0].default_gfx_object_id = 0x01000001u;
  r.sky->day_groups[0].sky_objects.push_back(SkyObject{});  // an eighth object
  const Region mapped = synthetic_sky_region(r);
  EXPECT_EQ(mapped.sky->day_groups[0].sky_objects[0].default_gfx_object_id, kSynthSunGfxObj);
  EXPECT_EQ(mapped.sky->day_groups[0].sky_objects[7].default_gfx_object_id, kSynthSunGfxObj);
  EXPECT_EQ(mapped.game_time, r.game_time);
}

// Every drawing polygon of the sky faces the viewer at the origin (its counter-clockwise normal
// points back at it), as retail culls.
TEST_F(SyntheticAssets, SkyMeshesFaceTheViewer) {
  for (std::uint32_t id :
       {kSynthSunGfxObj, kSynthAmberMoonGfxObj, kSynthGreenMoonGfxObj, kSynthSkyDomeGfxObj,
        kSynthSkyHorizonGfxObj, kSynthCloudGfxObj, kSynthStarsGfxObj}) {
    const GfxObj g = gfxobj(id);
    ASSERT_FALSE(g.polygons.empty()) << format_record_id(id);
    for (const Polygon& p : g.polygons) {
      const Plane pl = polygon_plane(g.vertices, p);
      // n·origin + d > 0: the origin is on the front side.
      EXPECT_GT(pl.d, 0.0f) << format_record_id(id) << " polygon " << p.id;
    }
    EXPECT_EQ(g.surfaces.size(), 1u);
  }
}

TEST_F(SyntheticAssets, SunIsA600UnitSquareOnTheEastAxis) {
  const GfxObj sun = gfxobj(kSynthSunGfxObj);
  EXPECT_EQ(sun.surfaces, std::vector<std::uint32_t>{0x0800A000u});
  ASSERT_EQ(sun.vertices.size(), 4u);
  ASSERT_EQ(sun.polygons.size(), 1u);
  for (const Vertex& v : sun.vertices) {
    EXPECT_FLOAT_EQ(v.position.x, 2500.0f);
    EXPECT_NEAR(std::fabs(v.position.y), 300.0f, 1e-3f);
    EXPECT_NEAR(std::fabs(v.position.z), 300.0f, 1e-3f);
    EXPECT_NEAR(v.normal.x, -1.0f, 1e-6f);
    // Texture top row (v = 0) at the top.
    EXPECT_EQ(v.uvs[0].v == 0.0f, v.position.z > 0.0f);
  }
  const Plane pl = polygon_plane(sun.vertices, sun.polygons[0]);
  EXPECT_NEAR(pl.n.x, -1.0f, 1e-6f);
  EXPECT_NEAR(pl.d, 2500.0f, 1e-2f);
}

TEST_F(SyntheticAssets, CloudCanopyHasTheNineVerticesOfDocsSky) {
  const GfxObj c = gfxobj(kSynthCloudGfxObj);
  ASSERT_EQ(c.vertices.size(), 9u);
  EXPECT_EQ(c.vertices[0].position, (Vec3{0.0f, 0.0f, 780.0f}));
  EXPECT_EQ(c.vertices[1].position, (Vec3{5044.63f, 5044.63f, 487.5f}));
  EXPECT_EQ(c.vertices[5].position, (Vec3{10087.7f, 10087.7f, -400.0f}));
  EXPECT_EQ(c.polygons.size(), 8u);  // 4 round the apex, 4 out to the rim
  // 2.5 + 0.0002 · 10087.7 = 4.51754; the texture wraps (stippling ≠ 0).
  EXPECT_NEAR(c.vertices[5].uvs[0].u, 4.51754f, 1e-4f);
  const TriangleMesh mesh = triangulate(c);
  ASSERT_EQ(mesh.subsets.size(), 1u);
  EXPECT_TRUE(mesh.subsets[0].wrap);
  EXPECT_EQ(mesh.subsets[0].triangle_count(), 4u + 8u);
  EXPECT_EQ(c.surfaces, std::vector<std::uint32_t>{synth_surface(kSynthTexClouds)});
}

TEST_F(SyntheticAssets, DomeRingsAndStarSetup) {
  const GfxObj d = gfxobj(kSynthSkyDomeGfxObj);
  // Apex + 4 rings of 17 (the seam repeated), 16 triangles + 3 × 16 quads.
  EXPECT_EQ(d.vertices.size(), 1u + 4u * 17u);
  EXPECT_EQ(d.polygons.size(), 64u);
  for (const Vertex& v : d.vertices) {
    const float r = std::sqrt(v.position.x * v.position.x + v.position.y * v.position.y +
                              v.position.z * v.position.z);
    EXPECT_NEAR(r, 4000.0f, 0.05f);
  }
  const aclight::Setup stars = setup(kSynthStarsSetup);
  EXPECT_EQ(stars.parts, std::vector<std::uint32_t>{kSynthStarsGfxObj});
  EXPECT_NE(default_placement(stars), nullptr);
}

TEST_F(SyntheticAssets, TreeHasTwoPartsAndATrunkLodList) {
  const aclight::Setup tree = setup(kSynthTreeSetup);
  EXPECT_EQ(tree.parts, (std::vector<std::uint32_t>{kSynthTreeTrunkGfxObj, kSynthTreeCrownGfxObj}));
  const auto parts = place_parts(tree, Frame{});
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[1].world.origin, (Vec3{}));
  const GfxObj trunk = gfxobj(kSynthTreeTrunkGfxObj);
  EXPECT_EQ(trunk.degrade_id, std::optional<std::uint32_t>{kSynthTreeTrunkDegrade});
  EXPECT_EQ(trunk.polygons.size(), 6u);  // hexagonal
  auto lod = decode_gfxobj_degrade(read(*portal_, kSynthTreeTrunkDegrade));
  ASSERT_TRUE(lod.ok());
  ASSERT_EQ(lod->degrades.size(), 2u);
  EXPECT_EQ(lod->degrades[0].gfxobj_id, kSynthTreeTrunkGfxObj);
  EXPECT_EQ(lod->degrades[1].gfxobj_id, kSynthTreeTrunkLowGfxObj);
  EXPECT_EQ(lod->degrades[1].min_dist, 60.0f);
  EXPECT_EQ(gfxobj(kSynthTreeTrunkLowGfxObj).polygons.size(), 4u);
  // The crown: two crossed double-sided quads = 2 × 2 front + 2 × 2 back triangles.
  const GfxObj crown = gfxobj(kSynthTreeCrownGfxObj);
  for (const Polygon& p : crown.polygons) EXPECT_EQ(p.sides_type, kSidesSame);
  EXPECT_EQ(triangulate(crown).subsets.at(0).triangle_count(), 8u);
  // Trunk walls face outward.
  for (const Polygon& p : trunk.polygons) {
    const Plane pl = polygon_plane(trunk.vertices, p);
    EXPECT_NEAR(pl.d, -0.35f * std::cos(3.14159265f / 6), 1e-4f);  // apothem of the hexagon
    EXPECT_NEAR(pl.n.z, 0.0f, 1e-6f);
  }
}

TEST_F(SyntheticAssets, HouseHasWallsRoofAndDoor) {
  const GfxObj h = gfxobj(kSynthHouseGfxObj);
  EXPECT_EQ(h.surfaces, (std::vector<std::uint32_t>{0x0800A020u, 0x0800A021u, 0x0800A022u}));
  // 4 walls + 2 gables + 2 roof slopes + the door.
  EXPECT_EQ(h.polygons.size(), 9u);
  const TriangleMesh mesh = triangulate(h);
  ASSERT_EQ(mesh.subsets.size(), 3u);
  EXPECT_EQ(mesh.subsets[0].triangle_count(), 4u * 2u + 2u);
  EXPECT_EQ(mesh.subsets[1].triangle_count(), 4u);
  EXPECT_EQ(mesh.subsets[2].triangle_count(), 2u);
  // Every face looks away from the middle of the house (0, 0, 1.5).
  for (const Polygon& p : h.polygons) {
    const Plane pl = polygon_plane(h.vertices, p);
    EXPECT_LT(pl.n.z * 1.5f + pl.d, 0.0f) << "polygon " << p.id;
  }
  EXPECT_EQ(setup(kSynthHouseSetup).parts, std::vector<std::uint32_t>{kSynthHouseGfxObj});
  // Physics: walls and roof slopes in one solid leaf.
  EXPECT_EQ(h.physics_polygons.size(), 6u);
  ASSERT_EQ(h.physics_bsp.nodes.size(), 1u);
  EXPECT_EQ(h.physics_bsp.nodes[0].tag, kBspLeaf);
  EXPECT_EQ(h.physics_bsp.nodes[0].polygons.size(), 6u);
}

TEST_F(SyntheticAssets, TorchCarriesOnePointLight) {
  const aclight::Setup t = setup(kSynthTorchSetup);
  EXPECT_EQ(t.parts, std::vector<std::uint32_t>{kSynthTorchGfxObj});
  ASSERT_EQ(t.lights.size(), 1u);
  const LightInfo& l = t.lights[0];
  EXPECT_EQ(light_type(l), LightType::kPoint);
  EXPECT_EQ(l.offset.origin, (Vec3{0.0f, 0.0f, 1.05f}));
  EXPECT_EQ(l.color, 0xFFFFB050u);
  EXPECT_EQ(l.intensity, 1.5f);
  EXPECT_EQ(l.falloff, 6.0f);
  const GfxObj g = gfxobj(kSynthTorchGfxObj);
  EXPECT_EQ(g.surfaces, (std::vector<std::uint32_t>{kSynthSurfaceTorchHandle, 0x0800A030u}));
  // The handle is the solid colour 0xFF5A3A1E: a 1 × 1 swatch (90, 58, 30, 255).
  const LoadedSurface handle = loaded(kSynthSurfaceTorchHandle);
  EXPECT_FALSE(handle.textured);
  EXPECT_EQ(texel(handle.image, 0, 0), (Px{90, 58, 30, 255}));
}

// World position of a cell struct vertex.
Vec3 to_landblock(const EnvCell& c, Vec3 p) {
  const Vec3 r = rotate_vector(c.position.orientation, p);
  return Vec3{r.x + c.position.origin.x, r.y + c.position.origin.y, r.z + c.position.origin.z};
}

TEST_F(SyntheticAssets, DungeonCellsAreJoinedByPortalsThatMeet) {
  auto env = decode_environment(read(*portal_, kSynthDungeonEnvironment));
  ASSERT_TRUE(env.ok());
  ASSERT_EQ(env->cell_structs.size(), 2u);
  EXPECT_EQ(env->cell_structs[0].portals.size(), 1u);
  EXPECT_EQ(env->cell_structs[1].portals.size(), 2u);
  std::map<std::uint16_t, EnvCell> cells;
  for (std::uint32_t id : kSynthDungeonCells) {
    const EnvCell c = env_cell(id);
    EXPECT_EQ(c.environment_did(), kSynthDungeonEnvironment);
    EXPECT_EQ(c.landblock_mask(), 0x01010000u);
    EXPECT_FALSE(c.seen_outside());
    ASSERT_EQ(c.static_objects.size(), id == kSynthDungeonCells[1] ? 2u : 1u);
    EXPECT_EQ(c.static_objects[0].id, kSynthTorchSetup);
    if (c.static_objects.size() == 2) {
      EXPECT_EQ(c.static_objects[1].id, kSynthCrateGfxObj);
    }
    EXPECT_EQ(c.visible_cells.size(), 2u);
    EXPECT_EQ(c.surface_did(3), kSynthSurfacePortal);
    cells[static_cast<std::uint16_t>(id & 0xFFFF)] = c;
  }
  EXPECT_EQ(cells[0x100].portals.size(), 1u);
  EXPECT_EQ(cells[0x101].portals.size(), 2u);
  EXPECT_EQ(cells[0x102].portals.size(), 1u);
  // Each portal names a neighbour whose portal names it back, and the two portal polygons have
  // the same corners in landblock coordinates.
  for (auto& [number, c] : cells) {
    const CellStruct& cs = env->cell_structs[c.cell_struct];
    for (std::size_t k = 0; k < c.portals.size(); ++k) {
      const CellPortal& p = c.portals[k];
      ASSERT_TRUE(cells.count(p.other_cell_id));
      const EnvCell& o = cells[p.other_cell_id];
      ASSERT_LT(p.other_portal_id, o.portals.size());
      EXPECT_EQ(o.portals[p.other_portal_id].other_cell_id, number);
      EXPECT_EQ(o.portals[p.other_portal_id].other_portal_id, k);
      const CellStruct& ocs = env->cell_structs[o.cell_struct];
      std::set<std::array<long, 3>> mine, theirs;
      auto corners = [](const EnvCell& cell, const CellStruct& s, std::uint16_t poly,
                        std::set<std::array<long, 3>>& out) {
        for (std::uint16_t v : s.polygons.at(poly).vertex_ids) {
          const Vec3 w = to_landblock(cell, s.vertices[v].position);
          out.insert({std::lround(w.x * 100), std::lround(w.y * 100), std::lround(w.z * 100)});
        }
      };
      corners(c, cs, p.polygon_id, mine);
      corners(o, ocs, o.portals[p.other_portal_id].polygon_id, theirs);
      EXPECT_EQ(mine, theirs) << "cell " << number << " portal " << k;
    }
  }
  // The first room's doorway: x = 60 + 10, y 80 + 4 … 80 + 6, z 0 … 3.
  const CellStruct& room = env->cell_structs[0];
  std::set<std::array<long, 3>> door;
  for (std::uint16_t v : room.polygons.at(cells[0x100].portals[0].polygon_id).vertex_ids) {
    const Vec3 w = to_landblock(cells[0x100], room.vertices[v].position);
    door.insert({std::lround(w.x), std::lround(w.y), std::lround(w.z)});
  }
  EXPECT_EQ(door,
            (std::set<std::array<long, 3>>{{70, 84, 0}, {70, 86, 0}, {70, 84, 3}, {70, 86, 3}}));
  // Portal polygons are the untextured surface: retail does not draw them in cells.
  for (const CellStruct& s : env->cell_structs) {
    for (std::uint16_t id : s.portals) {
      EXPECT_EQ(s.polygons.at(id).pos_surface, 3);
      EXPECT_FALSE(s.polygons.at(id).has_pos_uvs());
    }
  }
  auto info = decode_landblock_info(read(*cell_, kSynthDungeonLandBlockInfo));
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->num_cells, 3u);
}

TEST_F(SyntheticAssets, RoomWallsFaceInward) {
  auto env = decode_environment(read(*portal_, kSynthDungeonEnvironment));
  const CellStruct& room = env->cell_structs[0];
  // 1 m grids: floor and ceiling 10 × 10 each, 3 walls 10 × 4, the doorway wall's pieces 4 × 4,
  // 4 × 4 and the lintel 2 × 1, and the portal: 200 + 120 + 34 + 1.
  EXPECT_EQ(room.polygons.size(), 355u);
  for (const Polygon& p : room.polygons) {
    const Plane pl = polygon_plane(room.vertices, p);
    EXPECT_GT(pl.n.x * 5 + pl.n.y * 5 + pl.n.z * 2 + pl.d, 0.0f) << "polygon " << p.id;
  }
}

TEST_F(SyntheticAssets, TreeAndHouseStandOnTheBuiltinLandscape) {
  auto info = decode_landblock_info(read(*cell_, kSynthOutdoorLandBlockInfo));
  ASSERT_TRUE(info.ok());
  EXPECT_EQ(info->num_cells, 0u);
  ASSERT_EQ(info->objects.size(), 3u);
  ASSERT_EQ(info->buildings.size(), 1u);
  EXPECT_EQ(info->buildings[0].model_id, kSynthHouseSetup);
  EXPECT_EQ(info->buildings[0].frame.origin.x, 72.0f);  // vertex (3, 3)
  EXPECT_EQ(info->buildings[0].frame.origin.y, 72.0f);
  // The landblocks are the builtin landscape (0xAAB5 marked as having objects).
  const auto table = terrain_height_table(builtin_region());
  auto blocks = builtin_terrain(builtin_terrain_area(), table);
  ASSERT_TRUE(blocks.ok());
  ASSERT_EQ(blocks->size(), 16u);
  for (Landblock b : *blocks) {
    auto stored = decode_landblock(read(*cell_, b.id));
    ASSERT_TRUE(stored.ok());
    if (b.id == 0xAAB5FFFFu) {
      b.has_objects = 1;
      // Objects stand on a vertex at its height.
      for (const StaticObject& o : info->objects) {
        EXPECT_EQ(o.id, kSynthTreeSetup);
        const int vx = static_cast<int>(o.frame.origin.x / 24),
                  vy = static_cast<int>(o.frame.origin.y / 24);
        EXPECT_EQ(o.frame.origin.z, table[b.height[Landblock::index(vx, vy)]]);
      }
    }
    EXPECT_EQ(*stored, b) << format_record_id(b.id);
  }
}

// Texels of every texture, worked out from the formulas in docs/assets.md "Synthetic assets"
// (bit replication for 4-, 5- and 6-bit channels: 5 → (c << 3) | (c >> 2), 6 → (c << 2) | (c >>
// 4)).
TEST_F(SyntheticAssets, TexelsWorkedOutByHand) {
  // Sun: centre opaque; corner clear; (15, 2): d2 = 1 + 27² = 730, alpha 255 · 294 / 448 = 167.
  EXPECT_EQ(texel(kSynthTexSun, 15, 15), (Px{255, 240, 160, 255}));
  EXPECT_EQ(texel(kSynthTexSun, 0, 0)[3], 0);
  EXPECT_EQ(texel(kSynthTexSun, 15, 2), (Px{255, 240, 160, 167}));
  // Amber moon: (31, 40, 8) → (255, 162, 66); crater (20, 24, 4) → (165, 97, 33); black outside.
  EXPECT_EQ(texel(kSynthTexAmberMoon, 16, 16), (Px{255, 162, 66, 255}));
  EXPECT_EQ(texel(kSynthTexAmberMoon, 10, 12), (Px{165, 97, 33, 255}));
  EXPECT_EQ(texel(kSynthTexAmberMoon, 0, 0), (Px{0, 0, 0, 255}));
  // Green moon, a clipmap P8: index 0 transparent; (16, 16) index 8 → entry 1 = (16, 136, 64);
  // (20, 16) index 16 → entry 2 = (32, 144, 64).
  EXPECT_EQ(texel(kSynthTexGreenMoon, 0, 0), (Px{0, 0, 0, 0}));
  EXPECT_EQ(texel(kSynthTexGreenMoon, 16, 16), (Px{16, 136, 64, 255}));
  EXPECT_EQ(texel(kSynthTexGreenMoon, 20, 16), (Px{32, 144, 64, 255}));
  // Sky dome R8G8B8: row 0 (40, 90, 200), row 63 (166, 216, 231).
  EXPECT_EQ(texel(kSynthTexSkyDome, 0, 0), (Px{40, 90, 200, 255}));
  EXPECT_EQ(texel(kSynthTexSkyDome, 7, 63), (Px{166, 216, 231, 255}));
  // Horizon X8R8G8B8 row 15: (240, 235, 240).
  EXPECT_EQ(texel(kSynthTexHorizon, 3, 15), (Px{240, 235, 240, 255}));
  // Clouds DXT5: white; a puff centre is its block's largest alpha (exact 255); the block at
  // (60, 36) lies outside every puff (alpha 0 throughout, exact).
  EXPECT_EQ(texel(kSynthTexClouds, 16, 16), (Px{255, 255, 255, 255}));
  EXPECT_EQ(texel(kSynthTexClouds, 60, 36), (Px{255, 255, 255, 0}));
  // Stars A4R4G4B4: (0, 0) is a star (0xFFFF), (1, 0) is not.
  EXPECT_EQ(texel(kSynthTexStars, 0, 0), (Px{255, 255, 255, 255}));
  EXPECT_EQ(texel(kSynthTexStars, 1, 0), (Px{0, 0, 0, 0}));
  // Cloud mask A8: (0, 0, 0, 8x + 4).
  EXPECT_EQ(texel(kSynthTexCloudMask, 5, 9), (Px{0, 0, 0, 44}));
  // Bark X1R5G5B5: groove (8, 5, 2) → (66, 41, 16); bark (14, 9, 4) → (115, 74, 33).
  EXPECT_EQ(texel(kSynthTexBark, 0, 10), (Px{66, 41, 16, 255}));
  EXPECT_EQ(texel(kSynthTexBark, 1, 0), (Px{115, 74, 33, 255}));
  // Leaves DXT1: (0, 0) is a hole; block 0 (6, 34, 4) → (49, 138, 33); block 1 (10, 44, 6) →
  // (82, 178, 49).
  EXPECT_EQ(texel(kSynthTexLeaves, 0, 0), (Px{0, 0, 0, 0}));
  EXPECT_EQ(texel(kSynthTexLeaves, 1, 0), (Px{49, 138, 33, 255}));
  EXPECT_EQ(texel(kSynthTexLeaves, 5, 0), (Px{82, 178, 49, 255}));
  // Roof INDEX16 through the expanded palette: entries 16, 17, 19.
  EXPECT_EQ(texel(kSynthTexRoof, 0, 0), (Px{128, 40, 32, 255}));
  EXPECT_EQ(texel(kSynthTexRoof, 8, 0), (Px{136, 44, 32, 255}));
  EXPECT_EQ(texel(kSynthTexRoof, 0, 4), (Px{152, 52, 32, 255}));
  // Door A1R5G5B5: wood (16, 10, 5) → (132, 82, 41); the window is clear.
  EXPECT_EQ(texel(kSynthTexDoor, 0, 0), (Px{132, 82, 41, 255}));
  EXPECT_EQ(texel(kSynthTexDoor, 5, 5), (Px{0, 0, 0, 0}));
  // Flame A8R8G8B8: (255, 120 + 4y, 32), opaque inside |2x − 15| ≤ 2 + y/2.
  EXPECT_EQ(texel(kSynthTexFlame, 7, 0), (Px{255, 120, 32, 255}));
  EXPECT_EQ(texel(kSynthTexFlame, 0, 0), (Px{255, 120, 32, 0}));
  EXPECT_EQ(texel(kSynthTexFlame, 0, 31), (Px{255, 244, 32, 255}));
  // Stone DXT3: mortar (6, 12, 6) → (49, 48, 49); brick shade 0 (12, 24, 12) → (99, 97, 99).
  EXPECT_EQ(texel(kSynthTexStone, 0, 0), (Px{49, 48, 49, 255}));
  EXPECT_EQ(texel(kSynthTexStone, 1, 1), (Px{99, 97, 99, 255}));
  // Floor CUSTOM_LSCAPE_R8G8B8 (retail byte order b, g, r).
  EXPECT_EQ(texel(kSynthTexFloor, 0, 0), (Px{80, 75, 70, 255}));
  EXPECT_EQ(texel(kSynthTexFloor, 8, 0), (Px{110, 100, 90, 255}));
  // Ceiling R5G6B5: beam (4, 8, 4) → (33, 32, 33); (8, 16, 8) → (66, 65, 66).
  EXPECT_EQ(texel(kSynthTexCeiling, 0, 0), (Px{33, 32, 33, 255}));
  EXPECT_EQ(texel(kSynthTexCeiling, 0, 1), (Px{66, 65, 66, 255}));
  // Wall JPEG (lossy): plaster (210, 190, 150) mid-panel, timber (90, 60, 30) at a corner.
  const Px plaster = texel(kSynthTexWall, 16, 16), timber = texel(kSynthTexWall, 1, 1);
  const Px want_plaster{210, 190, 150, 255}, want_timber{90, 60, 30, 255};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(plaster[k], want_plaster[k], 6) << k;
    EXPECT_NEAR(timber[k], want_timber[k], 24) << k;
  }
  EXPECT_EQ(plaster[3], 255);
}

TEST_F(SyntheticAssets, TexturesHaveTheirDocumentedFormatsAndSizes) {
  struct Want {
    std::uint32_t tex;
    PixelFormat format;
    std::uint32_t w, h;
  };
  const Want want[] = {
      {kSynthTexSun, PixelFormat::kA8R8G8B8, 32, 32},
      {kSynthTexAmberMoon, PixelFormat::kR5G6B5, 32, 32},
      {kSynthTexGreenMoon, PixelFormat::kP8, 32, 32},
      {kSynthTexSkyDome, PixelFormat::kR8G8B8, 16, 64},
      {kSynthTexHorizon, PixelFormat::kX8R8G8B8, 64, 16},
      {kSynthTexClouds, PixelFormat::kDxt5, 64, 64},
      {kSynthTexStars, PixelFormat::kA4R4G4B4, 32, 32},
      {kSynthTexCloudMask, PixelFormat::kA8, 32, 32},
      {kSynthTexBark, PixelFormat::kX1R5G5B5, 32, 64},
      {kSynthTexLeaves, PixelFormat::kDxt1, 64, 64},
      {kSynthTexWall, PixelFormat::kCustomRawJpeg, 64, 64},
      {kSynthTexRoof, PixelFormat::kIndex16, 32, 32},
      {kSynthTexDoor, PixelFormat::kA1R5G5B5, 16, 32},
      {kSynthTexFlame, PixelFormat::kA8R8G8B8, 16, 32},
      {kSynthTexStone, PixelFormat::kDxt3, 64, 64},
      {kSynthTexFloor, PixelFormat::kCustomLscapeR8G8B8, 32, 32},
      {kSynthTexCeiling, PixelFormat::kR5G6B5, 32, 32},
  };
  for (const Want& w : want) {
    auto rs = decode_render_surface(read(*portal_, synth_render_surface(w.tex)));
    ASSERT_TRUE(rs.ok());
    EXPECT_EQ(rs->format, w.format) << format_record_id(rs->id);
    EXPECT_EQ(rs->width, w.w);
    EXPECT_EQ(rs->height, w.h);
    EXPECT_EQ(rs->default_palette_id, pixel_format_is_indexed(w.format) ? kSynthPalette : 0u);
    auto st = decode_surface_texture(read(*portal_, synth_surface_texture(w.tex)));
    ASSERT_TRUE(st.ok());
    EXPECT_EQ(st->levels, std::vector<std::uint32_t>{synth_render_surface(w.tex)});
    const LoadedSurface l = loaded(synth_surface(w.tex));
    EXPECT_TRUE(l.textured);
    EXPECT_EQ(l.render_surface_id, synth_render_surface(w.tex));
    EXPECT_EQ(l.image.width, static_cast<int>(w.w));
  }
  auto palette = decode_palette(read(*portal_, kSynthPalette));
  ASSERT_TRUE(palette.ok());
  ASSERT_EQ(palette->colors.size(), 256u);
  EXPECT_EQ(palette->colors[0], 0x00000000u);
  EXPECT_EQ(palette->colors[1], 0xFF108840u);    // (16, 136, 64)
  EXPECT_EQ(palette->colors[16], 0xFF802820u);   // (128, 40, 32)
  EXPECT_EQ(palette->colors[200], 0xFFC8C8C8u);  // grey 200
}

// The terrain images: base textures base_tex_size / tex_tiling = 256 / 2 = 128 texels square in
// A8R8G8B8, alpha maps base_tex_size / 2 = 128 square in CUSTOM_LSCAPE_ALPHA (docs/
// terrain-texture.md "Synthetic textures"), each SurfaceTexture 0x05F0xxxx naming 0x06F0xxxx.
TEST_F(SyntheticAssets, TerrainTexturesHaveTheirDocumentedFormatsAndSizes) {
  const TexMerge& m = builtin_region().terrain->land_surf.tex_merge;
  ASSERT_EQ(m.base_tex_size, 256u);
  std::vector<std::pair<std::uint32_t, PixelFormat>> want;
  for (const TMTerrainDesc& d : m.terrain_desc)
    want.push_back({d.tex.tex_gid, PixelFormat::kA8R8G8B8});
  for (const auto& a : m.corner_terrain_maps)
    want.push_back({a.texture_id, PixelFormat::kCustomLscapeAlpha});
  for (const auto& a : m.side_terrain_maps)
    want.push_back({a.texture_id, PixelFormat::kCustomLscapeAlpha});
  for (const auto& a : m.road_maps) want.push_back({a.texture_id, PixelFormat::kCustomLscapeAlpha});
  ASSERT_EQ(want.size(), 41u);
  for (const auto& [tex, format] : want) {
    EXPECT_EQ(tex & 0xFFFF0000u, 0x05F00000u) << format_record_id(tex);
    auto st = decode_surface_texture(read(*portal_, tex));
    ASSERT_TRUE(st.ok()) << format_record_id(tex);
    const std::uint32_t rs_id = 0x06000000u | (tex & 0x00FFFFFFu);
    EXPECT_EQ(st->levels, std::vector<std::uint32_t>{rs_id});
    auto rs = decode_render_surface(read(*portal_, rs_id));
    ASSERT_TRUE(rs.ok()) << format_record_id(rs_id);
    EXPECT_EQ(rs->format, format) << format_record_id(rs_id);
    EXPECT_EQ(rs->width, 128u);
    EXPECT_EQ(rs->height, 128u);
  }
}

// Every cell of the builtin landscape merges from the portal dat alone, strictly (no layer
// skipped for a missing image), and both kinds of cell occur: uniform and blended.
TEST_F(SyntheticAssets, BuiltinLandscapeIsTexturedFromThePortalDat) {
  const TexMerge& m = builtin_region().terrain->land_surf.tex_merge;
  MergeOptions o;
  o.strict = true;
  TexMerger merger(m, std::make_shared<DatTerrainImages>(RecordReader([](std::uint32_t id) {
                     return portal_->read(id);
                   })),
                   o);
  std::set<std::uint32_t> codes;
  const TerrainArea area = builtin_terrain_area();
  for (int x = area.block_x; x < area.block_x + area.blocks; ++x) {
    for (int y = area.block_y; y < area.block_y + area.blocks; ++y) {
      const std::uint32_t id =
          (static_cast<std::uint32_t>(x) << 24) | (static_cast<std::uint32_t>(y) << 16) | 0xFFFFu;
      auto block = decode_landblock(read(*cell_, id));
      ASSERT_TRUE(block.ok()) << format_record_id(id);
      for (int cx = 0; cx < 8; ++cx) {
        for (int cy = 0; cy < 8; ++cy) codes.insert(palette_code(*block, cx, cy));
      }
    }
  }
  int uniform = 0;
  for (std::uint32_t pcode : codes) {
    auto t = merger.build(pcode);
    ASSERT_TRUE(t.ok()) << t.error().message;
    EXPECT_TRUE(t->skipped.empty()) << format_record_id(pcode);
    EXPECT_EQ(t->size, 256u);
    uniform += single_texture(pcode) ? 1 : 0;
  }
  EXPECT_GT(uniform, 0);
  EXPECT_LT(uniform, static_cast<int>(codes.size()));
}

TEST_F(SyntheticAssets, CompressedRecordsReadTheSame) {
  test::TempDir other;
  SyntheticAssetsOptions o;
  o.compress = true;
  ASSERT_TRUE(write_synthetic_assets(other.path().string(), builtin_region(), o).ok());
  auto p = DatFile::open(other.file("client_portal.dat"));
  ASSERT_TRUE(p.ok());
  const auto entries = *p->entries();
  ASSERT_EQ(entries.size(), portal_->entries()->size());
  for (const DatEntry& e : entries) {
    EXPECT_TRUE(e.compressed());
    EXPECT_EQ(*p->read(e), read(*portal_, e.id)) << format_record_id(e.id);
  }
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight
