#pragma once
/// Euler angles in all 24 conventions, and roll/pitch/yaw (lecture 08-12 to 08-29, 08-88
/// to 08-99).
///
/// A convention is a sequence (enum class axes, 12 of them) and a frame:
///   frame::world  (extrinsic): each turn about the fixed world axis,
///                 R = R_c(third) · R_b(second) · R_a(first)   for axes::abc;
///   frame::object (intrinsic): each turn about the object's own, already turned axis,
///                 R = R_a(first) · R_b(second) · R_c(third).
/// In both, `first` is applied first. World + zxy is scipy's from_euler('zxy'), object +
/// zxy is scipy's 'ZXY'; GLM's eulerAngleXYZ(t1, t2, t3) is object + xyz. A world sequence
/// equals the reversed object sequence with the angles reversed (08-18: world RPY is
/// object YPR).
///
/// Canonical ranges: first and third in [−π, π]; second in [−π/2, π/2] for the Tait-Bryan
/// sequences (three different axes) and in [0, π] for the proper ones (first axis
/// repeated). Gimbal lock: when the second angle is within tolerance<T>::gimbal of its
/// singular value (±π/2, or 0 and π), the third angle is 0 and the first carries the whole
/// turn (08-98).

#include <cmath>
#include <type_traits>

#include "angle.hpp"
#include "convert.hpp"
#include "detail/atan2_lanes.hpp"
#include "detail/euler_sse2.hpp"
#include "detail/sqrt.hpp"
#include "detail/trig.hpp"
#include "frame.hpp"
#include "mat3.hpp"
#include "quat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace orient {

/// The 12 Euler sequences: six Tait-Bryan (three different axes) and six proper (the
/// first axis repeated). The letters name the axes in the order the turns are applied.
enum class axes { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };

/// Three angles in radians about the axes of a sequence, in the order they are applied.
template <class T>
struct euler {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T first{}, second{}, third{};
  constexpr euler() noexcept = default;
  constexpr euler(T first_, T second_, T third_) noexcept
      : first(first_), second(second_), third(third_) {}
};

/// Roll (about z), pitch (about x), yaw (about y), in radians: the lecture's standard
/// order (08-12, 08-15), the same as euler with axes::zxy (roll applied first).
template <class T>
struct rpy {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T roll{}, pitch{}, yaw{};
  constexpr rpy() noexcept = default;
  constexpr rpy(T roll_, T pitch_, T yaw_) noexcept : roll(roll_), pitch(pitch_), yaw(yaw_) {}
};

using eulerf = euler<float>;
using eulerd = euler<double>;
using rpyf = rpy<float>;
using rpyd = rpy<double>;

template <class T>
constexpr bool operator==(const euler<T>& a, const euler<T>& b) noexcept {
  return a.first == b.first && a.second == b.second && a.third == b.third;
}
template <class T>
constexpr bool operator!=(const euler<T>& a, const euler<T>& b) noexcept {
  return !(a == b);
}
template <class T>
constexpr bool operator==(const rpy<T>& a, const rpy<T>& b) noexcept {
  return a.roll == b.roll && a.pitch == b.pitch && a.yaw == b.yaw;
}
template <class T>
constexpr bool operator!=(const rpy<T>& a, const rpy<T>& b) noexcept {
  return !(a == b);
}

/// rpy as the euler triple of axes::zxy, and back.
template <class T>
constexpr euler<T> to_euler(const rpy<T>& r) noexcept {
  return euler<T>(r.roll, r.pitch, r.yaw);
}
template <class T>
constexpr rpy<T> to_rpy(const euler<T>& e) noexcept {
  return rpy<T>(e.first, e.second, e.third);
}

/// True for the six proper sequences (xyx, ..., zyz).
constexpr bool is_proper(axes a) noexcept { return static_cast<int>(a) >= 6; }

