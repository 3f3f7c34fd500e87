#pragma once
/// 2D rotations as unit complex numbers (lecture 08-33 to 08-42).
///
/// rot2<T> is re + i·im = cos θ + i sin θ (08-42). Multiplying a point p = x + iy by r
/// turns it counter-clockwise by θ (08-41): r * v. r2 * r1 turns by r1 first, then r2 (2D
/// rotations commute, so the order only matters for rounding). Unlike quaternions this is a
/// single cover: r and −r are different rotations (θ and θ + π). General complex arithmetic
/// is std::complex<T>; rot2 converts to and from it.

#include <cmath>
#include <complex>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace orient {

template <class T>
struct rot2 {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T re, im;

  /// The identity rotation 1 + 0i.
  constexpr rot2() noexcept : re(1), im(0) {}
  /// re + i·im, taken as given: a rotation needs re² + im² = 1 (see normalize).
  constexpr rot2(T re_, T im_) noexcept : re(re_), im(im_) {}
  /// From a std::complex, taken as given (unit for a rotation; see normalize).
  constexpr explicit rot2(const std::complex<T>& c) noexcept : re(c.real()), im(c.imag()) {}

  static constexpr rot2 identity() noexcept { return rot2(); }
  /// The counter-clockwise turn by `angle` radians: cos θ + i sin θ (08-42).
  static rot2 from_angle(T angle) noexcept { return rot2(std::cos(angle), std::sin(angle)); }
};

using rot2f = rot2<float>;
using rot2d = rot2<double>;

/// The same complex number as a std::complex.
template <class T>
constexpr std::complex<T> to_complex(const rot2<T>& r) noexcept {
  return std::complex<T>(r.re, r.im);
}

/// Complex product: a * b turns by b, then by a (their angles add).
template <class T>
constexpr rot2<T> operator*(const rot2<T>& a, const rot2<T>& b) noexcept {
  return rot2<T>(a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re);
}
template <class T>
constexpr rot2<T>& operator*=(rot2<T>& a, const rot2<T>& b) noexcept {
  return a = a * b;
}

/// Turns v counter-clockwise by r's angle: (re + i·im)(x + iy) = (re·x − im·y) + i(im·x + re·y)
/// (08-42). Assumes unit r (otherwise v is also scaled by |r|).
template <class T>
constexpr vec2<T> operator*(const rot2<T>& r, vec2<T> v) noexcept {
  return {r.re * v.x - r.im * v.y, r.im * v.x + r.re * v.y};
}
/// The same as r * v.
template <class T>
constexpr vec2<T> rotate(const rot2<T>& r, vec2<T> v) noexcept {
  return r * v;
}

/// Exact, component-wise equality.
template <class T>
constexpr bool operator==(const rot2<T>& a, const rot2<T>& b) noexcept {
  return a.re == b.re && a.im == b.im;
}
template <class T>
constexpr bool operator!=(const rot2<T>& a, const rot2<T>& b) noexcept {
  return !(a == b);
}

/// The conjugate re − i·im (08-36): for a unit r, the inverse rotation.
template <class T>
constexpr rot2<T> conjugate(const rot2<T>& r) noexcept {
  return rot2<T>(r.re, -r.im);
}
/// The inverse rotation of a unit r: its conjugate (r r* = |r|² = 1, 08-37).
template <class T>
constexpr rot2<T> inverse(const rot2<T>& r) noexcept {
  return conjugate(r);
}

/// The rotation angle atan2(im, re) in (−π, π]: a half turn gives +π, also for im = −0
/// (atan2 alone would give −π there). Scale-free: r need not be unit.
template <class T>
T angle(const rot2<T>& r) noexcept {
  const T a = std::atan2(r.im, r.re);
  return a <= -pi_v<T> ? pi_v<T> : a;
}

/// re² + im² (08-37: p p* = a² + b²).
template <class T>
constexpr T norm_sq(const rot2<T>& r) noexcept {
  return r.re * r.re + r.im * r.im;
}
/// |r| = √(r r*) (08-38), without overflow or underflow.
template <class T>
T norm(const rot2<T>& r) noexcept {
  return std::hypot(r.re, r.im);
}

/// r / |r|, robust to tiny and huge r; nullopt for zero. NaN or infinity in, NaN out.
template <class T>
std::optional<rot2<T>> try_normalize(const rot2<T>& r) noexcept {
  if (auto u = detail::try_unit(vec2<T>{r.re, r.im})) return rot2<T>(u->x, u->y);
  return std::nullopt;
}
/// r / |r|. Zero has no direction: returns the identity and ORIENT_ASSERT fires.
template <class T>
rot2<T> normalize(const rot2<T>& r) noexcept {
  if (auto u = try_normalize(r)) return *u;
  ORIENT_ASSERT(false && "orient::normalize: a zero rot2 has no angle");
  return rot2<T>::identity();
}

/// The turn from r0 to r1, in (−π, π]: angle(r1 · r0*). A half turn gives +π.
template <class T>
T angle_between(const rot2<T>& r0, const rot2<T>& r1) noexcept {
  return angle(r1 * conjugate(r0));
}

/// Constant-speed interpolation the short way: from_angle(t·φ)·r0 with
/// φ = angle_between(r0, r1) ∈ (−π, π] (a half turn goes counter-clockwise). t = 0 returns r0
/// and t = 1 returns r1 exactly; t outside [0, 1] extrapolates along the circle. Unit inputs;
/// the result is unit. NaN in, NaN out.
template <class T>
rot2<T> slerp(const rot2<T>& r0, const rot2<T>& r1, detail::non_deduced_t<T> t) noexcept {
  if (t == T(1)) return r1;
  const T theta = angle_between(r0, r1);
  T turn = t * theta;
  if (std::isinf(turn) && std::isfinite(t) && std::isfinite(theta)) {
    // t θ overflows (t near the largest value): the same turn modulo 2π, from t modulo the
    // period 2π/θ (exact), so the result is a rotation, not NaN.
    turn = std::fmod(t, two_pi_v<T> / theta) * theta;
  }
  return rot2<T>::from_angle(turn) * r0;
}

/// Normalized linear interpolation normalize((1 − t)·r0 + t·r1): the short way, faster
/// than slerp, not at constant speed. For opposite r0 and r1 the chord passes through 0 at
/// t = 1/2: the result then is the counter-clockwise quarter turn from r0 (slerp's
/// midpoint), and it jumps from r0 to r1 there. Inputs need not be unit. NaN in, NaN out.
template <class T>
rot2<T> nlerp(const rot2<T>& r0, const rot2<T>& r1, detail::non_deduced_t<T> t) noexcept {
  // For |t| > 1 both weights divided by |t| (the same direction; no overflow for any t).
  T a = T(1) - t, b = t;
  if (std::fabs(t) > T(1)) a = a / std::fabs(t), b = b / std::fabs(t);
  const rot2<T> m(a * r0.re + b * r1.re, a * r0.im + b * r1.im);
  if (auto u = try_normalize(m)) return *u;
  return rot2<T>(T(0), T(1)) * normalize(r0);
}

}  // namespace orient
