#pragma once
// The mixed_march test: what main.cpp and the two case translation units (baseline.cpp,
// v3.cpp) share. Only plain structs and pointers cross between them, so that the test's own
// scaffolding instantiates no template in both case units.

#include <cstddef>
#include <orient/batch.hpp>
#include <orient/euler.hpp>
#include <orient/mat3.hpp>
#include <orient/quat.hpp>
#include <orient/vec.hpp>

namespace mixed_march {

/// n inputs of each kind for one scalar type, and scratch arrays of n for the batch calls.
template <class T>
struct typed_inputs {
  std::size_t n = 0;
  const orient::quat<T>* q0 = nullptr;     // unit; a share near gimbal lock (zxy)
  const orient::quat<T>* q1 = nullptr;     // unit; a share equal, near or opposite to q0
  const orient::quat<T>* q2 = nullptr;     // unit
  const orient::quat<T>* q3 = nullptr;     // unit
  const orient::quat<T>* raw = nullptr;    // any length from tiny to huge
  const orient::quat<T>* small = nullptr;  // arguments of exp
  const orient::vec3<T>* v0 = nullptr;
  const orient::vec3<T>* v1 = nullptr;  // a share opposite or nearly opposite to v0
  const orient::rpy<T>* angles_rpy = nullptr;
  const orient::euler<T>* angles = nullptr;
  const orient::mat3<T>* m = nullptr;  // rotations; a share of half turns
  const T* t = nullptr;                // mostly in [0, 1], some 0, 1 and outside
  orient::quat<T>* out_q = nullptr;
  orient::vec3<T>* out_v = nullptr;
};

struct inputs {
  typed_inputs<float> f;
  typed_inputs<double> d;
};

/// Receives each result: count scalars of scalar_size bytes, under the name type + func +
/// variant (the same name in the same order from both case units).
struct sink {
  void* context;
  void (*put)(void* context, const char* type, const char* func, const char* variant,
              const void* scalars, std::size_t scalar_size, std::size_t count);
};

}  // namespace mixed_march

// The functions of one case unit; each unit defines them in its own namespace.
#define MIXED_MARCH_DECLARE(ns)                                              \
  namespace ns {                                                             \
  /* orient::active_batch_path() as seen from this unit. */                  \
  orient::batch_path active_path() noexcept;                                 \
  /* The instruction-set and math macros this unit was compiled with. */     \
  const char* target_macros() noexcept;                                      \
  /* Every case on every input, in a fixed order, into out. */               \
  void run_all(const mixed_march::inputs& in, const mixed_march::sink& out); \
  }

MIXED_MARCH_DECLARE(baseline_tu)
MIXED_MARCH_DECLARE(v3_tu)
