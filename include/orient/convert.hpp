#pragma once
/// Conversions between quaternions and matrices (lecture 08-100 to 08-102), rigid
/// transforms as 4×4 matrices, and the repair of a matrix that is no longer a rotation.
///
/// Column vectors and column storage throughout (see mat3.hpp). A rotation matrix's
/// columns are the images of the x, y and z axes: to_mat3(q) has columns q*x̂, q*ŷ, q*ẑ
/// (08-101).

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "mat3.hpp"
#include "mat4.hpp"
#include "quat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace orient {

/// The rotation matrix of the unit quaternion q: its columns are q*x̂, q*ŷ, q*ẑ (08-101),
/// so to_mat3(q) * v == q * v. Assumes |q| = 1, as GLM's mat3_cast (a non-unit q gives a
/// matrix that is not a rotation). Each entry is within a few ε of the exact value.
template <class T>
constexpr mat3<T> to_mat3(const quat<T>& q) noexcept {
  const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  mat3<T> m;
  m.c[0] = {T(1) - T(2) * (yy + zz), T(2) * (xy + wz), T(2) * (xz - wy)};
  m.c[1] = {T(2) * (xy - wz), T(1) - T(2) * (xx + zz), T(2) * (yz + wx)};
  m.c[2] = {T(2) * (xz + wy), T(2) * (yz - wx), T(1) - T(2) * (xx + yy)};
  return m;
}

/// The 4×4 rotation matrix of the unit quaternion q (no translation).
template <class T>
constexpr mat4<T> to_mat4(const quat<T>& q) noexcept {
  return mat4<T>(to_mat3(q));
}

/// The rigid transform p ↦ q*p + t as a 4×4 matrix: rotate first, then translate.
/// Assumes |q| = 1.
template <class T>
constexpr mat4<T> rigid(const quat<T>& q, vec3<T> translation) noexcept {
  return mat4<T>(to_mat3(q), translation);
}

namespace detail {
/// to_quat(mat3)'s selects and arithmetic (see to_quat below).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> to_quat_generic(const mat3<T>& m) noexcept {
  const T m00 = m.c[0].x, m10 = m.c[0].y, m20 = m.c[0].z;
  const T m01 = m.c[1].x, m11 = m.c[1].y, m21 = m.c[1].z;
  const T m02 = m.c[2].x, m12 = m.c[2].y, m22 = m.c[2].z;
  // 4w² − 1, 4x² − 1, 4y² − 1, 4z² − 1
  const T tw = m00 + m11 + m22, tx = m00 - m11 - m22;
  const T ty = m11 - m00 - m22, tz = m22 - (m00 + m11);
  // 4wx, 4wy, 4wz, 4xy, 4xz, 4yz
  const T wx = m21 - m12, wy = m02 - m20, wz = m10 - m01;
  const T xy = m01 + m10, xz = m02 + m20, yz = m12 + m21;
  // A tournament for the largest (ties go to the earlier of w, x, y, z, as in GLM).
  const bool w_over_x = tw >= tx, y_over_z = ty >= tz;
  const T t01 = w_over_x ? tw : tx, t23 = y_over_z ? ty : tz;
  const bool low = t01 >= t23;
  const T t = low ? t01 : t23;
  // 1 / (4 · largest component). The four candidates sum to 0 for any matrix (each m_ii
  // appears twice with + and twice with −), so t ≥ 0 up to rounding: t + 1 ≥ 1 − tiny for
  // a rotation. The square-root instruction alone (sqrt_positive) gives std::sqrt's value
  // for every argument (NaN for a negative one, which only a far-from-rotation matrix with
  // huge entries can produce), without the compare and errno call beside it.
  const T s = T(0.5) / detail::sqrt_positive(t + T(1));
  const T big = t + T(1);  // 4 · largest²
  const T w = low ? (w_over_x ? big : wx) : (y_over_z ? wy : wz);
  const T x = low ? (w_over_x ? wx : big) : (y_over_z ? xy : xz);
  const T y = low ? (w_over_x ? wy : xy) : (y_over_z ? big : yz);
  const T z = low ? (w_over_x ? wz : xz) : (y_over_z ? yz : big);
  return quat<T>::from_wxyz(w * s, x * s, y * s, z * s);
}
}  // namespace detail

/// The unit quaternion of the rotation matrix m, robust for every rotation (180° turns,
/// trace near −1, included): Shepperd's method, which takes the square root of the
/// largest of 4w², 4x², 4y², 4z² (at least 1), so no component comes from a cancelled
/// difference. The largest of |w|, |x|, |y|, |z| comes out positive, as in GLM's
/// quat_cast. m must be a rotation (nothing is checked; see try_to_quat); the result is
/// unit and within a few ε of the exact quaternion. NaN in, NaN out. Always inlined (g++
/// otherwise keeps the float one out of line, a call per matrix in a loop).
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE quat<T> to_quat(const mat3<T>& m) noexcept {
  return detail::to_quat_generic(m);
}

/// The unit quaternion of the rotation part (upper left 3×3) of m.
template <class T>
quat<T> to_quat(const mat4<T>& m) noexcept {
  return to_quat(linear_part(m));
}

/// The result of try_to_quat: the quaternion when the matrix was a rotation, otherwise
/// the reason it was not. Reads like std::optional: `if (auto r = try_to_quat(m)) use(*r);
/// else report(r.defect);`.
template <class T>
struct quat_result {
  /// The rotation when defect == matrix_defect::none, else the identity.
  quat<T> q;
  matrix_defect defect;
  constexpr bool has_value() const noexcept { return defect == matrix_defect::none; }
  constexpr explicit operator bool() const noexcept { return has_value(); }
  constexpr const quat<T>& operator*() const noexcept { return q; }
  constexpr const quat<T>* operator->() const noexcept { return &q; }
  constexpr quat<T> value_or(const quat<T>& fallback) const noexcept {
    return has_value() ? q : fallback;
  }
};

