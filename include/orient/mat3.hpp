#pragma once
/// 3×3 matrices (lecture 08-4 to 08-11).
///
/// Column vectors: v' = M * v, and M2 * M1 applies M1 first. Storage is by columns (the
/// GLM/OpenGL layout); m(row, col) is zero-based. The lecture writes row vectors (v M), so
/// each of its matrices is the transpose of ours. A rotation matrix's columns are the
/// images of the x, y and z axes (08-101).

#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "quat.hpp"
#include "scalar.hpp"
#include "vec.hpp"

namespace orient {

template <class T>
struct mat3 {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  /// The columns: c[0] is the image of x, c[1] of y, c[2] of z.
  vec3<T> c[3];

  /// The identity (as GLM's default).
  constexpr mat3() noexcept : c{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}} {}
  /// From three columns.
  constexpr mat3(vec3<T> c0, vec3<T> c1, vec3<T> c2) noexcept : c{c0, c1, c2} {}

  static constexpr mat3 identity() noexcept { return mat3(); }
  /// From three columns (the same as the constructor, named for readers).
  static constexpr mat3 from_columns(vec3<T> c0, vec3<T> c1, vec3<T> c2) noexcept {
    return mat3(c0, c1, c2);
  }
  /// From three rows, in reading order: from_rows({m00, m01, m02}, {m10, ...}, {m20, ...}).
  static constexpr mat3 from_rows(vec3<T> r0, vec3<T> r1, vec3<T> r2) noexcept {
    return mat3({r0.x, r1.x, r2.x}, {r0.y, r1.y, r2.y}, {r0.z, r1.z, r2.z});
  }
  /// The diagonal matrix diag(d.x, d.y, d.z), for example a scale.
  static constexpr mat3 diagonal(vec3<T> d) noexcept {
    return mat3({d.x, T(0), T(0)}, {T(0), d.y, T(0)}, {T(0), T(0), d.z});
  }

  /// Entry at zero-based (row, col).
  constexpr T& operator()(std::size_t row, std::size_t col) noexcept { return c[col][row]; }
  constexpr const T& operator()(std::size_t row, std::size_t col) const noexcept {
    return c[col][row];
  }
  /// Column i (0, 1, 2).
  constexpr vec3<T>& col(std::size_t i) noexcept { return c[i]; }
  constexpr const vec3<T>& col(std::size_t i) const noexcept { return c[i]; }
  /// Row i (0, 1, 2), as a copy.
  constexpr vec3<T> row(std::size_t i) const noexcept { return {c[0][i], c[1][i], c[2][i]}; }
};

using mat3f = mat3<float>;
using mat3d = mat3<double>;

/// M * v: v transformed as a column vector.
template <class T>
constexpr vec3<T> operator*(const mat3<T>& m, vec3<T> v) noexcept {
  return m.c[0] * v.x + m.c[1] * v.y + m.c[2] * v.z;
}
/// A * B: applies B first, then A.
template <class T>
constexpr mat3<T> operator*(const mat3<T>& a, const mat3<T>& b) noexcept {
  return mat3<T>(a * b.c[0], a * b.c[1], a * b.c[2]);
}
template <class T>
constexpr mat3<T>& operator*=(mat3<T>& a, const mat3<T>& b) noexcept {
  return a = a * b;
}
template <class T>
constexpr mat3<T> operator*(const mat3<T>& m, T s) noexcept {
  return mat3<T>(m.c[0] * s, m.c[1] * s, m.c[2] * s);
}
template <class T>
constexpr mat3<T> operator*(T s, const mat3<T>& m) noexcept {
  return m * s;
}
template <class T>
constexpr mat3<T> operator+(const mat3<T>& a, const mat3<T>& b) noexcept {
  return mat3<T>(a.c[0] + b.c[0], a.c[1] + b.c[1], a.c[2] + b.c[2]);
}
template <class T>
constexpr mat3<T> operator-(const mat3<T>& a, const mat3<T>& b) noexcept {
  return mat3<T>(a.c[0] - b.c[0], a.c[1] - b.c[1], a.c[2] - b.c[2]);
}
/// Exact, entry-wise equality.
template <class T>
constexpr bool operator==(const mat3<T>& a, const mat3<T>& b) noexcept {
  return a.c[0] == b.c[0] && a.c[1] == b.c[1] && a.c[2] == b.c[2];
}
template <class T>
constexpr bool operator!=(const mat3<T>& a, const mat3<T>& b) noexcept {
  return !(a == b);
}

/// The transpose: rows become columns.
template <class T>
constexpr mat3<T> transpose(const mat3<T>& m) noexcept {
  return mat3<T>(m.row(0), m.row(1), m.row(2));
}

