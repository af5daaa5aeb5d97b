#include "penumbra/core/arena.hpp"

#include "penumbra/core/check.hpp"

#include <algorithm>
#include <cstdint>

namespace penumbra {

FrameArena::FrameArena(size_t block_bytes) : block_bytes_(std::max<size_t>(block_bytes, 256)) {}
FrameArena::~FrameArena() = default;

void* FrameArena::allocate_bytes(size_t bytes, size_t align) {
    PENUMBRA_CHECK(align != 0 && (align & (align - 1)) == 0, "alignment must be a power of two");
    if (bytes == 0) bytes = 1;
    for (;;) {
        if (current_ < blocks_.size()) {
            Block& b = blocks_[current_];
            auto base = reinterpret_cast<uintptr_t>(b.data.get());
            uintptr_t p = (base + offset_ + align - 1) & ~(uintptr_t(align) - 1);
            size_t end = size_t(p - base) + bytes;
            if (end <= b.size) {
                used_total_ += end - offset_;
                offset_ = end;
                high_water_ = std::max(high_water_, used_total_);
                return reinterpret_cast<void*>(p);
            }
            ++current_;
            offset_ = 0;
            continue;
        }
        size_t size = std::max(block_bytes_, bytes + align);
        blocks_.push_back(Block{std::make_unique<std::byte[]>(size), size});
    }
}

void FrameArena::reset() {
    if (blocks_.size() > 1) {
        // The last frame needed more than one block: replace them by one that fits it all.
        size_t total = bytes_reserved();
        blocks_.clear();
        blocks_.push_back(Block{std::make_unique<std::byte[]>(total), total});
    }
    current_ = 0;
    offset_ = 0;
    used_total_ = 0;
}

size_t FrameArena::bytes_reserved() const {
    size_t total = 0;
    for (const auto& b : blocks_)
        total += b.size;
    return total;
}

} // namespace penumbra
