#pragma once
/// Batch kernels: the same rotation or interpolation applied to many elements at once.
///
/// - rotate(q, in, out, n): n vectors by one unit quaternion (q * v, lecture 08-60..64).
/// - rotate(qs, in, out, n): n (quaternion, vector) pairs.
/// - slerp(a, b, t, out, n): n shortest-arc slerps (lecture 08-73..83), one t or one per pair.
/// - slerp_fast(a, b, t, out, n): the same with orient::slerp_fast's formula (no
///   trigonometric call, no division, no sqrt; its own error bound, stated below).
/// - to_quat(matrices, out, n), to_quat(euler_in, out, n, axes, frame) and to_quat(rpy_in,
///   out, n, frame): n rotation matrices (convert.hpp), Euler or roll-pitch-yaw triples
///   (euler.hpp) to quaternions, array of structs only.
/// rotate and slerp come with an array-of-structs entry point (pointer + count, the arrays you
/// already have) and a structure-of-arrays one (vec3_soa, quat_soa: one array per component, the
/// layout that SIMD lanes load directly and the faster of the two).
///
/// Paths: a portable scalar loop, and on x86-64 (g++ and clang++, unless ORIENT_NO_INTRINSICS)
/// an AVX2 + FMA kernel, 8 float or 4 double lanes, compiled with a target attribute and
/// chosen at run time after asking the CPU, whatever the translation unit's -march.
/// batch_path::scalar forces the portable loop, batch_path::avx2 the 256-bit kernels.
/// Results of the paths differ only by rounding: rotate by FMA contraction, and the lanes of
/// rotate(q, in, out, n) turn by to_mat3(q), the same linear map as q * v (a few ulps of |v|,
/// tested to 8 ε), slerp and slerp_fast within their documented bounds below. No alignment is
/// assumed; out may be the same array as the input it replaces (in == out), other overlaps are not
/// allowed. n = 0 does nothing.
///
/// Conventions are those of quat.hpp and interpolate.hpp: rotate assumes unit quaternions
/// (as q * v, a non-unit q does not give a turn); slerp negates b when dot(a, b) < 0 (strictly),
/// t = 0 gives a and t = 1 gives ±b bit for bit (a −0 component can come out +0, as in
/// slerp), t outside [0, 1] extrapolates along the same great circle. When dot(a, b) is
/// exactly 0 both arcs are shortest; a build with FMA contraction (-march with FMA) may
/// round the scalar path's dot to either sign there.
/// NaN in, NaN out.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <type_traits>
#include <vector>

#include "config.hpp"
#include "convert.hpp"
#include "detail/cpu.hpp"
#include "detail/lanes.hpp"
#include "euler.hpp"
#include "interpolate.hpp"
#include "quat.hpp"
#include "vec.hpp"

namespace orient {

/// Which implementation a batch call uses. automatic = the fastest available: avx2 when
/// the CPU has AVX2 and FMA (asked once, at the first batch call), else scalar. avx512 is
/// kept for source compatibility and takes the avx2 kernels. A path that is not available
/// falls back to the next one down (avx512 -> avx2 -> scalar).
enum class batch_path { automatic, scalar, avx2, avx512 };

/// "automatic", "scalar", "avx2" or "avx512".
inline const char* batch_path_name(batch_path p) noexcept {
  switch (p) {
    case batch_path::scalar:
      return "scalar";
    case batch_path::avx2:
      return "avx2";
    case batch_path::avx512:
      return "avx512";
    default:
      return "automatic";
  }
}

/// The path batch_path::automatic resolves to on this machine (scalar or avx2): the CPU's
/// answer, the same in every translation unit.
inline batch_path active_batch_path() noexcept {
  return detail::cpu_has_avx2_fma() ? batch_path::avx2 : batch_path::scalar;
}

/// Structure-of-arrays 3-vectors: x[i], y[i], z[i] is element i.
template <class T>
struct vec3_soa {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  std::vector<T> x, y, z;

  vec3_soa() = default;
  /// n zero vectors (allocates; may throw std::bad_alloc like any vector).
  explicit vec3_soa(std::size_t n) : x(n), y(n), z(n) {}
  /// Copies an array of structs.
  vec3_soa(const vec3<T>* v, std::size_t n) : x(n), y(n), z(n) {
    for (std::size_t i = 0; i < n; ++i) set(i, v[i]);
  }
  std::size_t size() const noexcept { return x.size(); }
  void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n); }
  vec3<T> get(std::size_t i) const noexcept { return {x[i], y[i], z[i]}; }
  void set(std::size_t i, vec3<T> v) noexcept { x[i] = v.x, y[i] = v.y, z[i] = v.z; }
};

/// Structure-of-arrays quaternions: (x[i], y[i], z[i], w[i]) is element i.
template <class T>
struct quat_soa {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  std::vector<T> x, y, z, w;

  quat_soa() = default;
  /// n identity quaternions (allocates).
  explicit quat_soa(std::size_t n) : x(n), y(n), z(n), w(n, T(1)) {}
  /// Copies an array of structs.
  quat_soa(const quat<T>* q, std::size_t n) : x(n), y(n), z(n), w(n) {
    for (std::size_t i = 0; i < n; ++i) set(i, q[i]);
  }
  std::size_t size() const noexcept { return x.size(); }
  void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n), w.resize(n, T(1)); }
  quat<T> get(std::size_t i) const noexcept { return quat<T>::from_xyzw(x[i], y[i], z[i], w[i]); }
  void set(std::size_t i, const quat<T>& q) noexcept {
    x[i] = q.x, y[i] = q.y, z[i] = q.z, w[i] = q.w;
  }
};

