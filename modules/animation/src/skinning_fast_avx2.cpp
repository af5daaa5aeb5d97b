// skin_fast's block loop for AVX2 + FMA (this file is built with -mavx2 -mfma; skin_fast calls it
// only when the CPU has both).
#include "skinning_fast_detail.hpp"

#include <immintrin.h>

#include <algorithm>

namespace penumbra::animation::detail::avx2 {

#include "skinning_fast_kernel.inl"

} // namespace penumbra::animation::detail::avx2
