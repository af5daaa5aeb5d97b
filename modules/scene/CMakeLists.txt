penumbra_library(scene
  SOURCES src/camera.cpp src/instantiate.cpp src/camera_path.cpp src/scene_file.cpp
  DEPS penumbra::core penumbra::ecs penumbra::assets glm::glm)
