penumbra_library(render
  SOURCES src/gpu_scene.cpp src/renderer.cpp
  DEPS penumbra::core penumbra::ecs penumbra::gpu penumbra::scene glm::glm)
