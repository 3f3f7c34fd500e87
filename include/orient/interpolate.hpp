#pragma once
/// Quaternion interpolation (lecture 08-73 to 08-83): slerp, slerp_long, nlerp, slerp_fast,
/// squad with its intermediate() tangents, and rotate_towards.
///
/// Shortest path: slerp, nlerp and slerp_fast negate q1 when dot(q0, q1) < 0 (strictly; at
/// dot == 0 q1 is kept), so they turn by angle_between(q0, q1) ≤ π. slerp_long takes the
/// other way round the same great circle. squad and intermediate are Shoemake's, with GLM's
/// argument order and formulas; like GLM's they do not flip signs.
/// The measured error bounds are in docs/interpolation.md.

#include <cmath>
#include <limits>
#include <type_traits>

#include "config.hpp"
#include "detail/coefficients.hpp"
#include "detail/nlerp_sse2.hpp"
#include "detail/platform.hpp"
#include "quat.hpp"
#include "scalar.hpp"

namespace orient {

namespace detail {

/// The type slerp computes in: float inputs are carried in double (cheap, and it leaves
/// only the final rounding to float), double and long double in themselves.
template <class T>
using interp_t = std::conditional_t<std::is_same_v<T, float>, double, T>;

/// A quaternion's components converted to C, for the internal arithmetic.
template <class C>
struct quat4 {
  C x, y, z, w;
};
template <class C, class T>
constexpr quat4<C> widen(const quat<T>& q) noexcept {
  return {C(q.x), C(q.y), C(q.z), C(q.w)};
}
template <class C>
constexpr C dot4(const quat4<C>& a, const quat4<C>& b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
/// w0·a + w1·b, rounded to T once per component.
template <class T, class C>
constexpr quat<T> combine(C w0, const quat4<C>& a, C w1, const quat4<C>& b) noexcept {
  return quat<T>::from_xyzw(T(w0 * a.x + w1 * b.x), T(w0 * a.y + w1 * b.y), T(w0 * a.z + w1 * b.z),
                            T(w0 * a.w + w1 * b.w));
}

/// (sin(x)/x − 1)/x² for |x| ≤ π/2, as a polynomial in u = x² (detail/coefficients.hpp:
/// sinc_q_poly, Chebyshev interpolation; the Taylor series needs two terms more). sinc =
/// 1 + u·Q(u) has a relative error ≤ 3.6e-17 (double kernel, degree 7) and ≤ 1.1e-10
/// (float kernel, run in double, degree 4). Estrin's scheme: short dependency chains.
template <class C, bool for_float>
constexpr C sinc_q(C u) noexcept {
  const auto& c = sinc_q_poly<for_float>::c;  // highest power first
  const C u2 = u * u;
  if constexpr (for_float) {
    return (C(c[4]) + u * C(c[3])) + u2 * ((C(c[2]) + u * C(c[1])) + u2 * C(c[0]));
  } else {
    const C u4 = u2 * u2;
    return ((C(c[7]) + u * C(c[6])) + u2 * (C(c[5]) + u * C(c[4]))) +
           u4 * ((C(c[3]) + u * C(c[2])) + u2 * (C(c[1]) + u * C(c[0])));
  }
}

/// acos(c)² for c in [0, 1 + a few ulps], for the float kernel (run in double): the weights
/// need only θ², and acos(c) = √|1 − c|·P(c) with P of degree 8 fitted to acos(c)/√(1 − c)
/// at Chebyshev nodes (error ≤ 3.7e-9 rad in θ, measured), so θ² = |1 − c|·P(c)²: no sqrt,
/// no libm call, no jump. Its error moves slerp's result by < 1e-9 rad (see
/// slerp_weights). |1 − c|: c = 1 + 1 ulp (a rounded dot) gives θ ≈ 1e-8 rather than NaN,
/// which the weights cannot feel. NaN stays NaN. (The double kernel calls std::acos: as
/// fast here, and correctly rounded.)
ORIENT_DETAIL_ALWAYS_INLINE double acos_sq_f(double c) noexcept {
  const double c2 = c * c, c4 = c2 * c2;
  const double e01 = 1.570796323177175439880e+00 + c * -2.146012262498201609797e-01;
  const double e23 = 8.903147164319819059761e-02 + c * -5.060400373171771814911e-02;
  const double e45 = 3.261138406641964537953e-02 + c * -2.081215069290713592931e-02;
  const double e67 = 1.112696010080670497300e-02 + c * -4.034589382967176951489e-03;
  const double p = (e01 + c2 * e23) + c4 * ((e45 + c2 * e67) + c4 * 6.993961324556208225545e-04);
  return std::fabs(1.0 - c) * (p * p);
}

/// θ/sin θ for u = θ² ∈ [0, (π/2)²], for the float kernel (run in double): degree 7 fitted at
/// Chebyshev nodes, relative error ≤ 3.1e-9 (measured). It multiplies both weights, so its
/// error only scales the result (by less than a float's half ulp: the endpoints still round
/// to q0 and q1 exactly), and it takes the division off the critical path.
ORIENT_DETAIL_ALWAYS_INLINE double theta_over_sin_f(double u) noexcept {
  const double u2 = u * u, u4 = u2 * u2;
  return ((9.999999969288398361995e-01 + u * 1.666668230156379404004e-01) +
          u2 * (1.944314482965168368135e-02 + u * 2.054350818657538438014e-03)) +
         u4 * ((2.037475217069436116633e-04 + u * 2.641044696052013859838e-05) +
               u2 * (-3.681075795796176821995e-08 + u * 6.691244774374757535532e-07));
}

/// sin(x)/x for any x (libm), with its limit 1 at 0.
template <class C>
C sinc_any(C x) noexcept {
  return x == C(0) ? C(1) : std::sin(x) / x;
}

template <class C>
struct weights {
  C w0, w1;
};

/// The weights of slerp for t outside [0, 1] (and for long double): libm sines.
template <class C>
weights<C> slerp_weights_any(C theta, C t) noexcept {
  const C s = C(1) - t;
  const C k = sinc_any(theta);
  return {s * sinc_any(s * theta) / k, t * sinc_any(t * theta) / k};
}

/// slerp_weights_any out of the caller's loop, for t outside [0, 1] or NaN: x is θ² when
/// squared is set (the float kernel), else θ ∈ [0, π/2]. A t that is not finite or so large
/// (|t| > max/4) that tθ would overflow to infinity gives NaN weights, as before, but
/// without a libm call: every sine called then has a finite argument (no errno), so the
/// function has no side effect and is declared const, and the caller's loop need not
/// reload its pointers around it.
template <class C, bool squared>
ORIENT_DETAIL_NOINLINE ORIENT_DETAIL_CONST weights<C> slerp_weights_outside(C x, C t) noexcept {
  if (!(std::fabs(t) <= std::numeric_limits<C>::max() / C(4))) {
    const C nan = std::numeric_limits<C>::quiet_NaN();
    return {nan, nan};
  }
  if constexpr (squared) x = std::sqrt(x);  // x ≥ 0 or NaN: no errno
  return slerp_weights_any(x, t);
}

/// The weights (w0, w1) of slerp along the great circle from a to b, c = dot(a, b) ∈ [0, 1]:
/// w0 = sin((1−t)θ)/sin θ, w1 = sin(tθ)/sin θ, written with sinc so that θ → 0 needs no
/// branch: w0 = (1−t)·sinc((1−t)θ)/sinc θ. θ = acos(c) ∈ [0, π/2] is ill-conditioned near
/// c = 1, but the weights are flat there (w1 = t(1 + (1−t²)θ²/6 + ...)): an error δ in θ
/// moves the result by at most 0.1·δ along the arc, so it does not reach the result.
/// The double kernel divides (not multiplies by a reciprocal) so that t = 0 and t = 1 give
/// the weight x/x = 1 exactly: the endpoints come out bit for bit. (The float kernel's
/// weights are doubles within 3.1e-9 of 1 there, which still round to the float endpoint.)
template <class T, class C>
ORIENT_DETAIL_ALWAYS_INLINE weights<C> slerp_weights(C c, C t) noexcept {
  if constexpr (std::is_same_v<C, long double>) {
    return slerp_weights_any(std::acos(c > C(1) ? C(1) : c), t);
  } else {
    constexpr bool ff = std::is_same_v<T, float>;
    if constexpr (ff) {
      // Only θ² is needed: ua = (1−t)²θ², ub = t²θ², uk = θ².
      const C uk = acos_sq_f(c);
      if (!(t >= C(0) && t <= C(1))) return slerp_weights_outside<C, true>(uk, t);
      // The two weights as two lanes of the same code: compilers pack them into one
      // SSE2 register (measured 10-25% faster than two separate expressions).
      const C st[2] = {C(1) - t, t};
      C ab[2];
      for (int i = 0; i < 2; ++i) {
        const C u = (st[i] * st[i]) * uk;
        ab[i] = st[i] + st[i] * u * sinc_q<C, ff>(u);  // s·sinc(sθ) = s + s·u·Q(u)
      }
      // No division: 1/sinc θ = θ/sin θ as its own polynomial, beside the others.
      const C r = theta_over_sin_f(uk);
      return {ab[0] * r, ab[1] * r};
    } else {
      const C theta = std::acos(c > C(1) ? C(1) : c);
      if (!(t >= C(0) && t <= C(1))) return slerp_weights_outside<C, false>(theta, t);
      // As two lanes of the same code (packed by the compiler, as in the float kernel).
      const C st[2] = {C(1) - t, t};
      C ab[2];
      for (int i = 0; i < 2; ++i) {
        const C x = st[i] * theta, u = x * x;
        // sinc = 1 + u·Q(u), and s·sinc is summed as s + s·u·Q: one rounding fewer.
        ab[i] = st[i] + st[i] * u * sinc_q<C, ff>(u);
      }
      const C uk = theta * theta;
      const C k = C(1) + uk * sinc_q<C, ff>(uk);
      return {ab[0] / k, ab[1] / k};
    }
  }
}

/// The great-circle interpolation from a to b for any dot(a, b) = c, including the long
/// way (c < 0) and a == −b: cos(tθ)·a + sin(tθ)·u with u the unit vector in the plane of
/// a and b perpendicular to a. θ = 2·atan2(|a − b|, |a + b|) ∈ [0, π] (accurate at both
/// ends). When b == −a (no plane), u is a·k, a full turn about the object's z axis.
template <class T>
quat<T> great_circle(const quat<T>& a, const quat<T>& b, T t) noexcept {
  using C = interp_t<T>;
  const quat4<C> p = widen<C>(a), q = widen<C>(b);
  const C c = dot4(p, q);
  const quat4<C> dm{p.x - q.x, p.y - q.y, p.z - q.z, p.w - q.w};
  const quat4<C> dp{p.x + q.x, p.y + q.y, p.z + q.z, p.w + q.w};
  const C theta = C(2) * std::atan2(std::sqrt(dot4(dm, dm)), std::sqrt(dot4(dp, dp)));
  quat4<C> u{q.x - c * p.x, q.y - c * p.y, q.z - c * p.z, q.w - c * p.w};
  // Once more against p (p need not be exactly unit): when b ≈ ±a, u is rounding noise,
  // most of it along p.
  const C e = dot4(u, p) / dot4(p, p);
  u = {u.x - e * p.x, u.y - e * p.y, u.z - e * p.z, u.w - e * p.w};
  const C n2 = dot4(u, u);
  const C eps = std::numeric_limits<C>::epsilon();
  if (n2 > C(256) * eps * eps) {
    const C r = C(1) / std::sqrt(n2);
    u = {u.x * r, u.y * r, u.z * r, u.w * r};
  } else if (!std::isnan(n2)) {  // b == ±a to rounding: no plane; turn about object z
    u = {p.y, -p.x, p.w, -p.z};  // a * [0, ẑ] = [−a.z, (a.y, −a.x, a.w)]
  }
  const C ang = C(t) * theta;
  return combine<T>(std::cos(ang), p, std::sin(ang), u);
}

}  // namespace detail

/// Spherical linear interpolation along the shortest arc (lecture 08-73..83):
/// [sin((1−t)ω) q0 + sin(tω) q1'] / sin ω with q1' = ±q1 the sign with dot(q0, q1') ≥ 0
/// (q1 is negated when dot < 0, strictly) and ω the angle between q0 and q1'. The slide
/// writes q1 in the second term, a slip: it is q2. Equals q0 (q0⁻¹ q1')^t (08-74).
///
/// Precondition: q0, q1 unit (ORIENT_ASSERT within 1e-3 of the squared norm); the result is
/// then unit to a few ulps and never NaN: q0 == q1 and q0 == −q1 both give q0 for every t
/// (q1' = q0), to rounding (within 2 ε per component for t in [0, 1], about 25 ε at
/// t = −2 or 3.5), and dot = ±1 ± 1 ulp is harmless. There is no separate nearly-parallel
/// branch, so no branch can drop the sign correction (the bug of glm #65 and filament
/// #3478): the weights tend smoothly to (1 − t, t). t = 0 returns q0 and t = 1 returns q1'
/// (q1 or −q1) exactly, bit for bit, except that a −0 component can come out +0 (w0·q0 +
/// 0·q1 adds a +0). t outside [0, 1] extrapolates along the same great circle. NaN in,
/// NaN out. Worst error over 1e6 pairs (docs/interpolation.md): float
/// 1.3e-7 rad (the final rounding; GLM's slerp 2.8e-7), double 7.0e-16 rad (at parity with
/// GLM's 6.1e-16, within an ulp of the double rounding floor).
template <class T>
quat<T> slerp(const quat<T>& q0, const quat<T>& q1, detail::non_deduced_t<T> t) noexcept {
  using C = detail::interp_t<T>;
  ORIENT_ASSERT(detail::unit_or_nan(q0) && detail::unit_or_nan(q1) &&
                "orient::slerp: q0 and q1 must be unit quaternions");
  const detail::quat4<C> p = detail::widen<C>(q0), q = detail::widen<C>(q1);
  const C d = detail::dot4(p, q);
  // −1 when d < 0, else +1; d + 0 turns −0 into +0, so dot == 0 (either zero) keeps q1.
  // copysign is a bit operation: no jump to mispredict on random signs.
  const C sign = std::copysign(C(1), d + C(0));
  const C c = std::fabs(d);  // ∈ [0, 1 + a few ulps]; NaN stays NaN
  const detail::weights<C> w = detail::slerp_weights<T, C>(c, C(t));
  return detail::combine<T>(w.w0, p, w.w1 * sign, q);
}

/// Spherical interpolation the long way round: the other arc of slerp's great circle, a
/// turn of 2π − angle_between(q0, q1). Negates q1 when dot(q0, q1) ≥ 0 (exactly where
/// slerp does not). For q0 == ±q1 (no great circle) the path is a full turn about the
/// object's z axis: q0 · [cos(πt), sin(πt) ẑ]. Unit inputs (precondition); the result is
/// unit; t = 0 gives q0 exactly. Nearly equal inputs leave the plane of the path poorly
/// determined (it is ill-conditioned), but the result stays unit and never NaN.
template <class T>
quat<T> slerp_long(const quat<T>& q0, const quat<T>& q1, detail::non_deduced_t<T> t) noexcept {
  ORIENT_ASSERT(detail::unit_or_nan(q0) && detail::unit_or_nan(q1) &&
                "orient::slerp_long: q0 and q1 must be unit quaternions");
  return detail::great_circle(q0, dot(q0, q1) >= T(0) ? -q1 : q1, t);
}

namespace detail {
/// The sum of the four products a.x b.x, ..., a.w b.w as (x + z) + (y + w), the order the
/// SSE2 lanes sum them in (detail/nlerp_sse2.hpp), so both give the same bits.
template <class T>
constexpr T dot_pairs(const quat<T>& a, const quat<T>& b) noexcept {
  return (a.x * b.x + a.z * b.z) + (a.y * b.y + a.w * b.w);
}

/// nlerp's arithmetic (see nlerp below).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> nlerp_generic(const quat<T>& q0, const quat<T>& q1,
                                                  T t) noexcept {
  const auto [a, b] = nlerp_weights(t, dot_pairs(q0, q1));
  const quat<T> m = quat<T>::from_xyzw(a * q0.x + b * q1.x, a * q0.y + b * q1.y,
                                       a * q0.z + b * q1.z, a * q0.w + b * q1.w);
  const T n2 = dot_pairs(m, m);
  // normalize(m) without its zero-input assertion (m is zero only for two zero inputs,
  // which give the identity): the range test in line, the careful path out of line.
  if (is_normal_length_sq(n2)) return divide_by_length(m, n2);
  return normalize_slow(m);
}
}  // namespace detail

/// Normalized linear interpolation along the shortest arc: normalize((1−t) q0 + t q1'),
/// q1' = ±q1 as in slerp. Same path as slerp but not at constant speed (it runs fastest in
/// the middle); cheaper. The sum is never zero for t in any range (its squared norm is at
/// least 1/2 for unit inputs), so the result is unit and never NaN; q0 == −q1 gives q0.
/// Inputs need not be unit (tiny and huge ones are rescaled, as by normalize; two zero
/// inputs give the identity). NaN in, NaN out. float runs on SSE2's lanes on x86-64, with
/// the same bits (detail/nlerp_sse2.hpp).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> nlerp(const quat<T>& q0, const quat<T>& q1,
                                          detail::non_deduced_t<T> t) noexcept {
#if ORIENT_DETAIL_SSE2_LANES
  if constexpr (std::is_same_v<T, float>) return detail::nlerp_sse2(q0, q1, t);
#endif
  return detail::nlerp_generic(q0, q1, t);
}