/// The determinant, as the triple product c0 · (c1 × c2): +1 for a rotation, −1 for a
/// reflection.
template <class T>
constexpr T determinant(const mat3<T>& m) noexcept {
  return dot(m.c[0], cross(m.c[1], m.c[2]));
}

/// The inverse of a rotation matrix: its transpose (lecture 08-4). Exact, and the right
/// choice whenever m is known to be a rotation; for any other matrix use inverse().
template <class T>
constexpr mat3<T> inverse_rotation(const mat3<T>& m) noexcept {
  return transpose(m);
}

namespace detail {
/// The largest |entry| of a mat3 or mat4 (NaN entries are skipped, as by fmax).
template <class M>
typename M::value_type max_abs_entries(const M& m) noexcept {
  typename M::value_type r = 0;
  for (const auto& c : m.c) r = std::fmax(r, max_abs(c));
  return r;
}
/// True when no entry of the matrix (mat3 or mat4) is NaN or infinite: x · 0 is 0 only
/// for finite x.
template <class M>
bool all_finite(const M& m) noexcept {
  for (const auto& c : m.c) {
    if (!(dot(c * typename M::value_type(0), c * typename M::value_type(0)) == 0)) return false;
  }
  return true;
}
template <class T>
mat3<T> nan_mat3() noexcept {
  const T n = std::numeric_limits<T>::quiet_NaN();
  return mat3<T>({n, n, n}, {n, n, n}, {n, n, n});
}
/// The adjugate-over-determinant inverse, or nullopt when the determinant is 0 or the
/// result overflows. Assumes finite m.
template <class T>
std::optional<mat3<T>> adjugate_inverse(const mat3<T>& m) noexcept {
  // The rows of the inverse are the cross products of pairs of columns, over det.
  const vec3<T> r0 = cross(m.c[1], m.c[2]);
  const vec3<T> r1 = cross(m.c[2], m.c[0]);
  const vec3<T> r2 = cross(m.c[0], m.c[1]);
  const T det = dot(m.c[0], r0);
  if (det == T(0)) return std::nullopt;
  const T s = T(1) / det;
  const mat3<T> inv = mat3<T>::from_rows(r0 * s, r1 * s, r2 * s);
  if (!all_finite(inv)) return std::nullopt;
  return inv;
}

/// try_inverse for mat3 and mat4: the adjugate inverse, with the matrix scaled so that its
/// largest entry is in [1, 2) when the determinant is not a normal number (inverse(m) =
/// inverse(m / k) / k), so tiny and huge matrices do not underflow or overflow on the way.
/// k is a power of two, so the scaling is exact (down to subnormal entries): a matrix with
/// a zero determinant keeps it, where a rounded 1/k could make a singular matrix look
/// invertible.
template <class M, class Adjugate>
std::optional<M> scaled_inverse(const M& m, Adjugate adjugate_inverse) noexcept {
  using T = typename M::value_type;
  if (!all_finite(m)) return m * std::numeric_limits<T>::quiet_NaN();
  const T d = std::fabs(determinant(m));
  if (d >= std::numeric_limits<T>::min() && d <= std::numeric_limits<T>::max()) {
    if (auto r = adjugate_inverse(m)) return r;
  }
  const T largest = max_abs_entries(m);
  if (largest == T(0)) return std::nullopt;
  // 1/k = s1 · s2, two factors because 1/k alone may not fit in T (k = denorm_min).
  const int e = std::ilogb(largest);
  const T s1 = std::ldexp(T(1), -(e / 2)), s2 = std::ldexp(T(1), -(e - e / 2));
  const std::optional<M> r = adjugate_inverse((m * s1) * s2);
  if (!r) return std::nullopt;
  const M inv = (*r * s1) * s2;
  if (!all_finite(inv)) return std::nullopt;
  return inv;
}
}  // namespace detail

/// The general inverse (adjugate over determinant), or nullopt when m is singular (its
/// determinant is 0, or the inverse does not fit in T). Matrices with tiny or huge entries
/// are scaled first, so their determinant cannot underflow or overflow on the way.
/// NaN or infinity in, NaN out. Relative error about cond(m) · ε. For a rotation,
/// inverse_rotation (the transpose) is exact and cheaper.
template <class T>
std::optional<mat3<T>> try_inverse(const mat3<T>& m) noexcept {
  return detail::scaled_inverse(m, [](const mat3<T>& a) { return detail::adjugate_inverse(a); });
}

