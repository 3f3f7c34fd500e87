#pragma once
/// Private: the batch rotate kernels: q * v on lanes (one quaternion per lane, or one
/// matrix for many vectors), the scalar loop, and the AVX2 loops over SoA and AoS arrays.
/// Tails (n mod lanes) go through a small padded buffer, so every element gets the same
/// lane arithmetic wherever it sits in the array.

#include <cstddef>
#include <cstring>

#include "../convert.hpp"
#include "../mat3.hpp"
#include "../quat.hpp"
#include "../vec.hpp"
#include "batch_layout.hpp"
#include "lanes.hpp"
#include "platform.hpp"

namespace orient::detail::batch {

// ---- scalar loops (every target) ----

template <class T>
void rotate1_scalar(const quat<T>& q, const T* x, const T* y, const T* z, T* ox, T* oy, T* oz,
                    std::size_t n) noexcept {
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<T> r = q * vec3<T>{x[i], y[i], z[i]};
    ox[i] = r.x, oy[i] = r.y, oz[i] = r.z;
  }
}

#if ORIENT_DETAIL_BATCH_SIMD
/// q * v on lanes: quat.hpp's v + 2w(u×v) + 2u×(u×v) as v + 2 (w t + u × t) with
/// t = u × v, fused: 18 operations (the doubling folded into the last multiply-add).
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> rotate_lanes(const v4<V>& q, const v3<V>& v) noexcept {
  const V tx = fms(q.y, v.z, q.z * v.y), ty = fms(q.z, v.x, q.x * v.z),
          tz = fms(q.x, v.y, q.y * v.x);
  const V two = splat(typename V::scalar(2), V{});
  return {fma(two, fma(q.w, tx, fms(q.y, tz, q.z * ty)), v.x),
          fma(two, fma(q.w, ty, fms(q.z, tx, q.x * tz)), v.y),
          fma(two, fma(q.w, tz, fms(q.x, ty, q.y * tx)), v.z)};
}