namespace detail {
namespace batch {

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

template <class T>
struct poly;
template <>
struct poly<float> {
  static constexpr std::size_t atan_n = 6, sinc_n = 5;
  static constexpr float atan_c[atan_n] = {-0.0602630522765845909882f, 0.105698288064144480716f,
                                           -0.142395326696489745782f,  0.199981830410832056024f,
                                           -0.33333306893048512837f,   0.99999999937122815559f};
  static constexpr float sinc_c[sinc_n] = {0.00000260510763533478812718f,
                                           -0.000198090174086780038002f, 0.00833305017067177324831f,
                                           -0.166666579478460114359f, 0.99999999569880901928f};
};
template <>
struct poly<double> {
  static constexpr std::size_t atan_n = 12, sinc_n = 9;
  static constexpr double atan_c[atan_n] = {
      -0.0178053972054194452284, 0.037965257453865936236,   -0.0503510245660155184283,
      0.0584687829733087252005,  -0.0666295181362919008814, 0.0769204533090222495211,
      -0.0909089680906402707612, 0.111111107449196582369,   -0.14285714279250244942,
      0.199999999999408914622,   -0.333333333333331211634,  0.999999999999999998737};
  static constexpr double sinc_c[sinc_n] = {
      2.72157494229834428263e-15, -7.64302655797163266348e-13, 1.60589408784865599308e-10,
      -2.50521068905695195395e-8, 0.0000027557319211229606622, -0.0001984126984120867517,
      0.00833333333333318638401,  -0.166666666666666653072,    0.999999999999999999793};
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

// ---- scalar loops (every target) ----

template <class T>
void rotate1_scalar(const quat<T>& q, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                    std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<T> r = q * vec3<T>{x[i], y[i], z[i]};
    ox[i] = r.x, oy[i] = r.y, oz[i] = r.z;
  }
}

#if ORIENT_DETAIL_BATCH_SIMD
// ---------------------------------------------------------------------------------------
// AVX2 + FMA kernels on the lanes of detail/lanes.hpp. Every function that touches them
// carries the target attribute, so the rest of the program is compiled for the baseline
// ISA and this code runs only after active_batch_path() has checked the CPU.
// ---------------------------------------------------------------------------------------

/// q * v on lanes: quat.hpp's v + 2w(u×v) + 2u×(u×v) as v + 2 (w t + u × t) with
/// t = u × v, fused: 18 operations (the doubling folded into the last multiply-add).
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> rotate_lanes(const v4<V>& q, const v3<V>& v) noexcept {
  const V tx = fms(q.y, v.z, q.z * v.y), ty = fms(q.z, v.x, q.x * v.z),
          tz = fms(q.x, v.y, q.y * v.x);
  const V two = splat(typename V::scalar(2), V{});
  return {fma(two, fma(q.w, tx, fms(q.y, tz, q.z * ty)), v.x),
          fma(two, fma(q.w, ty, fms(q.z, tx, q.x * tz)), v.y),
          fma(two, fma(q.w, tz, fms(q.x, ty, q.y * tx)), v.z)};
}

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
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE v4<V> slerp_weights_lanes(const v4<V>& a,
                                                                         const v4<V>& b0,
                                                                         const slerp_angle<V>& g,
                                                                         V t) noexcept {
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
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE v4<V> slerp_lanes(const v4<V>& a, const v4<V>& b0,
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
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> slerp_fast_lanes(const v4<V>& a, const v4<V>& b, V t) noexcept {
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

// ---- array-of-structs <-> lanes (no alignment assumed; byte offsets from the array) ----

static_assert(sizeof(vec3<float>) == 3 * sizeof(float) &&
                  sizeof(vec3<double>) == 3 * sizeof(double),
              "vec3 is three packed scalars");
static_assert(sizeof(quat<float>) == 4 * sizeof(float) &&
                  sizeof(quat<double>) == 4 * sizeof(double),
              "quat is four packed scalars, x, y, z, w");

template <class S>
inline const S* scalars(const void* p, std::size_t i) noexcept {
  return reinterpret_cast<const S*>(static_cast<const unsigned char*>(p) + i * sizeof(S));
}
template <class S>
inline S* scalars(void* p, std::size_t i) noexcept {
  return reinterpret_cast<S*>(static_cast<unsigned char*>(p) + i * sizeof(S));
}

/// 8 float vec3 (24 floats, three registers) to lanes: blends put each component at its own
/// lane, one cross-lane permute puts the lanes in order.
ORIENT_DETAIL_TARGET_AVX2 inline v3<f32x8> deinterleave3(__m256 a, __m256 b, __m256 c) noexcept {
  const __m256 qx = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x92), c, 0x24);
  const __m256 qy = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x24), c, 0x49);
  const __m256 qz = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x49), c, 0x92);
  return {{_mm256_permutevar8x32_ps(qx, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5))},
          {_mm256_permutevar8x32_ps(qy, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6))},
          {_mm256_permutevar8x32_ps(qz, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline v3<f32x8> load_aos(const vec3<float>* p, f32x8) noexcept {
  return deinterleave3(_mm256_loadu_ps(scalars<float>(p, 0)), _mm256_loadu_ps(scalars<float>(p, 8)),
                       _mm256_loadu_ps(scalars<float>(p, 16)));
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(vec3<float>* p, const v3<f32x8>& v) noexcept {
  const __m256 qx = _mm256_permutevar8x32_ps(v.x.v, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
  const __m256 qy = _mm256_permutevar8x32_ps(v.y.v, _mm256_setr_epi32(5, 0, 3, 6, 1, 4, 7, 2));
  const __m256 qz = _mm256_permutevar8x32_ps(v.z.v, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
  _mm256_storeu_ps(scalars<float>(p, 0), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x92), qz, 0x24));
  _mm256_storeu_ps(scalars<float>(p, 8), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x24), qz, 0x49));
  _mm256_storeu_ps(scalars<float>(p, 16), _mm256_blend_ps(_mm256_blend_ps(qx, qy, 0x49), qz, 0x92));
}
/// 4 double vec3 (12 doubles, three registers) to lanes.
ORIENT_DETAIL_TARGET_AVX2 inline v3<f64x4> deinterleave3(__m256d a, __m256d b, __m256d c) noexcept {
  const __m256d qx = _mm256_blend_pd(_mm256_blend_pd(a, c, 0x2), b, 0x4);  // a0 c1 b2 a3
  const __m256d qy = _mm256_blend_pd(_mm256_blend_pd(b, a, 0x2), c, 0x4);  // b0 a1 c2 b3
  const __m256d qz = _mm256_blend_pd(_mm256_blend_pd(c, a, 0x4), b, 0x2);  // c0 b1 a2 c3
  return {{_mm256_permute4x64_pd(qx, _MM_SHUFFLE(1, 2, 3, 0))},
          {_mm256_permute4x64_pd(qy, _MM_SHUFFLE(2, 3, 0, 1))},
          {_mm256_permute4x64_pd(qz, _MM_SHUFFLE(3, 0, 1, 2))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline v3<f64x4> load_aos(const vec3<double>* p, f64x4) noexcept {
  return deinterleave3(_mm256_loadu_pd(scalars<double>(p, 0)),
                       _mm256_loadu_pd(scalars<double>(p, 4)),
                       _mm256_loadu_pd(scalars<double>(p, 8)));
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(vec3<double>* p, const v3<f64x4>& v) noexcept {
  const __m256d qx = _mm256_permute4x64_pd(v.x.v, _MM_SHUFFLE(1, 2, 3, 0));
  const __m256d qy = _mm256_permute4x64_pd(v.y.v, _MM_SHUFFLE(2, 3, 0, 1));
  const __m256d qz = _mm256_permute4x64_pd(v.z.v, _MM_SHUFFLE(3, 0, 1, 2));
  _mm256_storeu_pd(scalars<double>(p, 0), _mm256_blend_pd(_mm256_blend_pd(qx, qy, 0x2), qz, 0x4));
  _mm256_storeu_pd(scalars<double>(p, 4), _mm256_blend_pd(_mm256_blend_pd(qy, qz, 0x2), qx, 0x4));
  _mm256_storeu_pd(scalars<double>(p, 8), _mm256_blend_pd(_mm256_blend_pd(qz, qx, 0x2), qy, 0x4));
}
/// 8 float quaternions to lanes: a 4 x 4 transpose in each 128-bit half.
ORIENT_DETAIL_TARGET_AVX2 inline v4<f32x8> load_aos(const quat<float>* p, f32x8) noexcept {
  const __m256 m0 = _mm256_loadu2_m128(scalars<float>(p, 16), scalars<float>(p, 0));
  const __m256 m1 = _mm256_loadu2_m128(scalars<float>(p, 20), scalars<float>(p, 4));
  const __m256 m2 = _mm256_loadu2_m128(scalars<float>(p, 24), scalars<float>(p, 8));
  const __m256 m3 = _mm256_loadu2_m128(scalars<float>(p, 28), scalars<float>(p, 12));
  const __m256 t0 = _mm256_unpacklo_ps(m0, m1), t1 = _mm256_unpackhi_ps(m0, m1);
  const __m256 t2 = _mm256_unpacklo_ps(m2, m3), t3 = _mm256_unpackhi_ps(m2, m3);
  return {{_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0))},
          {_mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2))},
          {_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0))},
          {_mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2))}};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(quat<float>* p, const v4<f32x8>& q) noexcept {
  const __m256 t0 = _mm256_unpacklo_ps(q.x.v, q.y.v), t1 = _mm256_unpackhi_ps(q.x.v, q.y.v);
  const __m256 t2 = _mm256_unpacklo_ps(q.z.v, q.w.v), t3 = _mm256_unpackhi_ps(q.z.v, q.w.v);
  const __m256 m0 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 m1 = _mm256_shuffle_ps(t0, t2, _MM_SHUFFLE(3, 2, 3, 2));
  const __m256 m2 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(1, 0, 1, 0));
  const __m256 m3 = _mm256_shuffle_ps(t1, t3, _MM_SHUFFLE(3, 2, 3, 2));
  _mm256_storeu2_m128(scalars<float>(p, 16), scalars<float>(p, 0), m0);
  _mm256_storeu2_m128(scalars<float>(p, 20), scalars<float>(p, 4), m1);
  _mm256_storeu2_m128(scalars<float>(p, 24), scalars<float>(p, 8), m2);
  _mm256_storeu2_m128(scalars<float>(p, 28), scalars<float>(p, 12), m3);
}
/// 4 double quaternions to lanes: a 4 x 4 transpose.
ORIENT_DETAIL_TARGET_AVX2 inline v4<f64x4> load_aos(const quat<double>* p, f64x4) noexcept {
  const __m256d q0 = _mm256_loadu_pd(scalars<double>(p, 0)),
                q1 = _mm256_loadu_pd(scalars<double>(p, 4)),
                q2 = _mm256_loadu_pd(scalars<double>(p, 8)),
                q3 = _mm256_loadu_pd(scalars<double>(p, 12));
  const __m256d t0 = _mm256_unpacklo_pd(q0, q1),
                t1 = _mm256_unpackhi_pd(q0, q1);  // x0 x1 z0 z1 | y0 y1 w0 w1
  const __m256d t2 = _mm256_unpacklo_pd(q2, q3), t3 = _mm256_unpackhi_pd(q2, q3);
  return {{_mm256_permute2f128_pd(t0, t2, 0x20)},
          {_mm256_permute2f128_pd(t1, t3, 0x20)},
          {_mm256_permute2f128_pd(t0, t2, 0x31)},
          {_mm256_permute2f128_pd(t1, t3, 0x31)}};
}
ORIENT_DETAIL_TARGET_AVX2 inline void store_aos(quat<double>* p, const v4<f64x4>& q) noexcept {
  const __m256d t0 = _mm256_permute2f128_pd(q.x.v, q.z.v, 0x20),
                t2 = _mm256_permute2f128_pd(q.x.v, q.z.v, 0x31);
  const __m256d t1 = _mm256_permute2f128_pd(q.y.v, q.w.v, 0x20),
                t3 = _mm256_permute2f128_pd(q.y.v, q.w.v, 0x31);
  _mm256_storeu_pd(scalars<double>(p, 0), _mm256_unpacklo_pd(t0, t1));
  _mm256_storeu_pd(scalars<double>(p, 4), _mm256_unpackhi_pd(t0, t1));
  _mm256_storeu_pd(scalars<double>(p, 8), _mm256_unpacklo_pd(t2, t3));
  _mm256_storeu_pd(scalars<double>(p, 12), _mm256_unpackhi_pd(t2, t3));
}

