// The static-light bake, SIMD: Google Highway over double lanes, compiled once per x86 target
// (foreach_target.h) and chosen at run time. Each lane computes exactly bake_vertex
// (bake_reference.cpp): the same double operations in the same order, each float store done as
// a round trip through float (cvtpd2ps then cvtps2pd, round to nearest), Mul then Add (never
// MulAdd; the build has -ffp-contract=off), compare-and-select for the branches and the
// per-light min, so every target gives the reference's bits. Vertices are read 3 floats at a
// time into aligned double buffers (a partial last block repeats a valid vertex and drops its
// lanes); the bytes are made by to_byte from the float accumulators.
#include <cstring>

#include "interior/bake_detail.hpp"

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

// Rounds each lane to float and back: the x87 store to a float variable. On x86 cvtpd2ps
// rounds to nearest and overflows to ±inf exactly as the scalar cast does; Highway's emulated
// targets saturate instead, so there the lanes go through the scalar cast.
HWY_INLINE VD to_f32(VD v) {
#if HWY_ARCH_X86 && HWY_TARGET != HWY_SCALAR && HWY_TARGET != HWY_EMU128
  return hn::PromoteTo(DD(), hn::DemoteTo(DF(), v));
#else
  const DD d;
  HWY_ALIGN double buf[kMaxLanes];
  hn::Store(v, d, buf);
  for (std::size_t i = 0; i < hn::Lanes(d); ++i) {
    buf[i] = static_cast<double>(static_cast<float>(buf[i]));
  }
  return hn::Load(d, buf);
#endif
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

HWY_INLINE void point(const BakeLight& l, VD px, VD py, VD pz, VD nx, VD ny, VD nz, Acc& acc) {
  const DD d;
  const VD dx = to_f32(hn::Sub(hn::Set(d, l.x), px));
  const VD dy = to_f32(hn::Sub(hn::Set(d, l.y), py));
  const VD dz = to_f32(hn::Sub(hn::Set(d, l.z), pz));
  const VD dist2 = to_f32(hn::Add(hn::Add(hn::Mul(dz, dz), hn::Mul(dy, dy)), hn::Mul(dx, dx)));
  const VD dist = to_f32(hn::Sqrt(dist2));
  const VD range = hn::Set(d, l.range);
  const MD in_range = hn::Lt(dist, range);
  if (hn::AllFalse(d, in_range)) return;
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
  HWY_ALIGN double buf[6][kMaxLanes];
  HWY_ALIGN double res[3][kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t m = n - i < lanes ? n - i : lanes;
    for (std::size_t j = 0; j < lanes; ++j) {
      const std::size_t v = i + (j < m ? j : 0);
      buf[0][j] = positions[v].x;
      buf[1][j] = positions[v].y;
      buf[2][j] = positions[v].z;
      buf[3][j] = normals[v].x;
      buf[4][j] = normals[v].y;
      buf[5][j] = normals[v].z;
    }
    const VD px = hn::Load(d, buf[0]), py = hn::Load(d, buf[1]), pz = hn::Load(d, buf[2]);
    const VD nx = hn::Load(d, buf[3]), ny = hn::Load(d, buf[4]), nz = hn::Load(d, buf[5]);
    Acc acc{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
    for (std::size_t k = 0; k < count; ++k) {
      if (lights[k].kind == BakeLight::kDirectional) {
        directional(lights[k], nx, ny, nz, acc);
      } else {
        point(lights[k], px, py, pz, nx, ny, nz, acc);
      }
    }
    hn::Store(acc.r, d, res[0]);
    hn::Store(acc.g, d, res[1]);
    hn::Store(acc.b, d, res[2]);
    for (std::size_t j = 0; j < m; ++j) {
      // The lanes hold floats exactly (every value went through to_f32, or is 0).
      out[i + j] = to_rgba8(Rgb{static_cast<float>(res[0][j]), static_cast<float>(res[1][j]),
                                static_cast<float>(res[2][j])});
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
