#pragma once
/// Euler angles to a quaternion for one float or double triple on SIMD lanes, used by
/// euler.hpp when the build targets AVX2 and FMA (-march=x86-64-v3, haswell or later,
/// native on a recent x86-64). The three half angles sit in one register of doubles (float
/// input too), are reduced by π/2 and go through the sin and cos polynomials of their type
/// together, and the two quaternion products are lane-wise: about 85 instructions for the
/// whole double conversion, loads and range check included (g++ -O3 -march=x86-64-v3),
/// where the scalar code runs the reduction and both polynomials once per angle. Angles
/// beyond the reduction's range (|a/2| > 1e5), infinity and NaN take the scalar code (one
/// predictable branch for the three). float results are computed in double and rounded
/// once per component. In x86-64 builds without AVX2 and FMA, float conversions take the
/// four float lanes of SSE2 instead (the second part below).

#include "../quat.hpp"
#include "attributes.hpp"
#include "lanes.hpp"
#include "trig.hpp"

namespace orient::detail {

/// _mm256_permute4x64_pd's and _mm_shuffle_ps's immediate that puts source lane l[i] into
/// lane i.
constexpr int lanes_imm(int l0, int l1, int l2, int l3) noexcept {
  return l0 | (l1 << 2) | (l2 << 4) | (l3 << 6);
}

/// The lane moves of the two products in extrinsic_to_quat, for lanes [x, y, z, w] (axis
/// 0, 1, 2, and 3 for w). p = q_J(a2) q_I(a1): w = c2 c1, I: c2 s1, J: c1 s2, M: ±s2 s1,
/// as a ⊙ b with a and b picked from cs = [c1, s1, c2, s2]. q = [c3, s3 e_K] p: w = c3 pw −
/// s3 pK, K: c3 pK + s3 pw, K1: c3 pK1 − s3 pK2, K2: c3 pK2 + s3 pK1 (K1 = K + 1, K2 = K + 2
/// mod 3), so `turned` moves pK to w, pw to K, pK2 to K1 and pK1 to K2.
template <int I, int J, int K>
struct euler_product_lanes {
  static constexpr int M = 3 - I - J;  // the axis not in {I, J}
  static constexpr int K1 = (K + 1) % 3, K2 = (K + 2) % 3;
  static constexpr int c1 = 0, s1 = 1, c2 = 2, s2 = 3;
  static constexpr int pick_a(int lane) {
    return lane == 3 || lane == I ? c2 : lane == J ? c1 : s2;
  }
  static constexpr int pick_b(int lane) { return lane == 3 ? c1 : lane == J ? s2 : s1; }
  static constexpr int source(int lane) {
    return lane == 3 ? K : lane == K ? 3 : lane == K1 ? K2 : K1;
  }
  static constexpr int a = lanes_imm(pick_a(0), pick_a(1), pick_a(2), pick_a(3));
  static constexpr int b = lanes_imm(pick_b(0), pick_b(1), pick_b(2), pick_b(3));
  static constexpr int turned = lanes_imm(source(0), source(1), source(2), source(3));
  static constexpr int p_sign = J == (I + 1) % 3 ? 1 << M : 0;  // (I, J, M) even: −s2 s1
  static constexpr int s3_sign = (1 << K1) | 8;
};

}  // namespace orient::detail

#if defined(__AVX2__) && defined(__FMA__) && (defined(__GNUC__) || defined(__clang__))
#define ORIENT_DETAIL_EULER_SIMD 1
#include <immintrin.h>

namespace orient::detail {

/// Sines and cosines on four lanes.
struct euler_lanes {
  __m256d s, c;
};

/// sin and cos of the half angles x (every lane within ±reduce_limit of double), with the
/// polynomials of T: lanes.hpp's sincos_half, which batch.hpp's Euler loops use too.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE euler_lanes sincos_lanes(__m256d x) noexcept {
  const batch::sc_lanes<batch::f64x4> h = batch::sincos_half<T>(batch::f64x4{x});
  return {h.s.v, h.c.v};
}

/// −0.0 in the lanes whose bit is set in mask, else +0.0 (for xor).
ORIENT_DETAIL_ALWAYS_INLINE __m256d sign_lanes(int mask) noexcept {
  return _mm256_setr_pd((mask & 1) != 0 ? -0.0 : 0.0, (mask & 2) != 0 ? -0.0 : 0.0,
                        (mask & 4) != 0 ? -0.0 : 0.0, (mask & 8) != 0 ? -0.0 : 0.0);
}

