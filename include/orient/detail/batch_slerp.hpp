#pragma once
/// Private: the batch slerp and slerp_fast kernels: the scalar functions, the lane
/// functions (the method is below) and the AVX2 loops over SoA and AoS arrays.

#include <cstddef>
#include <cstring>

#include "../interpolate.hpp"
#include "../quat.hpp"
#include "batch_layout.hpp"
#include "coefficients.hpp"
#include "lanes.hpp"
#include "platform.hpp"

namespace orient::detail::batch {

// ---------------------------------------------------------------------------------------
// The slerp kernel on SIMD lanes (below), for t in [0, 1].
//
// d = dot(a, b); b' = −b when d < 0. With the chord lengths s = |a − b'| = 2 sin(θ/2) and
// c = |a + b'| = 2 cos(θ/2) (both accurate; no acos of a rounded dot), θ = 2 atan(s/c)
// ∈ [0, π/2], where s/c ∈ [0, 1] and c ≥ √2. The weights are written with sinc so that
// θ → 0 needs no branch: w0 = (1−t)·sinc((1−t)θ)·(θ/sin θ), w1 = t·sinc(tθ)·(θ/sin θ), and
// θ/sin θ needs no third polynomial: sin θ = 2 sin(θ/2) cos(θ/2) = 2sc/(s² + c²), so it is
// (s² + c²)·θ/(2sc), or (s² + c²)·A/c² with A = atan(r)/r below the cut (θ = 2rA there,
// r = s/c), which is 1 at θ = 0. A common factor of both weights changes the length of the
// result, not its direction. t = 0 and t = 1 select the weights 1 and 0, so they give a
// and b' bit for bit.
// atan is reduced to |r| ≤ tan(π/8) (r = (x − 1)/(x + 1) + π/4 above it) and both atan(r)/r
// and sinc are polynomials in the square, Chebyshev fits on the whole reduced domain.
// With the coefficients as stored (test_batch measures them against long double):
// float |error| ≤ 1.3e-9 (atan, degree 5) and 9.0e-9 (sinc on [0, π/2], degree 4);
// double 4.2e-18 (atan, degree 11) and 1.6e-17 (sinc, degree 8), all far below ε. Lanes
// with t outside [0, 1] (tθ leaves the sinc domain), and the scalar path, use
// orient::slerp.
// ---------------------------------------------------------------------------------------

/// The polynomials (detail/coefficients.hpp, generated): float's atan is trig.hpp's.
template <class T>
struct poly;
template <>
struct poly<float> {
  static constexpr std::size_t atan_n = 6, sinc_n = 5;
  static constexpr const float (&atan_c)[atan_n] = atan_poly<float>::c;
  static constexpr const float (&sinc_c)[sinc_n] = sinc_poly<float>::c;
};
template <>
struct poly<double> {
  static constexpr std::size_t atan_n = 12, sinc_n = 9;
  static constexpr const double (&atan_c)[atan_n] = batch_atan_poly<double>::c;
  static constexpr const double (&sinc_c)[sinc_n] = sinc_poly<double>::c;
};

/// The scalar path, the lanes the kernel cannot take (t outside [0, 1]) and long double:
/// orient::slerp itself, so batch_path::scalar gives slerp's results bit for bit.
template <class T>
quat<T> slerp_one(const quat<T>& a, const quat<T>& b, T t) noexcept {
  return orient::slerp(a, b, t);
}

/// The two batch slerps as kernels for the loops: the scalar function (the scalar path,
/// and the lanes the lane function cannot take) and whether the lane function needs t in
/// [0, 1]. The lane functions are lane_kernel<K> (AVX2 code below).
struct accurate_kernel {
  static constexpr bool unit_t_only = true;
  template <class T>
  static quat<T> one(const quat<T>& a, const quat<T>& b, T t) noexcept {
    return slerp_one(a, b, t);
  }
};
struct fast_kernel {
  static constexpr bool unit_t_only = false;
  template <class T>
  static quat<T> one(const quat<T>& a, const quat<T>& b, T t) noexcept {
    return orient::slerp_fast(a, b, t);
  }
};

#if ORIENT_DETAIL_BATCH_SIMD
/// dot(a, b) without FMA (each product rounded on its own, as plain scalar code does), so
/// that an exactly orthogonal pair gives d = 0 and keeps b, as slerp and slerp_fast do.
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline V dot_unfused(const v4<V>& a, const v4<V>& b) noexcept {
  return ((rounded(a.x * b.x) + rounded(a.y * b.y)) + rounded(a.z * b.z)) + rounded(a.w * b.w);
}

/// slerp_one on lanes in two parts, for the blocked loops (below): the angle, which ends in
/// the square roots, the division and the atan polynomial, and the weights and the result.
template <class V>
struct slerp_angle {
  V flip_mask;       // −0 where dot(a, b) < 0 (b is negated there), else +0
  V theta;           // the angle between a and ±b
  V theta_over_sin;  // θ / sin θ
};
template <class T, class V>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE slerp_angle<V> slerp_angle_lanes(
    const v4<V>& a, const v4<V>& b0) noexcept {
  const V m = sign_mask_if_negative(dot_unfused(a, b0));
  const v4<V> b{flip(b0.x, m), flip(b0.y, m), flip(b0.z, m), flip(b0.w, m)};
  const V mx = a.x - b.x, my = a.y - b.y, mz = a.z - b.z, mw = a.w - b.w;
  const V px = a.x + b.x, py = a.y + b.y, pz = a.z + b.z, pw = a.w + b.w;
  const V s2 = fma(mx, mx, fma(my, my, fma(mz, mz, mw * mw)));
  const V c2 = fma(px, px, fma(py, py, fma(pz, pz, pw * pw)));
  const V sq = sqrt(s2), cq = sqrt(c2);
  const V sc = sq * cq, sum = s2 + c2, two_sc = sc + sc;
  const V cut = c2 * splat(T(0.17157287525380990239), V{});
  const V r = select_gt(s2, cut, sq - cq, sq) / select_gt(s2, cut, sq + cq, cq);
  const V off = select_gt(s2, cut, splat(T(0.78539816339744830962), V{}), splat(T(0), V{}));
  const V at = horner_lanes(poly<T>::atan_c, r * r);
  const V half = fma(r, at, off);
  const V theta = half + half;
  const V theta_over_sin = sum * select_gt(s2, cut, theta, at) / select_gt(s2, cut, two_sc, c2);
  return {m, theta, theta_over_sin};
}
template <class T, class V>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE v4<V> slerp_weights_lanes(
    const v4<V>& a, const v4<V>& b0, const slerp_angle<V>& g, V t) noexcept {
  const V m = g.flip_mask;
  const v4<V> b{flip(b0.x, m), flip(b0.y, m), flip(b0.z, m), flip(b0.w, m)};
  const V one = splat(T(1), V{}), zero = splat(T(0), V{});
  const V u = one - t;
  const V x0 = u * g.theta, x1 = t * g.theta;
  const V w0 =
      select_eq(t, zero, one, u * horner_lanes(poly<T>::sinc_c, x0 * x0) * g.theta_over_sin);
  const V w1 =
      select_eq(u, zero, one, t * horner_lanes(poly<T>::sinc_c, x1 * x1) * g.theta_over_sin);
  return {fma(w0, a.x, w1 * b.x), fma(w0, a.y, w1 * b.y), fma(w0, a.z, w1 * b.z),
          fma(w0, a.w, w1 * b.w)};
}
/// slerp_one on lanes, for t in [0, 1] in every lane (the caller checks).
template <class T, class V>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE v4<V> slerp_lanes(const v4<V>& a,
                                                                        const v4<V>& b0,
                                                                        V t) noexcept {
  return slerp_weights_lanes<T>(a, b0, slerp_angle_lanes<T>(a, b0), t);
}

/// r·x^(I+1) + c[I]x^I + ... + c[0] on lanes: Horner's steps written out at compile time
/// (g++ -O2 does not unroll the equivalent loop over a pointer, which then reloads and
/// broadcasts a coefficient per step).
template <int I, class T, class V>
ORIENT_DETAIL_TARGET_AVX2 inline V horner_steps(const T* c, V x, V r) noexcept {
  if constexpr (I < 0) {
    return r;
  } else {
    return horner_steps<I - 1>(c, x, fma(r, x, splat(c[I], V{})));
  }
}
/// c[0] + c[1]x + ... + c[N−1]x^(N−1) on lanes (Horner: the lanes are independent, so
/// the short chains of Estrin's form buy nothing here and cost multiplies).
template <int N, class T, class V>
ORIENT_DETAIL_TARGET_AVX2 inline V horner_n(const T* c, V x) noexcept {
  return horner_steps<N - 2>(c, x, splat(c[N - 1], V{}));
}

/// orient::slerp_fast on lanes, any t: the same formula with the same polynomials
/// (detail::slerp_fast_table: θ² = y·g(y) with y = 1 − |dot|, the weights s·S(s²θ²) and
/// t·S(t²θ²), the scale from r(θ²) ≈ θ/sin θ and one Newton step on the scalar
/// |a q0 + b q1'|²), evaluated by Horner's rule with FMA instead of Estrin's form, so the
/// results differ from slerp_fast's by rounding only.
template <class T, class V>
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> slerp_fast_lanes(const v4<V>& a, const v4<V>& b,
                                                        V t) noexcept {
  using K = detail::slerp_fast_table<T>;
  const K& k = detail::slerp_fast_coeffs<T>;
  const V d = dot_unfused(a, b);
  const V m = sign_mask_if_negative(d);
  const V one = splat(T(1), V{});
  const V c = flip(d, m);  // cos θ ∈ [0, 1 + a few ulps]
  const V y = one - c;
  const V u = y * horner_n<K::ng>(k.g, y);  // θ²
  const V s = one - t;
  const V wa = s * horner_n<K::ns>(k.s, (s * s) * u);  // sin(sθ)/θ
  const V wb = t * horner_n<K::ns>(k.s, (t * t) * u);  // sin(tθ)/θ
  const V r = horner_n<K::nr>(k.r, u);                 // ≈ θ/sin θ
  const V e = fma(wa, wa, wb * fma(wa + wa, c, wb)) * (r * r);
  const V f = r * fms(splat(T(-0.5), V{}), e, splat(T(-1.5), V{}));  // r·(1.5 − e/2)
  const V w0 = wa * f, w1 = flip(wb * f, m);
  return {fma(w0, a.x, w1 * b.x), fma(w0, a.y, w1 * b.y), fma(w0, a.z, w1 * b.z),
          fma(w0, a.w, w1 * b.w)};
}

/// The lane function of each kernel (kernels: below, outside the AVX2 code).
template <class K>
struct lane_kernel;
template <>
struct lane_kernel<accurate_kernel> {
  template <class T, class V>
  ORIENT_DETAIL_TARGET_AVX2 static v4<V> lanes(const v4<V>& a, const v4<V>& b, V t) noexcept {
    return slerp_lanes<T>(a, b, t);
  }
};
template <>
struct lane_kernel<fast_kernel> {
  template <class T, class V>
  ORIENT_DETAIL_TARGET_AVX2 static v4<V> lanes(const v4<V>& a, const v4<V>& b, V t) noexcept {
    return slerp_fast_lanes<T>(a, b, t);
  }
};

/// The t of the register at i: t[i..] (t_step = 1) or the one t (t_step = 0).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE V t_lanes(const T* t, std::size_t t_step,
                                                                std::size_t i) noexcept {
  return t_step ? load(t + i, V{}) : splat(*t, V{});
}
/// True when every t of the `vectors` registers from i is in [0, 1].
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline bool t_in_unit_interval(const T* t, std::size_t t_step,
                                                         std::size_t i,
                                                         std::size_t vectors) noexcept {
  if (!t_step) return all_unit_interval(splat(*t, V{}));
  bool in = true;
  for (std::size_t j = 0; j < vectors; ++j)
    in = in && all_unit_interval(load(t + i + j * V::n, V{}));
  return in;
}