/// The same sequence read backwards (xyz ↔ zyx; a proper sequence is its own reverse).
constexpr axes reversed(axes a) noexcept {
  switch (a) {
    case axes::xyz:
      return axes::zyx;
    case axes::xzy:
      return axes::yzx;
    case axes::yxz:
      return axes::zxy;
    case axes::yzx:
      return axes::xzy;
    case axes::zxy:
      return axes::yxz;
    case axes::zyx:
      return axes::xyz;
    default:
      return a;
  }
}

namespace detail {

/// Axis indices (0 = x, 1 = y, 2 = z) of a sequence.
struct axis_triple {
  int i, j, k;
};
constexpr axis_triple axis_indices(axes a) noexcept {
  switch (a) {
    case axes::xyz:
      return {0, 1, 2};
    case axes::xzy:
      return {0, 2, 1};
    case axes::yxz:
      return {1, 0, 2};
    case axes::yzx:
      return {1, 2, 0};
    case axes::zxy:
      return {2, 0, 1};
    case axes::zyx:
      return {2, 1, 0};
    case axes::xyx:
      return {0, 1, 0};
    case axes::xzx:
      return {0, 2, 0};
    case axes::yxy:
      return {1, 0, 1};
    case axes::yzy:
      return {1, 2, 1};
    case axes::zxz:
      return {2, 0, 2};
    case axes::zyz:
      return {2, 1, 2};
  }
  return {0, 1, 2};
}

/// Calls f(integral_constant<int, I>, <J>, <K>) for the sequence a: the dispatch from the
/// run-time enum to the compile-time kernels, so each kernel is straight-line code.
template <class F>
decltype(auto) with_axes(axes a, F&& f) noexcept {
  using std::integral_constant;
  switch (a) {
    case axes::xyz:
      return f(integral_constant<int, 0>{}, integral_constant<int, 1>{},
               integral_constant<int, 2>{});
    case axes::xzy:
      return f(integral_constant<int, 0>{}, integral_constant<int, 2>{},
               integral_constant<int, 1>{});
    case axes::yxz:
      return f(integral_constant<int, 1>{}, integral_constant<int, 0>{},
               integral_constant<int, 2>{});
    case axes::yzx:
      return f(integral_constant<int, 1>{}, integral_constant<int, 2>{},
               integral_constant<int, 0>{});
    case axes::zxy:
      return f(integral_constant<int, 2>{}, integral_constant<int, 0>{},
               integral_constant<int, 1>{});
    case axes::zyx:
      return f(integral_constant<int, 2>{}, integral_constant<int, 1>{},
               integral_constant<int, 0>{});
    case axes::xyx:
      return f(integral_constant<int, 0>{}, integral_constant<int, 1>{},
               integral_constant<int, 0>{});
    case axes::xzx:
      return f(integral_constant<int, 0>{}, integral_constant<int, 2>{},
               integral_constant<int, 0>{});
    case axes::yxy:
      return f(integral_constant<int, 1>{}, integral_constant<int, 0>{},
               integral_constant<int, 1>{});
    case axes::yzy:
      return f(integral_constant<int, 1>{}, integral_constant<int, 2>{},
               integral_constant<int, 1>{});
    case axes::zxz:
      return f(integral_constant<int, 2>{}, integral_constant<int, 0>{},
               integral_constant<int, 2>{});
    default:
      return f(integral_constant<int, 2>{}, integral_constant<int, 1>{},
               integral_constant<int, 2>{});
  }
}

template <class T>
constexpr T& component(quat<T>& q, int i) noexcept {
  return i == 0 ? q.x : (i == 1 ? q.y : q.z);
}
template <class T>
constexpr T component(const quat<T>& q, int i) noexcept {
  return i == 0 ? q.x : (i == 1 ? q.y : q.z);
}

/// The sines and cosines of a1/2, a2/2, a3/2: one range check for the three angles (a
/// single predictable branch), then the polynomials of T, and std::sin/cos beyond the range.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE void half_sincos3(T a1, T a2, T a3, sin_cos<T>& h1, sin_cos<T>& h2,
                                              sin_cos<T>& h3) noexcept {
  const T x1 = a1 * T(0.5), x2 = a2 * T(0.5), x3 = a3 * T(0.5);
  // The sum is NaN if any angle is NaN (which must not reach sincos_reduced), and in range
  // only if each angle is.
  if constexpr (has_trig_poly<T>) {
    if (in_reduce_range(std::fabs(x1) + std::fabs(x2) + std::fabs(x3))) {
      h1 = sincos_reduced(x1), h2 = sincos_reduced(x2), h3 = sincos_reduced(x3);
      return;
    }
  }
  h1 = sincos(x1), h2 = sincos(x2), h3 = sincos(x3);
}