namespace detail {

/// c[0] + c[1]x + ... + c[N−1]x^(N−1) in Estrin's form: the powers x², x⁴, x⁸ and the pairs
/// c[2i] + c[2i+1]x are independent, so the dependency chain is about log2(N) multiply-adds
/// long instead of N (Horner).
template <int N, class T>
ORIENT_DETAIL_ALWAYS_INLINE constexpr T estrin(const T* c, T x) noexcept {
  static_assert(N >= 4 && N <= 10, "estrin: 4 to 10 coefficients");
  const T x2 = x * x;
  const T p01 = c[0] + c[1] * x, p23 = c[2] + c[3] * x;
  const T lo = p01 + x2 * p23;
  if constexpr (N == 4) {
    return lo;
  } else {
    const T x4 = x2 * x2;
    if constexpr (N == 5) {
      return lo + x4 * c[4];
    } else if constexpr (N == 6) {
      return lo + x4 * (c[4] + c[5] * x);
    } else if constexpr (N == 7) {
      return lo + x4 * ((c[4] + c[5] * x) + x2 * c[6]);
    } else {
      const T hi = (c[4] + c[5] * x) + x2 * (c[6] + c[7] * x);
      const T p = lo + x4 * hi;
      if constexpr (N == 8) return p;
      if constexpr (N == 9) return p + (x4 * x4) * c[8];
      if constexpr (N == 10) return p + (x4 * x4) * (c[8] + c[9] * x);
    }
  }
}

/// The coefficients of slerp_fast, per type: three polynomials fitted at Chebyshev nodes
/// (relative errors measured over their whole interval):
/// - g: θ² = y·g(y) with y = 1 − cos θ ∈ [0, 1], that is g(y) = acos(1 − y)²/y: degree 6
///   for float (3.4e-7), 9 otherwise (1.1e-9). An error in θ hardly moves the result (see
///   slerp_weights), and none of its rounding is amplified near y = 0.
/// - s: sin(x)/x as a polynomial in v = x² ∈ [0, (π/2)²]: degree 4 (1.3e-8) / 6 (7.8e-14).
///   sin(sθ)/θ = s·s(s²θ²): these two weights set the point on the arc.
/// - r: θ/sin θ as a polynomial in u = θ² ∈ [0, (π/2)²]: degree 3 (1.1e-4) / 7 (2.8e-9). It
///   is only the first guess of the common scale, which one Newton step then makes exact
///   (the error squares: < 2e-8 / 1e-17).
/// Arrays of the largest size; ng, ns, nr say how many coefficients are used.
template <class T>
struct slerp_fast_table {
  static constexpr bool low = std::is_same_v<T, float>;
  static constexpr int ng = low ? 7 : 10, ns = low ? 5 : 7, nr = low ? 4 : 8;
  T g[10], s[7], r[8];
  constexpr slerp_fast_table() noexcept : g(), s(), r() {
    using P = slerp_fast_poly<std::conditional_t<low, float, T>>;
    for (int i = 0; i < ng; ++i) g[i] = static_cast<T>(P::g[i]);
    for (int i = 0; i < ns; ++i) s[i] = static_cast<T>(P::s[i]);
    for (int i = 0; i < nr; ++i) r[i] = static_cast<T>(P::r[i]);
  }
};
template <class T>
inline constexpr slerp_fast_table<T> slerp_fast_coeffs{};

}  // namespace detail

