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

struct Consts {
  VF sx, sy, sz, rr, rg, rb, ar, ag, ab, fl, ce;
};

HWY_INLINE Consts make_consts(const KernelFrame& f) {
  const DF d;
  return Consts{hn::Set(d, f.sx), hn::Set(d, f.sy),    hn::Set(d, f.sz),     hn::Set(d, f.rr),
                hn::Set(d, f.rg), hn::Set(d, f.rb),    hn::Set(d, f.ar),     hn::Set(d, f.ag),
                hn::Set(d, f.ab), hn::Set(d, f.floor), hn::Set(d, f.ceiling)};
}

// light_vertex, lane-wise.
HWY_INLINE void shade(const Consts& c, VF nx, VF ny, VF nz, VF& r, VF& g, VF& b) {
  const VF yz = hn::Add(hn::Mul(ny, c.sy), hn::Mul(nz, c.sz));
  const VF dot = hn::Add(hn::Mul(nx, c.sx), yz);
  const VF d = hn::IfThenElse(hn::Gt(dot, c.fl), dot, c.fl);  // dot > floor ? dot : floor
  r = hn::Add(hn::Mul(c.rr, d), c.ar);
  g = hn::Add(hn::Mul(c.rg, d), c.ag);
  b = hn::Add(hn::Mul(c.rb, d), c.ab);
  r = hn::IfThenElse(hn::Lt(r, c.ce), r, c.ce);  // r < ceiling ? r : ceiling
  g = hn::IfThenElse(hn::Lt(g, c.ce), g, c.ce);
  b = hn::IfThenElse(hn::Lt(b, c.ce), b, c.ce);
}

// to_byte, lane-wise, as an int in [0, 255].
HWY_INLINE VU to_byte(VF c) {
  const DF d;
  const VF zero = hn::Zero(d);
  const VF one = hn::Set(d, 1.0f);
  c = hn::IfThenElse(hn::Gt(c, zero), c, zero);  // NaN → 0
  c = hn::IfThenElse(hn::Lt(c, one), c, one);
  const VF k = hn::Floor(hn::Mul(c, hn::Set(d, 255.0f)));
  const VF rem = hn::Sub(hn::Mul(c, hn::Set(d, 256.0f)), k);
  const VF byte = hn::IfThenElse(hn::Ge(rem, c), k, hn::Sub(k, one));
  return hn::BitCast(DU(), hn::ConvertTo(DI(), byte));
}

// Rgba8 {r, g, b, 255} as one little-endian uint32.
HWY_INLINE VU pack_rgba8(VF r, VF g, VF b) {
  const DU du;
  return hn::Or(hn::Or(to_byte(r), hn::ShiftLeft<8>(to_byte(g))),
                hn::Or(hn::ShiftLeft<16>(to_byte(b)), hn::Set(du, 0xFF000000u)));
}

// unpack_normal, lane-wise: sign-extend each byte, times float(1/127), max with -1.
HWY_INLINE VF snorm8(VI bits) {
  const DF d;
  const VF minus_one = hn::Set(d, -1.0f);
  const VF v = hn::Mul(hn::ConvertTo(d, bits), hn::Set(d, 0.0078740157f));  // 0x3C010204
  return hn::IfThenElse(hn::Gt(v, minus_one), v, minus_one);
}
HWY_INLINE void unpack(VU p, VF& x, VF& y, VF& z) {
  const VI v = hn::BitCast(DI(), p);
  x = snorm8(hn::ShiftRight<24>(hn::ShiftLeft<24>(v)));
  y = snorm8(hn::ShiftRight<24>(hn::ShiftLeft<16>(v)));
  z = snorm8(hn::ShiftRight<24>(hn::ShiftLeft<8>(v)));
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

// ---- Outputs: store(i) writes lanes i .. i+N-1; store_partial writes `count` < N lanes.

struct RgbOut {
  float* out;
  static constexpr bool kCanStream = false;
  HWY_INLINE void store(std::size_t i, VF r, VF g, VF b, bool) const {
    hn::StoreInterleaved3(r, g, b, DF(), out + 3 * i);
  }
  HWY_INLINE void store_partial(std::size_t i, std::size_t count, VF r, VF g, VF b) const {
    HWY_ALIGN float buf[3 * kMaxLanes];
    hn::StoreInterleaved3(r, g, b, DF(), buf);
    std::memcpy(out + 3 * i, buf, 3 * count * sizeof(float));
  }
  std::size_t head_for_alignment(std::size_t) const { return 0; }
};

struct Rgba8Out {
  std::uint8_t* out;
  static constexpr bool kCanStream = true;
  HWY_INLINE void store(std::size_t i, VF r, VF g, VF b, bool stream) const {
    const DU du;
    auto* p = reinterpret_cast<std::uint32_t*>(out + 4 * i);
    if (stream) {
      hn::Stream(pack_rgba8(r, g, b), du, p);  // aligned: see head_for_alignment
    } else {
      hn::StoreU(pack_rgba8(r, g, b), du, p);
    }
  }
  HWY_INLINE void store_partial(std::size_t i, std::size_t count, VF r, VF g, VF b) const {
    HWY_ALIGN std::uint32_t buf[kMaxLanes];
    hn::Store(pack_rgba8(r, g, b), DU(), buf);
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
  VF nx, ny, nz, r, g, b;
  std::size_t i = 0;
  if (Out::kCanStream && stream) {
    const std::size_t head = out.head_for_alignment(lanes);
    if (head == SIZE_MAX) {
      stream = false;
    } else if (head > 0) {
      const std::size_t count = head < n ? head : n;
      in.load_partial(0, count, nx, ny, nz);
      shade(c, nx, ny, nz, r, g, b);
      out.store_partial(0, count, r, g, b);
      i = count;
    }
  }
  for (; i + lanes <= n; i += lanes) {
    in.load(i, nx, ny, nz);
    shade(c, nx, ny, nz, r, g, b);
    out.store(i, r, g, b, stream);
  }
  if (i < n) {
    in.load_partial(i, n - i, nx, ny, nz);
    shade(c, nx, ny, nz, r, g, b);
    out.store_partial(i, n - i, r, g, b);
  }
  if (Out::kCanStream && stream) hwy::FlushStream();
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
  run(f, SoAIn{x, y, z}, Rgba8Out{out}, n, stream);
}
void AosRgba8(const KernelFrame& f, const float* xyz, std::uint8_t* out, std::size_t n,
              bool stream) {
  run(f, AoSIn{xyz}, Rgba8Out{out}, n, stream);
}
void PackedRgba8(const KernelFrame& f, const std::uint32_t* in, std::uint8_t* out, std::size_t n,
                 bool stream) {
  run(f, PackedIn{in}, Rgba8Out{out}, n, stream);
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
  return KernelFrame{f.sun.x,         f.sun.y,       f.sun.z,         f.sun_rgb.x,
                     f.sun_rgb.y,     f.sun_rgb.z,   f.ambient_rgb.x, f.ambient_rgb.y,
                     f.ambient_rgb.z, f.ndotl_floor, f.ceiling};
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