/// q_K(a3) · q_J(a2) · q_I(a1): turns about the fixed axes I, then J, then K (I ≠ J ≠ K,
/// K == I allowed), each basis quaternion [cos a/2, sin a/2 e]. 6 sin/cos and about 20
/// multiplications, with no multiplication by a known zero.
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> extrinsic_to_quat(T a1, T a2, T a3) noexcept {
  static_assert(I != J && J != K, "consecutive axes must differ");
  using C = T;
  constexpr int M = 3 - I - J;               // the axis not in {I, J}
  constexpr bool cyclic = J == (I + 1) % 3;  // (I, J, M) an even permutation
  sin_cos<C> h1, h2, h3;
  half_sincos3(a1, a2, a3, h1, h2, h3);
  const C c1 = h1.c, s1 = h1.s, c2 = h2.c, s2 = h2.s, c3 = h3.c, s3 = h3.s;
  // p = q_J(a2) q_I(a1) = [c2 c1, c2 s1 e_I + c1 s2 e_J + s2 s1 (e_J × e_I)].
  quat<C> p;
  p.w = c2 * c1;
  component(p, I) = c2 * s1;
  component(p, J) = c1 * s2;
  component(p, M) = cyclic ? -(s2 * s1) : s2 * s1;
  // q = [c3, s3 e_K] p: w = c3 pw − s3 p_K, v = c3 pv + s3 pw e_K + s3 e_K × pv.
  constexpr int K1 = (K + 1) % 3, K2 = (K + 2) % 3;
  quat<C> q;
  q.w = c3 * p.w - s3 * component(p, K);
  component(q, K) = c3 * component(p, K) + s3 * p.w;
  component(q, K1) = c3 * component(p, K1) - s3 * component(p, K2);
  component(q, K2) = c3 * component(p, K2) + s3 * component(p, K1);
  return q;
}

/// extrinsic_to_quat kept out of line: where the SIMD lanes take the common case, the
/// scalar code is only for angles beyond their range, infinity and NaN.
template <int I, int J, int K, class T>
ORIENT_DETAIL_NOINLINE quat<T> extrinsic_to_quat_outline(T a1, T a2, T a3) noexcept {
  return extrinsic_to_quat<I, J, K>(a1, a2, a3);
}

/// What the public conversions call: extrinsic_to_quat, for float on SSE2's lanes where
/// the build has them (detail/platform.hpp, exception 1; the same bits).
template <int I, int J, int K, class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> euler_to_quat(T a1, T a2, T a3) noexcept {
#if ORIENT_DETAIL_SSE2_LANES
  if constexpr (std::is_same_v<T, float>) {
    quat<T> q;
    if (extrinsic_to_quat_sse2<I, J, K>(a1, a2, a3, q)) return q;
    return extrinsic_to_quat_outline<I, J, K>(a1, a2, a3);
  }
#endif
  return extrinsic_to_quat<I, J, K>(a1, a2, a3);
}

/// Where a to_euler result sits relative to gimbal lock.
enum class lock_state { none, at_low, at_high };

template <class T>
struct euler_solution {
  euler<T> angles;
  lock_state lock;
};

/// The product u v of the complex numbers u = (ur, ui), v = (vr, vi), and arg(u v) in
/// (−π, π]. (A build with FMA contraction may contract each inlined copy its own way.)
template <class T>
struct complex_parts {
  T im, re;
};
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE complex_parts<T> product_parts(T ur, T ui, T vr, T vi) noexcept {
  return {ur * vi + ui * vr, ur * vr - ui * vi};
}
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T arg_product(T ur, T ui, T vr, T vi) noexcept {
  const complex_parts<T> z = product_parts(ur, ui, vr, vi);
  return detail::atan2(z.im, z.re);
}