/// q_K(a3) · q_J(a2) · q_I(a1) (extrinsic_to_quat) as [x, y, z, w] on lanes, or false when
/// an angle is out of the reduction's range (or infinite, or NaN): the caller then takes
/// the scalar code. `half` holds the half angles as [a1, a3, a2, 0] / 2, so that one unpack
/// gives [c1, s1, c2, s2] and lane 1 holds the third angle.
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_lanes(__m256d half, __m256d& out) noexcept {
  const __m256d magnitude = _mm256_andnot_pd(_mm256_set1_pd(-0.0), half);
  const __m256d in_range =
      _mm256_cmp_pd(magnitude, _mm256_set1_pd(trig_poly<double>::reduce_limit), _CMP_LE_OQ);
  if (__builtin_expect(_mm256_movemask_pd(in_range) != 0xF, 0)) return false;
  const euler_lanes h = sincos_lanes<T>(half);
  using L = euler_product_lanes<I, J, K>;
  // cs = [c1, s1, c2, s2]; p = q_J(a2) q_I(a1) = a ⊙ b with a sign, on [x, y, z, w].
  const __m256d cs = _mm256_unpacklo_pd(h.c, h.s);
  const __m256d a = _mm256_permute4x64_pd(cs, L::a);
  const __m256d b = _mm256_permute4x64_pd(cs, L::b);
  const __m256d p = _mm256_xor_pd(_mm256_mul_pd(a, b), sign_lanes(L::p_sign));
  // q = [c3, s3 e_K] p = c3 p + (±s3) ⊙ (p on permuted lanes).
  const __m256d c3 = _mm256_permute4x64_pd(h.c, lanes_imm(1, 1, 1, 1));
  const __m256d s3 =
      _mm256_xor_pd(_mm256_permute4x64_pd(h.s, lanes_imm(1, 1, 1, 1)), sign_lanes(L::s3_sign));
  const __m256d turned = _mm256_permute4x64_pd(p, L::turned);
  out = _mm256_fmadd_pd(c3, p, _mm256_mul_pd(s3, turned));
  return true;
}

/// [a, b, c, 0] in double lanes, and four double lanes stored as quat<T>'s x, y, z, w.
ORIENT_DETAIL_ALWAYS_INLINE __m256d to_lanes(double a, double b, double c) noexcept {
  return _mm256_setr_pd(a, b, c, 0.0);
}
ORIENT_DETAIL_ALWAYS_INLINE __m256d to_lanes(float a, float b, float c) noexcept {
  return _mm256_cvtps_pd(_mm_setr_ps(a, b, c, 0.0f));
}
ORIENT_DETAIL_ALWAYS_INLINE void store_lanes(__m256d v, quat<double>& q) noexcept {
  static_assert(sizeof(quat<double>) == 4 * sizeof(double));
  _mm256_storeu_pd(&q.x, v);
}
ORIENT_DETAIL_ALWAYS_INLINE void store_lanes(__m256d v, quat<float>& q) noexcept {
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  _mm_storeu_ps(&q.x, _mm256_cvtpd_ps(v));
}

/// extrinsic_to_quat<I, J, K>(a1, a2, a3) for float and double into q, or false (q
/// untouched) when an angle is beyond |a/2| ≤ 1e5, infinite or NaN.
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_simd(T a1, T a2, T a3, quat<T>& q) noexcept {
  __m256d r;
  if (!extrinsic_to_quat_lanes<I, J, K, T>(_mm256_mul_pd(to_lanes(a1, a3, a2), _mm256_set1_pd(0.5)),
                                           r))
    return false;
  store_lanes(r, q);
  return true;
}

}  // namespace orient::detail

#elif defined(__SSE2__) && defined(__SSE2_MATH__) && (defined(__GNUC__) || defined(__clang__))
// Builds without AVX2 and FMA (the x86-64 default): float only, on the four float lanes
// that SSE2 always has. The three half angles go through trig.hpp's float reduction and
// polynomials together, with sincos_reduced's operations in its order, and the two
// products are lane-wise. Without FMA (SSE2 has none, and then neither has the scalar
// code) the result is extrinsic_to_quat's to the bit wherever each |a/2| ≤ 8192, the
// range in which the scalar code takes the polynomials too; a build with FMA but not AVX2
// may contract the scalar code's steps, within its bound. The scalar code runs the
// reduction and both polynomials once per angle:
// a loop of float to_quat(rpy) at -O2 took 15.4 ns per conversion with g++ and 16.2 with
// clang++, on these lanes 9.5 and 8.7 (GLM's sinf/cosf loop 11.1 and 14.2). double stays
// scalar: it is already 0.76 of GLM's time with g++ -O2 (GLM's double sin and cos cost more).
#define ORIENT_DETAIL_EULER_SSE2 1
#include <emmintrin.h>

