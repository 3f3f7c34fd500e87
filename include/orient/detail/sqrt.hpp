#pragma once
/// Private: √x for x ≥ 0 (or NaN), std::sqrt's value. On x86-64 with g++ or clang++
/// (ORIENT_DETAIL_SQRT_BUILTIN) the square-root instruction itself: std::sqrt must also set
/// errno for x < 0, so compilers put a compare and a library call beside the instruction,
/// which keeps clang++'s loops from vectorizing. Elsewhere std::sqrt.

#include <cmath>
#include <type_traits>

#include "platform.hpp"

namespace orient::detail {

template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_nonneg(T x) noexcept {
#if ORIENT_DETAIL_SQRT_BUILTIN
  if constexpr (std::is_same_v<T, float>) {
    typedef float f4 __attribute__((vector_size(16)));
    const f4 v = {x, 0.0f, 0.0f, 0.0f};
    return __builtin_ia32_sqrtss(v)[0];
  } else if constexpr (std::is_same_v<T, double>) {
    typedef double d2 __attribute__((vector_size(16)));
    const d2 v = {x, 0.0};
    return __builtin_ia32_sqrtsd(v)[0];
  }
#endif
  return std::sqrt(x);
}

}  // namespace orient::detail