/// Whether extrinsic_from_quat takes its three atan2 with the off-lock arguments before
/// the lock test (off_lock_angles), so that none waits for it: float with the SSE2 lanes,
/// double except where a loop of the branch-free code vectorizes (platform.hpp, exception
/// 3). The same bits either way.
template <class T>
constexpr bool off_lock_first = (std::is_same_v<T, float> && ORIENT_DETAIL_SSE2_LANES) ||
                                (std::is_same_v<T, double> && !ORIENT_DETAIL_LOCK_TEST_FIRST);

/// atan2 of the middle angle's (y, x) and the off-lock a1 = arg((a + ib)(c − id)) and
/// a3 = arg((a + ib)(c + id)), as [middle, a1, a3]: float on the lanes of one SSE2
/// register, double one after the other.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE void off_lock_angles(T my, T mx, T a, T b, T c, T d,
                                                 T (&angle)[3]) noexcept {
  const complex_parts<T> z1 = product_parts(a, b, c, -d), z3 = product_parts(a, b, c, d);
#if ORIENT_DETAIL_SSE2_LANES
  if constexpr (std::is_same_v<T, float>) {
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, atan2_lanes(_mm_setr_ps(my, z1.im, z3.im, 0.0f),
                                    _mm_setr_ps(mx, z1.re, z3.re, 1.0f)));
    angle[0] = lanes[0], angle[1] = lanes[1], angle[2] = lanes[2];
    return;
  }
#endif
  angle[0] = detail::atan2(my, mx), angle[1] = detail::atan2(z1.im, z1.re);
  angle[2] = detail::atan2(z3.im, z3.re);
}

/// The extrinsic angles (a1 about I, then a2 about J, then a3 about K) of the unit q:
/// Bernardes and Viollet, "Quaternion to Euler angles conversion: a direct, general and
/// computationally efficient method", PLOS ONE 2022, one code path for all 12 sequences.
/// q is first written in the sequence's own "proper" basis (a, b, c, d); then
///   (a1 + a3)/2 = atan2(b, a),  (a1 − a3)/2 = atan2(−d, c),
///   middle = 2 atan2(|(c, d)|, |(a, b)|)  (Tait-Bryan: minus π/2),
/// all of them atan2 forms, accurate at every distance from lock (no asin or acos of a
/// rounded value). a1 and a3 come straight out of one atan2 each as the argument of a
/// product of two complex numbers, so they are already in (−π, π]. At lock (within
/// tolerance<T>::gimbal), a3 = 0 and a1 carries the whole turn; with zero_first it is the
/// other way round (what frame::object needs after the reversal). q need not be unit
/// (every formula is scale-free) but |q|⁴ must not overflow. lanes = false keeps the
/// plain code where off_lock_first would take off_lock_angles (for the tests).
template <int I, int J, int K, class T, bool lanes = true>
ORIENT_DETAIL_ALWAYS_INLINE euler_solution<T> extrinsic_from_quat(const quat<T>& q,
                                                                  bool zero_first) noexcept {
  constexpr bool proper = I == K;
  constexpr int K3 = proper ? 3 - I - J : K;
  // +1 when (I, J, K3) is an even permutation of (x, y, z), −1 when odd.
  constexpr int sign = (I - J) * (J - K3) * (K3 - I) / 2;
  const T qi = component(q, I), qj = component(q, J), qk = component(q, K3) * T(sign);
  const T a = proper ? q.w : q.w - qj;
  const T b = proper ? qi : qi + qk;
  const T c = proper ? qj : qj + q.w;
  const T d = proper ? qk : qk - qi;
  const T p = a * a + b * b, r = c * c + d * d;
  const T tol = tolerance<T>::gimbal;
  // middle = 2 atan2(√r, √p) = atan2(2√(pr), p − r): one square root, accurate at 0 and π.
  const T my = T(2) * detail::sqrt_nonneg(p * r), mx = p - r;
  if constexpr (lanes && off_lock_first<T>) {
    // The three atan2 with the arguments they take off lock, so that none waits for the
    // lock test (and float's run together); at lock (and for NaN) the code below.
    T angle[3];
    off_lock_angles(my, mx, a, b, c, d, angle);
    if (angle[0] > tol && angle[0] < pi_v<T> - tol) {
      return {euler<T>(angle[1], proper ? angle[0] : angle[0] - half_pi_v<T>,
                       angle[2] * T(proper ? 1 : sign)),
              lock_state::none};
    }
  }
  const T middle = detail::atan2(my, mx);
  const bool low = middle <= tol, high = middle >= pi_v<T> - tol;
  // a1 = arg((a + ib)(c − id)), a3 = arg((a + ib)(c + id)); at lock one of the half
  // angles is undefined and the other is doubled: arg(z²).
  // Written as selects, so a loop of conversions has no data-dependent branch.
  const bool lo1 = low, hi1 = high && !low;  // which doubled half angle a1 takes
  const bool lo3 = low && zero_first, hi3 = hi1 && zero_first;
  const T ur = hi1 ? c : a, ui = hi1 ? -d : b;  // a1: (a + ib)(c − id), or z² at lock
  const T vr = lo1 ? a : c, vi = lo1 ? b : -d;
  const T xr = hi3 ? c : a, xi = hi3 ? d : b;  // a3: (a + ib)(c + id), or z² at lock
  const T yr = lo3 ? a : c, yi = lo3 ? b : d;
  const bool locked = low || high;
  const T a1_raw = arg_product(ur, ui, vr, vi);
  const T a3_raw = arg_product(xr, xi, yr, yi);
  const T a1 = locked && zero_first ? T(0) : a1_raw;
  const T a3 = locked && !zero_first ? T(0) : a3_raw * T(proper ? 1 : sign);
  const T a2 = proper ? middle : middle - half_pi_v<T>;
  return {euler<T>(a1, a2, a3),
          low ? lock_state::at_low : (high ? lock_state::at_high : lock_state::none)};
}

