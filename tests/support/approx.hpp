#pragma once
// Comparisons with stated tolerances that print both values, the error and the tolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <iomanip>
#include <limits>
#include <orient/quat.hpp>
#include <orient/vec.hpp>
#include <sstream>
#include <string>

namespace orient_test {

using float_types = ::testing::Types<float, double, long double>;
using glm_float_types = ::testing::Types<float, double>;

/// n units of machine epsilon of T (relative ulps near 1).
template <class T>
constexpr T ulps(T n) {
  return n * std::numeric_limits<T>::epsilon();
}

inline std::string show(long double v) {
  std::ostringstream s;
  s << std::setprecision(21) << v;
  return s.str();
}
template <class T>
std::string show(const orient::vec2<T>& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ")";
}
template <class T>
std::string show(const orient::vec3<T>& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ")";
}
template <class T>
std::string show(const orient::vec4<T>& v) {
  return "(" + show(v.x) + ", " + show(v.y) + ", " + show(v.z) + ", " + show(v.w) + ")";
}
template <class T>
std::string show(const orient::quat<T>& q) {
  return "quat(w=" + show(q.w) + ", x=" + show(q.x) + ", y=" + show(q.y) + ", z=" + show(q.z) + ")";
}

inline long double err(long double a, long double b) { return std::fabs(a - b); }
/// The larger error, NaN if either is (std::fmax drops a NaN, and then a NaN component would
/// pass: "NaN anywhere fails" below needs it kept).
inline long double worse(long double e, long double d) {
  return std::isnan(e) || std::isnan(d) ? e + d : std::fmax(e, d);
}
template <class T>
long double err(const orient::vec2<T>& a, const orient::vec2<T>& b) {
  return worse(err(a.x, b.x), err(a.y, b.y));
}
template <class T>
long double err(const orient::vec3<T>& a, const orient::vec3<T>& b) {
  return worse(worse(err(a.x, b.x), err(a.y, b.y)), err(a.z, b.z));
}
template <class T>
long double err(const orient::vec4<T>& a, const orient::vec4<T>& b) {
  return worse(worse(err(a.x, b.x), err(a.y, b.y)), worse(err(a.z, b.z), err(a.w, b.w)));
}
template <class T>
long double err(const orient::quat<T>& a, const orient::quat<T>& b) {
  return err(a.xyzw(), b.xyzw());
}

inline bool is_nan_err(long double e) { return std::isnan(e); }

/// The factor by which an error bound may grow under -ffast-math, where the compiler
/// reorders sums (docs/build-configurations.md): 2, in the few tests that use it; 1 elsewhere.
#if defined(ORIENT_TEST_FAST_MATH)
inline constexpr long double fast_math_slack = 2.0L;
#else
inline constexpr long double fast_math_slack = 1.0L;
#endif

/// Whether this process computes with subnormal numbers: -ffast-math links code that sets
/// flush-to-zero, and then a subnormal input reads as 0.
template <class T>
bool subnormals_work() {
  volatile T tiny = std::numeric_limits<T>::denorm_min();
  return tiny * T(2) > T(0);
}

/// |a − b| ≤ tol, componentwise (max norm). NaN anywhere fails.
template <class A>
::testing::AssertionResult near(const A& a, const A& b, long double tol) {
  const long double e = err(a, b);
  if (!is_nan_err(e) && e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\n  actual:    " << show(a) << "\n  expected:  " << show(b)
         << "\n  error:     " << show(e) << "\n  tolerance: " << show(tol);
}
inline ::testing::AssertionResult near(float a, float b, long double tol) {
  return near<long double>(a, b, tol);
}
inline ::testing::AssertionResult near(double a, double b, long double tol) {
  return near<long double>(a, b, tol);
}

/// The polynomial c[0]x^(n−1) + ... + c[n−1] (coefficients highest degree first, as the
/// library's tables store them) evaluated in long double, for checking the tables' errors.
template <class T, std::size_t n>
long double horner_highest_first(const T (&c)[n], long double x) {
  long double p = c[0];
  for (std::size_t i = 1; i < n; ++i) p = p * x + c[i];
  return p;
}

/// The same value: equal with the same sign (so +0 and −0 differ), or both NaN.
template <class T>
bool same_value(T a, T b) {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}
template <class T>
bool same_value(const orient::quat<T>& a, const orient::quat<T>& b) {
  return same_value(a.x, b.x) && same_value(a.y, b.y) && same_value(a.z, b.z) &&
         same_value(a.w, b.w);
}

/// The angle of the rotation that takes b to a, in radians, computed in long double;
/// q and −q give 0. Inputs need not be exactly unit (they are normalized in long double).
template <class T>
long double rotation_angle_error(const orient::quat<T>& a, const orient::quat<T>& b) {
  using L = long double;
  const L na = std::sqrt(L(a.w) * a.w + L(a.x) * a.x + L(a.y) * a.y + L(a.z) * a.z);
  const L nb = std::sqrt(L(b.w) * b.w + L(b.x) * b.x + L(b.y) * b.y + L(b.z) * b.z);
  const L aw = a.w / na, ax = a.x / na, ay = a.y / na, az = a.z / na;
  L bw = b.w / nb, bx = b.x / nb, by = b.y / nb, bz = b.z / nb;
  if (aw * bw + ax * bx + ay * by + az * bz < 0) bw = -bw, bx = -bx, by = -by, bz = -bz;
  const L dm = std::sqrt((aw - bw) * (aw - bw) + (ax - bx) * (ax - bx) + (ay - by) * (ay - by) +
                         (az - bz) * (az - bz));
  const L dp = std::sqrt((aw + bw) * (aw + bw) + (ax + bx) * (ax + bx) + (ay + by) * (ay + by) +
                         (az + bz) * (az + bz));
  return 4 * std::atan2(dm, dp);  // the 4-sphere angle is 2 atan2(dm, dp); the rotation twice that
}

/// a and b are the same rotation to within tol radians (q and −q are equal).
template <class T>
::testing::AssertionResult same_rotation(const orient::quat<T>& a, const orient::quat<T>& b,
                                         long double tol) {
  const long double e = rotation_angle_error(a, b);
  if (!std::isnan(e) && e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "\n  actual:    " << show(a) << "\n  expected:  " << show(b)
         << "\n  error:     " << show(e) << " rad"
         << "\n  tolerance: " << show(tol) << " rad";
}

// ---- GLM interop for the cross-checks (no orient/glm.hpp dependency) ----
template <class T>
glm::vec<3, T> to_glm(const orient::vec3<T>& v) {
  return glm::vec<3, T>(v.x, v.y, v.z);
}
template <class T>
orient::vec3<T> from_glm(const glm::vec<3, T>& v) {
  return {v.x, v.y, v.z};
}
template <class T>
glm::qua<T> to_glm(const orient::quat<T>& q) {
  return glm::qua<T>(q.w, glm::vec<3, T>(q.x, q.y, q.z));
}
template <class T>
orient::quat<T> from_glm(const glm::qua<T>& q) {
  return orient::quat<T>::from_wxyz(q.w, q.x, q.y, q.z);
}

}  // namespace orient_test
