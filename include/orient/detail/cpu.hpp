#pragma once
/// Private: what the CPU running the program can do, asked once (for the batch kernels'
/// run-time dispatch). The answer is kept in a relaxed atomic, not a function-local static,
/// so it is race-free without thread-safe statics (-fno-threadsafe-statics): two threads
/// that ask at once both compute the same answer.

#include "platform.hpp"

#if ORIENT_DETAIL_BATCH_SIMD
#include <atomic>
#endif

namespace orient::detail {

#if ORIENT_DETAIL_BATCH_SIMD
/// 0 = not asked yet, 1 = no, 2 = yes.
inline std::atomic<int> cpu_avx2_fma_state{0};

/// Whether the CPU has AVX2 and FMA (the batch kernels' instructions).
inline bool cpu_has_avx2_fma() noexcept {
  int state = cpu_avx2_fma_state.load(std::memory_order_relaxed);
  if (state == 0) {
    __builtin_cpu_init();
    state = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 2 : 1;
    cpu_avx2_fma_state.store(state, std::memory_order_relaxed);
  }
  return state == 2;
}
#else
inline bool cpu_has_avx2_fma() noexcept { return false; }
#endif

}  // namespace orient::detail
