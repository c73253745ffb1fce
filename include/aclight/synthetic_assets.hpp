// `aclight synth assets`: a synthetic client_portal.dat and client_cell_1.dat holding at least
// one record of every asset type, built through the encoders (docs/assets.md "Synthetic
// assets"). Sky meshes for the region's sky objects, a textured tree and house, a torch with a
// point light, a three-cell dungeon, the builtin landscape's landblocks and a LandBlockInfo
// placing the objects. Textures are small procedural images in many pixel formats. Nothing here
// is retail data; the output is the same bytes on every run.
//
// The generator is a set of functions, one per asset group, each adding its records to a
// DatWriter, so other data sets (terrain textures, more objects) can be added beside them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "aclight/dat.hpp"
#include "aclight/export.hpp"
#include "aclight/region.hpp"
#include "aclight/result.hpp"

namespace aclight {

// Sky meshes, at the ids the builtin region's sky objects name (docs/sky.md "The builtin
// region": 0 sun, 1 amber moon, 2 green moon, 3-4 base shells, 5 cloud band, 6 a Setup).
inline constexpr std::uint32_t kSynthSunGfxObj = 0x01001348u;
inline constexpr std::uint32_t kSynthAmberMoonGfxObj = 0x01001F67u;
inline constexpr std::uint32_t kSynthGreenMoonGfxObj = 0x01001F6Au;
inline constexpr std::uint32_t kSynthSkyDomeGfxObj = 0x010015EEu;     // inner shell: the sky
inline constexpr std::uint32_t kSynthSkyHorizonGfxObj = 0x010015EFu;  // outer shell: haze band
inline constexpr std::uint32_t kSynthCloudGfxObj = 0x01004C36u;       // 9-vertex cloud canopy
inline constexpr std::uint32_t kSynthStarsSetup = 0x02000714u;        // one part: the star dome
inline constexpr std::uint32_t kSynthStarsGfxObj = 0x0100A001u;
// The sky objects in the builtin region's order (synthetic_sky_region maps onto these).
inline constexpr std::array<std::uint32_t, 7> kSynthSkyObjects = {
    kSynthSunGfxObj,        kSynthAmberMoonGfxObj, kSynthGreenMoonGfxObj, kSynthSkyDomeGfxObj,
    kSynthSkyHorizonGfxObj, kSynthCloudGfxObj,     kSynthStarsSetup};

// Objects.
inline constexpr std::uint32_t kSynthTreeTrunkGfxObj = 0x0100A010u;
inline constexpr std::uint32_t kSynthTreeCrownGfxObj = 0x0100A011u;
inline constexpr std::uint32_t kSynthTreeTrunkLowGfxObj = 0x0100A012u;  // trunk LOD 1
inline constexpr std::uint32_t kSynthTreeTrunkDegrade = 0x1100A010u;    // trunk LOD list
inline constexpr std::uint32_t kSynthTreeSetup = 0x0200A010u;           // trunk + crown
inline constexpr std::uint32_t kSynthHouseGfxObj = 0x0100A020u;
inline constexpr std::uint32_t kSynthHouseSetup = 0x0200A020u;
inline constexpr std::uint32_t kSynthTorchGfxObj = 0x0100A030u;
inline constexpr std::uint32_t kSynthTorchSetup = 0x0200A030u;          // one point light
inline constexpr std::uint32_t kSynthCrateGfxObj = 0x0100A040u;         // in the corridor
inline constexpr std::uint32_t kSynthDungeonEnvironment = 0x0D00A000u;  // cell structs 0 and 1

// The palette that the P8 and INDEX16 textures use (256 entries).
inline constexpr std::uint32_t kSynthPalette = 0x0400A000u;

// Textures: RenderSurface 0x0600A0nn, its one-level SurfaceTexture 0x0500A0nn and the Surface
// 0x0800A0nn painted with it share the low 16 bits. The format of each is in the comment.
inline constexpr std::uint32_t kSynthTexSun = 0x0000A000u;        // A8R8G8B8 32 x 32
inline constexpr std::uint32_t kSynthTexAmberMoon = 0x0000A001u;  // R5G6B5 32 x 32
inline constexpr std::uint32_t kSynthTexGreenMoon = 0x0000A002u;  // P8 32 x 32, clipmap
inline constexpr std::uint32_t kSynthTexSkyDome = 0x0000A003u;    // R8G8B8 16 x 64
inline constexpr std::uint32_t kSynthTexHorizon = 0x0000A004u;    // X8R8G8B8 64 x 16
inline constexpr std::uint32_t kSynthTexClouds = 0x0000A005u;     // DXT5 64 x 64
inline constexpr std::uint32_t kSynthTexStars = 0x0000A006u;      // A4R4G4B4 32 x 32
inline constexpr std::uint32_t kSynthTexCloudMask = 0x0000A007u;  // A8 32 x 32
inline constexpr std::uint32_t kSynthTexBark = 0x0000A010u;       // X1R5G5B5 32 x 64
inline constexpr std::uint32_t kSynthTexLeaves = 0x0000A011u;     // DXT1 64 x 64, 1-bit alpha
inline constexpr std::uint32_t kSynthTexWall = 0x0000A020u;       // CUSTOM_RAW_JPEG 64 x 64
inline constexpr std::uint32_t kSynthTexRoof = 0x0000A021u;       // INDEX16 32 x 32
inline constexpr std::uint32_t kSynthTexDoor = 0x0000A022u;       // A1R5G5B5 16 x 32
inline constexpr std::uint32_t kSynthTexFlame = 0x0000A030u;      // A8R8G8B8 16 x 32
inline constexpr std::uint32_t kSynthTexStone = 0x0000A040u;      // DXT3 64 x 64
inline constexpr std::uint32_t kSynthTexFloor = 0x0000A041u;      // CUSTOM_LSCAPE_R8G8B8 32 x 32
inline constexpr std::uint32_t kSynthTexCeiling = 0x0000A042u;    // R5G6B5 32 x 32
constexpr std::uint32_t synth_render_surface(std::uint32_t tex) {
  return 0x06000000u | tex;
}
constexpr std::uint32_t synth_surface_texture(std::uint32_t tex) {
  return 0x05000000u | tex;
}
constexpr std::uint32_t synth_surface(std::uint32_t tex) {
  return 0x08000000u | tex;
}
// Untextured Surfaces: the torch handle's colour and the dungeon's portal polygons (retail
// skips untextured EnvCell subsets, docs/assets.md "Polygons and triangles").
inline constexpr std::uint32_t kSynthSurfaceTorchHandle = 0x0800A0F0u;  // solid 0xFF5A3A1E
inline constexpr std::uint32_t kSynthSurfacePortal = 0x0800A0F1u;       // solid black

// Cell dat. The builtin landscape's 16 landblocks (builtin_terrain_area(): 0xA9B4 .. 0xACB7)
// are written as 0xXXYYFFFF records; the tree and house stand on kSynthOutdoorBlock, whose
// LandBlockInfo lists them. The dungeon has its own level landblock (as retail dungeons do).
inline constexpr std::uint32_t kSynthOutdoorBlock = 0xAAB5u;  // 0xXXYY
inline constexpr std::uint32_t kSynthOutdoorLandBlockInfo = 0xAAB5FFFEu;
inline constexpr std::uint32_t kSynthDungeonBlock = 0x0101u;
inline constexpr std::uint32_t kSynthDungeonLandblock = 0x0101FFFFu;
inline constexpr std::uint32_t kSynthDungeonLandBlockInfo = 0x0101FFFEu;
// Room (cell struct 0) → corridor (cell struct 1) → room (cell struct 0, turned 180°), in a row
// along +x, joined by portals; each holds a torch, and the corridor a crate (a bare GfxObj).
inline constexpr std::array<std::uint32_t, 3> kSynthDungeonCells = {0x01010100u, 0x01010101u,
                                                                    0x01010102u};

struct SyntheticAssetsOptions {
  bool compress = false;  // zlib-compress every record
};

// The region written as 0x13000000: `base` with every day group's sky object i pointed at
// kSynthSkyObjects[i % 7] (the builtin region already names exactly these ids, so for it this
// changes nothing). Other fields are kept.
ACLIGHT_API Region synthetic_sky_region(const Region& base);

// One function per asset group; each adds its records (every id above that belongs to it).
ACLIGHT_API void add_synthetic_textures(DatWriter& portal,
                                        const SyntheticAssetsOptions& options = {});
ACLIGHT_API void add_synthetic_sky(DatWriter& portal, const SyntheticAssetsOptions& options = {});
ACLIGHT_API void add_synthetic_objects(DatWriter& portal,
                                       const SyntheticAssetsOptions& options = {});
// The Environment (portal) and the three EnvCells, their LandBlockInfo and level landblock (cell).
ACLIGHT_API void add_synthetic_dungeon(DatWriter& portal, DatWriter& cell,
                                       const SyntheticAssetsOptions& options = {});
// The builtin landscape's landblocks (heights through `region`'s height table, as
// builtin_terrain does) and the LandBlockInfo of kSynthOutdoorBlock with the tree and house
// standing on the ground.
ACLIGHT_API Status add_synthetic_landscape(DatWriter& cell, const Region& region,
                                           const SyntheticAssetsOptions& options = {});

// Terrain textures, alpha maps and road maps (portal): every record of
// synthetic_terrain_texture_records(region's TexMerge, its terrain types) (ids 0x05F0xxxx and
// 0x06F0xxxx, aclight/synthetic_terrain_textures.hpp), so the landscape can be textured from the
// portal dat alone (docs/terrain-texture.md "Synthetic textures"). Adds nothing when the region
// has no terrain part.
ACLIGHT_API void add_synthetic_terrain_textures(DatWriter& portal, const Region& region,
                                                const SyntheticAssetsOptions& options = {});

// DatWriterOptions of an end-of-retail portal (block size 1024, data set 1) and cell (256, 2) dat.
ACLIGHT_API DatWriterOptions synthetic_portal_dat_options();
ACLIGHT_API DatWriterOptions synthetic_cell_dat_options();

// The two dats in memory: the portal dat (textures, terrain textures, sky, objects, the dungeon's
// Environment and synthetic_sky_region(region)) and the cell dat (landscape, LandBlockInfos,
// EnvCells).
struct SyntheticAssetDats {
  std::vector<std::uint8_t> portal, cell;
};
ACLIGHT_API Result<SyntheticAssetDats> build_synthetic_assets(
    const Region& region, const SyntheticAssetsOptions& options = {});

// Writes DIR/client_portal.dat (textures, terrain textures, sky, objects, the dungeon's Environment
// and synthetic_sky_region(region)) and DIR/client_cell_1.dat, creating DIR if needed.
ACLIGHT_API Status write_synthetic_assets(const std::string& dir, const Region& region,
                                          const SyntheticAssetsOptions& options = {});

}  // namespace aclight
