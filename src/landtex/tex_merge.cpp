// The merge of one cell texture (docs/terrain-texture.md "The merge"): TexMerge::FillTempTexBuffer
// drives ImgTex::CopyCSI / TileCSI for the base layer and ImgTex::MergeTexture for each overlay
// and road layer, all in one persistent scratch; ImgTex::CreateLScapeTexture copies its first
// N x N texels into the X8R8G8B8 texture. The walks are the literal ones: no resampling and no
// clipping, so below full detail the result is the crop and shift the docs page shows. A walk
// that would leave an image or the scratch (retail reads or writes out of bounds there) fails the
// build instead.
#include <algorithm>
#include <cstring>
#include <string>

#include "aclight/landtex_merge.hpp"
#include "aclight/record_id.hpp"

namespace aclight {

namespace {

// The largest base_tex_size accepted: the scratch is 4 * base_tex_size^2 bytes (64 MiB here).
constexpr std::uint32_t kMaxBaseTexSize = 4096;

std::string hex(std::uint32_t v) {
  return format_record_id(v);
}

Error build_error(std::uint32_t pcode, ErrorCode code, const std::string& why) {
  return Error{code, "terrain texture for pcode " + hex(pcode) + ": " + why};
}

// ImgTex::TileCSI: t x t whole copies, column tiles outer, row tiles inner, rows top to bottom;
// source texel (i, j) of copy (c, q) goes to linear scratch texel (q*h + j)*N + c*w + i.
Status tile_base(std::vector<std::uint8_t>& scratch, std::uint32_t n, const TerrainColourImage& src,
                 std::uint32_t tiling, std::uint32_t pcode) {
  const std::uint64_t w = src.width, h = src.height, t = tiling;
  if (t == 0 || w == 0 || h == 0) return {};
  const std::uint64_t last = ((t - 1) * h + h - 1) * n + (t - 1) * w + w;  // one past, texels
  if (last * 4 > scratch.size()) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "base texture " + hex(src.id) + " (" + std::to_string(w) + " x " +
                           std::to_string(h) + ", tiling " + std::to_string(t) +
                           ") would be written past the " + std::to_string(scratch.size() / 4) +
                           "-texel scratch");
  }
  if (t * t * w * h > 16 * (scratch.size() / 4)) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "base texture " + hex(src.id) + " tiling " + std::to_string(t) +
                           " would copy more than 16 scratches of texels");
  }
  const std::size_t row_bytes = static_cast<std::size_t>(w) * 4;
  for (std::uint64_t c = 0; c < t; ++c) {
    for (std::uint64_t q = 0; q < t; ++q) {
      for (std::uint64_t j = 0; j < h; ++j) {
        std::memcpy(scratch.data() + ((q * h + j) * n + c * w) * 4, src.bgra.data() + j * row_bytes,
                    row_bytes);
      }
    }
  }
  return {};
}

struct Walk {
  std::int64_t start = 0, dx = 0, dy = 0;
};

// ImgTex::MergeTexture's alpha walk for rotation r, in bytes of the alpha image, using the colour
// image's w and h as the alpha image's dimensions (as retail does).
Walk alpha_walk(std::uint32_t r, std::int64_t w, std::int64_t h) {
  switch (r & 3u) {
    case 0:
      return {0, 1, w};
    case 1:
      return {w - 1, w, -1};
    case 2:
      return {w * h - 1, -1, -w};
    default:
      return {w * (h - 1), -w, 1};
  }
}