// The slerp loops, AoS and SoA alike (a register holds L = V::n pairs):
// 1. the accurate kernel in blocks of 8 registers, in two passes: the angles of all 8
//    (the chain through the square roots, the division and the atan polynomial), then
//    the weights and results of all 8. One register's whole chain is about 185 cycles in
//    double, more than the out-of-order window overlaps across loop steps, while its
//    arithmetic needs about a third of that; two shorter loops overlap better
//    (docs/performance.md has the figures). AoS keeps the transposed a and b for the
//    second pass. float SoA measured slower that way and skips this loop;
// 2. two registers per step, whose chains interleave;
// 3. one register per step;
// 4. the last pairs, through one register on a padded copy.
// Every lane performs slerp_lanes' operations, so a pair gets the same bits in every loop.
// A block or step with a t outside [0, 1] goes through the one-register step, which takes
// such lanes through the scalar function, and the loop goes on.
inline constexpr std::size_t slerp_block = 8;

/// Step 3 for AoS pairs: one register at i.
template <class V, class K, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void slerp_aos_register(
    const quat<T>* a, const quat<T>* b, const T* t, std::size_t t_step, quat<T>* out,
    std::size_t i) noexcept {
  constexpr std::size_t L = V::n;
  const V tv = t_lanes<V>(t, t_step, i);
  if (!K::unit_t_only || all_unit_interval(tv)) {
    store_aos(out + i,
              lane_kernel<K>::template lanes<T>(load_aos(a + i, V{}), load_aos(b + i, V{}), tv));
  } else {
    for (std::size_t k = i; k < i + L; ++k) out[k] = K::one(a[k], b[k], t[k * t_step]);
  }
}