/// One matrix with each entry in every lane (columns, as mat3).
template <class V>
struct m3 {
  v3<V> c[3];
};
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> splat_vec3(const vec3<T>& v) noexcept {
  return {splat(v.x, V{}), splat(v.y, V{}), splat(v.z, V{})};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline m3<V> splat_mat(const mat3<T>& m) noexcept {
  return {{splat_vec3<V>(m.c[0]), splat_vec3<V>(m.c[1]), splat_vec3<V>(m.c[2])}};
}
/// m * v on lanes, column 0 first as mat3's operator*: 3 products and 6 multiply-adds.
/// The many-vectors-by-one-q loops turn by to_mat3(q) this way: 9 operations per vector
/// where rotate_lanes takes 18, the same rotation (v + 2w(u×v) + 2u×(u×v) is the matrix
/// I + 2w[u]× + 2(uuᵀ − |u|²I) = to_mat3(q), for any q), rounded differently.
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> mul_lanes(const m3<V>& m, const v3<V>& v) noexcept {
  return {fma(m.c[2].x, v.z, fma(m.c[1].x, v.y, m.c[0].x * v.x)),
          fma(m.c[2].y, v.z, fma(m.c[1].y, v.y, m.c[0].y * v.x)),
          fma(m.c[2].z, v.z, fma(m.c[1].z, v.y, m.c[0].z * v.x))};
}

/// rotate1's array-of-structs step, L vectors turned by one matrix: moved to lanes,
/// multiplied and moved back. (The AVX-512 lanes below work on the interleaved scalars.)
template <class V>
struct aos_rotation {
  m3<V> m;
};
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline aos_rotation<V> make_aos_rotation(const mat3<T>& m, V) noexcept {
  return {splat_mat<V>(m)};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline void rotate_aos_block(const aos_rotation<V>& r, const vec3<T>* in,
                                                vec3<T>* out) noexcept {
  store_aos(out, mul_lanes(r.m, load_aos(in, V{})));
}


/// Four SoA arrays (x, y, z, w) at element i to lanes, and back.
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> load_soa(const T* const p[4], std::size_t i, V) noexcept {
  return {load(p[0] + i, V{}), load(p[1] + i, V{}), load(p[2] + i, V{}), load(p[3] + i, V{})};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline void store_soa(T* const p[4], std::size_t i, const v4<V>& q) noexcept {
  store(p[0] + i, q.x), store(p[1] + i, q.y), store(p[2] + i, q.z), store(p[3] + i, q.w);
}

// ---- SIMD loops, for any lane type V (AVX2, and AVX-512 when the build targets it). Tails (n mod
// lanes) go through a small padded buffer, so every element gets the same lane arithmetic wherever
// it sits in the array. ----

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate1_soa_simd(const quat<T>& q, const T* x, const T* y, const T* z,
                                         T* ox, T* oy, T* oz, std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  const m3<V> rm = splat_mat<V>(to_mat3(q));
  std::size_t i = 0;
  if (n >= L) {  // the next block loaded before this one is stored (see rotate_soa_simd)
    v3<V> v{load(x, V{}), load(y, V{}), load(z, V{})};
    for (; i + 2 * L <= n; i += L) {
      const std::size_t j = i + L;
      const v3<V> vn{load(x + j, V{}), load(y + j, V{}), load(z + j, V{})};
      const v3<V> r = mul_lanes(rm, v);
      store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
      v = vn;
    }
    const v3<V> r = mul_lanes(rm, v);
    store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
    i += L;
  }
  if (i == n) return;
  T bx[L] = {}, by[L] = {}, bz[L] = {};
  const std::size_t m = n - i;
  std::memcpy(bx, x + i, m * sizeof(T)), std::memcpy(by, y + i, m * sizeof(T)),
      std::memcpy(bz, z + i, m * sizeof(T));
  const v3<V> r = mul_lanes(rm, v3<V>{load(bx, V{}), load(by, V{}), load(bz, V{})});
  store(bx, r.x), store(by, r.y), store(bz, r.z);
  std::memcpy(ox + i, bx, m * sizeof(T)), std::memcpy(oy + i, by, m * sizeof(T)),
      std::memcpy(oz + i, bz, m * sizeof(T));
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate_soa_simd(const T* qx, const T* qy, const T* qz, const T* qw,
                                        const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                                        std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  // The next block is loaded before this one is stored: seven input and three output
  // arrays of the same size often sit a multiple of 4 KiB apart, and a load right after a
  // store to the same address bits below 4 KiB waits for it (4K aliasing).
  if (n >= L) {
    v4<V> q{load(qx, V{}), load(qy, V{}), load(qz, V{}), load(qw, V{})};
    v3<V> v{load(x, V{}), load(y, V{}), load(z, V{})};
    for (; i + 2 * L <= n; i += L) {
      const std::size_t j = i + L;
      const v4<V> qn{load(qx + j, V{}), load(qy + j, V{}), load(qz + j, V{}), load(qw + j, V{})};
      const v3<V> vn{load(x + j, V{}), load(y + j, V{}), load(z + j, V{})};
      const v3<V> r = rotate_lanes(q, v);
      store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
      q = qn, v = vn;
    }
    const v3<V> r = rotate_lanes(q, v);
    store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
    i += L;
  }
  for (; i < n; ++i) {  // tail: the same fused formula, one lane at a time
    T b[7][L] = {};
    const T* src[7] = {qx, qy, qz, qw, x, y, z};
    for (int k = 0; k < 7; ++k) b[k][0] = src[k][i];
    const v3<V> r =
        rotate_lanes(v4<V>{load(b[0], V{}), load(b[1], V{}), load(b[2], V{}), load(b[3], V{})},
                     v3<V>{load(b[4], V{}), load(b[5], V{}), load(b[6], V{})});
    store(b[4], r.x), store(b[5], r.y), store(b[6], r.z);
    ox[i] = b[4][0], oy[i] = b[5][0], oz[i] = b[6][0];
  }
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate1_aos_simd(const quat<T>& q, const vec3<T>* in, vec3<T>* out,
                                         std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  const auto m = make_aos_rotation(to_mat3(q), V{});
  std::size_t i = 0;
  for (; i + L <= n; i += L) rotate_aos_block(m, in + i, out + i);
  if (i == n) return;
  vec3<T> buf[L] = {};
  std::memcpy(static_cast<void*>(buf), in + i, (n - i) * sizeof(vec3<T>));
  rotate_aos_block(m, buf, buf);
  std::memcpy(static_cast<void*>(out + i), buf, (n - i) * sizeof(vec3<T>));
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate_aos_simd(const quat<T>* q, const vec3<T>* in, vec3<T>* out,
                                        std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L)
    store_aos(out + i, rotate_lanes(load_aos(q + i, V{}), load_aos(in + i, V{})));
  if (i == n) return;
  quat<T> qb[L];
  vec3<T> vb[L] = {};
  std::memcpy(static_cast<void*>(qb), q + i, (n - i) * sizeof(quat<T>));
  std::memcpy(static_cast<void*>(vb), in + i, (n - i) * sizeof(vec3<T>));
  store_aos(vb, rotate_lanes(load_aos(qb, V{}), load_aos(vb, V{})));
  std::memcpy(static_cast<void*>(out + i), vb, (n - i) * sizeof(vec3<T>));
}

/// The t of the register at i: t[i..] (t_step = 1) or the one t (t_step = 0).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE V t_lanes(const T* t, std::size_t t_step,
                                                         std::size_t i) noexcept {
  return t_step ? load(t + i, V{}) : splat(*t, V{});
}
/// True when every t of the `vectors` registers from i is in [0, 1].
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline bool t_in_unit_interval(const T* t, std::size_t t_step, std::size_t i,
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
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void slerp_aos_register(const quat<T>* a,
                                                                       const quat<T>* b, const T* t,
                                                                       std::size_t t_step,
                                                                       quat<T>* out,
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
                                       std::size_t t_step, quat<T>* out, std::size_t n) noexcept {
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
                                       std::size_t t_step, T* const o[4], std::size_t n) noexcept {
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

// ---- Euler angles to quaternions on lanes (euler.hpp's to_quat, many at a time) ----
// Each lane holds one conversion: the half angles in double lanes (float input widened),
// reduced by π/2 and through the sin and cos polynomials of the input type (lanes.hpp's
// sincos_half, which detail/euler_simd.hpp runs on one conversion per register), then
// euler.hpp's two products, lane-wise. A block with an angle beyond |a/2| ≤ 1e5, infinity
// or NaN goes through the scalar function.

/// Double lanes: all |a| ≤ limit (false for NaN).
ORIENT_DETAIL_TARGET_AVX2 inline bool all_within(f64x4 a, double limit) noexcept {
  const __m256d m = _mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v);
  return _mm256_movemask_pd(_mm256_cmp_pd(m, _mm256_set1_pd(limit), _CMP_LE_OQ)) == 0xf;
}
/// The double lanes that hold a float lane type's values, two registers per one.
template <class F>
struct lanes_of_double;
/// 8 floats to two double registers, and back.
ORIENT_DETAIL_TARGET_AVX2 inline void widen(f32x8 a, f64x4& lo, f64x4& hi) noexcept {
  lo.v = _mm256_cvtps_pd(_mm256_castps256_ps128(a.v));
  hi.v = _mm256_cvtps_pd(_mm256_extractf128_ps(a.v, 1));
}
ORIENT_DETAIL_TARGET_AVX2 inline f32x8 narrow(f64x4 lo, f64x4 hi) noexcept {
  return {_mm256_insertf128_ps(_mm256_castps128_ps256(_mm256_cvtpd_ps(lo.v)), _mm256_cvtpd_ps(hi.v),
                               1)};
}
/// 8 conversions in two double registers stored as float quaternions.
ORIENT_DETAIL_TARGET_AVX2 inline void store_narrowed(quat<float>* out, const v4<f64x4>& lo,
                                              const v4<f64x4>& hi) noexcept {
  store_aos(out, v4<f32x8>{narrow(lo.x, hi.x), narrow(lo.y, hi.y), narrow(lo.z, hi.z),
                           narrow(lo.w, hi.w)});
}
template <>
struct lanes_of_double<f32x8> {
  using type = f64x4;
};

/// euler.hpp's extrinsic_to_quat<I, J, K> on lanes: q_K(a3) · q_J(a2) · q_I(a1) from the
/// half angles' sines and cosines, the same products in the same order.
template <int I, int J, int K, class D>
ORIENT_DETAIL_TARGET_AVX2 inline v4<D> extrinsic_lanes(const sc_lanes<D>& h1, const sc_lanes<D>& h2,
                                                const sc_lanes<D>& h3) noexcept {
  constexpr int M = 3 - I - J;
  constexpr bool cyclic = J == (I + 1) % 3;
  constexpr int K1 = (K + 1) % 3, K2 = (K + 2) % 3;
  D p[4];  // x, y, z, w
  p[3] = h2.c * h1.c;
  p[I] = h2.c * h1.s;
  p[J] = h1.c * h2.s;
  p[M] = cyclic ? flip(h2.s * h1.s, splat(-0.0, D{})) : h2.s * h1.s;
  const D c3 = h3.c, s3 = h3.s;
  D q[4];
  q[3] = fms(c3, p[3], s3 * p[K]);
  q[K] = fma(c3, p[K], s3 * p[3]);
  q[K1] = fms(c3, p[K1], s3 * p[K2]);
  q[K2] = fma(c3, p[K2], s3 * p[K1]);
  return {q[0], q[1], q[2], q[3]};
}

/// The half angles' conversion on double lanes a (first, second, third), into q; false when an
/// angle is out of the lanes' range. `object` swaps first and third (see euler.hpp's to_quat).
template <int I, int J, int K, class T, class D>
ORIENT_DETAIL_TARGET_AVX2 inline bool euler_lanes(const v3<D>& a, bool object, v4<D>& q) noexcept {
  const D half = splat(0.5, D{});
  const D a1 = (object ? a.z : a.x) * half, a2 = a.y * half, a3 = (object ? a.x : a.z) * half;
  constexpr double limit = trig_poly<double>::reduce_limit;
  if (!(all_within(a1, limit) && all_within(a2, limit) && all_within(a3, limit))) return false;
  q = extrinsic_lanes<I, J, K>(sincos_half<T>(a1), sincos_half<T>(a2), sincos_half<T>(a3));
  return true;
}

/// The scalar function for a block the lanes cannot take (kept out of line).
template <int I, int J, int K, class T>
ORIENT_DETAIL_NOINLINE void euler_to_quat_scalar(const void* in, quat<T>* out, std::size_t n,
                                                 bool object) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    T a[3];
    std::memcpy(a, scalars<T>(in, 3 * i), sizeof a);
    out[i] = object ? euler_to_quat<I, J, K>(a[2], a[1], a[0])
                    : euler_to_quat<I, J, K>(a[0], a[1], a[2]);
  }
}

/// V::n conversions: the angles of V::n packed triples at in to quaternions at out (always
/// inlined, as to_quat_step below).
template <int I, int J, int K, class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void euler_to_quat_step(const void* in, quat<T>* out,
                                                                       bool object) noexcept {
  const v3<V> a = load_aos(static_cast<const vec3<T>*>(in), V{});
  if constexpr (std::is_same_v<T, double>) {
    v4<V> q;
    if (euler_lanes<I, J, K, double>(a, object, q)) return store_aos(out, q);
  } else {
    using D = typename lanes_of_double<V>::type;
    v3<D> lo, hi;
    widen(a.x, lo.x, hi.x), widen(a.y, lo.y, hi.y), widen(a.z, lo.z, hi.z);
    v4<D> ql, qh;
    if (euler_lanes<I, J, K, float>(lo, object, ql) && euler_lanes<I, J, K, float>(hi, object, qh))
      return store_narrowed(out, ql, qh);
  }
  euler_to_quat_scalar<I, J, K>(in, out, V::n, object);
}

/// n triples (euler<T> or rpy<T>: three packed T) at in to quaternions, sequence I, J, K
/// of the world frame (object: with first and third swapped, the axes already reversed).
template <int I, int J, int K, class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void euler_to_quat_simd(const void* in, quat<T>* out, std::size_t n,
                                           bool object) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L) euler_to_quat_step<I, J, K, V>(scalars<T>(in, 3 * i), out + i, object);
  if (i == n) return;
  T eb[3 * L] = {};
  quat<T> qb[L];
  const std::size_t m = n - i;
  std::memcpy(eb, scalars<T>(in, 3 * i), 3 * m * sizeof(T));
  euler_to_quat_step<I, J, K, V>(eb, qb, object);
  std::memcpy(static_cast<void*>(out + i), qb, m * sizeof(quat<T>));
}

// ---- rotation matrices to quaternions on lanes (convert.hpp's to_quat, many at a time) ----

/// convert.hpp's to_quat_generic on lanes, the same operations in the same order (Shepperd's
/// method, the tournament's tie rule, one square root and one division), so every lane is
/// that function's result to the bit.
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v4<V> to_quat_lanes(const v3<V> (&r)[3]) noexcept {
  const V m00 = r[0].x, m01 = r[0].y, m02 = r[0].z;
  const V m10 = r[1].x, m11 = r[1].y, m12 = r[1].z;
  const V m20 = r[2].x, m21 = r[2].y, m22 = r[2].z;
  const V tw = m00 + m11 + m22, tx = m00 - m11 - m22;
  const V ty = m11 - m00 - m22, tz = m22 - (m00 + m11);
  const V wx = m21 - m12, wy = m02 - m20, wz = m10 - m01;
  const V xy = m01 + m10, xz = m02 + m20, yz = m12 + m21;
  const V t01 = select_ge(tw, tx, tw, tx), t23 = select_ge(ty, tz, ty, tz);
  const V t = select_ge(t01, t23, t01, t23);
  using S = typename V::scalar;
  const V big = t + splat(S(1), V{});
  const V s = splat(S(0.5), V{}) / sqrt(big);
  // low (t01 >= t23) ? (w_over_x (tw >= tx) ? a : b) : (y_over_z (ty >= tz) ? c : d)
  return {select_ge(t01, t23, select_ge(tw, tx, wx, big), select_ge(ty, tz, xy, xz)) * s,
          select_ge(t01, t23, select_ge(tw, tx, wy, xy), select_ge(ty, tz, big, yz)) * s,
          select_ge(t01, t23, select_ge(tw, tx, wz, xz), select_ge(ty, tz, yz, big)) * s,
          select_ge(t01, t23, select_ge(tw, tx, big, wx), select_ge(ty, tz, wy, wz)) * s};
}

/// Rows of V::n matrices on lanes: r[k] = (m(k, 0), m(k, 1), m(k, 2)).
template <class V>
struct matrix_rows {
  v3<V> r[3];
};
/// V::n matrices at p to lanes: the vec3 de-interleave applied to their 3 V::n columns, then
/// to each component of those (component k of the columns in order is row k).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE matrix_rows<V> load_matrices(const mat3<T>* p,
                                                                            V) noexcept {
  constexpr std::size_t L = V::n;
  const auto at = [p](std::size_t k) { return scalars<T>(p, k * L); };
  const v3<V> c0 = deinterleave3(load(at(0), V{}).v, load(at(1), V{}).v, load(at(2), V{}).v),
              c1 = deinterleave3(load(at(3), V{}).v, load(at(4), V{}).v, load(at(5), V{}).v),
              c2 = deinterleave3(load(at(6), V{}).v, load(at(7), V{}).v, load(at(8), V{}).v);
  return {{deinterleave3(c0.x.v, c1.x.v, c2.x.v), deinterleave3(c0.y.v, c1.y.v, c2.y.v),
           deinterleave3(c0.z.v, c1.z.v, c2.z.v)}};
}
/// Entries j and j + 1 of 4 double matrices at e (9 doubles apart) on lanes: two 128-bit
/// loads joined per half (matrices 0 and 2, 1 and 3), then the lanes in order by unpacks.
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void entry_pair(const double* e, __m256d& first,
                                                               __m256d& second) noexcept {
  const __m256d a =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(e)), _mm_loadu_pd(e + 18), 1);
  const __m256d b =
      _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(e + 9)), _mm_loadu_pd(e + 27), 1);
  first = _mm256_unpacklo_pd(a, b);
  second = _mm256_unpackhi_pd(a, b);
}
/// 4 double matrices: the entries by pairs, (7, 8) last so that entry 7 comes twice: 20
/// shuffles where the two rounds of de-interleave take 54.
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE matrix_rows<f64x4> load_matrices(
    const mat3<double>* p, f64x4) noexcept {
  const double* e = scalars<double>(p, 0);
  __m256d m00, m10, m20, m01, m11, m21, m02, m12, m22;
  entry_pair(e, m00, m10), entry_pair(e + 2, m20, m01), entry_pair(e + 4, m11, m21);
  entry_pair(e + 6, m02, m12), entry_pair(e + 7, m12, m22);
  return {{{{m00}, {m01}, {m02}}, {{m10}, {m11}, {m12}}, {{m20}, {m21}, {m22}}}};
}