// One overlay or road layer merged into the composite (ImgTex::MergeTexture).
Status merge_layer(std::vector<std::uint8_t>& scratch, std::uint32_t n, const TerrainColourImage& s,
                   const TerrainAlphaImage& a, std::uint32_t rotation, std::uint32_t pcode) {
  const std::int64_t w = s.width, h = s.height, aw = a.width;
  if (w == 0 || h == 0 || aw == 0) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "empty image: terrain texture " + hex(s.id) + " or alpha map " + hex(a.id));
  }
  const std::int64_t nn = n;
  const std::int64_t up = nn > aw ? nn / aw : 1;
  const std::int64_t down = nn < aw ? aw / nn : 1;
  const bool replicate = up >= 2;
  const Walk wk = alpha_walk(rotation, w, h);
  const std::int64_t step = replicate ? 1 : down;  // walk coordinates per composite texel
  const auto walk_coord = [&](std::int64_t x) { return replicate ? x / up : x * step; };
  // The walk is affine in (X, Y): its extremes are at the corners.
  const std::int64_t axmax = walk_coord(nn - 1), aymax = walk_coord(nn - 1);
  std::int64_t lo = wk.start, hi = wk.start;
  for (std::int64_t cx : {std::int64_t{0}, axmax}) {
    for (std::int64_t cy : {std::int64_t{0}, aymax}) {
      const std::int64_t at = wk.start + cx * wk.dx + cy * wk.dy;
      lo = std::min(lo, at);
      hi = std::max(hi, at);
    }
  }
  if (lo < 0 || hi >= static_cast<std::int64_t>(a.alpha.size())) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "alpha map " + hex(a.id) + " (" + std::to_string(a.width) + " x " +
                           std::to_string(a.height) +
                           ") is too small for the walk over terrain "
                           "texture " +
                           hex(s.id) + " (" + std::to_string(w) + " x " + std::to_string(h) +
                           ") at rotation " + std::to_string(rotation) +
                           " and N = " + std::to_string(n));
  }
  if (!replicate && (nn - 1) * w + (nn - 1) >= w * h) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "terrain texture " + hex(s.id) + " (" + std::to_string(w) + " x " +
                           std::to_string(h) + ") is smaller than the " + std::to_string(n) +
                           " x " + std::to_string(n) + " crop the merge reads");
  }
  const std::uint8_t* alpha = a.alpha.data();
  const std::uint8_t* src = s.bgra.data();
  const std::int64_t wmask = w - 1;
  const auto blend = [](std::uint8_t* d, const std::uint8_t* sp, unsigned ap) {
    const unsigned bp = 256u - ap;
    d[0] = static_cast<std::uint8_t>((ap * d[0] + bp * sp[0]) >> 8);
    d[1] = static_cast<std::uint8_t>((ap * d[1] + bp * sp[1]) >> 8);
    d[2] = static_cast<std::uint8_t>((ap * d[2] + bp * sp[2]) >> 8);
  };
  for (std::int64_t y = 0; y < nn; ++y) {
    std::uint8_t* drow = scratch.data() + y * nn * 4;
    const std::int64_t row_alpha = wk.start + walk_coord(y) * wk.dy;
    if (replicate) {
      // Each alpha texel covers `up` composite texels of the row; colour wraps every w texels.
      const std::uint8_t* srow = src + (y % h) * w * 4;
      std::int64_t x = 0;
      for (std::int64_t ax = 0; x < nn; ++ax) {
        const std::uint8_t av = alpha[row_alpha + ax * wk.dx];
        const std::int64_t end = std::min(x + up, nn);
        if (av == 255) {  // the alpha-255 rule: the texel is left as it is
          x = end;
          continue;
        }
        const unsigned ap = av > 128 ? av + 1u : av;
        for (; x < end; ++x) blend(drow + x * 4, srow + (x & wmask) * 4, ap);
      }
    } else {
      const std::uint8_t* srow = src + y * w * 4;
      const std::uint8_t* ap_row = alpha + row_alpha;
      const std::int64_t adx = step * wk.dx;
      for (std::int64_t x = 0; x < nn; ++x) {
        const std::uint8_t av = ap_row[x * adx];
        if (av == 255) continue;
        blend(drow + x * 4, srow + x * 4, av > 128 ? av + 1u : av);
      }
    }
  }
  return {};
}

// One 2:1 box step of B, G, R, X texels with round half up (the mip filter's rule).
std::vector<std::uint8_t> halve(const std::vector<std::uint8_t>& in, std::uint32_t n) {
  const std::uint32_t m = n / 2;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(m) * m * 4);
  for (std::uint32_t y = 0; y < m; ++y) {
    for (std::uint32_t x = 0; x < m; ++x) {
      for (int c = 0; c < 4; ++c) {
        const auto p = [&](std::uint32_t xx, std::uint32_t yy) {
          return static_cast<unsigned>(in[(static_cast<std::size_t>(yy) * n + xx) * 4 + c]);
        };
        out[(static_cast<std::size_t>(y) * m + x) * 4 + c] =
            static_cast<std::uint8_t>((p(2 * x, 2 * y) + p(2 * x + 1, 2 * y) + p(2 * x, 2 * y + 1) +
                                       p(2 * x + 1, 2 * y + 1) + 2) /
                                      4);
      }
    }
  }
  return out;
}