/// Slerp (kernel K) of AoS pairs; t is one value (t_step = 0) or an array (t_step = 1).
template <class V, class K, class T>
ORIENT_DETAIL_TARGET_AVX2 void slerp_aos_simd(const quat<T>* a, const quat<T>* b, const T* t,
                                              std::size_t t_step, quat<T>* out,
                                              std::size_t n) noexcept {
  constexpr std::size_t L = V::n, B = slerp_block;
  std::size_t i = 0;
  if constexpr (std::is_same_v<K, accurate_kernel>) {
    for (; i + B * L <= n; i += B * L) {
      if (!t_in_unit_interval<V>(t, t_step, i, B)) {
        for (std::size_t j = 0; j < B; ++j)
          slerp_aos_register<V, K>(a, b, t, t_step, out, i + j * L);
        continue;
      }
      v4<V> ab[B], bb[B];
      slerp_angle<V> angle[B];
      for (std::size_t j = 0; j < B; ++j) {
        ab[j] = load_aos(a + i + j * L, V{}), bb[j] = load_aos(b + i + j * L, V{});
        angle[j] = slerp_angle_lanes<T>(ab[j], bb[j]);
      }
      for (std::size_t j = 0; j < B; ++j)
        store_aos(out + i + j * L,
                  slerp_weights_lanes<T>(ab[j], bb[j], angle[j], t_lanes<V>(t, t_step, i + j * L)));
    }
  }
  for (; i + 2 * L <= n; i += 2 * L) {
    if (K::unit_t_only && !t_in_unit_interval<V>(t, t_step, i, 2)) {
      slerp_aos_register<V, K>(a, b, t, t_step, out, i);
      slerp_aos_register<V, K>(a, b, t, t_step, out, i + L);
      continue;
    }
    const v4<V> a0 = load_aos(a + i, V{}), b0 = load_aos(b + i, V{});
    const v4<V> a1 = load_aos(a + i + L, V{}), b1 = load_aos(b + i + L, V{});
    const v4<V> r0 = lane_kernel<K>::template lanes<T>(a0, b0, t_lanes<V>(t, t_step, i));
    const v4<V> r1 = lane_kernel<K>::template lanes<T>(a1, b1, t_lanes<V>(t, t_step, i + L));
    store_aos(out + i, r0), store_aos(out + i + L, r1);
  }
  for (; i + L <= n; i += L) slerp_aos_register<V, K>(a, b, t, t_step, out, i);
  if (i == n) return;
  quat<T> ab[L], bb[L], ob[L];
  T tb[L] = {};
  const std::size_t m = n - i;
  std::memcpy(static_cast<void*>(ab), a + i, m * sizeof(quat<T>));
  std::memcpy(static_cast<void*>(bb), b + i, m * sizeof(quat<T>));
  for (std::size_t k = 0; k < m; ++k) tb[k] = t[(i + k) * t_step];
  slerp_aos_register<V, K>(ab, bb, tb, 1, ob, 0);
  std::memcpy(static_cast<void*>(out + i), ob, m * sizeof(quat<T>));
}