/// Slerp with no trigonometric call, no sqrt, no division and no jump (so a loop of it
/// vectorizes), and short dependency chains (so the core overlaps consecutive calls).
/// With y = 1 − |dot(q0, q1)| (shortest path as slerp: q1 negated when dot < 0, strictly):
/// θ² = y·g(y), a = s·S(s²θ²) and b = t·S(t²θ²) (s = 1 − t, S(x²) = sin x/x), so that
/// a q0 + b q1' = (sin θ/θ)·slerp; the common scale comes from r(θ²) ≈ θ/sin θ and one
/// Newton step on the scalar |a q0 + b q1'|² = a² + b² + 2ab·cos θ (polynomials:
/// detail::slerp_fast_table). Unit inputs, t ∈ [0, 1]; the result is then unit to a few
/// ulps. Measured worst error over 1,000,002 pairs (random, nearly equal, nearly opposite;
/// docs/interpolation.md): float 3.7e-7 rad, double 1.7e-10 rad (the polynomials' error).
/// t = 0 and t = 1 give q0 and ±q1 to within 2 ε per component. q0 == ±q1 give q0. t outside [0, 1]
/// still lands on the great circle through q0 and q1, but the error grows fast (use
/// slerp). NaN in, NaN out.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> slerp_fast(const quat<T>& q0, const quat<T>& q1,
                                               detail::non_deduced_t<T> t) noexcept {
  using K = detail::slerp_fast_table<T>;
  const K& k = detail::slerp_fast_coeffs<T>;
  const T d = dot(q0, q1);
  const T sign = std::copysign(T(1), d + T(0));  // as in slerp: dot == 0 keeps q1
  const T c = d * sign;                          // cos θ ∈ [0, 1 + a few ulps]
  const T y = T(1) - c;
  const T u = y * detail::estrin<K::ng>(k.g, y);  // θ²
  const T s = T(1) - t;
  const T a = s * detail::estrin<K::ns>(k.s, (s * s) * u);  // sin(sθ)/θ
  const T b = t * detail::estrin<K::ns>(k.s, (t * t) * u);  // sin(tθ)/θ
  const T r = detail::estrin<K::nr>(k.r, u);                // ≈ θ/sin θ
  // |a q0 + b q1'|² r² ≈ 1; one Newton step for its inverse square root: 1.5 − e/2.
  const T e = (a * a + b * (b + T(2) * a * c)) * (r * r);
  T f = r * (T(1.5) - T(0.5) * e);
  if constexpr (!std::is_same_v<T, float> && !std::is_same_v<T, double>) {
    // Wider types use the double coefficients: once more, so that the scale is exact to
    // their rounding too (the error 1e-17 of one step is 100 long-double ulps).
    f = f * (T(1.5) - T(0.5) * (e * (T(1.5) - T(0.5) * e) * (T(1.5) - T(0.5) * e)));
  }
  const T w0 = a * f, w1 = b * f * sign;
  return quat<T>::from_xyzw(w0 * q0.x + w1 * q1.x, w0 * q0.y + w1 * q1.y, w0 * q0.z + w1 * q1.z,
                            w0 * q0.w + w1 * q1.w);
}

