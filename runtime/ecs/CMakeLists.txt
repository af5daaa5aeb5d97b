penumbra_library(ecs
  SOURCES src/sparse_set.cpp src/registry.cpp src/scheduler.cpp
  DEPS penumbra::core)
