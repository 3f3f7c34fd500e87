#pragma once
// Shared inputs for the Euler, matrix and conversion tests: the 24 conventions, reference
// rotations built from first principles in long double, and matrix comparisons.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <orient/convert.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/mat4.hpp>
#include <string>

#include "approx.hpp"

namespace orient_test {

inline constexpr std::array<orient::axes, 12> all_axes = {
    orient::axes::xyz, orient::axes::xzy, orient::axes::yxz, orient::axes::yzx,
    orient::axes::zxy, orient::axes::zyx, orient::axes::xyx, orient::axes::xzx,
    orient::axes::yxy, orient::axes::yzy, orient::axes::zxz, orient::axes::zyz};
inline constexpr std::array<orient::frame, 2> both_frames = {orient::frame::world,
                                                             orient::frame::object};

/// The sequence's letters, e.g. "zxy".
inline std::string axes_name(orient::axes a) {
  static const char* names[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};
  return names[static_cast<int>(a)];
}
inline std::string convention_name(orient::axes a, orient::frame f) {
  return axes_name(a) + (f == orient::frame::world ? " world" : " object");
}
/// Axis index (0 = x, 1 = y, 2 = z) of the n-th letter, read from the name.
inline int letter(orient::axes a, int n) { return axes_name(a)[static_cast<std::size_t>(n)] - 'x'; }

using L = long double;
/// Rows of a 3×3 long double matrix: m[row][col].
using lmat = std::array<std::array<L, 3>, 3>;

/// The column-vector rotation matrix by angle t about basis axis `axis` (right-hand rule).
inline lmat basis_matrix(int axis, L t) {
  const L c = std::cos(t), s = std::sin(t);
  if (axis == 0) return lmat{{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return lmat{{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return lmat{{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}
inline lmat mul(const lmat& a, const lmat& b) {
  lmat r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
/// The defining equation: world R = R_c(third) R_b(second) R_a(first); object
/// R = R_a(first) R_b(second) R_c(third).
template <class T>
lmat reference_matrix(const orient::euler<T>& e, orient::axes a, orient::frame f) {
  const lmat r1 = basis_matrix(letter(a, 0), e.first);
  const lmat r2 = basis_matrix(letter(a, 1), e.second);
  const lmat r3 = basis_matrix(letter(a, 2), e.third);
  return f == orient::frame::world ? mul(r3, mul(r2, r1)) : mul(r1, mul(r2, r3));
}
template <class T>
lmat to_lmat(const orient::mat3<T>& m) {
  lmat r{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) r[i][j] = m(i, j);
  return r;
}
/// The larger of e and d, NaN if d is NaN (std::fmax would drop a NaN difference, and an
/// all-NaN matrix would then compare equal to anything).
inline L max_or_nan(L e, L d) { return std::isnan(d) || std::isnan(e) ? d + e : std::fmax(e, d); }
/// Largest entry-wise difference (NaN if any entry differs by NaN).
inline L max_diff(const lmat& a, const lmat& b) {
  L e = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) e = max_or_nan(e, std::fabs(a[i][j] - b[i][j]));
  return e;
}
template <class T>
L max_diff(const orient::mat3<T>& a, const orient::mat3<T>& b) {
  return max_diff(to_lmat(a), to_lmat(b));
}
template <class T>
L max_diff(const orient::mat4<T>& a, const orient::mat4<T>& b) {
  L e = 0;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) e = max_or_nan(e, std::fabs(L(a(i, j)) - L(b(i, j))));
  return e;
}
/// |a − b| entry-wise ≤ tol, printing both matrices otherwise.
template <class M>
::testing::AssertionResult near_mat(const M& a, const M& b, long double tol) {
  const long double e = max_diff(a, b);
  if (!std::isnan(e) && e <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "matrix error " << show(e) << " > tolerance " << show(tol);
}

/// The rotation angle of the long double rotation matrix a^T b, i.e. the angle between the
/// rotations a and b, from the skew part (accurate for small angles).
inline L rotation_angle_between(const lmat& a, const lmat& b) {
  lmat d{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) d[i][j] += a[k][i] * b[k][j];
  const L sx = d[2][1] - d[1][2], sy = d[0][2] - d[2][0], sz = d[1][0] - d[0][1];
  const L tr = d[0][0] + d[1][1] + d[2][2];
  return std::atan2(std::sqrt(sx * sx + sy * sy + sz * sz), tr - 1);
}

/// The middle angle's singular values: ±π/2 (Tait-Bryan) or 0 and π (proper).
template <class T>
T lock_low(orient::axes a) {
  return orient::is_proper(a) ? T(0) : -orient::half_pi_v<T>;
}
template <class T>
T lock_high(orient::axes a) {
  return orient::is_proper(a) ? orient::pi_v<T> : orient::half_pi_v<T>;
}
/// The distance of a middle angle from lock.
template <class T>
L lock_distance(T middle, orient::axes a) {
  return std::fmin(std::fabs(L(middle) - L(lock_low<T>(a))),
                   std::fabs(L(middle) - L(lock_high<T>(a))));
}

}  // namespace orient_test