/// Step 3 for SoA pairs: one register at i.
template <class V, class K, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void slerp_soa_register(
    const T* const a[4], const T* const b[4], const T* t, std::size_t t_step, T* const o[4],
    std::size_t i) noexcept {
  constexpr std::size_t L = V::n;
  const V tv = t_lanes<V>(t, t_step, i);
  if (!K::unit_t_only || all_unit_interval(tv)) {
    store_soa(o, i,
              lane_kernel<K>::template lanes<T>(load_soa(a, i, V{}), load_soa(b, i, V{}), tv));
  } else {
    for (std::size_t k = i; k < i + L; ++k) {
      const quat<T> r =
          K::one(quat<T>::from_xyzw(a[0][k], a[1][k], a[2][k], a[3][k]),
                 quat<T>::from_xyzw(b[0][k], b[1][k], b[2][k], b[3][k]), t[k * t_step]);
      o[0][k] = r.x, o[1][k] = r.y, o[2][k] = r.z, o[3][k] = r.w;
    }
  }
}

/// Slerp (kernel K) of SoA pairs; t_step as above. o may be a or b: each step reads its
/// own lanes before it stores them.
template <class V, class K, class T>
ORIENT_DETAIL_TARGET_AVX2 void slerp_soa_simd(const T* const a[4], const T* const b[4], const T* t,
                                              std::size_t t_step, T* const o[4],
                                              std::size_t n) noexcept {
  constexpr std::size_t L = V::n, B = slerp_block;
  std::size_t i = 0;
  if constexpr (std::is_same_v<K, accurate_kernel> && std::is_same_v<T, double>) {
    for (; i + B * L <= n; i += B * L) {
      if (!t_in_unit_interval<V>(t, t_step, i, B)) {
        for (std::size_t j = 0; j < B; ++j) slerp_soa_register<V, K>(a, b, t, t_step, o, i + j * L);
        continue;
      }
      slerp_angle<V> angle[B];
      for (std::size_t j = 0; j < B; ++j)
        angle[j] = slerp_angle_lanes<T>(load_soa(a, i + j * L, V{}), load_soa(b, i + j * L, V{}));
      for (std::size_t j = 0; j < B; ++j)
        store_soa(o, i + j * L,
                  slerp_weights_lanes<T>(load_soa(a, i + j * L, V{}), load_soa(b, i + j * L, V{}),
                                         angle[j], t_lanes<V>(t, t_step, i + j * L)));
    }
  }
  // (Loading the next two registers before storing these, as the rotate loops do against
  // 4K aliasing, measured slower here: registers spill.)
  for (; i + 2 * L <= n; i += 2 * L) {
    if (K::unit_t_only && !t_in_unit_interval<V>(t, t_step, i, 2)) {
      slerp_soa_register<V, K>(a, b, t, t_step, o, i);
      slerp_soa_register<V, K>(a, b, t, t_step, o, i + L);
      continue;
    }
    const v4<V> a0 = load_soa(a, i, V{}), b0 = load_soa(b, i, V{});
    const v4<V> a1 = load_soa(a, i + L, V{}), b1 = load_soa(b, i + L, V{});
    const v4<V> r0 = lane_kernel<K>::template lanes<T>(a0, b0, t_lanes<V>(t, t_step, i));
    const v4<V> r1 = lane_kernel<K>::template lanes<T>(a1, b1, t_lanes<V>(t, t_step, i + L));
    store_soa(o, i, r0), store_soa(o, i + L, r1);
  }
  for (; i + L <= n; i += L) slerp_soa_register<V, K>(a, b, t, t_step, o, i);
  if (i == n) return;
  quat<T> ab[L], bb[L], ob[L];
  T tb[L] = {};
  const std::size_t m = n - i;
  for (std::size_t k = 0; k < m; ++k) {
    ab[k] = quat<T>::from_xyzw(a[0][i + k], a[1][i + k], a[2][i + k], a[3][i + k]);
    bb[k] = quat<T>::from_xyzw(b[0][i + k], b[1][i + k], b[2][i + k], b[3][i + k]);
    tb[k] = t[(i + k) * t_step];
  }
  slerp_aos_register<V, K>(ab, bb, tb, 1, ob, 0);
  for (std::size_t k = 0; k < m; ++k) {
    o[0][i + k] = ob[k].x, o[1][i + k] = ob[k].y, o[2][i + k] = ob[k].z, o[3][i + k] = ob[k].w;
  }
}
#endif  // ORIENT_DETAIL_BATCH_SIMD

}  // namespace orient::detail::batch
