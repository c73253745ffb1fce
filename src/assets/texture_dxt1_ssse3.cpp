// DXT1 whole blocks with SSSE3 (docs/assets.md "Performance"): the colours of dxt_colour.hpp
// computed in 16-bit vector lanes (the same integer arithmetic, so the same bytes), then each
// 4-texel row is one PSHUFB of the four colours by a control
// taken from a 256-entry table indexed by the row's index byte, and one 16-byte store. That
// replaces sixteen index extractions, loads and stores per block. The function is compiled for
// SSSE3 only (target attribute) and runs only after a CPU check, so the library itself keeps
// the baseline instruction set.
#include "assets/texture_internal.hpp"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>

#include <array>

namespace aclight::assets {

namespace {

// kRowShuffle[b]: texel x of a row whose index byte is b takes bytes 4i … 4i+3 of the colour
// vector, i = (b >> 2x) & 3.
constexpr std::array<std::array<std::uint8_t, 16>, 256> make_row_shuffles() {
  std::array<std::array<std::uint8_t, 16>, 256> t{};
  for (unsigned b = 0; b < 256; ++b) {
    for (unsigned x = 0; x < 4; ++x) {
      const unsigned i = (b >> (2 * x)) & 3u;
      for (unsigned k = 0; k < 4; ++k) t[b][4 * x + k] = static_cast<std::uint8_t>(4 * i + k);
    }
  }
  return t;
}
alignas(16) constexpr std::array<std::array<std::uint8_t, 16>, 256> kRowShuffle =
    make_row_shuffles();

// The four colours of a DXT1 block as one vector of RGBA words, the arithmetic of
// dxt_colour.hpp in 16-bit lanes: [c0 r, g, b, 255, c1 r, g, b, 255].
__attribute__((target("ssse3"))) inline __m128i block_colours(const std::uint8_t* block,
                                                              __m128i third, __m128i half) {
  const std::uint16_t c0 = detail::load_u16_le(block), c1 = detail::load_u16_le(block + 2);
  // The endpoint bytes c0 lo, c0 hi, c1 lo, c1 hi spread to 16-bit lanes
  // [c0, c0, c0, 0, c1, c1, c1, 0] (control byte -128 writes a zero).
  const __m128i v =
      _mm_shuffle_epi8(_mm_cvtsi32_si128(static_cast<int>(detail::load_u32_le(block))),
                       _mm_setr_epi8(0, 1, 0, 1, 0, 1, -128, -128, 2, 3, 2, 3, 2, 3, -128, -128));
  // Move each channel to the top of its lane (r × 1, g × 32, b × 2048) and mask it: T.
  __m128i t = _mm_mullo_epi16(v, _mm_set_epi16(0, 2048, 32, 1, 0, 2048, 32, 1));
  t = _mm_and_si128(t, _mm_set_epi16(0, -2048, -1024, -2048, 0, -2048, -1024, -2048));
  // Bit replication: (T >> 8) | (T >> 13) for 5 bits, (T >> 8) | (T >> 14) for 6 bits; the
  // second shift is a high multiply by 2^3 or 2^2.
  __m128i e =
      _mm_or_si128(_mm_srli_epi16(t, 8), _mm_mulhi_epu16(t, _mm_set_epi16(0, 8, 4, 8, 0, 8, 4, 8)));
  e = _mm_or_si128(e, _mm_set_epi16(255, 0, 0, 0, 255, 0, 0, 0));
  const __m128i swapped = _mm_shuffle_epi32(e, _MM_SHUFFLE(1, 0, 3, 2));  // [c1, c0]
  // Four colours: (2c0 + c1 + third) / 3 and (c0 + 2c1 + third) / 3; x / 3 for x < 767 is
  // (x · 0xAAAB) >> 17, a high multiply and a shift. Alpha: (3 · 255 + third) / 3 = 255.
  const __m128i sum3 = _mm_add_epi16(_mm_add_epi16(e, e), _mm_add_epi16(swapped, third));
  const __m128i four =
      _mm_srli_epi16(_mm_mulhi_epu16(sum3, _mm_set1_epi16(static_cast<short>(0xAAAB))), 1);
  // Three colours: (c0 + c1 + half) / 2, then transparent black.
  __m128i three = _mm_srli_epi16(_mm_add_epi16(_mm_add_epi16(e, swapped), half), 1);
  three = _mm_unpacklo_epi64(three, _mm_setzero_si128());
  const __m128i use_four = _mm_set1_epi32(-static_cast<int>(c0 > c1));
  const __m128i mixes =
      _mm_or_si128(_mm_and_si128(use_four, four), _mm_andnot_si128(use_four, three));
  return _mm_packus_epi16(e, mixes);  // bytes: c0, c1, c2, c3 as RGBA
}

__attribute__((target("ssse3"))) void whole_blocks(const std::uint8_t* data, std::uint32_t width,
                                                   std::uint32_t height, bool nearest,
                                                   std::uint8_t* out) {
  const __m128i third = _mm_set1_epi16(nearest ? 1 : 0), half = _mm_set1_epi16(nearest ? 1 : 0);
  const std::uint32_t bw = (width + 3) / 4, full_w = width / 4, full_h = height / 4;
  const std::size_t row_bytes = std::size_t{width} * 4;
  for (std::uint32_t by = 0; by < full_h; ++by) {
    const std::uint8_t* block = data + std::size_t{by} * bw * 8;
    std::uint8_t* dst = out + std::size_t{by} * 4 * row_bytes;
    for (std::uint32_t bx = 0; bx < full_w; ++bx, block += 8, dst += 16) {
      const __m128i colours = block_colours(block, third, half);
      const std::uint32_t indices = detail::load_u32_le(block + 4);
      for (std::uint32_t y = 0; y < 4; ++y) {
        const __m128i control = _mm_load_si128(
            reinterpret_cast<const __m128i*>(kRowShuffle[(indices >> (8 * y)) & 0xFFu].data()));
        _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + y * row_bytes),
                         _mm_shuffle_epi8(colours, control));
      }
    }
  }
}

}  // namespace

bool decode_dxt1_whole_blocks_ssse3(const std::uint8_t* data, std::uint32_t width,
                                    std::uint32_t height, bool nearest, std::uint8_t* out) {
  static const bool available = __builtin_cpu_supports("ssse3");
  if (!available) return false;
  whole_blocks(data, width, height, nearest, out);
  return true;
}

}  // namespace aclight::assets

#else

namespace aclight::assets {

bool decode_dxt1_whole_blocks_ssse3(const std::uint8_t*, std::uint32_t, std::uint32_t, bool,
                                    std::uint8_t*) {
  return false;
}

}  // namespace aclight::assets

#endif
