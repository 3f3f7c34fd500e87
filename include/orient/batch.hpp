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
#include "detail/batch_euler.hpp"
#include "detail/batch_matrix.hpp"
#include "detail/batch_rotate.hpp"
#include "detail/batch_slerp.hpp"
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
/// pairs: random, nearly equal, nearly opposite; t in [0, 1]): AVX2 lanes float 3.5e-7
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
/// [0, 1]), AVX2 lanes: float 3.5e-7 rad, double 1.7e-10 rad (slerp_fast's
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
