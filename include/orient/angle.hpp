#pragma once
/// Angle wrap and angle interpolation (lecture 08-22 to 08-27).
///
/// wrap_deg(x) = x − 360⌊(x + 180)/360⌋ ∈ [−180, 180) (08-27), computed exactly;
/// wrap_rad reduces by the period 2·pi_v<T> into [−pi_v<T>, pi_v<T>). The deltas and
/// interpolations go the short way round the circle: from 170° to −170° is +20°, not −340°
/// (08-26), and from 45° to 495° is +90°, not +450° (08-24; slide 08-25 says 45°, a slip).
/// Radians everywhere except the functions whose names end in _deg.

#include <cmath>
#include <type_traits>

#include "scalar.hpp"

namespace orient {

namespace detail {
/// x reduced modulo `period` into [−period/2, period/2), exactly: fmod is exact, and the
/// one correction step r ∓ period is exact too (Sterbenz: r and period are within a
/// factor of 2). `half` must be period/2 exactly. NaN and ±∞ give NaN.
template <class T>
T wrap_exact(T x, T period, T half) noexcept {
  T r = std::fmod(x, period);  // exact, in (−period, period), sign of x
  if (r >= half) {
    r -= period;
  } else if (r < -half) {
    r += period;
  }
  return r;
}
}  // namespace detail

/// Degrees wrapped into [−180, 180): x − 360⌊(x + 180)/360⌋ (lecture 08-27), exact for every
/// finite x (the literal formula rounds once |x| is large, for float already near 1e7).
/// wrap_deg(180) = −180, wrap_deg(−180) = −180, wrap_deg(540) = −180,
/// wrap_deg(1e-300) = 1e-300. Idempotent. NaN and ±∞ give NaN.
template <class T, enable_if_floating_t<T> = 0>
T wrap_deg(T x) noexcept {
  return detail::wrap_exact(x, T(360), T(180));
}

/// Radians reduced by the period P = two_pi_v<T> (= 2·pi_v<T> exactly) into
/// [−pi_v<T>, pi_v<T>): wrap_rad(pi_v<T>) = −pi_v<T>. The reduction modulo P is exact;
/// P differs from the true 2π by 1.7e-7 (float), 2.4e-16 (double), so for large |x| the
/// result differs from the true-2π reduction by about |x|·2.8e-8 (float), |x|·3.9e-17
/// (double), |x|·1.6e-20 (x87 long double): below one ulp of the result for |x| < 2π.
/// Idempotent. NaN and ±∞ give NaN.
template <class T, enable_if_floating_t<T> = 0>
T wrap_rad(T x) noexcept {
  return detail::wrap_exact(x, two_pi_v<T>, pi_v<T>);
}

/// The signed short-way turn from a0 to a1 in radians: wrap_rad(a1 − a0) ∈ [−π, π).
/// A half turn gives −π. a1 − a0 is rounded once before the exact wrap; where it overflows
/// (finite angles near the largest value) each angle is wrapped first, so the result is
/// still the turn between them, never NaN.
template <class T, enable_if_floating_t<T> = 0>
T delta_angle(T a0, T a1) noexcept {
  const T d = a1 - a0;
  if (std::isinf(d) && std::isfinite(a0) && std::isfinite(a1))
    return wrap_rad(wrap_rad(a1) - wrap_rad(a0));
  return wrap_rad(d);
}

/// The signed short-way turn from a0 to a1 in degrees: wrap_deg(a1 − a0) ∈ [−180, 180).
/// delta_angle_deg(170, −170) = 20; delta_angle_deg(45, 495) = 90. As delta_angle where
/// a1 − a0 overflows.
template <class T, enable_if_floating_t<T> = 0>
T delta_angle_deg(T a0, T a1) noexcept {
  const T d = a1 - a0;
  if (std::isinf(d) && std::isfinite(a0) && std::isfinite(a1))
    return wrap_deg(wrap_deg(a1) - wrap_deg(a0));
  return wrap_deg(d);
}

/// The lecture's Θt = a0 + t·delta_angle(a0, a1) (08-27), radians: t = 0 gives a0, t = 1
/// an angle equal to a1 modulo 2π. Not wrapped again (wrap_rad it if you need the range);
/// t outside [0, 1] extrapolates along the same short way.
template <class T, enable_if_floating_t<T> = 0>
T lerp_angle(T a0, T a1, T t) noexcept {
  return a0 + t * delta_angle(a0, a1);
}

/// lerp_angle in degrees: a0 + t·wrap_deg(a1 − a0), not wrapped again.
/// lerp_angle_deg(45, 495, t) = 45 + 90t; lerp_angle_deg(170, −170, t) = 170 + 20t.
template <class T, enable_if_floating_t<T> = 0>
T lerp_angle_deg(T a0, T a1, T t) noexcept {
  return a0 + t * delta_angle_deg(a0, a1);
}

/// One step of at most max_step radians from a towards target, the short way round
/// (08-22: "rotate a little bit each frame"). Returns target itself (bit for bit) once it
/// is within max_step, so a loop reaches it exactly and stays; otherwise
/// a ± max_step, not wrapped. max_step ≤ 0 returns a (max_step = 0 returns target when
/// the delta is 0: it is within reach). A half turn goes the negative way
/// (delta_angle's range is [−π, π)). NaN in any argument gives NaN.
template <class T, enable_if_floating_t<T> = 0>
T move_towards_angle(T a, T target, T max_step) noexcept {
  const T d = delta_angle(a, target);
  if (std::isnan(d) || std::isnan(max_step)) return d + max_step;  // NaN in, NaN out
  if (std::fabs(d) <= max_step) return target;
  if (max_step <= T(0)) return a;
  return a + std::copysign(max_step, d);
}

}  // namespace orient
