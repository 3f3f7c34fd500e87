// The mixed_march cases, included by baseline.cpp and by v3.cpp with MIXED_NS set to the
// unit's own namespace: the two units hold the same code under different names, compiled
// with different -march, and each runs its own copy. orient's inline functions, which the
// cases call, are the same by name in both units: their results must not depend on the
// unit's -march (main.cpp compares the two units' results bit for bit).

#ifndef MIXED_NS
#error "define MIXED_NS (the unit's namespace) before including mixed_march_cases.hpp"
#endif

#include <cstddef>
#include <orient/orient.hpp>
#include <type_traits>

#include "mixed_march.hpp"

namespace MIXED_NS {
namespace {

template <class T>
constexpr const char* type_name = std::is_same_v<T, float> ? "float" : "double";

template <class T>
void put_scalar(const mixed_march::sink& s, const char* func, const char* variant, T v) {
  s.put(s.context, type_name<T>, func, variant, &v, sizeof(T), 1);
}

template <class T>
void put_vec(const mixed_march::sink& s, const char* func, const char* variant,
             const orient::vec3<T>& v) {
  const T a[3] = {v.x, v.y, v.z};
  s.put(s.context, type_name<T>, func, variant, a, sizeof(T), 3);
}

template <class T>
void put_quat(const mixed_march::sink& s, const char* func, const char* variant,
              const orient::quat<T>& q) {
  const T a[4] = {q.x, q.y, q.z, q.w};
  s.put(s.context, type_name<T>, func, variant, a, sizeof(T), 4);
}

template <class T>
void put_euler(const mixed_march::sink& s, const char* func, const char* variant,
               const orient::euler<T>& e) {
  const T a[3] = {e.first, e.second, e.third};
  s.put(s.context, type_name<T>, func, variant, a, sizeof(T), 3);
}

template <class T>
void put_rpy(const mixed_march::sink& s, const char* func, const char* variant,
             const orient::rpy<T>& r) {
  const T a[3] = {r.roll, r.pitch, r.yaw};
  s.put(s.context, type_name<T>, func, variant, a, sizeof(T), 3);
}

template <class T>
void put_mat(const mixed_march::sink& s, const char* func, const char* variant,
             const orient::mat3<T>& m) {
  const T a[9] = {m.c[0].x, m.c[0].y, m.c[0].z, m.c[1].x, m.c[1].y,
                  m.c[1].z, m.c[2].x, m.c[2].y, m.c[2].z};
  s.put(s.context, type_name<T>, func, variant, a, sizeof(T), 9);
}

struct sequence {
  orient::axes ax;
  const char* world;
  const char* object;
};

// Tait-Bryan (zxy is roll-pitch-yaw) and proper sequences.
constexpr sequence sequences[] = {
    {orient::axes::xyz, ", xyz, world", ", xyz, object"},
    {orient::axes::zxy, ", zxy, world", ", zxy, object"},
    {orient::axes::zyx, ", zyx, world", ", zyx, object"},
    {orient::axes::yzx, ", yzx, world", ", yzx, object"},
    {orient::axes::zxz, ", zxz, world", ", zxz, object"},
    {orient::axes::yxy, ", yxy, world", ", yxy, object"},
};

template <class T>
void run_typed(const mixed_march::typed_inputs<T>& in, const mixed_march::sink& s) {
  using orient::frame;
  const std::size_t n = in.n;

  // Roll-pitch-yaw and Euler angles.
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "to_quat(rpy)", ", world", orient::to_quat(in.angles_rpy[i], frame::world));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "to_quat(rpy)", ", object", orient::to_quat(in.angles_rpy[i], frame::object));
  for (std::size_t i = 0; i < n; ++i)
    put_rpy(s, "to_rpy(q)", ", world", orient::to_rpy(in.q0[i], frame::world));
  for (std::size_t i = 0; i < n; ++i)
    put_rpy(s, "to_rpy(q)", ", object", orient::to_rpy(in.q0[i], frame::object));
  for (const sequence& seq : sequences) {
    for (std::size_t i = 0; i < n; ++i)
      put_quat(s, "to_quat(euler)", seq.world, orient::to_quat(in.angles[i], seq.ax, frame::world));
    for (std::size_t i = 0; i < n; ++i)
      put_quat(s, "to_quat(euler)", seq.object,
               orient::to_quat(in.angles[i], seq.ax, frame::object));
    for (std::size_t i = 0; i < n; ++i)
      put_euler(s, "to_euler(q)", seq.world, orient::to_euler(in.q0[i], seq.ax, frame::world));
    for (std::size_t i = 0; i < n; ++i)
      put_euler(s, "to_euler(q)", seq.object, orient::to_euler(in.q0[i], seq.ax, frame::object));
  }

