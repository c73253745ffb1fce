// The static-light bake, SIMD: Google Highway, compiled once per x86 target (foreach_target.h)
// and chosen at run time. Each lane computes exactly bake_vertex (bake_reference.cpp): the same
// operations in the same order on double lanes, each float store done as a round trip through
// float (cvtpd2ps, round to nearest, then cvtps2pd), except where the reference's double
// operation on floats rounds exactly like the float operation (the difference L − V and the
// square root of dist²), which run on float lanes. Mul then Add, never MulAdd (the build has
// -ffp-contract=off); compare-and-select for the branches and the per-light min. So every
// target gives the reference's bits. Vertices are read 3 floats at a time (LoadInterleaved3; a
// partial last block repeats a valid vertex and drops its lanes); the bytes are to_byte's,
// computed on the lanes.
#include <cstring>

#include "interior/bake_detail.hpp"

static_assert(sizeof(aclight::Vec3) == 3 * sizeof(float), "positions are read as 3 floats each");
static_assert(sizeof(aclight::Rgba8) == 4, "bytes are written as one uint32 per vertex");

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "interior/bake_kernels.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
// foreach_target.h re-includes this file once per target; the code below is per target.
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace aclight::bake_detail {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using DD = hn::ScalableTag<double>;
using DF = hn::Rebind<float, DD>;
using VD = hn::Vec<DD>;
using MD = hn::Mask<DD>;
constexpr std::size_t kMaxLanes = HWY_LANES(double);

using VF = hn::Vec<DF>;

// Rounds each lane to float: the x87 store to a float variable. On x86 cvtpd2ps rounds to
// nearest and overflows to ±inf exactly as the scalar cast does; Highway's emulated targets
// saturate instead, so there the lanes go through the scalar cast.
HWY_INLINE VF demote(VD v) {
#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
  return hn::DemoteTo(DF(), v);
#else
  const DD d;
  HWY_ALIGN double in[kMaxLanes];
  HWY_ALIGN float out[kMaxLanes];
  hn::Store(v, d, in);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) out[i] = static_cast<float>(in[i]);
  return hn::Load(DF(), out);
#endif
}
HWY_INLINE VD promote(VF v) {
  return hn::PromoteTo(DD(), v);
}
HWY_INLINE VD to_f32(VD v) {
  return promote(demote(v));
}

using DI = hn::Rebind<std::int32_t, DD>;
using VI = hn::Vec<DI>;

// to_byte of a lane holding a float: clamp (NaN → 0), times 255 (exact), truncate.
HWY_INLINE VI byte_of(VD c) {
  const DD d;
  c = hn::IfThenElse(hn::Gt(c, hn::Zero(d)), c, hn::Zero(d));
  c = hn::IfThenElse(hn::Lt(c, hn::Set(d, 1.0)), c, hn::Set(d, 1.0));
  return hn::DemoteTo(DI(), hn::Mul(c, hn::Set(d, 255.0)));
}

HWY_INLINE VD min_of(VD a, VD b) {  // a < b ? a : b (the reference's rule, NaN a → b)
  return hn::IfThenElse(hn::Lt(a, b), a, b);
}

struct Acc {
  VD r, g, b;
};

HWY_INLINE void directional(const BakeLight& l, VD nx, VD ny, VD nz, Acc& acc) {
  const DD d;
  // k = (Lx·Nx + Ly·Ny) + Lz·Nz; if k > 0: acc = f(acc + colour·(k·intensity)).
  const VD k = hn::Add(hn::Add(hn::Mul(hn::Set(d, l.x), nx), hn::Mul(hn::Set(d, l.y), ny)),
                       hn::Mul(hn::Set(d, l.z), nz));
  const MD lit = hn::Gt(k, hn::Zero(d));
  if (hn::AllFalse(d, lit)) return;
  const VD ki = hn::Mul(k, hn::Set(d, l.intensity));
  acc.r = hn::IfThenElse(lit, to_f32(hn::Add(acc.r, hn::Mul(hn::Set(d, l.r), ki))), acc.r);
  acc.g = hn::IfThenElse(lit, to_f32(hn::Add(acc.g, hn::Mul(hn::Set(d, l.g), ki))), acc.g);
  acc.b = hn::IfThenElse(lit, to_f32(hn::Add(acc.b, hn::Mul(hn::Set(d, l.b), ki))), acc.b);
}

HWY_INLINE VD channel(MD lit, VD w, VD col, VD acc) {
  const VD m = min_of(hn::Mul(w, col), col);
  return hn::IfThenElse(lit, to_f32(hn::Add(acc, m)), acc);
}

