# The shadow module's ECS adapter: casters and lights from the registry into the CPU frame
# pipeline (modules/shadow). No GL, like the module it adapts.
penumbra_library(shadow_system
  SOURCES src/shadow_system.cpp
  DEPS penumbra::shadow penumbra::scene penumbra::ecs)
