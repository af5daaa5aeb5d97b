// skin_fast's block loop for SSE2, the x86-64 baseline.
#include "skinning_fast_detail.hpp"

#include <emmintrin.h>

#include <algorithm>

namespace penumbra::animation::detail::sse2 {

#include "skinning_fast_kernel.inl"

} // namespace penumbra::animation::detail::sse2
