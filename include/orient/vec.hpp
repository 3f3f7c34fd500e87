#pragma once
/// Small vectors: only what rotations need. Column vectors; members x, y, z, w.
/// A default-constructed vector is zero.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "detail/platform.hpp"
#include "detail/sqrt.hpp"
#include "scalar.hpp"

namespace orient {

template <class T>
struct vec2 {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T x{}, y{};
  constexpr vec2() noexcept = default;
  constexpr vec2(T x_, T y_) noexcept : x(x_), y(y_) {}
  constexpr T& operator[](std::size_t i) noexcept { return i == 0 ? x : y; }
  constexpr const T& operator[](std::size_t i) const noexcept { return i == 0 ? x : y; }
};

template <class T>
struct vec3 {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T x{}, y{}, z{};
  constexpr vec3() noexcept = default;
  constexpr vec3(T x_, T y_, T z_) noexcept : x(x_), y(y_), z(z_) {}
  constexpr T& operator[](std::size_t i) noexcept { return i == 0 ? x : (i == 1 ? y : z); }
  constexpr const T& operator[](std::size_t i) const noexcept {
    return i == 0 ? x : (i == 1 ? y : z);
  }
};

template <class T>
struct vec4 {
  static_assert(std::is_floating_point_v<T>, "orient works on float, double and long double");
  using value_type = T;
  T x{}, y{}, z{}, w{};
  constexpr vec4() noexcept = default;
  constexpr vec4(T x_, T y_, T z_, T w_) noexcept : x(x_), y(y_), z(z_), w(w_) {}
  constexpr vec4(vec3<T> v, T w_) noexcept : x(v.x), y(v.y), z(v.z), w(w_) {}
  constexpr T& operator[](std::size_t i) noexcept {
    return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
  }
  constexpr const T& operator[](std::size_t i) const noexcept {
    return i == 0 ? x : (i == 1 ? y : (i == 2 ? z : w));
  }
};

using vec2f = vec2<float>;
using vec2d = vec2<double>;
using vec3f = vec3<float>;
using vec3d = vec3<double>;
using vec4f = vec4<float>;
using vec4d = vec4<double>;

// ---- vec2 ----
template <class T>
constexpr vec2<T> operator+(vec2<T> a, vec2<T> b) noexcept {
  return {a.x + b.x, a.y + b.y};
}
template <class T>
constexpr vec2<T> operator-(vec2<T> a, vec2<T> b) noexcept {
  return {a.x - b.x, a.y - b.y};
}
template <class T>
constexpr vec2<T> operator-(vec2<T> a) noexcept {
  return {-a.x, -a.y};
}
template <class T>
constexpr vec2<T> operator*(vec2<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x * s, a.y * s};
}
template <class T>
constexpr vec2<T> operator*(detail::non_deduced_t<T> s, vec2<T> a) noexcept {
  return {a.x * s, a.y * s};
}
template <class T>
constexpr vec2<T> operator/(vec2<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x / s, a.y / s};
}
template <class T>
constexpr bool operator==(vec2<T> a, vec2<T> b) noexcept {
  return a.x == b.x && a.y == b.y;
}
template <class T>
constexpr bool operator!=(vec2<T> a, vec2<T> b) noexcept {
  return !(a == b);
}
template <class T>
constexpr T dot(vec2<T> a, vec2<T> b) noexcept {
  return a.x * b.x + a.y * b.y;
}
/// The z component of the 3D cross product: positive when b is counter-clockwise of a.
template <class T>
constexpr T cross(vec2<T> a, vec2<T> b) noexcept {
  return a.x * b.y - a.y * b.x;
}
template <class T>
constexpr T length_sq(vec2<T> a) noexcept {
  return dot(a, a);
}
template <class T>
T length(vec2<T> a) noexcept {
  return std::hypot(a.x, a.y);
}