/// The unit quaternion of m if m is a rotation to within tol (see check_rotation), else
/// the defect: non_finite, not_orthogonal (sheared), scaled, or reflection (det −1). A
/// scaled or sheared matrix is never silently turned into a quaternion. A matrix within
/// tol of a rotation (matrix creep) gives the normalized Shepperd quaternion, within
/// about tol of the nearest rotation; call nearest_rotation first for the best repair.
template <class T>
quat_result<T> try_to_quat(const mat3<T>& m, T tol = tolerance<T>::rotation) noexcept {
  const matrix_defect d = check_rotation(m, tol);
  if (d != matrix_defect::none) return {quat<T>::identity(), d};
  return {normalize(to_quat(m)), matrix_defect::none};
}
/// try_to_quat of the upper left 3×3 of m (the translation and the bottom row are not read).
template <class T>
quat_result<T> try_to_quat(const mat4<T>& m, T tol = tolerance<T>::rotation) noexcept {
  return try_to_quat(linear_part(m), tol);
}

namespace detail {
/// The unit quaternion of the rotation nearest m in the Frobenius norm: the eigenvector of
/// the largest eigenvalue of the symmetric 4×4 matrix K with qᵀKq = trace(R(q)ᵀ m)
/// (Horn 1987; Bar-Itzhack 2000). Cyclic Jacobi, at most 16 sweeps (it converges in about
/// 5), so it always ends. Defined for every finite m, whatever its determinant or rank.
template <class T>
quat<T> nearest_rotation_quat(const mat3<T>& m_in) noexcept {
  const T k = max_abs_entries(m_in);
  if (k == T(0)) return quat<T>::identity();
  // Scale-free, and no overflow in K. A division, not a product with 1/k, which overflows
  // for a subnormal k (diag(1e-39f) gave NaN).
  const mat3<T> m(m_in.c[0] / k, m_in.c[1] / k, m_in.c[2] / k);
  const T m00 = m(0, 0), m01 = m(0, 1), m02 = m(0, 2);
  const T m10 = m(1, 0), m11 = m(1, 1), m12 = m(1, 2);
  const T m20 = m(2, 0), m21 = m(2, 1), m22 = m(2, 2);
  // Order w, x, y, z.
  T a[4][4] = {{m00 + m11 + m22, m21 - m12, m02 - m20, m10 - m01},
               {m21 - m12, m00 - m11 - m22, m01 + m10, m02 + m20},
               {m02 - m20, m01 + m10, m11 - m00 - m22, m12 + m21},
               {m10 - m01, m02 + m20, m12 + m21, m22 - m00 - m11}};
  T v[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
  const T tiny = std::numeric_limits<T>::min();
  for (int sweep = 0; sweep < 16; ++sweep) {
    T off = T(0);
    for (int p = 0; p < 4; ++p)
      for (int q = p + 1; q < 4; ++q) off += a[p][q] * a[p][q];
    if (off <= tiny) break;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        if (std::fabs(a[p][q]) <= tiny) continue;
        // The rotation in the (p, q) plane that zeroes a[p][q] (the smaller angle).
        const T theta = (a[q][q] - a[p][p]) / (T(2) * a[p][q]);
        const T t = std::copysign(T(1) / (std::fabs(theta) + std::hypot(theta, T(1))), theta);
        const T c = T(1) / std::sqrt(t * t + T(1));
        const T s = t * c;
        for (int r = 0; r < 4; ++r) {
          const T arp = a[r][p], arq = a[r][q];
          a[r][p] = c * arp - s * arq;
          a[r][q] = s * arp + c * arq;
        }
        for (int r = 0; r < 4; ++r) {
          const T apr = a[p][r], aqr = a[q][r];
          a[p][r] = c * apr - s * aqr;
          a[q][r] = s * apr + c * aqr;
        }
        for (int r = 0; r < 4; ++r) {
          const T vrp = v[r][p], vrq = v[r][q];
          v[r][p] = c * vrp - s * vrq;
          v[r][q] = s * vrp + c * vrq;
        }
      }
    }
  }
  int best = 0;
  for (int i = 1; i < 4; ++i)
    if (a[i][i] > a[best][best]) best = i;
  return normalize(quat<T>::from_wxyz(v[0][best], v[1][best], v[2][best], v[3][best]));
}
}  // namespace detail

/// The rotation nearest m in the Frobenius norm (the orthogonal polar factor when
/// det m > 0): the accurate repair of matrix creep, independent of the column order, unlike
/// orthonormalize (Gram-Schmidt, 08-10). Defined for every finite m: for det m < 0 it is
/// the nearest proper rotation (never a reflection); for a singular m it is still a
/// nearest rotation; where several are equally near (the zero matrix, diag(1, 1, −1)) one
/// of them is returned (the identity for the zero matrix). A rotation comes back within a
/// few ε. Computed through a quaternion (Horn's method with a Jacobi eigen-solver of fixed
/// maximum length: no hang). NaN or infinity in, NaN out.
template <class T>
mat3<T> nearest_rotation(const mat3<T>& m) noexcept {
  if (!detail::all_finite(m)) return detail::nan_mat3<T>();
  return to_mat3(detail::nearest_rotation_quat(m));
}

}  // namespace orient