void to_rgba_into(const std::vector<std::uint8_t>& bgrx, std::uint32_t n, RgbaImage& img) {
  img.width = static_cast<int>(n);
  img.height = static_cast<int>(n);
  img.rgba.resize(bgrx.size());
  const std::size_t texels = bgrx.size() / 4;
  for (std::size_t i = 0; i < texels; ++i) {
    std::uint32_t v;
    std::memcpy(&v, bgrx.data() + i * 4, 4);
    // Bytes B, G, R, X -> R, G, B, 255 (X8R8G8B8 samples alpha 1).
    const std::uint32_t o = ((v >> 16) & 0xFFu) | (v & 0xFF00u) | ((v & 0xFFu) << 16) | 0xFF000000u;
    std::memcpy(img.rgba.data() + i * 4, &o, 4);
  }
}

RgbaImage to_rgba(const std::vector<std::uint8_t>& bgrx, std::uint32_t n) {
  RgbaImage img;
  to_rgba_into(bgrx, n, img);
  return img;
}

}  // namespace

std::uint8_t merge_byte(std::uint8_t d, std::uint8_t s, std::uint8_t a) {
  if (a == 255) return d;
  const unsigned ap = a > 128 ? a + 1u : a;
  return static_cast<std::uint8_t>((ap * d + (256u - ap) * s) >> 8);
}

TexMerger::TexMerger(TexMerge merge, std::shared_ptr<TerrainImageSource> images,
                     MergeOptions options)
    : merge_(std::move(merge)), images_(std::move(images)), options_(options) {}

Result<MergedTexture> TexMerger::build(std::uint32_t pcode) {
  MergedTexture out;
  ACLIGHT_TRY(build_into(pcode, out));
  return out;
}

Status TexMerger::build_into(std::uint32_t pcode, MergedTexture& t) {
  if (merge_.base_tex_size == 0 || merge_.base_tex_size > kMaxBaseTexSize) {
    return build_error(pcode, ErrorCode::kBadValue,
                       "base_tex_size " + std::to_string(merge_.base_tex_size) + " is outside 1.." +
                           std::to_string(kMaxBaseTexSize));
  }
  const std::uint32_t n = cell_texture_size(merge_.base_tex_size, pcode, options_.detail);
  const std::uint32_t full = std::max<std::uint32_t>(8, merge_.base_tex_size);
  if (options_.literal_reduced_detail || n >= full) return build_at(pcode, n, t);
  // The switch: the full-detail composite (same pcode, same choices), box-filtered down.
  ACLIGHT_TRY(build_at(pcode, full, t));
  std::uint32_t size = full;
  while (size / 2 >= n && size % 2 == 0) {
    t.x8r8g8b8 = halve(t.x8r8g8b8, size);
    size /= 2;
  }
  if (size != n) {  // not a power-of-two ratio: point-sample the rest
    std::vector<std::uint8_t> out(static_cast<std::size_t>(n) * n * 4);
    for (std::uint32_t y = 0; y < n; ++y) {
      for (std::uint32_t x = 0; x < n; ++x) {
        const std::size_t from = (static_cast<std::size_t>(y * size / n) * size + x * size / n) * 4;
        std::memcpy(out.data() + (static_cast<std::size_t>(y) * n + x) * 4,
                    t.x8r8g8b8.data() + from, 4);
      }
    }
    t.x8r8g8b8 = std::move(out);
  }
  t.size = n;
  to_rgba_into(t.x8r8g8b8, n, t.image);
  return {};
}

