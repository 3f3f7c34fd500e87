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
/// once per component.

#include "../quat.hpp"
#include "attributes.hpp"
#include "lanes.hpp"
#include "trig.hpp"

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

/// _mm256_permute4x64_pd's immediate that puts source lane l[i] into lane i.
constexpr int lanes_imm(int l0, int l1, int l2, int l3) noexcept {
  return l0 | (l1 << 2) | (l2 << 4) | (l3 << 6);
}

/// −0.0 in the lanes whose bit is set in mask, else +0.0 (for xor).
ORIENT_DETAIL_ALWAYS_INLINE __m256d sign_lanes(int mask) noexcept {
  return _mm256_setr_pd((mask & 1) != 0 ? -0.0 : 0.0, (mask & 2) != 0 ? -0.0 : 0.0,
                        (mask & 4) != 0 ? -0.0 : 0.0, (mask & 8) != 0 ? -0.0 : 0.0);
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
#endif