/// One matrix with each entry in every lane (columns, as mat3).
template <class V>
struct m3 {
  v3<V> c[3];
};
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> splat_vec3(const vec3<T>& v) noexcept {
  return {splat(v.x, V{}), splat(v.y, V{}), splat(v.z, V{})};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline m3<V> splat_mat(const mat3<T>& m) noexcept {
  return {{splat_vec3<V>(m.c[0]), splat_vec3<V>(m.c[1]), splat_vec3<V>(m.c[2])}};
}
/// m * v on lanes, column 0 first as mat3's operator*: 3 products and 6 multiply-adds.
/// The many-vectors-by-one-q loops turn by to_mat3(q) this way: 9 operations per vector
/// where rotate_lanes takes 18, the same rotation (v + 2w(u×v) + 2u×(u×v) is the matrix
/// I + 2w[u]× + 2(uuᵀ − |u|²I) = to_mat3(q), for any q), rounded differently.
template <class V>
ORIENT_DETAIL_TARGET_AVX2 inline v3<V> mul_lanes(const m3<V>& m, const v3<V>& v) noexcept {
  return {fma(m.c[2].x, v.z, fma(m.c[1].x, v.y, m.c[0].x * v.x)),
          fma(m.c[2].y, v.z, fma(m.c[1].y, v.y, m.c[0].y * v.x)),
          fma(m.c[2].z, v.z, fma(m.c[1].z, v.y, m.c[0].z * v.x))};
}

/// rotate1's array-of-structs step, L vectors turned by one matrix: moved to lanes,
/// multiplied and moved back.
template <class V>
struct aos_rotation {
  m3<V> m;
};
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline aos_rotation<V> make_aos_rotation(const mat3<T>& m, V) noexcept {
  return {splat_mat<V>(m)};
}
template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 inline void rotate_aos_block(const aos_rotation<V>& r, const vec3<T>* in,
                                                       vec3<T>* out) noexcept {
  store_aos(out, mul_lanes(r.m, load_aos(in, V{})));
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate1_soa_simd(const quat<T>& q, const T* x, const T* y,
                                                const T* z, T* ox, T* oy, T* oz,
                                                std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  const m3<V> rm = splat_mat<V>(to_mat3(q));
  std::size_t i = 0;
  if (n >= L) {  // the next block loaded before this one is stored (see rotate_soa_simd)
    v3<V> v{load(x, V{}), load(y, V{}), load(z, V{})};
    for (; i + 2 * L <= n; i += L) {
      const std::size_t j = i + L;
      const v3<V> vn{load(x + j, V{}), load(y + j, V{}), load(z + j, V{})};
      const v3<V> r = mul_lanes(rm, v);
      store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
      v = vn;
    }
    const v3<V> r = mul_lanes(rm, v);
    store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
    i += L;
  }
  if (i == n) return;
  T bx[L] = {}, by[L] = {}, bz[L] = {};
  const std::size_t m = n - i;
  std::memcpy(bx, x + i, m * sizeof(T)), std::memcpy(by, y + i, m * sizeof(T)),
      std::memcpy(bz, z + i, m * sizeof(T));
  const v3<V> r = mul_lanes(rm, v3<V>{load(bx, V{}), load(by, V{}), load(bz, V{})});
  store(bx, r.x), store(by, r.y), store(bz, r.z);
  std::memcpy(ox + i, bx, m * sizeof(T)), std::memcpy(oy + i, by, m * sizeof(T)),
      std::memcpy(oz + i, bz, m * sizeof(T));
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate_soa_simd(const T* qx, const T* qy, const T* qz, const T* qw,
                                               const T* x, const T* y, const T* z, T* ox, T* oy,
                                               T* oz, std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  // The next block is loaded before this one is stored: seven input and three output
  // arrays of the same size often sit a multiple of 4 KiB apart, and a load right after a
  // store to the same address bits below 4 KiB waits for it (4K aliasing).
  if (n >= L) {
    v4<V> q{load(qx, V{}), load(qy, V{}), load(qz, V{}), load(qw, V{})};
    v3<V> v{load(x, V{}), load(y, V{}), load(z, V{})};
    for (; i + 2 * L <= n; i += L) {
      const std::size_t j = i + L;
      const v4<V> qn{load(qx + j, V{}), load(qy + j, V{}), load(qz + j, V{}), load(qw + j, V{})};
      const v3<V> vn{load(x + j, V{}), load(y + j, V{}), load(z + j, V{})};
      const v3<V> r = rotate_lanes(q, v);
      store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
      q = qn, v = vn;
    }
    const v3<V> r = rotate_lanes(q, v);
    store(ox + i, r.x), store(oy + i, r.y), store(oz + i, r.z);
    i += L;
  }
  for (; i < n; ++i) {  // tail: the same fused formula, one lane at a time
    T b[7][L] = {};
    const T* src[7] = {qx, qy, qz, qw, x, y, z};
    for (int k = 0; k < 7; ++k) b[k][0] = src[k][i];
    const v3<V> r =
        rotate_lanes(v4<V>{load(b[0], V{}), load(b[1], V{}), load(b[2], V{}), load(b[3], V{})},
                     v3<V>{load(b[4], V{}), load(b[5], V{}), load(b[6], V{})});
    store(b[4], r.x), store(b[5], r.y), store(b[6], r.z);
    ox[i] = b[4][0], oy[i] = b[5][0], oz[i] = b[6][0];
  }
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate1_aos_simd(const quat<T>& q, const vec3<T>* in, vec3<T>* out,
                                                std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  const auto m = make_aos_rotation(to_mat3(q), V{});
  std::size_t i = 0;
  for (; i + L <= n; i += L) rotate_aos_block(m, in + i, out + i);
  if (i == n) return;
  vec3<T> buf[L] = {};
  std::memcpy(static_cast<void*>(buf), in + i, (n - i) * sizeof(vec3<T>));
  rotate_aos_block(m, buf, buf);
  std::memcpy(static_cast<void*>(out + i), buf, (n - i) * sizeof(vec3<T>));
}

template <class V, class T>
ORIENT_DETAIL_TARGET_AVX2 void rotate_aos_simd(const quat<T>* q, const vec3<T>* in, vec3<T>* out,
                                               std::size_t n) noexcept {
  constexpr std::size_t L = V::n;
  std::size_t i = 0;
  for (; i + L <= n; i += L)
    store_aos(out + i, rotate_lanes(load_aos(q + i, V{}), load_aos(in + i, V{})));
  if (i == n) return;
  quat<T> qb[L];
  vec3<T> vb[L] = {};
  std::memcpy(static_cast<void*>(qb), q + i, (n - i) * sizeof(quat<T>));
  std::memcpy(static_cast<void*>(vb), in + i, (n - i) * sizeof(vec3<T>));
  store_aos(vb, rotate_lanes(load_aos(qb, V{}), load_aos(vb, V{})));
  std::memcpy(static_cast<void*>(out + i), vb, (n - i) * sizeof(vec3<T>));
}
#endif  // ORIENT_DETAIL_BATCH_SIMD

}  // namespace orient::detail::batch