/// to_euler with the lock state, for the continuity rule.
template <class T>
euler_solution<T> euler_from_quat(const quat<T>& q, axes ax, frame f) noexcept {
  if (f == frame::world) {
    return with_axes(ax, [&](auto i, auto j, auto k) {
      return extrinsic_from_quat<decltype(i)::value, decltype(j)::value, decltype(k)::value>(q,
                                                                                             false);
    });
  }
  euler_solution<T> s = with_axes(reversed(ax), [&](auto i, auto j, auto k) {
    return extrinsic_from_quat<decltype(i)::value, decltype(j)::value, decltype(k)::value>(q, true);
  });
  s.angles = euler<T>(s.angles.third, s.angles.second, s.angles.first);
  return s;
}

/// x + 2πk for the integer k that brings it nearest to target.
template <class T>
T nearest_turn(T x, T target) noexcept {
  return x + two_pi_v<T> * std::nearbyint((target - x) / two_pi_v<T>);
}

/// The other Euler branch: the same rotation with the middle angle mirrored.
template <class T>
euler<T> other_branch(const euler<T>& e, bool proper) noexcept {
  return euler<T>(e.first + pi_v<T>, proper ? -e.second : pi_v<T> - e.second, e.third + pi_v<T>);
}
}  // namespace detail

/// The unit quaternion of the Euler angles e in sequence ax and frame f (see the top of
/// this file for the defining equations). Any finite angles; within a few ε of exact.
template <class T>
quat<T> to_quat(const euler<T>& e, axes ax, frame f) noexcept {
  if (f == frame::world) {
    return detail::with_axes(ax, [&](auto i, auto j, auto k) {
      return detail::euler_to_quat<decltype(i)::value, decltype(j)::value, decltype(k)::value>(
          e.first, e.second, e.third);
    });
  }
  // object abc (first, second, third) = world cba (third, second, first)
  return detail::with_axes(reversed(ax), [&](auto i, auto j, auto k) {
    return detail::euler_to_quat<decltype(i)::value, decltype(j)::value, decltype(k)::value>(
        e.third, e.second, e.first);
  });
}