namespace detail {
/// Great-circle interpolation from q0 to q1 as given, without the shortest-path flip (GLM's
/// mix): slerp when dot ≥ 0, the long way (slerp_long) when dot < 0.
template <class T>
quat<T> slerp_no_flip(const quat<T>& q0, const quat<T>& q1, T t) noexcept {
  return dot(q0, q1) >= T(0) ? slerp(q0, q1, t) : great_circle(q0, q1, t);
}
}  // namespace detail

/// Shoemake's spherical cubic (squad) between keys q1 and q2 with tangents s1 and s2, in
/// GLM's argument order and formula: slerp(slerp(q1, q2, h), slerp(s1, s2, h), 2h(1 − h)).
/// As in Shoemake and GLM, none of the three slerps takes the shortest-path flip: each
/// follows the great circle between its arguments as given, so make consecutive keys
/// hemisphere-consistent first (negate q[i] when dot(q[i−1], q[i]) < 0) and build the
/// tangents with intermediate(). h = 0 gives q1 exactly, h = 1 gives q2 (exactly when
/// dot(q1, q2) ≥ 0, else to an ulp). Unit inputs; the result is unit.
template <class T>
quat<T> squad(const quat<T>& q1, const quat<T>& q2, const quat<T>& s1, const quat<T>& s2,
              detail::non_deduced_t<T> h) noexcept {
  return detail::slerp_no_flip(detail::slerp_no_flip(q1, q2, h), detail::slerp_no_flip(s1, s2, h),
                               T(2) * (T(1) - h) * h);
}

