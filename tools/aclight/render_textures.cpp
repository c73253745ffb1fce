// The retail terrain textures of `render` and `demo` (docs/terrain-texture.md "Drawing"): the
// --albedo flags, and a portal dat's images merged through the region's TexMerge into a
// LandSurfCache and uploaded to the terrain renderer.
#ifdef ACLIGHT_HAVE_GL

#include <filesystem>
#include <memory>

#include "aclight/dat.hpp"
#include "aclight/land_surf_cache.hpp"
#include "aclight/landtex_merge.hpp"
#include "render_common.hpp"

namespace aclight::cli {

void add_albedo_options(CLI::App& app, AlbedoArgs& args) {
  app.add_option("--albedo", args.albedo,
                 "retail (each cell's TexMerge texture, MODULATE; the default with --portal), "
                 "palette (a flat colour per terrain type) or white");
  app.add_flag("--resampled-lod", args.resampled_lod,
               "LOD and reduced-detail cells: the full composite box-filtered down, instead of "
               "the literal retail walks (a top-left crop of each texture)");
}

inline namespace ACLIGHT_FILE_LOCAL {

bool is_portal_dat(const std::string& path) {
  if (path == "builtin" || !std::filesystem::is_regular_file(path)) return false;
  auto d = DatFile::open(path);
  return d.ok() && d->header().data_set == 1;
}

}  // namespace ACLIGHT_FILE_LOCAL

std::string texture_portal(const std::string& portal, const std::string& region_arg) {
  if (!portal.empty()) return portal;
  return is_portal_dat(region_arg) ? region_arg : std::string{};
}

Result<AlbedoMode> albedo_mode(const AlbedoArgs& args, const std::string& portal,
                               const std::string& region_arg) {
  const std::string name =
      args.albedo.empty() ? (portal.empty() ? "palette" : "retail") : args.albedo;
  if (name == "palette") return AlbedoMode::kPalette;
  if (name == "white") return AlbedoMode::kWhite;
  if (name != "retail") {
    return Error{ErrorCode::kParse, "--albedo: retail, palette or white, got \"" + name + "\""};
  }
  if (texture_portal(portal, region_arg).empty()) {
    return Error{ErrorCode::kBadValue,
                 "--albedo retail: the terrain textures come from a portal dat; give --portal "
                 "P.dat (`aclight synth assets -o DIR` writes one)"};
  }
  return AlbedoMode::kRetail;
}

Result<TerrainTextureUpload> upload_retail_textures(TerrainRenderer& renderer, const Region& region,
                                                    const std::string& portal_path,
                                                    bool literal_reduced_detail) {
  if (!region.terrain) {
    return Error{ErrorCode::kBadValue, "--albedo retail: region \"" + region.name +
                                           "\" has no terrain part (TerrainDesc / TexMerge)"};
  }
  ACLIGHT_TRY_ASSIGN(DatFile dat, DatFile::open(portal_path));
  auto portal = std::make_shared<DatFile>(std::move(dat));
  auto images = std::make_shared<DatTerrainImages>(
      RecordReader([portal](std::uint32_t id) -> Result<std::vector<std::uint8_t>> {
        return portal->read(id);
      }));
  MergeOptions merge;
  merge.strict = true;
  merge.literal_reduced_detail = literal_reduced_detail;
  LandSurfCache cache(TexMerger(region.terrain->land_surf.tex_merge, images, merge));
  auto up = renderer.upload_textures(cache);
  if (!up) return Error{up.error().code, portal_path + ": " + up.error().message};
  return up;
}

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