// Positions arrive as floats: D = f(L − V) is one float subtraction per component (the
// double difference rounded to float is the float difference), and dist = f(sqrt(dist²)) is
// one float square root of the float dist² (both correctly rounded), so both run on float
// lanes and only what the reference keeps in double is promoted.
HWY_INLINE void point(const BakeLight& l, VF px, VF py, VF pz, VD nx, VD ny, VD nz, Acc& acc) {
  const DD d;
  const DF df;
  const VD dx = promote(hn::Sub(hn::Set(df, l.x), px));
  const VD dy = promote(hn::Sub(hn::Set(df, l.y), py));
  const VD dz = promote(hn::Sub(hn::Set(df, l.z), pz));
  const VF dist2f = demote(hn::Add(hn::Add(hn::Mul(dz, dz), hn::Mul(dy, dy)), hn::Mul(dx, dx)));
  const VD dist = promote(hn::Sqrt(dist2f));
  const VD range = hn::Set(d, l.range);
  const MD in_range = hn::Lt(dist, range);
  if (hn::AllFalse(d, in_range)) return;
  const VD dist2 = promote(dist2f);
  const VD nd = hn::Add(hn::Add(hn::Mul(nx, dx), hn::Mul(ny, dy)), hn::Mul(nz, dz));
  const VD s = hn::Mul(hn::Add(nd, hn::Mul(hn::Set(d, kWrapBias), dist)), hn::Set(d, kWrapScale));
  const MD lit = hn::And(in_range, hn::Gt(s, hn::Zero(d)));
  if (hn::AllFalse(d, lit)) return;
  const VD den = hn::IfThenElse(hn::Le(dist2, hn::Set(d, 1.0)), dist, hn::Mul(dist2, dist));
  const VD a = hn::Div(s, den);
  const VD fade = hn::Sub(hn::Set(d, 1.0), hn::Div(dist, range));
  const VD w = hn::Mul(a, hn::Mul(fade, hn::Set(d, l.intensity)));
  acc.r = channel(lit, w, hn::Set(d, l.r), acc.r);
  acc.g = channel(lit, w, hn::Set(d, l.g), acc.g);
  acc.b = channel(lit, w, hn::Set(d, l.b), acc.b);
}

void BakeSimd(const BakeLight* lights, std::size_t count, const Vec3* positions,
              const Vec3* normals, Rgba8* out, std::size_t n) {
  const DD d;
  const std::size_t lanes = hn::Lanes(d);
  const DF df;
  // A partial last block: its valid vertices, then copies of the first, in a full buffer.
  HWY_ALIGN float tail[2][3 * kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t m = n - i < lanes ? n - i : lanes;
    const float* pp = &positions[i].x;
    const float* np = &normals[i].x;
    if (m < lanes) {
      for (std::size_t j = 0; j < lanes; ++j) {
        const std::size_t v = i + (j < m ? j : 0);
        std::memcpy(&tail[0][3 * j], &positions[v], sizeof(Vec3));
        std::memcpy(&tail[1][3 * j], &normals[v], sizeof(Vec3));
      }
      pp = tail[0];
      np = tail[1];
    }
    VF px, py, pz, fx, fy, fz;
    hn::LoadInterleaved3(df, pp, px, py, pz);
    hn::LoadInterleaved3(df, np, fx, fy, fz);
    const VD nx = promote(fx), ny = promote(fy), nz = promote(fz);
    Acc acc{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
    for (std::size_t k = 0; k < count; ++k) {
      if (lights[k].kind == BakeLight::kDirectional) {
        directional(lights[k], nx, ny, nz, acc);
      } else {
        point(lights[k], px, py, pz, nx, ny, nz, acc);
      }
    }
    // The bytes: clamp to [0, 1] with to_byte's rule (c > 0 ? c : 0, then c < 1 ? c : 1, so
    // NaN → 0), then trunc(c·255): the product of a float and 255 is exact in double, so the
    // truncating conversion gives to_byte's value exactly. Packed as r | g << 8 | b << 16 |
    // 0xFF << 24, the Rgba8 bytes in memory order.
    const VI rgba = hn::Or(hn::Or(byte_of(acc.r), hn::ShiftLeft<8>(byte_of(acc.g))),
                           hn::Or(hn::ShiftLeft<16>(byte_of(acc.b)), hn::Set(DI(), -16777216)));
    if (m == lanes) {
      hn::StoreU(rgba, DI(), reinterpret_cast<std::int32_t*>(out + i));
    } else {
      HWY_ALIGN std::int32_t buf[kMaxLanes];
      hn::Store(rgba, DI(), buf);
      std::memcpy(out + i, buf, m * sizeof(std::int32_t));
    }
  }
}

std::int64_t BakeTarget() {
  return HWY_TARGET;
}

}  // namespace HWY_NAMESPACE
}  // namespace aclight::bake_detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace aclight::bake_detail {

HWY_EXPORT(BakeSimd);
HWY_EXPORT(BakeTarget);

void bake_simd(const BakeLight* lights, std::size_t count, const Vec3* positions,
               const Vec3* normals, Rgba8* out, std::size_t n) {
  HWY_DYNAMIC_DISPATCH(BakeSimd)(lights, count, positions, normals, out, n);
}

std::int64_t bake_dispatched_target() {
  return HWY_DYNAMIC_DISPATCH(BakeTarget)();
}

}  // namespace aclight::bake_detail
#endif  // HWY_ONCE