  // Matrices.
  for (std::size_t i = 0; i < n; ++i) put_mat(s, "to_mat3(q)", "", orient::to_mat3(in.q0[i]));
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "to_quat(mat3)", "", orient::to_quat(in.m[i]));

  // The quaternion core.
  for (std::size_t i = 0; i < n; ++i) put_vec(s, "q * v", "", in.q0[i] * in.v0[i]);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "q * q", "", in.q0[i] * in.q1[i]);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "normalize", "", orient::normalize(in.raw[i]));
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "log", ", unit", orient::log(in.q0[i]));
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "log", ", any length", orient::log(in.raw[i]));
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "exp", "", orient::exp(in.small[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_scalar(s, "angle_between", "", orient::angle_between(in.q0[i], in.q1[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "look_rotation", "", orient::look_rotation(in.v0[i], in.v1[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "from_to", "", orient::from_to(in.v0[i], in.v1[i]));

  // Interpolation.
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "slerp", "", orient::slerp(in.q0[i], in.q1[i], in.t[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "nlerp", "", orient::nlerp(in.q0[i], in.q1[i], in.t[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "slerp_fast", "", orient::slerp_fast(in.q0[i], in.q1[i], in.t[i]));
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "squad", "", orient::squad(in.q0[i], in.q1[i], in.q2[i], in.q3[i], in.t[i]));

  // Batch calls (batch.hpp), each on the automatic path.
  orient::to_quat(in.angles_rpy, in.out_q, n, frame::world);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch to_quat(rpy[])", ", world", in.out_q[i]);
  orient::to_quat(in.angles_rpy, in.out_q, n, frame::object);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch to_quat(rpy[])", ", object", in.out_q[i]);
  orient::to_quat(in.angles, in.out_q, n, orient::axes::xyz, frame::world);
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "batch to_quat(euler[])", ", xyz, world", in.out_q[i]);
  orient::to_quat(in.angles, in.out_q, n, orient::axes::zxz, frame::object);
  for (std::size_t i = 0; i < n; ++i)
    put_quat(s, "batch to_quat(euler[])", ", zxz, object", in.out_q[i]);
  orient::to_quat(in.m, in.out_q, n);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch to_quat(mat3[])", "", in.out_q[i]);
  orient::slerp(in.q0, in.q1, in.t, in.out_q, n);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch slerp", ", t[]", in.out_q[i]);
  orient::slerp(in.q0, in.q1, T(0.375), in.out_q, n);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch slerp", ", one t", in.out_q[i]);
  orient::slerp_fast(in.q0, in.q1, in.t, in.out_q, n);
  for (std::size_t i = 0; i < n; ++i) put_quat(s, "batch slerp_fast", ", t[]", in.out_q[i]);
  orient::rotate(in.q0[0], in.v0, in.out_v, n);
  for (std::size_t i = 0; i < n; ++i) put_vec(s, "batch rotate", ", one q", in.out_v[i]);
  orient::rotate(in.q0, in.v0, in.out_v, n);
  for (std::size_t i = 0; i < n; ++i) put_vec(s, "batch rotate", ", pairs", in.out_v[i]);
}

}  // namespace

orient::batch_path active_path() noexcept { return orient::active_batch_path(); }

const char* target_macros() noexcept {
  return ""
#if defined(__AVX__)
         " __AVX__"
#endif
#if defined(__AVX2__)
         " __AVX2__"
#endif
#if defined(__FMA__)
         " __FMA__"
#endif
#if defined(__AVX512F__)
         " __AVX512F__"
#endif
#if defined(__FAST_MATH__)
         " __FAST_MATH__"
#endif
#if defined(__OPTIMIZE__)
         " __OPTIMIZE__"
#endif
#if defined(ORIENT_NO_INTRINSICS)
         " ORIENT_NO_INTRINSICS"
#endif
      ;
}

void run_all(const mixed_march::inputs& in, const mixed_march::sink& out) {
  run_typed(in.f, out);
  run_typed(in.d, out);
}

}  // namespace MIXED_NS
