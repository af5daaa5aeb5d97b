// The whole ECS in one include: entities, sparse sets, storages, views, the registry and the
// system scheduler. Each header states its rules; runtime/ecs/README.md gives the reasons.
#pragma once

#include "penumbra/ecs/entity.hpp"
#include "penumbra/ecs/registry.hpp"
#include "penumbra/ecs/scheduler.hpp"
#include "penumbra/ecs/sparse_set.hpp"
#include "penumbra/ecs/storage.hpp"
#include "penumbra/ecs/view.hpp"