/// The squad tangent at key curr, between prev and next (Shoemake; GLM's formula, in the
/// world frame): exp(−(log(next·curr⁻¹) + log(prev·curr⁻¹))/4)·curr. Use it as
/// s_i = intermediate(q[i−1], q[i], q[i+1]); at the ends, repeat the end key. Unit inputs,
/// hemisphere-consistent as for squad; the result is unit.
template <class T>
quat<T> intermediate(const quat<T>& prev, const quat<T>& curr, const quat<T>& next) noexcept {
  const quat<T> inv = inverse(curr);
  return exp((log(next * inv) + log(prev * inv)) / T(-4)) * curr;
}

/// Turns q towards target by exactly min(max_angle, angle_between(q, target)) radians,
/// along the shortest arc (the path of slerp(q, target, ·)). Never overshoots: once
/// max_angle ≥ the remaining angle it returns target itself (bit for bit), so a loop
/// `q = rotate_towards(q, target, step)` arrives exactly and stays. max_angle ≤ 0 returns q.
/// Unit inputs; the result is unit. NaN in, NaN out.
template <class T>
quat<T> rotate_towards(const quat<T>& q, const quat<T>& target,
                       detail::non_deduced_t<T> max_angle) noexcept {
  quat<T> d = target * conjugate(q);  // the turn from q to target (unit q)
  if (d.w < T(0)) d = -d;             // the short way round
  const T s = length(d.vec());
  const T remaining = T(2) * std::atan2(s, d.w);
  if (max_angle >= remaining) return target;
  if (max_angle <= T(0)) return std::isnan(remaining) ? q * remaining : q;
  // 0 < max_angle < remaining, so s > 0: the axis d.vec()/s is well defined.
  const T h = max_angle * T(0.5);
  return quat<T>(std::cos(h), d.vec() * (std::sin(h) / s)) * q;
}

}  // namespace orient
