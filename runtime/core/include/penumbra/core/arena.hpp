// A per-frame bump allocator. Everything a frame allocates comes from here and is released at
// once by reset() at the start of the next frame. Blocks are kept between frames, so a steady
// frame allocates nothing from the heap. Not thread-safe: each job takes its own arena or
// allocates up front on the submitting thread.
#pragma once

#include <cstddef>
#include <memory>
#include <memory_resource>
#include <new>
#include <span>
#include <type_traits>
#include <vector>

namespace penumbra {

class FrameArena : public std::pmr::memory_resource {
public:
    explicit FrameArena(size_t block_bytes = 1 << 20);
    ~FrameArena() override;
    FrameArena(const FrameArena&) = delete;
    FrameArena& operator=(const FrameArena&) = delete;

    void* allocate_bytes(size_t bytes, size_t align = alignof(std::max_align_t));

    // Uninitialised storage for n trivially destructible objects (value-initialised).
    template <class T>
    std::span<T> alloc(size_t n) {
        static_assert(std::is_trivially_destructible_v<T>, "arena memory is never destroyed");
        T* p = static_cast<T*>(allocate_bytes(n * sizeof(T), alignof(T)));
        for (size_t i = 0; i < n; ++i)
            new (p + i) T();
        return {p, n};
    }

    // Frees everything allocated since the last reset; keeps the blocks (merged into one when
    // the frame overflowed the first block, so the next frame fits in one).
    void reset();

    size_t bytes_used() const { return used_total_; }
    size_t bytes_reserved() const;
    size_t high_water() const { return high_water_; }

private:
    void* do_allocate(size_t bytes, size_t align) override { return allocate_bytes(bytes, align); }
    void do_deallocate(void*, size_t, size_t) override {}
    bool do_is_equal(const std::pmr::memory_resource& o) const noexcept override {
        return this == &o;
    }

    struct Block {
        std::unique_ptr<std::byte[]> data;
        size_t size = 0;
    };
    std::vector<Block> blocks_;
    size_t current_ = 0; // index of the block being bumped
    size_t offset_ = 0;  // bytes used in the current block
    size_t used_total_ = 0;
    size_t high_water_ = 0;
    size_t block_bytes_;
};

} // namespace penumbra
