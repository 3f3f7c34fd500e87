#pragma once
/// Private: the AVX2 lane types of the batch kernels: f32x8 and f64x4 with their
/// arithmetic, v3 and v4 of lanes, Horner's scheme, and sin and cos of half angles on
/// double lanes.
///
/// Sign bits are built from integers (a -0.0 constant may be folded to +0.0 under
/// -fno-signed-zeros). Every function carries ORIENT_DETAIL_TARGET_AVX2 (detail/platform.hpp),
/// whatever the translation unit's -march, and the batch entry points run this code only after the
/// CPU has said it has AVX2 and FMA (detail/cpu.hpp).

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <type_traits>

#include "platform.hpp"
#include "trig.hpp"

#if ORIENT_DETAIL_BATCH_SIMD
#include <immintrin.h>

namespace orient::detail::batch {

struct f32x8 {
  __m256 v;
  using scalar = float;
  static constexpr std::size_t n = 8;
};
struct f64x4 {
  __m256d v;
  using scalar = double;
  static constexpr std::size_t n = 4;
};
template <class T>
struct lanes_of;
template <>
struct lanes_of<float> {
  using type = f32x8;
  static constexpr std::size_t n = 8;
};
template <>
struct lanes_of<double> {
  using type = f64x4;
  static constexpr std::size_t n = 4;
};
template <class V>
struct tag {
  using type = V;
};

// float lanes
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 splat(float a, f32x8) noexcept {
  return {_mm256_set1_ps(a)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 load(const float* p, f32x8) noexcept {
  return {_mm256_loadu_ps(p)};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store(float* p, f32x8 a) noexcept {
  _mm256_storeu_ps(p, a.v);
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 operator+(f32x8 a, f32x8 b) noexcept {
  return {_mm256_add_ps(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 operator-(f32x8 a, f32x8 b) noexcept {
  return {_mm256_sub_ps(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 operator*(f32x8 a, f32x8 b) noexcept {
  return {_mm256_mul_ps(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 operator/(f32x8 a, f32x8 b) noexcept {
  return {_mm256_div_ps(a.v, b.v)};
}
/// a * b + c, one rounding.
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 fma(f32x8 a, f32x8 b, f32x8 c) noexcept {
  return {_mm256_fmadd_ps(a.v, b.v, c.v)};
}
/// a * b − c, one rounding.
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 fms(f32x8 a, f32x8 b, f32x8 c) noexcept {
  return {_mm256_fmsub_ps(a.v, b.v, c.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 sqrt(f32x8 a) noexcept { return {_mm256_sqrt_ps(a.v)}; }
/// −1 where d < 0 (strictly; −0 and NaN give +1), else +1, as a sign mask to xor with.
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 sign_mask_if_negative(f32x8 d) noexcept {
  return {_mm256_and_ps(_mm256_cmp_ps(d.v, _mm256_setzero_ps(), _CMP_LT_OQ),
                        _mm256_castsi256_ps(_mm256_set1_epi32(INT32_MIN)))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 flip(f32x8 a, f32x8 mask) noexcept {
  return {_mm256_xor_ps(a.v, mask.v)};
}
/// a > b ? x : y per lane.
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 select_gt(f32x8 a, f32x8 b, f32x8 x, f32x8 y) noexcept {
  return {_mm256_blendv_ps(y.v, x.v, _mm256_cmp_ps(a.v, b.v, _CMP_GT_OQ))};
}
/// a >= b ? x : y per lane (y where either is NaN, as the scalar comparison).
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 select_ge(f32x8 a, f32x8 b, f32x8 x, f32x8 y) noexcept {
  return {_mm256_blendv_ps(y.v, x.v, _mm256_cmp_ps(a.v, b.v, _CMP_GE_OQ))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 select_eq(f32x8 a, f32x8 b, f32x8 x, f32x8 y) noexcept {
  return {_mm256_blendv_ps(y.v, x.v, _mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ))};
}
/// True when every lane of t is in [0, 1] (NaN is not).
ORIENT_DETAIL_TARGET_AVX2 inline bool all_unit_interval(f32x8 t) noexcept {
  const __m256 in = _mm256_and_ps(_mm256_cmp_ps(t.v, _mm256_setzero_ps(), _CMP_GE_OQ),
                                  _mm256_cmp_ps(t.v, _mm256_set1_ps(1.0f), _CMP_LE_OQ));
  return _mm256_movemask_ps(in) == 0xff;
}

/// The value as it is, opaque to the optimizer: a product passed through here is rounded
/// on its own and never fused into the next add (FMA contraction).
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 rounded(f32x8 a) noexcept {
  __asm__("" : "+x"(a.v));
  return a;
}

// double lanes
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 rounded(f64x4 a) noexcept {
  __asm__("" : "+x"(a.v));
  return a;
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 splat(double a, f64x4) noexcept {
  return {_mm256_set1_pd(a)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 load(const double* p, f64x4) noexcept {
  return {_mm256_loadu_pd(p)};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store(double* p, f64x4 a) noexcept {
  _mm256_storeu_pd(p, a.v);
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 operator+(f64x4 a, f64x4 b) noexcept {
  return {_mm256_add_pd(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 operator-(f64x4 a, f64x4 b) noexcept {
  return {_mm256_sub_pd(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 operator*(f64x4 a, f64x4 b) noexcept {
  return {_mm256_mul_pd(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 operator/(f64x4 a, f64x4 b) noexcept {
  return {_mm256_div_pd(a.v, b.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 fma(f64x4 a, f64x4 b, f64x4 c) noexcept {
  return {_mm256_fmadd_pd(a.v, b.v, c.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 fms(f64x4 a, f64x4 b, f64x4 c) noexcept {
  return {_mm256_fmsub_pd(a.v, b.v, c.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 sqrt(f64x4 a) noexcept { return {_mm256_sqrt_pd(a.v)}; }
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 sign_mask_if_negative(f64x4 d) noexcept {
  return {_mm256_and_pd(_mm256_cmp_pd(d.v, _mm256_setzero_pd(), _CMP_LT_OQ),
                        _mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MIN)))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 flip(f64x4 a, f64x4 mask) noexcept {
  return {_mm256_xor_pd(a.v, mask.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 select_gt(f64x4 a, f64x4 b, f64x4 x, f64x4 y) noexcept {
  return {_mm256_blendv_pd(y.v, x.v, _mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 select_ge(f64x4 a, f64x4 b, f64x4 x, f64x4 y) noexcept {
  return {_mm256_blendv_pd(y.v, x.v, _mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 select_eq(f64x4 a, f64x4 b, f64x4 x, f64x4 y) noexcept {
  return {_mm256_blendv_pd(y.v, x.v, _mm256_cmp_pd(a.v, b.v, _CMP_EQ_OQ))};
}
ORIENT_DETAIL_TARGET_AVX2 inline bool all_unit_interval(f64x4 t) noexcept {
  const __m256d in = _mm256_and_pd(_mm256_cmp_pd(t.v, _mm256_setzero_pd(), _CMP_GE_OQ),
                                   _mm256_cmp_pd(t.v, _mm256_set1_pd(1.0), _CMP_LE_OQ));
  return _mm256_movemask_pd(in) == 0xf;
}

template <class V>
struct v3 {
  V x, y, z;
};
template <class V>
struct v4 {
  V x, y, z, w;
};

/// c[0] u^(n−1) + ... + c[n−1] on lanes (Horner), the coefficients converted to the lanes'
/// type (float coefficients are exact in double lanes). With m < n, the first m only.
template <std::size_t m = 0, class T, std::size_t n, class V>
ORIENT_DETAIL_TARGET_AVX2 inline V horner_lanes(const T (&c)[n], V u) noexcept {
  constexpr std::size_t used = m == 0 ? n : m;
  static_assert(used >= 1 && used <= n);
  using S = typename V::scalar;
  V r = splat(static_cast<S>(c[0]), V{});
  for (std::size_t i = 1; i < used; ++i) r = fma(r, u, splat(static_cast<S>(c[i]), V{}));
  return r;
}

/// Double-lane helpers of sincos_half.
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 fnma(f64x4 a, f64x4 b, f64x4 c) noexcept {
  return {_mm256_fnmadd_pd(a.v, b.v, c.v)};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 sign_of(f64x4 a) noexcept {
  return {_mm256_and_pd(a.v, _mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MIN)))};
}
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 bit_or(f64x4 a, f64x4 b) noexcept {
  return {_mm256_or_pd(a.v, b.v)};
}
/// The value as it is, opaque to the optimizer where it may reassociate (-ffast-math; as
/// trig.hpp's in_order): x + magic − magic is not folded to x.
ORIENT_DETAIL_TARGET_AVX2 inline f64x4 in_order(f64x4 a) noexcept {
#if ORIENT_DETAIL_REASSOCIATES
  __asm__("" : "+x"(a.v));
#endif
  return a;
}
/// sin and cos of x from those of the reduced argument, sr and cr, and the quadrant k mod 4
/// in the low bits of `shifted`: bit 0 swaps them, bit 1 negates sin, bit 1 of k + 1 cos.
ORIENT_DETAIL_TARGET_AVX2 inline void to_quadrant(f64x4 shifted, f64x4& s, f64x4& c) noexcept {
  const __m256i q = _mm256_castpd_si256(shifted.v);
  const __m256d odd = _mm256_castsi256_pd(_mm256_slli_epi64(q, 63));
  const __m256d sign = _mm256_castsi256_pd(_mm256_set1_epi64x(INT64_MIN));
  const __m256d s_neg = _mm256_and_pd(_mm256_castsi256_pd(_mm256_slli_epi64(q, 62)), sign);
  const __m256d c_neg = _mm256_and_pd(
      _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_add_epi64(q, _mm256_set1_epi64x(1)), 62)), sign);
  const __m256d sr = s.v, cr = c.v;
  s.v = _mm256_xor_pd(_mm256_blendv_pd(sr, cr, odd), s_neg);
  c.v = _mm256_xor_pd(_mm256_blendv_pd(cr, sr, odd), c_neg);
}

template <class D>
struct sc_lanes {
  D s, c;
};
/// sin and cos of the half angles x (double lanes, each |x| ≤ 1e5) with the polynomials of
/// T: trig.hpp's sincos_reduced of double lane-wise (float's polynomials are short and far
/// more accurate than a float result needs).
template <class T, class D>
ORIENT_DETAIL_TARGET_AVX2 inline sc_lanes<D> sincos_half(D x) noexcept {
  using P = trig_poly<double>;
  const D magic = splat(P::round_magic, D{});
  const D shifted = in_order(fma(x, splat(0.636619772367581343075535053490057448, D{}), magic));
  const D k = shifted - magic;
  D r = fnma(k, splat(P::pio2_1, D{}), x);  // exact
  r = fnma(k, splat(P::pio2_2, D{}), r);    // exact
  r = fnma(k, splat(P::pio2_3, D{}), r);    // in [−π/4, π/4] + tiny
  const D u = r * r;
  // sin r = r + r u Q(u), the last coefficient being 1 in double: one rounding at the end
  // (r · (1 + u Q(u)) rounds twice, up to 1 ε instead of 0.5). r's sign bit put back:
  // −0 + (+0) would give sin(−0) = +0 (sincos_quadrant does the same).
  constexpr std::size_t ns = std::size(trig_poly<T>::sin_c);
  static_assert(static_cast<double>(trig_poly<T>::sin_c[ns - 1]) == 1.0);
  D s = bit_or(fma(r * u, horner_lanes<ns - 1>(trig_poly<T>::sin_c, u), r), sign_of(r));
  D c;
  if constexpr (std::is_same_v<T, double>) {
    // cos r = (1 − u/2) + u e + u² R(u) (the coefficient of u is −1/2 + e, e =
    // cos_u_excess), with 1 − r²/2 carried exactly: its rounding error and that of r² go
    // into the small terms, so the last add is the one rounding that counts, and e is
    // kept unrounded (Horner's 1 + u (c + ...), with c = −1/2 − 1.1e-16 as stored,
    // reaches 1.13 ulp on [0.7, 1]; this, 0.6).
    constexpr std::size_t nc = std::size(trig_poly<double>::cos_c);
    static_assert(trig_poly<double>::cos_c[nc - 1] == 1.0);
    const D one = splat(1.0, D{}), half = splat(0.5, D{});
    const D u_low = fms(r, r, u);  // r² = u + u_low exactly
    const D hu = half * u;
    const D w = one - hu;
    const D w_error = (one - w) - hu;  // exact
    const D low = fma(splat(trig_poly<double>::cos_u_excess, D{}), u, fnma(half, u_low, w_error));
    c = w + fma(u * u, horner_lanes<nc - 2>(trig_poly<double>::cos_c, u), low);
  } else {
    c = horner_lanes(trig_poly<T>::cos_c, u);
  }
  to_quadrant(shifted, s, c);
  return {s, c};
}

}  // namespace orient::detail::batch
#endif  // ORIENT_DETAIL_BATCH_SIMD
