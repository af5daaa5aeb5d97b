// The process heap's policy for a program that renders frame after frame. By default glibc
// returns freed memory at the top of the heap to the OS (trim) and serves large blocks with
// mmap/munmap, so a driver that allocates and frees big blocks every frame (Mesa's llvmpipe:
// the page faults come from its JIT code and its rasterizer) faults their pages in again, every
// frame.
// Keeping freed memory in the process trades resident size (at most the thresholds) for that.
#pragma once

#include <cstddef>

namespace penumbra::platform {

struct HeapPolicy {
    size_t mmap_threshold = size_t(32) << 20; // blocks above come from mmap, returned at free
    size_t trim_threshold = size_t(64) << 20; // free memory above this at the heap's top is
                                              // returned to the OS
};

// Applies `policy` to the process heap (glibc's mallopt). Process-wide: for a program's own main
// loop (app::AppDesc::retain_heap), not for libraries. False where the C library has no such
// controls or refused a value.
bool retain_freed_memory(const HeapPolicy& policy = {});

} // namespace penumbra::platform