/// L matrices at in to quaternions at out (always inlined: g++ -O2 otherwise calls it from
/// both the loop and the tail, 1.8x GLM's time in double instead of 0.9).
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 ORIENT_DETAIL_ALWAYS_INLINE void to_quat_step(const mat3<T>* in,
                                                                 quat<T>* out) noexcept {
  store_aos(out, to_quat_lanes(load_matrices(in, V{}).r));
}

/// to_quat of n matrices.
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void matrices_to_quat_simd(const mat3<T>* in, quat<T>* out,
                                              std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L) to_quat_step<V>(in + i, out + i);
  if (i == n) return;
  mat3<T> mb[L];
  quat<T> qb[L];
  std::memcpy(static_cast<void*>(mb), in + i, (n - i) * sizeof(mat3<T>));
  for (std::size_t k = n - i; k < L; ++k) mb[k] = mat3<T>::identity();
  to_quat_step<V>(mb, qb);
  std::memcpy(static_cast<void*>(out + i), qb, (n - i) * sizeof(quat<T>));
}
#endif  // ORIENT_DETAIL_BATCH_SIMD

/// Runs f(tag<V>{}) with the lane type V of path p for T and returns true, or returns
/// false when p resolves to the scalar path (or T is long double).
template <class T, class F>
bool run_simd(batch_path p, F&& f) noexcept {
#if ORIENT_DETAIL_BATCH_SIMD
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, double>) {
    if (p == batch_path::scalar) return false;
    if (active_batch_path() == batch_path::scalar) return false;
    f(tag<typename lanes_of<T>::type>{});
    return true;
  }