Status TexMerger::build_at(std::uint32_t pcode, std::uint32_t n, MergedTexture& out) {
  out.skipped.clear();
  out.pcode = pcode;
  out.size = n;
  out.choice = choose_cell_texture(merge_, pcode);
  const CellTextureChoice& choice = out.choice;
  const std::uint64_t base = merge_.base_tex_size;
  const std::size_t texels =
      static_cast<std::size_t>(std::max<std::uint64_t>(base * base, std::uint64_t{n} * n));
  if (scratch_.size() < texels * 4) scratch_.resize(texels * 4, 0);
  const std::size_t composite_bytes = static_cast<std::size_t>(n) * n * 4;

  // Base layer (the road texture for a full-road cell). Its failure fills the composite green.
  const auto fail_green = [&](Error e) -> Status {
    for (std::size_t i = 0; i < composite_bytes; i += 4) {
      scratch_[i] = 0x00;
      scratch_[i + 1] = 0xFF;
      scratch_[i + 2] = 0x00;
      scratch_[i + 3] = 0x00;
    }
    return e;
  };
  const TMTerrainDesc* base_desc = terrain_tex(merge_, choice.base);
  if (base_desc == nullptr) {
    return fail_green(
        build_error(pcode, ErrorCode::kNotFound, "the TexMerge has no terrain descriptors"));
  }
  auto base_image = images_->colour(base_desc->tex.tex_gid);
  if (!base_image) {
    return fail_green(build_error(
        pcode, base_image.error().code,
        "base layer (terrain " + std::to_string(choice.base) + "): " + base_image.error().message));
  }
  ACLIGHT_TRY(tile_base(scratch_, n, **base_image, base_desc->tex.tex_tiling, pcode));
  const auto observe = [&](const std::string& name) {
    if (!options_.on_layer) return;
    const std::vector<std::uint8_t> now(scratch_.begin(),
                                        scratch_.begin() + static_cast<long>(composite_bytes));
    options_.on_layer(name, to_rgba(now, n));
  };
  observe("base");

  // One layer: its alpha and colour images (missing ones skip the layer unless strict).
  const auto layer = [&](const std::string& what, std::uint32_t texture_gid,
                         const AlphaChoice& a) -> Status {
    auto alpha = images_->alpha(a.texture_id);
    auto colour = alpha ? images_->colour(texture_gid)
                        : Result<std::shared_ptr<const TerrainColourImage>>(alpha.error());
    if (!alpha || !colour) {
      const Error& e = !alpha ? alpha.error() : colour.error();
      if (options_.strict) return build_error(pcode, e.code, what + ": " + e.message);
      out.skipped.push_back(what + ": " + e.message);
      return {};
    }
    return merge_layer(scratch_, n, **colour, **alpha, a.rotation, pcode);
  };
  for (std::size_t i = 0; i < choice.overlays.size(); ++i) {
    const CellTextureChoice::Overlay& o = choice.overlays[i];
    const TMTerrainDesc* d = terrain_tex(merge_, o.layer.terrain);
    ACLIGHT_TRY(layer("overlay terrain " + std::to_string(o.layer.terrain) + " code " +
                          std::to_string(o.layer.code),
                      d->tex.tex_gid, o.alpha));
    observe("overlay " + std::to_string(i));
  }
  if (choice.error) {
    return Error{choice.error->code, "terrain texture: " + choice.error->message};
  }
  const TMTerrainDesc* road = terrain_tex(merge_, kRoadTerrainType);
  for (std::size_t i = 0; i < choice.roads.size(); ++i) {
    const CellTextureChoice::Road& r = choice.roads[i];
    ACLIGHT_TRY(layer("road code " + std::to_string(r.code), road->tex.tex_gid, r.alpha));
    observe("road " + std::to_string(i));
  }

  out.x8r8g8b8.assign(scratch_.begin(), scratch_.begin() + static_cast<long>(composite_bytes));
  to_rgba_into(out.x8r8g8b8, n, out.image);
  return {};
}

Result<MergedTexture> merge_cell_texture(const TexMerge& merge,
                                         std::shared_ptr<TerrainImageSource> images,
                                         std::uint32_t pcode, const MergeOptions& options) {
  TexMerger merger(merge, std::move(images), options);
  return merger.build(pcode);
}

}  // namespace aclight
