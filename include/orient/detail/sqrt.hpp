#pragma once
/// Private: the square-root instruction itself, for float and double where the compiler
/// has the x86 builtins (g++ and clang++ with SSE2), else std::sqrt. Its value is
/// std::sqrt's for every x (NaN for x < 0); what it leaves out is errno, which std::sqrt
/// must set for x < 0, so compilers put a compare and a library call beside the
/// instruction. clang++ lowers the builtin to its plain square root, which a loop around it
/// can vectorize; g++ keeps it as the one instruction.

#include <cmath>
#include <type_traits>

#include "attributes.hpp"

namespace orient::detail {

template <class T>
ORIENT_DETAIL_ALWAYS_INLINE T sqrt_instruction(T x) noexcept {
#if (defined(__GNUC__) || defined(__clang__)) && defined(__SSE2__)
  if constexpr (std::is_same_v<T, float>) {
    typedef float f4 __attribute__((vector_size(16)));
    const f4 v = {x, 0.0f, 0.0f, 0.0f};
    return __builtin_ia32_sqrtss(v)[0];
  } else if constexpr (std::is_same_v<T, double>) {
    typedef double d2 __attribute__((vector_size(16)));
    const d2 v = {x, 0.0};
    return __builtin_ia32_sqrtsd(v)[0];
  } else {
    return std::sqrt(x);
  }
#else
  return std::sqrt(x);
#endif
}

}  // namespace orient::detail