#endif
  (void)p, (void)f;
  return false;
}

}  // namespace batch
}  // namespace detail

// ---- array-of-structs entry points ----

/// out[i] = q * in[i] for i < n: n vectors turned by one unit quaternion (08-60).
/// Precision: as q * v (a few ulps of |v|); the SIMD paths turn by to_mat3(q), the same map.
template <class T>
void rotate(const quat<T>& q, const vec3<T>* in, vec3<T>* out, std::size_t n,
            batch_path path = batch_path::automatic) noexcept {
#if ORIENT_DETAIL_BATCH_SIMD
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::batch::rotate1_aos_simd<typename decltype(v)::type>(q, in, out, n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out[i] = q * in[i];
}

/// out[i] = q[i] * in[i] for i < n: each vector turned by its own unit quaternion.
template <class T>
void rotate(const quat<T>* q, const vec3<T>* in, vec3<T>* out, std::size_t n,
            batch_path path = batch_path::automatic) noexcept {
#if ORIENT_DETAIL_BATCH_SIMD
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::batch::rotate_aos_simd<typename decltype(v)::type>(q, in, out, n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out[i] = q[i] * in[i];
}

namespace detail {
namespace batch {
/// Slerp (kernel K) of AoS pairs on the chosen path; t_step = 0: one t, 1: one per pair.
template <class K, class T>
void slerp_aos(const quat<T>* a, const quat<T>* b, const T* t, std::size_t t_step, quat<T>* out,
               std::size_t n, batch_path path) noexcept {
#if ORIENT_DETAIL_BATCH_SIMD
  if (run_simd<T>(path, [&](auto v) {
        slerp_aos_simd<typename decltype(v)::type, K>(a, b, t, t_step, out, n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out[i] = K::one(a[i], b[i], t[i * t_step]);
}
}  // namespace batch
}  // namespace detail

/// out[i] = slerp(a[i], b[i], t) for i < n (shortest arc, unit inputs).
/// Worst rotation-angle error against a long-double reference (bench/accuracy.cpp, 10⁶
/// pairs: random, nearly equal, nearly opposite; t in [0, 1]): AVX2 and AVX-512 lanes float 3.5e-7
/// rad, double 6.0e-16 rad (GLM's slerp on the same pairs: 3.3e-7 and 6.5e-16); the scalar path is
/// orient::slerp (float 2.0e-7, double 5.6e-16). Lanes with t outside [0, 1] use orient::slerp too.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, detail::non_deduced_t<T> t, quat<T>* out,
           std::size_t n, batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_aos<detail::batch::accurate_kernel>(a, b, &t, 0, out, n, path);
}

/// out[i] = slerp(a[i], b[i], t[i]) for i < n.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n,
           batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_aos<detail::batch::accurate_kernel>(a, b, t, 1, out, n, path);
}

/// out[i] = slerp_fast(a[i], b[i], t) for i < n: the fast slerp (no trigonometric call,
/// no division, no sqrt) on many pairs. The scalar path is orient::slerp_fast itself, bit
/// for bit; the SIMD lanes evaluate the same formula with the same polynomials, by Horner's
/// rule with FMA (detail::batch::slerp_fast_lanes). Worst rotation-angle error against a
/// long-double reference over 10⁶ pairs (random, nearly equal, nearly opposite; t in
/// [0, 1]), AVX2 and AVX-512 lanes: float 3.5e-7 rad, double 1.7e-10 rad (slerp_fast's
/// polynomials); against orient::slerp_fast itself: float 3.9e-7, double 6.9e-16. Unit
/// inputs, t in [0, 1] (outside it the error grows fast, as for slerp_fast). t = 0 and
/// t = 1 give a and ±b to within 2 ε per component; a == ±b gives a. NaN in, NaN out.
template <class T>
void slerp_fast(const quat<T>* a, const quat<T>* b, detail::non_deduced_t<T> t, quat<T>* out,
                std::size_t n, batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_aos<detail::batch::fast_kernel>(a, b, &t, 0, out, n, path);
}

/// out[i] = slerp_fast(a[i], b[i], t[i]) for i < n.
template <class T>
void slerp_fast(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n,
                batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_aos<detail::batch::fast_kernel>(a, b, t, 1, out, n, path);
}

/// out[i] = to_quat(in[i]) for i < n: rotation matrices to unit quaternions (convert.hpp).
/// The SIMD paths perform to_quat's own operations in the same order on lanes (4 to 16
/// matrices per register, one square-root and one division instruction for all of them),
/// so each result is the scalar function's to the bit; m must be a rotation, as there.
template <class T>
void to_quat(const mat3<T>* in, quat<T>* out, std::size_t n,
             batch_path path = batch_path::automatic) noexcept {
  static_assert(sizeof(mat3<T>) == 9 * sizeof(T), "mat3 is nine packed scalars");
#if ORIENT_DETAIL_BATCH_SIMD
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::batch::matrices_to_quat_simd<typename decltype(v)::type>(in, out, n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out[i] = to_quat(in[i]);
}

/// out[i] = to_quat(in[i], ax, f) for i < n: Euler angles to unit quaternions (euler.hpp).
/// The SIMD paths compute each conversion on one double lane (4 or 8 per register, float
/// input widened) with the reduction, polynomials and products of euler.hpp's own SIMD
/// code, float results rounded once per component: within 2 ε (float) and 3 ε (double) of
/// the exact rotation, as an angle (tested; measured 0.83 ε and 2.44 ε). A block with an
/// angle beyond |a/2| ≤ 1e5, infinity or NaN takes the scalar function (NaN in, NaN out).
template <class T>
void to_quat(const euler<T>* in, quat<T>* out, std::size_t n, axes ax, frame f,
             batch_path path = batch_path::automatic) noexcept {
  static_assert(sizeof(euler<T>) == 3 * sizeof(T), "euler is three packed scalars");
#if ORIENT_DETAIL_BATCH_SIMD
  const bool object = f == frame::object;
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::with_axes(object ? reversed(ax) : ax, [&](auto i, auto j, auto k) {
          detail::batch::euler_to_quat_simd<decltype(i)::value, decltype(j)::value,
                                            decltype(k)::value, typename decltype(v)::type>(
              in, out, n, object);
        });
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out[i] = to_quat(in[i], ax, f);
}

/// out[i] = to_quat(in[i], f) for i < n: roll, pitch, yaw to unit quaternions (euler.hpp),
/// as the euler<T> version with axes::zxy.
template <class T>
void to_quat(const rpy<T>* in, quat<T>* out, std::size_t n, frame f = frame::world,
             batch_path path = batch_path::automatic) noexcept {
  static_assert(sizeof(rpy<T>) == 3 * sizeof(T), "rpy is three packed scalars");
#if ORIENT_DETAIL_BATCH_SIMD
  const bool object = f == frame::object;
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        using V = typename decltype(v)::type;
        if (object) {
          detail::batch::euler_to_quat_simd<1, 0, 2, V>(in, out, n, true);
        } else {
          detail::batch::euler_to_quat_simd<2, 0, 1, V>(in, out, n, false);
        }
      }))
    return;
#endif
  (void)path;
  if (f == frame::world) {  // one loop per frame, so that a loop that can vectorize does
    for (std::size_t i = 0; i < n; ++i) out[i] = to_quat(in[i], frame::world);
  } else {
    for (std::size_t i = 0; i < n; ++i) out[i] = to_quat(in[i], frame::object);
  }
}

// ---- structure-of-arrays entry points. out must already have in's size; if it is
// shorter, only out.size() elements are written and ORIENT_ASSERT fires. ----

namespace detail {
namespace batch {
template <class A, class B>
std::size_t common_size(const A& in, const B& out) noexcept {
  ORIENT_ASSERT(out.size() >= in.size() && "orient batch: the output is shorter than the input");
  return out.size() < in.size() ? out.size() : in.size();
}
}  // namespace batch
}  // namespace detail

/// out[i] = q * in[i] for every element (SoA).
template <class T>
void rotate(const quat<T>& q, const vec3_soa<T>& in, vec3_soa<T>& out,
            batch_path path = batch_path::automatic) noexcept {
  const std::size_t n = detail::batch::common_size(in, out);
#if ORIENT_DETAIL_BATCH_SIMD
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::batch::rotate1_soa_simd<typename decltype(v)::type>(
            q, in.x.data(), in.y.data(), in.z.data(), out.x.data(), out.y.data(), out.z.data(), n);
      }))
    return;
