// The SIMD batch kernels: Google Highway, compiled once per x86 target (foreach_target.h) and
// chosen at run time (HWY_DYNAMIC_DISPATCH), so the library runs on any x86-64 and uses AVX2 or
// AVX-512 where present. Each kernel computes exactly light_vertex and to_byte per lane, in the
// same operation order (docs/lighting.md "Operation order"): Mul then Add, never MulAdd (and the
// build has -ffp-contract=off so the compiler does not fuse them either); max/min written as
// compare + select with the scalar code's tie and NaN rule, since Highway's Max/Min differ
// between targets on ±0 and NaN. Partial vectors (tails, and the head before an aligned
// streaming store) go through a zero-padded buffer so every element takes the SIMD path.
#include "lighting/light_kernels.hpp"

#include <cstring>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "lighting/light_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// foreach_target.h re-includes this file once per target; the code below is per target.
#include <hwy/cache_control.h>
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace aclight::lighting_kernels {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DF = hn::ScalableTag<float>;
using DU = hn::RebindToUnsigned<DF>;
using DI = hn::RebindToSigned<DF>;
using VF = hn::Vec<DF>;
using VU = hn::Vec<DU>;
using VI = hn::Vec<DI>;
constexpr std::size_t kMaxLanes = HWY_LANES(float);

// x86 SIMD targets, where Highway's Max/Min are maxps/minps: maxps(a, b) = a > b ? a : b and
// minps(a, b) = a < b ? a : b exactly (the second operand wins ties and NaN), the scalar rule.
#undef ACLIGHT_X86_SIMD
#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
#define ACLIGHT_X86_SIMD 1
#else
#define ACLIGHT_X86_SIMD 0
#endif

HWY_INLINE VF max_of(VF a, VF b) {  // a > b ? a : b
#if ACLIGHT_X86_SIMD
  return hn::Max(a, b);
#else
  return hn::IfThenElse(hn::Gt(a, b), a, b);
#endif
}
HWY_INLINE VF min_of(VF a, VF b) {  // a < b ? a : b
#if ACLIGHT_X86_SIMD
  return hn::Min(a, b);
#else
  return hn::IfThenElse(hn::Lt(a, b), a, b);
#endif
}

// Truncating float → int32 for t in [0, 255] (no out-of-range lanes, so no fix-up needed).
HWY_INLINE VI trunc_small(VF t) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
  return VI{_mm512_cvttps_epi32(t.raw)};
#elif HWY_TARGET == HWY_AVX2
  return VI{_mm256_cvttps_epi32(t.raw)};
#elif HWY_TARGET == HWY_SSE4 || HWY_TARGET == HWY_SSSE3
  return VI{_mm_cvttps_epi32(t.raw)};
#else
  return hn::ConvertTo(DI(), t);
#endif
}

struct Consts {
  VF sx, sy, sz, rr, rg, rb, ar, ag, ab, fl, ce, ce1;
};

HWY_INLINE Consts make_consts(const KernelFrame& f) {
  const DF d;
  return Consts{hn::Set(d, f.sx),    hn::Set(d, f.sy),      hn::Set(d, f.sz),
                hn::Set(d, f.rr),    hn::Set(d, f.rg),      hn::Set(d, f.rb),
                hn::Set(d, f.ar),    hn::Set(d, f.ag),      hn::Set(d, f.ab),
                hn::Set(d, f.floor), hn::Set(d, f.ceiling), hn::Set(d, f.byte_ceiling)};
}

// light_vertex up to d = max(N·sun, floor).
HWY_INLINE VF diffuse_factor(const Consts& c, VF nx, VF ny, VF nz) {
  const VF yz = hn::Add(hn::Mul(ny, c.sy), hn::Mul(nz, c.sz));
  const VF dot = hn::Add(hn::Mul(nx, c.sx), yz);
  return max_of(dot, c.fl);
}

// light_vertex, lane-wise.
HWY_INLINE void shade(const Consts& c, VF nx, VF ny, VF nz, VF& r, VF& g, VF& b) {
  const VF d = diffuse_factor(c, nx, ny, nz);
  r = min_of(hn::Add(hn::Mul(c.rr, d), c.ar), c.ce);
  g = min_of(hn::Add(hn::Mul(c.rg, d), c.ag), c.ce);
  b = min_of(hn::Add(hn::Mul(c.rb, d), c.ab), c.ce);
}

