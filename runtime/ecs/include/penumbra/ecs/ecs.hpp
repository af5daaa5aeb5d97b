// The whole ECS in one include: entities, sparse sets, storages, views, the registry and the
// system scheduler. See runtime/ecs/README.md for the rules they follow.
#pragma once

#include "penumbra/ecs/entity.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/ecs/scheduler.hpp"
#include "penumbra/ecs/sparse_set.hpp"
#include "penumbra/ecs/storage.hpp"
#include "penumbra/ecs/view.hpp"