/// The rotation matrix of the Euler angles e in sequence ax and frame f: equal to the
/// product of the three basis rotations (08-90, 08-92; there written for row vectors).
template <class T>
mat3<T> to_mat3(const euler<T>& e, axes ax, frame f) noexcept {
  return to_mat3(to_quat(e, ax, f));
}

/// The Euler angles of the unit quaternion q in sequence ax and frame f, in the canonical
/// ranges, with the gimbal-lock rule (third = 0 within tolerance<T>::gimbal of lock). The
/// angles rebuild q to a few ε at every distance from lock; at lock the rotation is
/// reproduced to within the distance from lock (at most tolerance<T>::gimbal). q and −q give
/// the same angles, bit for bit except where a sum of components is exactly zero: there an
/// angle can differ by an ulp, or be π for one and −π for the other (the same rotation). Method:
/// Bernardes and Viollet 2022 (atan2 forms only, no asin). NaN in, NaN out.
template <class T>
euler<T> to_euler(const quat<T>& q, axes ax, frame f) noexcept {
  return detail::euler_from_quat(q, ax, f).angles;
}

/// The Euler angles of the rotation matrix m (through to_quat(m), so m must be a rotation).
template <class T>
euler<T> to_euler(const mat3<T>& m, axes ax, frame f) noexcept {
  return to_euler(to_quat(m), ax, f);
}

/// Of all the triples that give the rotation q in sequence ax and frame f (both Euler
/// branches, each angle shifted by any multiple of 2π), the one with the smallest sum of
/// squared differences to `previous`: an editor or an animation curve that feeds back its
/// last value never jumps from 179° to −179° or flips (0, 80, 0) into (180, 100, 180).
/// The result may leave the canonical ranges. At gimbal lock (within tolerance<T>::gimbal)
/// only first ± third is defined: the split between them is the one nearest previous.
template <class T>
euler<T> to_euler(const quat<T>& q, axes ax, frame f, const euler<T>& previous) noexcept {
  using detail::nearest_turn;
  const detail::euler_solution<T> s = detail::euler_from_quat(q, ax, f);
  const bool proper = is_proper(ax);
  const euler<T> alt = detail::other_branch(s.angles, proper);
  if (s.lock == detail::lock_state::none) {
    const auto shifted = [&](const euler<T>& e) {
      return euler<T>(nearest_turn(e.first, previous.first),
                      nearest_turn(e.second, previous.second),
                      nearest_turn(e.third, previous.third));
    };
    const auto cost = [&](const euler<T>& e) {
      const T d1 = e.first - previous.first, d2 = e.second - previous.second,
              d3 = e.third - previous.third;
      return d1 * d1 + d2 * d2 + d3 * d3;
    };
    const euler<T> e0 = shifted(s.angles), e1 = shifted(alt);
    return cost(e1) < cost(e0) ? e1 : e0;
  }
  // Locked: the rotation fixes only u = first + σ third (mod 2π). σ comes from the
  // kernel's half angles: at the low lock a1 + a3' is fixed, at the high lock a1 − a3',
  // with a3' = sign · a3 for Tait-Bryan; the object frame only swaps first and third.
  const detail::axis_triple t = detail::axis_indices(f == frame::world ? ax : reversed(ax));
  const int k3 = proper ? 3 - t.i - t.j : t.k;
  const int sign = proper ? 1 : (t.i - t.j) * (t.j - k3) * (k3 - t.i) / 2;
  const T sigma = T((s.lock == detail::lock_state::at_low ? 1 : -1) * sign);
  const T m0 = nearest_turn(s.angles.second, previous.second);
  const T m1 = nearest_turn(alt.second, previous.second);
  const T middle = std::fabs(m1 - previous.second) < std::fabs(m0 - previous.second) ? m1 : m0;
  const T u = s.angles.first + sigma * s.angles.third;
  const T target = previous.first + sigma * previous.third;
  const T r = nearest_turn(u, target) - target;  // the nearest line first + σ third = u + 2πk
  return euler<T>(previous.first + r * T(0.5), middle, previous.third + sigma * r * T(0.5));
}