// One channel of to_byte(light_vertex(..)), as an int in [0, 255].
// min(c, byte_ceiling) with byte_ceiling = min(ceiling, 1) (0 for a NaN ceiling) equals
// light_vertex's min(c, ceiling) followed by to_byte's clamp to <= 1, NaN included (a NaN c
// becomes the ceiling in both). When the frame cannot produce a negative c (kNonNegative, see
// KernelFrame) to_byte's clamp to >= 0 is a no-op and skipped. Then trunc(float(c·255)): for
// every float c in [0, 1] this equals to_byte's exact-product truncation (it never rounds up
// across an integer; proven over all of them by ToByte.SimdMatchesForEveryFloat...).
template <bool kNonNegative>
HWY_INLINE VI channel_byte(VF d, VF rgb, VF amb, const Consts& c) {
  VF v = min_of(hn::Add(hn::Mul(rgb, d), amb), c.ce1);
  if (!kNonNegative) v = max_of(v, hn::Zero(DF()));  // NaN cannot reach here; negatives → 0
  return trunc_small(hn::Mul(v, hn::Set(DF(), 255.0f)));
}

// Rgba8 {r, g, b, 255} as one little-endian uint32.
template <bool kNonNegative>
HWY_INLINE VU shade_rgba8(const Consts& c, VF nx, VF ny, VF nz) {
  const VF d = diffuse_factor(c, nx, ny, nz);
  const VI r = channel_byte<kNonNegative>(d, c.rr, c.ar, c);
  const VI g = channel_byte<kNonNegative>(d, c.rg, c.ag, c);
  const VI b = channel_byte<kNonNegative>(d, c.rb, c.ab, c);
  const VI rgba = hn::Or(hn::Or(r, hn::ShiftLeft<8>(g)),
                         hn::Or(hn::ShiftLeft<16>(b), hn::Set(DI(), -16777216)));  // 0xFF000000
  return hn::BitCast(DU(), rgba);
}

// unpack_normal, lane-wise: float(int8)·float(1/127). Shifting the byte to the top of the lane
// makes the int32 int8·2^24, converted exactly; multiplying by float(1/127)·2^-24 (an exact
// power-of-two scaling of the constant) rounds the same exact product int8·float(1/127) once,
// so the result is bit-identical to the scalar decode.
HWY_INLINE void unpack(VU p, VF& x, VF& y, VF& z) {
  const DF d;
  const DI di;
  const VI v = hn::BitCast(di, p);
  const VI top = hn::Set(di, -16777216);  // 0xFF000000
  const VF k = hn::Set(d, 0.0078740157f / 16777216.0f);
  x = hn::Mul(hn::ConvertTo(d, hn::ShiftLeft<24>(v)), k);
  y = hn::Mul(hn::ConvertTo(d, hn::And(hn::ShiftLeft<16>(v), top)), k);
  z = hn::Mul(hn::ConvertTo(d, hn::And(hn::ShiftLeft<8>(v), top)), k);
}

// ---- Inputs: load(i) reads lanes i .. i+N-1; load_partial reads `count` < N lanes.

struct SoAIn {
  const float* x;
  const float* y;
  const float* z;
  HWY_INLINE void load(std::size_t i, VF& nx, VF& ny, VF& nz) const {
    const DF d;
    nx = hn::LoadU(d, x + i);
    ny = hn::LoadU(d, y + i);
    nz = hn::LoadU(d, z + i);
  }
  HWY_INLINE void load_partial(std::size_t i, std::size_t count, VF& nx, VF& ny, VF& nz) const {
    const DF d;
    HWY_ALIGN float bx[kMaxLanes] = {}, by[kMaxLanes] = {}, bz[kMaxLanes] = {};
    std::memcpy(bx, x + i, count * sizeof(float));
    std::memcpy(by, y + i, count * sizeof(float));
    std::memcpy(bz, z + i, count * sizeof(float));
    nx = hn::Load(d, bx);
    ny = hn::Load(d, by);
    nz = hn::Load(d, bz);
  }
};

struct AoSIn {
  const float* xyz;
  HWY_INLINE void load(std::size_t i, VF& nx, VF& ny, VF& nz) const {
    hn::LoadInterleaved3(DF(), xyz + 3 * i, nx, ny, nz);
  }
  HWY_INLINE void load_partial(std::size_t i, std::size_t count, VF& nx, VF& ny, VF& nz) const {
    HWY_ALIGN float buf[3 * kMaxLanes] = {};
    std::memcpy(buf, xyz + 3 * i, 3 * count * sizeof(float));
    hn::LoadInterleaved3(DF(), buf, nx, ny, nz);
  }
};

