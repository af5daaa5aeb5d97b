// Dense small integers per component/resource type, so the registry finds a type's storage by
// indexing a vector (no hashing, no RTTI). Indices are handed out on first use, process-wide.
//
// Across shared libraries (hot-reloaded modules) the function-local static below is unified by
// the dynamic linker (default visibility, vague linkage), so host and module agree on the index.
// A module built with -fvisibility=hidden would get its own copy: keep component types visible.
#pragma once

#include <cstdint>
#include <type_traits>

namespace penumbra::ecs::detail {

uint32_t next_type_index();

template <class T>
uint32_t type_index() {
    static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "strip cv/ref before asking");
    static const uint32_t index = next_type_index();
    return index;
}

} // namespace penumbra::ecs::detail