#endif
  (void)path;
  detail::batch::rotate1_scalar(q, in.x.data(), in.y.data(), in.z.data(), out.x.data(),
                                out.y.data(), out.z.data(), n);
}

/// out[i] = q[i] * in[i] for every element (SoA); q must have in's size (else the
/// shorter count is used and ORIENT_ASSERT fires).
template <class T>
void rotate(const quat_soa<T>& q, const vec3_soa<T>& in, vec3_soa<T>& out,
            batch_path path = batch_path::automatic) noexcept {
  const std::size_t n = detail::batch::common_size(in, out) < detail::batch::common_size(in, q)
                            ? detail::batch::common_size(in, out)
                            : detail::batch::common_size(in, q);
#if ORIENT_DETAIL_BATCH_SIMD
  if (detail::batch::run_simd<T>(path, [&](auto v) {
        detail::batch::rotate_soa_simd<typename decltype(v)::type>(
            q.x.data(), q.y.data(), q.z.data(), q.w.data(), in.x.data(), in.y.data(), in.z.data(),
            out.x.data(), out.y.data(), out.z.data(), n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out.set(i, q.get(i) * in.get(i));
}

namespace detail {
namespace batch {
template <class K, class T>
void slerp_soa(const quat_soa<T>& a, const quat_soa<T>& b, const T* t, std::size_t t_step,
               quat_soa<T>& out, std::size_t n, batch_path path) noexcept {
#if ORIENT_DETAIL_BATCH_SIMD
  if (run_simd<T>(path, [&](auto v) {
        const T* const pa[4] = {a.x.data(), a.y.data(), a.z.data(), a.w.data()};
        const T* const pb[4] = {b.x.data(), b.y.data(), b.z.data(), b.w.data()};
        T* const po[4] = {out.x.data(), out.y.data(), out.z.data(), out.w.data()};
        slerp_soa_simd<typename decltype(v)::type, K>(pa, pb, t, t_step, po, n);
      }))
    return;
#endif
  (void)path;
  for (std::size_t i = 0; i < n; ++i) out.set(i, K::one(a.get(i), b.get(i), t[i * t_step]));
}

/// The common count of a, b, out (and t): the shortest (ORIENT_ASSERT fires if they differ).
template <class T>
std::size_t pair_count(const quat_soa<T>& a, const quat_soa<T>& b,
                       const quat_soa<T>& out) noexcept {
  const std::size_t n1 = common_size(a, b), n2 = common_size(a, out);
  return n1 < n2 ? n1 : n2;
}
template <class T>
std::size_t pair_count(const quat_soa<T>& a, const quat_soa<T>& b, const std::vector<T>& t,
                       const quat_soa<T>& out) noexcept {
  const std::size_t n = pair_count(a, b, out), n3 = common_size(a, t);
  return n < n3 ? n : n3;
}
}  // namespace batch
}  // namespace detail

/// out[i] = slerp(a[i], b[i], t) for every pair (SoA). a and b must have the same size.
template <class T>
void slerp(const quat_soa<T>& a, const quat_soa<T>& b, detail::non_deduced_t<T> t, quat_soa<T>& out,
           batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_soa<detail::batch::accurate_kernel>(
      a, b, &t, 0, out, detail::batch::pair_count(a, b, out), path);
}

/// out[i] = slerp(a[i], b[i], t[i]) for every pair (SoA); t must have a's size.
template <class T>
void slerp(const quat_soa<T>& a, const quat_soa<T>& b, const std::vector<T>& t, quat_soa<T>& out,
           batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_soa<detail::batch::accurate_kernel>(
      a, b, t.data(), 1, out, detail::batch::pair_count(a, b, t, out), path);
}

/// out[i] = slerp_fast(a[i], b[i], t) for every pair (SoA); as the pointer version.
template <class T>
void slerp_fast(const quat_soa<T>& a, const quat_soa<T>& b, detail::non_deduced_t<T> t,
                quat_soa<T>& out, batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_soa<detail::batch::fast_kernel>(a, b, &t, 0, out,
                                                       detail::batch::pair_count(a, b, out), path);
}

/// out[i] = slerp_fast(a[i], b[i], t[i]) for every pair (SoA); t must have a's size.
template <class T>
void slerp_fast(const quat_soa<T>& a, const quat_soa<T>& b, const std::vector<T>& t,
                quat_soa<T>& out, batch_path path = batch_path::automatic) noexcept {
  detail::batch::slerp_soa<detail::batch::fast_kernel>(
      a, b, t.data(), 1, out, detail::batch::pair_count(a, b, t, out), path);
}

}  // namespace orient