struct PackedIn {
  const std::uint32_t* p;
  HWY_INLINE void load(std::size_t i, VF& nx, VF& ny, VF& nz) const {
    unpack(hn::LoadU(DU(), p + i), nx, ny, nz);
  }
  HWY_INLINE void load_partial(std::size_t i, std::size_t count, VF& nx, VF& ny, VF& nz) const {
    HWY_ALIGN std::uint32_t buf[kMaxLanes] = {};
    std::memcpy(buf, p + i, count * sizeof(std::uint32_t));
    unpack(hn::Load(DU(), buf), nx, ny, nz);
  }
};

// ---- Outputs: store(i) shades and writes lanes i .. i+N-1; store_partial `count` < N lanes.

struct RgbOut {
  float* out;
  static constexpr bool kCanStream = false;
  HWY_INLINE void store(std::size_t i, const Consts& c, VF nx, VF ny, VF nz, bool) const {
    VF r, g, b;
    shade(c, nx, ny, nz, r, g, b);
    hn::StoreInterleaved3(r, g, b, DF(), out + 3 * i);
  }
  HWY_INLINE void store_partial(std::size_t i, std::size_t count, const Consts& c, VF nx, VF ny,
                                VF nz) const {
    VF r, g, b;
    shade(c, nx, ny, nz, r, g, b);
    HWY_ALIGN float buf[3 * kMaxLanes];
    hn::StoreInterleaved3(r, g, b, DF(), buf);
    std::memcpy(out + 3 * i, buf, 3 * count * sizeof(float));
  }
  std::size_t head_for_alignment(std::size_t) const { return 0; }
};

template <bool kNonNegative>
struct Rgba8Out {
  std::uint8_t* out;
  static constexpr bool kCanStream = true;
  HWY_INLINE void store(std::size_t i, const Consts& c, VF nx, VF ny, VF nz, bool stream) const {
    const DU du;
    auto* p = reinterpret_cast<std::uint32_t*>(out + 4 * i);
    const VU v = shade_rgba8<kNonNegative>(c, nx, ny, nz);
    if (stream) {
      hn::Stream(v, du, p);  // aligned: see head_for_alignment
    } else {
      hn::StoreU(v, du, p);
    }
  }
  HWY_INLINE void store_partial(std::size_t i, std::size_t count, const Consts& c, VF nx, VF ny,
                                VF nz) const {
    HWY_ALIGN std::uint32_t buf[kMaxLanes];
    hn::Store(shade_rgba8<kNonNegative>(c, nx, ny, nz), DU(), buf);
    std::memcpy(out + 4 * i, buf, count * sizeof(std::uint32_t));
  }
  // Elements to write before out + 4·head is aligned to a whole vector (< N), or SIZE_MAX when
  // the pointer is not even 4-byte aligned (then no streaming).
  std::size_t head_for_alignment(std::size_t lanes) const {
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(out);
    if (a % 4 != 0) return SIZE_MAX;
    const std::uintptr_t bytes = lanes * 4;
    return ((bytes - a % bytes) % bytes) / 4;
  }
};

template <class In, class Out>
HWY_INLINE void run(const KernelFrame& kf, const In& in, const Out& out, std::size_t n,
                    bool stream) {
  const DF d;
  const std::size_t lanes = hn::Lanes(d);
  const Consts c = make_consts(kf);
  VF nx, ny, nz;
  std::size_t i = 0;
  if (Out::kCanStream && stream) {
    const std::size_t head = out.head_for_alignment(lanes);
    if (head == SIZE_MAX) {
      stream = false;
    } else if (head > 0) {
      const std::size_t count = head < n ? head : n;
      in.load_partial(0, count, nx, ny, nz);
      out.store_partial(0, count, c, nx, ny, nz);
      i = count;
    }
  }
  if (stream) {
    for (; i + lanes <= n; i += lanes) {
      in.load(i, nx, ny, nz);
      out.store(i, c, nx, ny, nz, true);
    }
  } else {
    for (; i + lanes <= n; i += lanes) {
      in.load(i, nx, ny, nz);
      out.store(i, c, nx, ny, nz, false);
    }
  }
  if (i < n) {
    in.load_partial(i, n - i, nx, ny, nz);
    out.store_partial(i, n - i, c, nx, ny, nz);
  }
  if (Out::kCanStream && stream) hwy::FlushStream();
}

template <class In>
HWY_INLINE void run_rgba8(const KernelFrame& f, const In& in, std::uint8_t* out, std::size_t n,
                          bool stream) {
  if (f.non_negative) {
    run(f, in, Rgba8Out<true>{out}, n, stream);
  } else {
    run(f, in, Rgba8Out<false>{out}, n, stream);
  }
}