namespace orient::detail {

/// −0.0f in the lanes whose bit is set in mask, else +0.0f (for xor).
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_sign_lanes(int mask) noexcept {
  return _mm_setr_ps((mask & 1) != 0 ? -0.0f : 0.0f, (mask & 2) != 0 ? -0.0f : 0.0f,
                     (mask & 4) != 0 ? -0.0f : 0.0f, (mask & 8) != 0 ? -0.0f : 0.0f);
}

/// c[0] u^(m−1) + ... + c[m−1] lane-wise, eval_poly's Horner steps (m = 0: all of c).
template <std::size_t m = 0, std::size_t n>
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_poly(const float (&c)[n], __m128 u) noexcept {
  constexpr std::size_t used = m == 0 ? n : m;
  __m128 r = _mm_set1_ps(c[0]);
  for (std::size_t i = 1; i < used; ++i) r = _mm_add_ps(_mm_mul_ps(r, u), _mm_set1_ps(c[i]));
  return r;
}

/// extrinsic_to_quat<I, J, K>(a1, a2, a3) for float into q, or false (q untouched) when
/// an angle is beyond |a/2| ≤ 8192 (float's reduction limit), infinite or NaN.
template <int I, int J, int K>
ORIENT_DETAIL_ALWAYS_INLINE bool extrinsic_to_quat_sse2(float a1, float a2, float a3,
                                                        quat<float>& q) noexcept {
  using P = trig_poly<float>;
  const __m128 x = _mm_mul_ps(_mm_setr_ps(a1, a2, a3, 0.0f), _mm_set1_ps(0.5f));
  const __m128 sign = _mm_set1_ps(-0.0f);
  const __m128 in_range = _mm_cmple_ps(_mm_andnot_ps(sign, x), _mm_set1_ps(P::reduce_limit));
  if (__builtin_expect(_mm_movemask_ps(in_range) != 0xF, 0)) return false;
  // sincos_reduced: k = round(2x/π) by the magic constant, whose low bits then hold k
  // mod 4; r = x − k π/2 in three parts.
  const __m128 magic = _mm_set1_ps(P::round_magic);
  const __m128 shifted = _mm_add_ps(
      _mm_mul_ps(x, _mm_set1_ps(static_cast<float>(0.636619772367581343075535053490057448L))),
      magic);
  const __m128 k = _mm_sub_ps(shifted, magic);
  __m128 r = _mm_sub_ps(x, _mm_mul_ps(k, _mm_set1_ps(P::pio2_1)));
  r = _mm_sub_ps(r, _mm_mul_ps(k, _mm_set1_ps(P::pio2_2)));
  r = _mm_sub_ps(r, _mm_mul_ps(k, _mm_set1_ps(P::pio2_3)));
  // sincos_quadrant: sin r = r + r u Q(u) with r's sign bit put back, cos r = C(u).
  const __m128 u = _mm_mul_ps(r, r);
  constexpr std::size_t ns = sizeof(P::sin_c) / sizeof(float);
  static_assert(P::sin_c[ns - 1] == 1.0f);
  __m128 s = _mm_add_ps(r, _mm_mul_ps(_mm_mul_ps(r, u), sse_poly<ns - 1>(P::sin_c, u)));
  s = _mm_or_ps(s, _mm_and_ps(r, sign));
  __m128 c = sse_poly(P::cos_c, u);
  // Odd quadrants swap sin and cos; bit 1 of k negates sin, bit 1 of k + 1 cos.
  const __m128i kq = _mm_castps_si128(shifted);
  const __m128 odd = _mm_castsi128_ps(_mm_srai_epi32(_mm_slli_epi32(kq, 31), 31));
  const __m128 swap = _mm_and_ps(_mm_xor_ps(s, c), odd);
  const __m128 s_neg = _mm_and_ps(_mm_castsi128_ps(_mm_slli_epi32(kq, 30)), sign);
  const __m128 c_neg =
      _mm_and_ps(_mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(kq, _mm_set1_epi32(1)), 30)), sign);
  s = _mm_xor_ps(_mm_xor_ps(s, swap), s_neg);
  c = _mm_xor_ps(_mm_xor_ps(c, swap), c_neg);
  // cs = [c1, s1, c2, s2]; p = q_J(a2) q_I(a1) = a ⊙ b with a sign; q = c3 p + (±s3) ⊙
  // (p on permuted lanes), each lane the scalar code's products and sum.
  using L = euler_product_lanes<I, J, K>;
  constexpr int third = lanes_imm(2, 2, 2, 2);  // c3 or s3 in every lane
  const __m128 cs = _mm_unpacklo_ps(c, s);
  const __m128 p =
      _mm_xor_ps(_mm_mul_ps(_mm_shuffle_ps(cs, cs, L::a), _mm_shuffle_ps(cs, cs, L::b)),
                 sse_sign_lanes(L::p_sign));
  const __m128 c3 = _mm_shuffle_ps(c, c, third);
  const __m128 s3 = _mm_xor_ps(_mm_shuffle_ps(s, s, third), sse_sign_lanes(L::s3_sign));
  const __m128 turned = _mm_shuffle_ps(p, p, L::turned);
  static_assert(sizeof(quat<float>) == 4 * sizeof(float));
  _mm_storeu_ps(&q.x, _mm_add_ps(_mm_mul_ps(c3, p), _mm_mul_ps(s3, turned)));
  return true;
}

}  // namespace orient::detail
#endif