/// The general inverse. A singular matrix has none: returns the identity and ORIENT_ASSERT
/// fires (use try_inverse to test). NaN or infinity in, NaN out.
template <class T>
mat3<T> inverse(const mat3<T>& m) noexcept {
  if (auto r = try_inverse(m)) return *r;
  ORIENT_ASSERT(false && "orient::inverse: a singular matrix has no inverse");
  return mat3<T>::identity();
}

/// Why a matrix is not a rotation (the result of check_rotation and try_to_quat).
enum class matrix_defect {
  none,            ///< a rotation, within the tolerance
  non_finite,      ///< an entry is NaN or infinite
  not_orthogonal,  ///< two columns are not perpendicular (a shear, or matrix creep)
  scaled,          ///< perpendicular columns, but one is not of unit length (a scale)
  reflection,      ///< orthonormal with determinant −1 (a mirror, not a turn)
};

/// Checks that m is a rotation: every column of unit length and every pair of columns
/// perpendicular, each to within tol (|cᵢ·cᵢ − 1| ≤ tol, |cᵢ·cⱼ| ≤ tol |cᵢ||cⱼ|), and
/// determinant +1. Returns the first defect found, in the order of matrix_defect; a zero
/// column counts as scaled. The perpendicularity test is on the normalized columns, so it
/// holds at every scale (a sheared matrix times 1e20 or 1e-20 is not_orthogonal, not
/// scaled). A NaN or negative tol accepts nothing: every matrix is then non_finite. The
/// default tol is tolerance<T>::rotation (1e-4 for float, 1e-9 for double): a product of a
/// few hundred rotations still passes.
template <class T>
matrix_defect check_rotation(const mat3<T>& m, T tol = tolerance<T>::rotation) noexcept {
  if (!(tol >= T(0)) || !detail::all_finite(m)) return matrix_defect::non_finite;
  const std::optional<vec3<T>> u0 = try_normalize(m.c[0]), u1 = try_normalize(m.c[1]),
                               u2 = try_normalize(m.c[2]);
  if (!u0 || !u1 || !u2) return matrix_defect::scaled;
  if (std::fabs(dot(*u0, *u1)) > tol || std::fabs(dot(*u0, *u2)) > tol ||
      std::fabs(dot(*u1, *u2)) > tol) {
    return matrix_defect::not_orthogonal;
  }
  const T n0 = length_sq(m.c[0]), n1 = length_sq(m.c[1]), n2 = length_sq(m.c[2]);
  if (std::fabs(n0 - T(1)) > tol || std::fabs(n1 - T(1)) > tol || std::fabs(n2 - T(1)) > tol) {
    return matrix_defect::scaled;
  }
  if (determinant(m) < T(0)) return matrix_defect::reflection;
  return matrix_defect::none;
}

/// True when m is a rotation to within tol (see check_rotation for the exact test).
template <class T>
bool is_rotation(const mat3<T>& m, T tol = tolerance<T>::rotation) noexcept {
  return check_rotation(m, tol) == matrix_defect::none;
}

/// Gram-Schmidt on the columns, as the lecture (08-10) and GLM's orthonormalize do: x keeps
/// its direction, y loses its x part, z its y and x parts, each is then normalized. The
/// cheap repair for matrix creep; the result depends on the column order, and a reflection
/// stays a reflection. For the closest rotation use nearest_rotation. Degenerate input: a
/// zero first column has no direction (returns the identity, ORIENT_ASSERT fires); a second
/// or third column that is parallel to the ones before is replaced so the result is a
/// rotation (y by a perpendicular of x, z by x × y). NaN in, NaN out.
template <class T>
mat3<T> orthonormalize(const mat3<T>& m) noexcept {
  if (!detail::all_finite(m)) return detail::nan_mat3<T>();
  const std::optional<vec3<T>> x = try_normalize(m.c[0]);
  if (!x) {
    ORIENT_ASSERT(false && "orient::orthonormalize: the first column is zero");
    return mat3<T>::identity();
  }
  const T eps = std::numeric_limits<T>::epsilon();
  // A column whose remainder is at rounding level of its length has no usable direction.
  const auto usable = [eps](vec3<T> rest, vec3<T> original) {
    return length_sq(rest) > T(64) * eps * eps * length_sq(original);
  };
  vec3<T> y = m.c[1] - *x * dot(*x, m.c[1]);
  y = usable(y, m.c[1]) ? normalize(y) : detail::any_perpendicular(*x);
  // Classical Gram-Schmidt for z (both projections of the original column), as GLM.
  const vec3<T> z0 = m.c[2] - (*x * dot(*x, m.c[2]) + y * dot(y, m.c[2]));
  const vec3<T> z = usable(z0, m.c[2]) ? normalize(z0) : cross(*x, y);
  return mat3<T>(*x, y, z);
}

}  // namespace orient