// ---- vec3 ----
template <class T>
constexpr vec3<T> operator+(vec3<T> a, vec3<T> b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
constexpr vec3<T> operator-(vec3<T> a, vec3<T> b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
constexpr vec3<T> operator-(vec3<T> a) noexcept {
  return {-a.x, -a.y, -a.z};
}
template <class T>
constexpr vec3<T> operator*(vec3<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
constexpr vec3<T> operator*(detail::non_deduced_t<T> s, vec3<T> a) noexcept {
  return {a.x * s, a.y * s, a.z * s};
}
template <class T>
constexpr vec3<T> operator/(vec3<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x / s, a.y / s, a.z / s};
}
template <class T>
constexpr vec3<T>& operator+=(vec3<T>& a, vec3<T> b) noexcept {
  return a = a + b;
}
template <class T>
constexpr vec3<T>& operator-=(vec3<T>& a, vec3<T> b) noexcept {
  return a = a - b;
}
template <class T>
constexpr vec3<T>& operator*=(vec3<T>& a, detail::non_deduced_t<T> s) noexcept {
  return a = a * s;
}
template <class T>
constexpr vec3<T>& operator/=(vec3<T>& a, detail::non_deduced_t<T> s) noexcept {
  return a = a / s;
}
template <class T>
constexpr bool operator==(vec3<T> a, vec3<T> b) noexcept {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class T>
constexpr bool operator!=(vec3<T> a, vec3<T> b) noexcept {
  return !(a == b);
}
template <class T>
constexpr T dot(vec3<T> a, vec3<T> b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// Right-handed cross product: cross(x, y) = z.
template <class T>
constexpr vec3<T> cross(vec3<T> a, vec3<T> b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
constexpr T length_sq(vec3<T> a) noexcept {
  return dot(a, a);
}

// ---- vec4 ----
template <class T>
constexpr vec4<T> operator+(vec4<T> a, vec4<T> b) noexcept {
  return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w};
}
template <class T>
constexpr vec4<T> operator-(vec4<T> a, vec4<T> b) noexcept {
  return {a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w};
}
template <class T>
constexpr vec4<T> operator-(vec4<T> a) noexcept {
  return {-a.x, -a.y, -a.z, -a.w};
}
template <class T>
constexpr vec4<T> operator*(vec4<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x * s, a.y * s, a.z * s, a.w * s};
}
template <class T>
constexpr vec4<T> operator*(detail::non_deduced_t<T> s, vec4<T> a) noexcept {
  return {a.x * s, a.y * s, a.z * s, a.w * s};
}
template <class T>
constexpr vec4<T> operator/(vec4<T> a, detail::non_deduced_t<T> s) noexcept {
  return {a.x / s, a.y / s, a.z / s, a.w / s};
}
template <class T>
constexpr bool operator==(vec4<T> a, vec4<T> b) noexcept {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
template <class T>
constexpr bool operator!=(vec4<T> a, vec4<T> b) noexcept {
  return !(a == b);
}
template <class T>
constexpr T dot(vec4<T> a, vec4<T> b) noexcept {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}
template <class T>
constexpr T length_sq(vec4<T> a) noexcept {
  return dot(a, a);
}

namespace detail {
template <class T>
T max_abs(vec2<T> v) noexcept {
  return std::fmax(std::fabs(v.x), std::fabs(v.y));
}
template <class T>
T max_abs(vec3<T> v) noexcept {
  return std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)), std::fabs(v.z));
}
template <class T>
T max_abs(vec4<T> v) noexcept {
  return std::fmax(std::fmax(std::fabs(v.x), std::fabs(v.y)),
                   std::fmax(std::fabs(v.z), std::fabs(v.w)));
}

/// True when |v|² = n2 is a normal, finite number: then v / sqrt(n2) neither underflows
/// nor overflows, and normalizing takes the fast path. For IEEE float and double it is one
/// unsigned compare on the bits (the positive normal numbers are one contiguous range of
/// encodings; zero, subnormals, infinity, NaN and negatives all fall outside it), which
/// keeps the fast path as short as a plain v * (1 / |v|) with its zero test.
template <class T>
bool is_normal_length_sq(T n2) noexcept {
  constexpr bool bits32 = std::numeric_limits<T>::is_iec559 && sizeof(T) == 4;
  constexpr bool bits64 = std::numeric_limits<T>::is_iec559 && sizeof(T) == 8;
  if constexpr (bits32 || bits64) {
    using U = std::conditional_t<bits32, std::uint32_t, std::uint64_t>;
    U b;
    std::memcpy(&b, &n2, sizeof b);
    // [encoding of min, encoding of +infinity): 0x00800000..0x7f7fffff for float
    constexpr U lo = bits32 ? U(0x00800000u) : U(0x0010000000000000u);
    constexpr U end = bits32 ? U(0x7f800000u) : U(0x7ff0000000000000u);
    return U(b - lo) < U(end - lo);
  } else {
    return n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max();
  }
}

/// √x for x a positive normal number (is_normal_length_sq): the square-root instruction
/// (detail/sqrt.hpp), without std::sqrt's errno, which this caller has ruled out.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_positive(T x) noexcept {
  return sqrt_instruction(x);
}

/// The slow path of try_unit, kept out of line so that loops over the fast path stay as
/// small as a plain v * (1 / |v|): rescales tiny and huge v, NaN or infinity gives NaN,
/// zero gives nullopt.
template <class V>
ORIENT_DETAIL_NOINLINE std::optional<V> try_unit_slow(V v) noexcept {
  using T = typename V::value_type;
  const T n2 = length_sq(v);
  if (std::isnan(n2)) return v * n2;
  const T m = max_abs(v);
  if (m > std::numeric_limits<T>::max()) return v * std::numeric_limits<T>::quiet_NaN();
  if (m == T(0)) return std::nullopt;
  const V s = v / m;  // largest component is now ±1: no underflow, no overflow
  return s * (T(1) / std::sqrt(length_sq(s)));
}

/// v / |v| without spurious underflow or overflow. Returns nullopt for a zero vector;
/// a NaN or infinite component gives a NaN vector (NaN in, NaN out).
template <class V>
std::optional<V> try_unit(V v) noexcept {
  using T = typename V::value_type;
  const T n2 = length_sq(v);
  if (is_normal_length_sq(n2)) return v * (T(1) / std::sqrt(n2));
  return try_unit_slow(v);
}

/// |v| without spurious underflow or overflow (the slow path runs only when |v|² is not
/// a normal finite number).
template <class V>
typename V::value_type robust_length(V v) noexcept {
  using T = typename V::value_type;
  const T n2 = length_sq(v);
  if (is_normal_length_sq(n2) || std::isnan(n2)) {
    return std::sqrt(n2);
  }
  const T m = max_abs(v);
  if (m == T(0) || m > std::numeric_limits<T>::max()) return m;
  return m * std::sqrt(length_sq(v / m));
}
}  // namespace detail

/// |v|, accurate for every finite v (no underflow of |v|² for tiny v, no overflow for huge v).
template <class T>
T length(vec3<T> a) noexcept {
  return detail::robust_length(a);
}
template <class T>
T length(vec4<T> a) noexcept {
  return detail::robust_length(a);
}

/// v scaled to unit length, robust to very small and very large v (no underflow).
/// A zero vector has no direction: it is returned unchanged (zero) and ORIENT_ASSERT fires.
/// NaN or infinity in, NaN out.
template <class V, class = typename V::value_type>
V normalize(V v) noexcept {
  using T = typename V::value_type;
  const T n2 = length_sq(v);
  if (detail::is_normal_length_sq(n2)) return v * (T(1) / std::sqrt(n2));
  if (auto u = detail::try_unit_slow(v)) return *u;
  ORIENT_ASSERT(false && "orient::normalize: a zero vector has no direction");
  return V{};
}

/// v scaled to unit length, or nullopt for a zero vector.
template <class V, class = typename V::value_type>
std::optional<V> try_normalize(V v) noexcept {
  return detail::try_unit(v);
}

}  // namespace orient
