// Typed handles: an index plus a generation, with a distinguished invalid value. Resources cross
// module boundaries as handles, never as raw pointers, so a stale handle can be detected.
#pragma once

#include <cstdint>
#include <functional>

namespace penumbra {

template <class Tag>
struct Handle {
    static constexpr uint32_t kInvalidIndex = 0xFFFFFFFFu;

    uint32_t index = kInvalidIndex;
    uint32_t generation = 0;

    constexpr bool valid() const { return index != kInvalidIndex; }
    constexpr explicit operator bool() const { return valid(); }
    static constexpr Handle invalid() { return {}; }

    friend constexpr bool operator==(Handle, Handle) = default;
};

} // namespace penumbra

template <class Tag>
struct std::hash<penumbra::Handle<Tag>> {
    size_t operator()(penumbra::Handle<Tag> h) const noexcept {
        return std::hash<uint64_t>{}((uint64_t(h.generation) << 32) | h.index);
    }
};
