#include "penumbra/platform/heap.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace penumbra::platform {

bool retain_freed_memory(const HeapPolicy& policy) {
#if defined(__GLIBC__)
    if (policy.mmap_threshold > size_t(INT_MAX) || policy.trim_threshold > size_t(INT_MAX))
        return false;
    // Setting either turns glibc's dynamic thresholds off, so both are set.
    const bool mmap_ok = mallopt(M_MMAP_THRESHOLD, int(policy.mmap_threshold)) == 1;
    const bool trim_ok = mallopt(M_TRIM_THRESHOLD, int(policy.trim_threshold)) == 1;
    return mmap_ok && trim_ok;
#else
    (void)policy;
    return false;
#endif
}

} // namespace penumbra::platform