/// The same triple rotation-wise, in the canonical ranges: first and third in [−π, π],
/// second in [−π/2, π/2] (Tait-Bryan) or [0, π] (proper), using the identities
/// (a, b, c) ≡ (a + π, π − b, c + π) (Tait-Bryan) and (a, b, c) ≡ (a + π, −b, c + π)
/// (proper), which hold in both frames (08-25), and wrap_rad (exact reduction by 2π). No
/// gimbal-lock rule is applied. NaN and infinity give NaN.
template <class T>
euler<T> canonical(const euler<T>& e, axes ax) noexcept {
  euler<T> r(wrap_rad(e.first), wrap_rad(e.second), wrap_rad(e.third));
  const bool flip =
      is_proper(ax) ? r.second < T(0) : (r.second > half_pi_v<T> || r.second < -half_pi_v<T>);
  if (flip) {
    const T mid = is_proper(ax) ? -r.second : (r.second > T(0) ? pi_v<T> : -pi_v<T>)-r.second;
    r = euler<T>(wrap_rad(r.first + pi_v<T>), mid, wrap_rad(r.third + pi_v<T>));
  }
  return r;
}

// ---- roll, pitch, yaw (axes::zxy) ----

/// The unit quaternion of roll, pitch, yaw: world (default) R = Ry(yaw) Rx(pitch) Rz(roll),
/// which is GLM's yawPitchRoll(yaw, pitch, roll); object R = Rz(roll) Rx(pitch) Ry(yaw).
/// Always inlined: g++ otherwise keeps it out of line in a file that calls it from more
/// than one place, and a loop of calls then no longer vectorizes (g++ AVX-512 builds).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> to_quat(const rpy<T>& a, frame f = frame::world) noexcept {
  return f == frame::world ? detail::euler_to_quat<2, 0, 1>(a.roll, a.pitch, a.yaw)
                           : detail::euler_to_quat<1, 0, 2>(a.yaw, a.pitch, a.roll);
}
/// The rotation matrix of roll, pitch, yaw (see to_quat(rpy, frame)).
template <class T>
mat3<T> to_mat3(const rpy<T>& a, frame f = frame::world) noexcept {
  return to_mat3(to_quat(a, f));
}
/// Roll, pitch, yaw of the unit quaternion q, in world space by default (08-18): roll and
/// yaw in [−π, π], pitch in [−π/2, π/2]; at gimbal lock (pitch = ±π/2) yaw is 0 and roll
/// carries the turn (08-98). See to_euler for the precision. Always inlined, as
/// to_quat(rpy, frame): a loop of it vectorizes in g++ AVX-512 builds only when it is inlined.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE rpy<T> to_rpy(const quat<T>& q, frame f = frame::world) noexcept {
  if (f == frame::world) return to_rpy(detail::extrinsic_from_quat<2, 0, 1>(q, false).angles);
  const euler<T> e = detail::extrinsic_from_quat<1, 0, 2>(q, true).angles;
  return rpy<T>(e.third, e.second, e.first);
}
/// Roll, pitch, yaw of the rotation matrix m (world space by default).
template <class T>
rpy<T> to_rpy(const mat3<T>& m, frame f = frame::world) noexcept {
  return to_rpy(to_quat(m), f);
}
/// Roll, pitch, yaw of q nearest previous (the continuity rule of to_euler with previous).
template <class T>
rpy<T> to_rpy(const quat<T>& q, frame f, const rpy<T>& previous) noexcept {
  return to_rpy(to_euler(q, axes::zxy, f, to_euler(previous)));
}
/// canonical for roll, pitch, yaw (axes::zxy).
template <class T>
rpy<T> canonical(const rpy<T>& a) noexcept {
  return to_rpy(canonical(to_euler(a), axes::zxy));
}

}  // namespace orient
