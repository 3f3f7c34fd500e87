#pragma once
/// Private: √x, std::sqrt's value, without std::sqrt's errno. std::sqrt must set errno for
/// x < 0, so compilers put a compare and a library call beside the square-root instruction.
/// sqrt_instruction is the instruction itself on x86-64 with g++ and clang++
/// (ORIENT_DETAIL_SQRT_BUILTIN), std::sqrt elsewhere. sqrt_nonneg takes it with clang++
/// (ORIENT_DETAIL_SQRT_NONNEG_BUILTIN), whose loops the call keeps from vectorizing; g++'s
/// code around std::sqrt measured faster there (float to_rpy at -O2: 16.0 against 18.7 ns).

#include <cmath>
#include <type_traits>

#include "platform.hpp"

namespace orient::detail {

template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_instruction(T x) noexcept {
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

/// √x for x ≥ 0 or NaN.
template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_nonneg(T x) noexcept {
#if ORIENT_DETAIL_SQRT_NONNEG_BUILTIN
  return sqrt_instruction(x);
#else
  return std::sqrt(x);
#endif
}

}  // namespace orient::detail
