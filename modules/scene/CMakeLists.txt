penumbra_library(scene
  SOURCES
    src/camera.cpp
    src/instantiate.cpp
    src/camera_path.cpp
    src/scene_file.cpp
    src/node_extras.cpp
    src/lights.cpp
    src/orbit.cpp
    src/ground.cpp
  DEPS penumbra::core penumbra::ecs penumbra::assets glm::glm
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
