penumbra_library(render
  SOURCES src/gpu_scene.cpp src/half_visibility.cpp src/renderer.cpp src/sky_pass.cpp src/light_spheres_pass.cpp
  DEPS penumbra::core penumbra::ecs penumbra::gpu penumbra::scene glm::glm)
