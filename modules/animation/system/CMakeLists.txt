# The animation module's ECS systems (the pure algorithms are in modules/animation).
penumbra_library(animation_system
  SOURCES src/animation_system.cpp
  DEPS penumbra::animation penumbra::scene penumbra::ecs penumbra::core)
