// Entities: a row of the registry named by a generational handle (core/handle.hpp). The index
// picks a slot; the generation says which life of that slot the handle means, so a handle kept
// after destroy() is detectably stale (Registry::alive() is false) instead of silently naming
// whatever entity reuses the slot.
#pragma once

#include "penumbra/core/handle.hpp"

#include <cstdint>

namespace penumbra::ecs {

struct EntityTag;
using Entity = penumbra::Handle<EntityTag>;

// The null entity: never alive, never stored in any component storage.
inline constexpr Entity kNull{};

// Component types a view must NOT have: registry.view<A, B>(exclude<C>).
template <class... T>
struct Exclude {};
template <class... T>
inline constexpr Exclude<T...> exclude{};

} // namespace penumbra::ecs