void SoaRgb(const KernelFrame& f, const float* x, const float* y, const float* z, float* out,
            std::size_t n) {
  run(f, SoAIn{x, y, z}, RgbOut{out}, n, false);
}
void AosRgb(const KernelFrame& f, const float* xyz, float* out, std::size_t n) {
  run(f, AoSIn{xyz}, RgbOut{out}, n, false);
}
void PackedRgb(const KernelFrame& f, const std::uint32_t* in, float* out, std::size_t n) {
  run(f, PackedIn{in}, RgbOut{out}, n, false);
}
void SoaRgba8(const KernelFrame& f, const float* x, const float* y, const float* z,
              std::uint8_t* out, std::size_t n, bool stream) {
  run_rgba8(f, SoAIn{x, y, z}, out, n, stream);
}
void AosRgba8(const KernelFrame& f, const float* xyz, std::uint8_t* out, std::size_t n,
              bool stream) {
  run_rgba8(f, AoSIn{xyz}, out, n, stream);
}
void PackedRgba8(const KernelFrame& f, const std::uint32_t* in, std::uint8_t* out, std::size_t n,
                 bool stream) {
  run_rgba8(f, PackedIn{in}, out, n, stream);
}
std::int64_t Target() {
  return HWY_TARGET;
}

}  // namespace HWY_NAMESPACE
}  // namespace aclight::lighting_kernels
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace aclight::lighting_kernels {

HWY_EXPORT(SoaRgb);
HWY_EXPORT(AosRgb);
HWY_EXPORT(PackedRgb);
HWY_EXPORT(SoaRgba8);
HWY_EXPORT(AosRgba8);
HWY_EXPORT(PackedRgba8);
HWY_EXPORT(Target);

KernelFrame kernel_frame(const FrameLighting& f) {
  KernelFrame k{f.sun.x,
                f.sun.y,
                f.sun.z,
                f.sun_rgb.x,
                f.sun_rgb.y,
                f.sun_rgb.z,
                f.ambient_rgb.x,
                f.ambient_rgb.y,
                f.ambient_rgb.z,
                f.ndotl_floor,
                f.ceiling,
                0.0f,
                false};
  // min(min(c, ceiling), 1) = min(c, min(ceiling, 1)); a NaN ceiling makes every c NaN, which
  // to_byte turns into 0.
  k.byte_ceiling = std::isnan(f.ceiling) ? 0.0f : (f.ceiling < 1.0f ? f.ceiling : 1.0f);
  // c = min(sun_rgb·d + ambient, ceiling) >= 0 (or -0) for every normal when all of these are
  // >= 0 (d >= floor >= 0; NaN products become the ceiling): to_byte's lower clamp is a no-op.
  k.non_negative = f.ndotl_floor >= 0.0f && f.sun_rgb.x >= 0.0f && f.sun_rgb.y >= 0.0f &&
                   f.sun_rgb.z >= 0.0f && f.ambient_rgb.x >= 0.0f && f.ambient_rgb.y >= 0.0f &&
                   f.ambient_rgb.z >= 0.0f && k.byte_ceiling >= 0.0f;
  return k;
}

void soa_rgb(const KernelFrame& f, const float* x, const float* y, const float* z, float* out,
             std::size_t n) {
  HWY_DYNAMIC_DISPATCH(SoaRgb)(f, x, y, z, out, n);
}
void aos_rgb(const KernelFrame& f, const float* xyz, float* out, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(AosRgb)(f, xyz, out, n);
}
void packed_rgb(const KernelFrame& f, const std::uint32_t* in, float* out, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(PackedRgb)(f, in, out, n);
}
void soa_rgba8(const KernelFrame& f, const float* x, const float* y, const float* z,
               std::uint8_t* out, std::size_t n, bool stream) {
  HWY_DYNAMIC_DISPATCH(SoaRgba8)(f, x, y, z, out, n, stream);
}
void aos_rgba8(const KernelFrame& f, const float* xyz, std::uint8_t* out, std::size_t n,
               bool stream) {
  HWY_DYNAMIC_DISPATCH(AosRgba8)(f, xyz, out, n, stream);
}
void packed_rgba8(const KernelFrame& f, const std::uint32_t* in, std::uint8_t* out, std::size_t n,
                  bool stream) {
  HWY_DYNAMIC_DISPATCH(PackedRgba8)(f, in, out, n, stream);
}

std::vector<std::int64_t> compiled_targets() {
  return hwy::SupportedAndGeneratedTargets();
}
std::int64_t dispatched_target() {
  return HWY_DYNAMIC_DISPATCH(Target)();
}
const char* target_name(std::int64_t target) {
  return hwy::TargetName(target);
}
void set_targets_for_test(std::int64_t targets) {
  hwy::SetSupportedTargetsForTest(targets);
}

}  // namespace aclight::lighting_kernels
#endif  // HWY_ONCE
