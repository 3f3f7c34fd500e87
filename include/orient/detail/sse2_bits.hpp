#pragma once
/// Private: what SSE2's float lanes need to keep their results under -ffast-math: sign-bit
/// masks built from integers (a -0.0f constant may be folded to +0.0f under
/// -fno-signed-zeros, which would turn every "and/xor with the sign bit" into a no-op),
/// and trig.hpp's in_order barrier on a register.

#include <cstdint>

#include "platform.hpp"

#if ORIENT_DETAIL_SSE2_LANES
#include <emmintrin.h>

namespace orient::detail {

/// The sign bit in every lane.
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_sign_bits() noexcept {
  return _mm_castsi128_ps(_mm_set1_epi32(INT32_MIN));
}

/// The sign bit in the lanes whose bit is set in mask, else 0 (for xor).
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_sign_lanes(int mask) noexcept {
  const auto lane = [mask](int i) { return (mask >> i & 1) != 0 ? INT32_MIN : 0; };
  return _mm_castsi128_ps(_mm_setr_epi32(lane(0), lane(1), lane(2), lane(3)));
}

/// v itself, opaque to the optimizer where it may reassociate (as trig.hpp's in_order).
ORIENT_DETAIL_ALWAYS_INLINE __m128 sse_in_order(__m128 v) noexcept {
#if ORIENT_DETAIL_REASSOCIATES
  __asm__("" : "+x"(v));
#endif
  return v;
}

}  // namespace orient::detail
#endif  // ORIENT_DETAIL_SSE2_LANES
